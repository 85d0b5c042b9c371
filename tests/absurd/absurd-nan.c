/*
 * NaN and infinite vertex coordinates (in glBegin/glEnd, glDrawArrays, lines
 * and points), NaN and infinite normals under lighting, NaN in the matrices:
 * llvmpipe draws nothing of a primitive with a NaN vertex and lights a NaN
 * normal to ambient.
 */
#include "probe.h"
static void tri_with(float bx, float by, float bz) {
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-0.8f, -0.8f, 0);
    glColor3f(0, 1, 0); glVertex3f(bx, by, bz);
    glColor3f(0, 0, 1); glVertex3f(0.0f, 0.8f, 0);
    /* a normal triangle after it, on the right */
    glColor3f(1, 1, 0); glVertex3f(0.2f, -0.9f, 0);
    glColor3f(1, 1, 0); glVertex3f(0.9f, -0.9f, 0);
    glColor3f(1, 1, 0); glVertex3f(0.9f, -0.2f, 0);
    glEnd();
}
static float arr[18];
static void arrays_with(float bx, float by, float bz) {
    float a[18] = {-0.8f, -0.8f, 0, bx, by, bz, 0.0f, 0.8f, 0, 0.2f, -0.9f, 0, 0.9f, -0.9f, 0, 0.9f, -0.2f, 0};
    memcpy(arr, a, sizeof a);
    glColor3f(1, 0, 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, arr);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glDisableClientState(GL_VERTEX_ARRAY);
}
static void lines_points(float bx) {
    glColor3f(1, 1, 1);
    glBegin(GL_LINES);
    glVertex3f(-0.9f, 0.5f, 0); glVertex3f(bx, 0.5f, 0);
    glVertex3f(-0.9f, -0.5f, 0); glVertex3f(0.9f, -0.5f, 0);
    glEnd();
    glBegin(GL_POINTS);
    glVertex3f(bx, 0, 0);
    glVertex3f(0.5f, 0.5f, 0);
    glEnd();
}
void display(void) {
    const float cases[][3] = {{0.8f, -0.8f, 0}, {NAN, 0, 0}, {0, NAN, 0}, {0, 0, NAN}, {INFINITY, 0, 0}, {-INFINITY, 0, 0},
                              {0, INFINITY, 0}, {0, 0, INFINITY}, {INFINITY, INFINITY, 0}};
    const char *names[] = {"finite", "x=NaN", "y=NaN", "z=NaN", "x=+Inf", "x=-Inf", "y=+Inf", "z=+Inf", "x=y=+Inf"};
    char tag[64];
    for (int i = 0; i < 9; i++) {
        clear_all(); tri_with(cases[i][0], cases[i][1], cases[i][2]);
        snprintf(tag, sizeof tag, "begin/end %s", names[i]); summary(tag);
        clear_all(); arrays_with(cases[i][0], cases[i][1], cases[i][2]);
        snprintf(tag, sizeof tag, "drawarrays %s", names[i]); summary(tag);
        clear_all(); lines_points(cases[i][0]);
        snprintf(tag, sizeof tag, "lines+points %s", names[i]); summary(tag);
    }
    /* glVertex4f-like w: w=NaN / w=0 via LoadMatrix giving w */
    /* NaN normals with lighting */
    const float normals[][3] = {{0, 0, 1}, {NAN, 0, 1}, {0, 0, NAN}, {INFINITY, 0, 0}, {0, 0, 0}};
    const char *nn[] = {"n=(0,0,1)", "n=(NaN,0,1)", "n=(0,0,NaN)", "n=(Inf,0,0)", "n=(0,0,0)"};
    for (int norm = 0; norm < 2; norm++)
    for (int i = 0; i < 5; i++) {
        clear_all();
        glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
        if (norm) glEnable(GL_NORMALIZE);
        GLfloat spec[] = {1, 1, 1, 1}; glMaterialfv(GL_FRONT, GL_SPECULAR, spec); glMaterialf(GL_FRONT, GL_SHININESS, 10);
        glBegin(GL_TRIANGLES);
        glNormal3f(0, 0, 1); glVertex3f(-0.8f, -0.8f, 0);
        glNormal3f(normals[i][0], normals[i][1], normals[i][2]); glVertex3f(0.8f, -0.8f, 0);
        glNormal3f(0, 0, 1); glVertex3f(0.0f, 0.8f, 0);
        glEnd();
        glDisable(GL_LIGHTING); glDisable(GL_NORMALIZE);
        snprintf(tag, sizeof tag, "lit %s%s", nn[i], norm ? " NORMALIZE" : ""); summary(tag);
    }
    /* NaN in the modelview */
    const float tr[][3] = {{NAN, 0, 0}, {INFINITY, 0, 0}, {0, 0, NAN}};
    const char *tn[] = {"Translate(NaN,0,0)", "Translate(Inf,0,0)", "Translate(0,0,NaN)"};
    for (int i = 0; i < 3; i++) {
        clear_all();
        glMatrixMode(GL_MODELVIEW); glPushMatrix(); glTranslatef(tr[i][0], tr[i][1], tr[i][2]);
        tri();
        snprintf(tag, sizeof tag, "%s", tn[i]); summary(tag);
        clear_all(); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glNormal3f(0, 0, 1); tri(); glDisable(GL_LIGHTING);
        snprintf(tag, sizeof tag, "%s lit", tn[i]); summary(tag);
        clear_all(); glutSolidSphere(0.5, 8, 8);
        snprintf(tag, sizeof tag, "%s sphere", tn[i]); summary(tag);
        glPopMatrix();
    }
    clear_all();
    glMatrixMode(GL_PROJECTION); glPushMatrix(); glTranslatef(NAN, 0, 0); tri(); glPopMatrix(); glMatrixMode(GL_MODELVIEW);
    summary("projection Translate(NaN)");
    clear_all();
    glMatrixMode(GL_MODELVIEW); glPushMatrix(); glRotatef(NAN, 0, 0, 1); tri(); glPopMatrix();
    summary("Rotate(NaN)");
    clear_all();
    glPushMatrix(); glRotatef(30, NAN, 0, 1); tri(); glPopMatrix();
    summary("Rotate(30,NaN,0,1)");
    clear_all();
    glPushMatrix(); glRotatef(INFINITY, 0, 0, 1); tri(); glPopMatrix();
    summary("Rotate(Inf)");
    clear_all();
    glPushMatrix(); glScalef(NAN, 1, 1); tri(); glPopMatrix();
    summary("Scale(NaN)");
    clear_all();
    glPushMatrix(); glScalef(0, 0, 0); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glNormal3f(0,0,1); tri(); glDisable(GL_LIGHTING); glPopMatrix();
    summary("Scale(0) lit");
    clear_all();
    GLfloat pos[] = {NAN, 0, 1, 0}; glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glNormal3f(0, 0, 1); tri(); glDisable(GL_LIGHTING);
    summary("light pos NaN");
    GLfloat pos2[] = {0, 0, 1, 0}; glLightfv(GL_LIGHT0, GL_POSITION, pos2);
    glViewport(0, 0, W, H);
    clear_all(); tri_with(NAN, 0, 0);
    glutSwapBuffers();
}
MAIN("b")
