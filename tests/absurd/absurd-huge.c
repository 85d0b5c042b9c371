/*
 * Huge coordinates (1e30, 3e38), huge viewport origins, tiny and infinite
 * matrices: clipping and setup with denormals flushed, the viewport origin
 * clamped to [-32768, 32767].
 */
#include "probe.h"
static void t3(float ax, float ay, float bx, float by, float cx, float cy) {
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(ax, ay, 0);
    glColor3f(0, 1, 0); glVertex3f(bx, by, 0);
    glColor3f(0, 0, 1); glVertex3f(cx, cy, 0);
    glEnd();
}
void display(void) {
    char tag[80];
    /* object coordinates 1e30: clipped (the clipper sees them) */
    clear_all(); t3(-1e30f, -1e30f, 1e30f, -1e30f, 0, 1e30f); summary("obj +-1e30 (clipped)");
    clear_all(); t3(-0.5f, -0.5f, 1e30f, -0.5f, 0, 0.5f); summary("one vertex x=1e30");
    clear_all(); t3(-0.5f, -0.5f, 3e38f, -0.5f, 0, 0.5f); summary("one vertex x=3e38");
    clear_all(); t3(-3e38f, -3e38f, 3e38f, -3e38f, 0, 3e38f); summary("all +-3e38");
    /* window coordinates huge without clipping: an ortho that keeps the
     * vertices inside the clip volume but a viewport of 16384 whose pixels
     * land far outside: use glViewport x far negative with a large w */
    /* Window coordinates beyond 2^31/256 = 8388608 px: only reachable with
     * the viewport; Mesa clamps the viewport to [-32768, 32767] + 16384,
     * so window x stays within ~[-32768, 49152]. Try anyway. */
    GLint xs[] = {0, -16384, 32767, -32768, 8388608, -8388608, 100000000, 2147483000};
    for (int i = 0; i < 8; i++) {
        clear_all();
        glViewport(xs[i], 0, 16384, 16384);
        t3(-1, -1, 1, -1, -1, 1);
        snprintf(tag, sizeof tag, "viewport x=%d 16384^2, full tri", xs[i]); summary(tag);
        clear_all(); glViewport(xs[i], 0, 16384, 16384); glColor3f(1, 1, 1);
        glBegin(GL_POINTS); glVertex3f(-1, -1, 0); glVertex3f(0, 0, 0); glEnd();
        glBegin(GL_LINES); glVertex3f(-1, -0.999f, 0); glVertex3f(1, -0.999f, 0); glEnd();
        snprintf(tag, sizeof tag, "viewport x=%d points+line", xs[i]); summary(tag);
    }
    glViewport(0, 0, W, H);
    /* w tiny: x_c/w_c huge after divide. clip coords (x, y, 0, w) with w=1e-30,
     * inside the clip volume needs |x|<=w, so ndc stays within [-1,1]. Huge
     * ndc needs the vertex outside -> clipped. Try a w of -0 / denormals. */
    glMatrixMode(GL_MODELVIEW);
    clear_all();
    GLfloat m[16] = {1e-30f, 0, 0, 0, 0, 1e-30f, 0, 0, 0, 0, 1e-30f, 0, 0, 0, 0, 1e-30f};
    glPushMatrix(); glLoadMatrixf(m); t3(-0.8f, -0.8f, 0.8f, -0.8f, 0, 0.8f); glPopMatrix();
    summary("modelview scale 1e-30 (w=1e-30)");
    clear_all();
    GLfloat m2[16] = {1e-45f, 0, 0, 0, 0, 1e-45f, 0, 0, 0, 0, 1e-45f, 0, 0, 0, 0, 1e-45f};
    glPushMatrix(); glLoadMatrixf(m2); t3(-0.8f, -0.8f, 0.8f, -0.8f, 0, 0.8f); glPopMatrix();
    summary("modelview scale 1e-45 (denormal w)");
    clear_all();
    GLfloat m3[16] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    glPushMatrix(); glLoadMatrixf(m3); t3(-0.8f, -0.8f, 0.8f, -0.8f, 0, 0.8f); glPopMatrix();
    summary("zero matrix (all clip coords 0)");
    clear_all();
    glPushMatrix(); glScalef(1e30f, 1e30f, 1); t3(-0.8f, -0.8f, 0.8f, -0.8f, 0, 0.8f); glPopMatrix();
    summary("scale 1e30 then tri");
    clear_all();
    glPushMatrix(); glScalef(1e30f, 1e30f, 1e30f); glScalef(1e30f, 1e30f, 1e30f); t3(-0.8f, -0.8f, 0.8f, -0.8f, 0, 0.8f); glPopMatrix();
    summary("scale 1e60 (Inf matrix)");
    /* lines and points at 1e30 */
    clear_all();
    glColor3f(1, 1, 1);
    glBegin(GL_LINES); glVertex3f(-1e30f, 0.1f, 0); glVertex3f(1e30f, 0.1f, 0); glVertex3f(0.1f, -1e30f, 0); glVertex3f(0.1f, 1e30f, 0); glEnd();
    summary("lines +-1e30");
    clear_all();
    glBegin(GL_POINTS); glVertex3f(1e30f, 0, 0); glVertex3f(0, 0, 0); glEnd();
    summary("points 1e30 + origin");
    /* Lines under huge viewports: window coords ~ 8e6 */
    clear_all();
    glViewport(-8000, -8000, 16384, 16384);
    glBegin(GL_LINES); glVertex3f(-1, -1, 0); glVertex3f(1, 1, 0); glEnd();
    glBegin(GL_POINTS); glVertex3f(-0.9765f, -0.9765f, 0); glEnd();
    summary("line diag, viewport -8000 16384");
    glViewport(0, 0, W, H);
    clear_all(); t3(-0.8f, -0.8f, 0.8f, -0.8f, 0, 0.8f);
    glutSwapBuffers();
}
MAIN("g")
