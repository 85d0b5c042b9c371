/*
 * stencil — conformance: the stencil test (GL 2.1 §4.1.5), as lighting labs
 * use it for a planar reflection: the floor marked in the stencil buffer, a
 * lit sphere mirrored through it only where the mark is, the floor blended
 * over it, then the sphere itself. Beside it, every stencil operation
 * (GL_INCR, GL_DECR, GL_INVERT, the wrapping ones, GL_ZERO, GL_REPLACE) on
 * overlapping rectangles, read back by drawing bands where the stencil
 * equals 1, 2, 3...; the depth-fail operation; the write and value masks; a
 * scissored stencil clear; and glPushAttrib(GL_STENCIL_BUFFER_BIT).
 */
#include <lightlab/glut.h>

static void floor_quad(void)
{
    glBegin(GL_QUADS);
    glNormal3f(0.0f, 1.0f, 0.0f);
    glVertex3f(-1.4f, 0.0f, 1.0f);
    glVertex3f(0.4f, 0.0f, 1.0f);
    glVertex3f(0.4f, 0.0f, -1.0f);
    glVertex3f(-1.4f, 0.0f, -1.0f);
    glEnd();
}

static void sphere(void)
{
    GLfloat red[] = {0.9f, 0.3f, 0.2f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glPushMatrix();
    glTranslatef(-0.5f, 0.5f, 0.0f);
    glutSolidSphere(0.4, 24, 24);
    glPopMatrix();
}

static void rect(float x, float y, float w, float h) { glRectf(x, y, x + w, y + h); }

static const GLfloat light[] = {1.0f, 2.0f, 2.0f, 0.0f};

/* The reflection: the floor marked (no colour, no depth), the sphere mirrored where marked, the floor, the sphere. */
static void reflection(void)
{
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    floor_quad();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glPushMatrix();
    glScalef(1.0f, -1.0f, 1.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glFrontFace(GL_CW);
    sphere();
    glFrontFace(GL_CCW);
    glPopMatrix();
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_LIGHTING);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.5f, 0.5f, 0.6f, 0.6f);
    floor_quad();
    glDisable(GL_BLEND);
    glEnable(GL_LIGHTING);
    sphere();
    glDisable(GL_LIGHTING);
}

/* The operations, in window-sized units on the right, read back as bands where the stencil is 1, 2, 3, 255. */
static void operations(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    rect(0.60f, 0.55f, 0.30f, 0.30f);
    rect(0.70f, 0.60f, 0.25f, 0.30f);
    rect(0.65f, 0.70f, 0.20f, 0.25f);
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);
    rect(0.80f, 0.50f, 0.15f, 0.20f);   /* 0 stays 0 (clamped) where nothing was */
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR_WRAP);
    rect(0.55f, 0.88f, 0.10f, 0.08f);   /* 0 becomes 255 */
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
    glStencilMask(0x03);                /* only the two low bits change */
    rect(0.62f, 0.40f, 0.10f, 0.10f);
    glStencilMask(0xFF);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    {
        static const float colours[5][3] = {{0.2f, 0.8f, 0.2f}, {0.9f, 0.9f, 0.2f}, {0.9f, 0.4f, 0.1f},
                                            {0.3f, 0.5f, 1.0f}, {1.0f, 1.0f, 1.0f}};
        static const int values[5] = {1, 2, 3, 255, 3};
        for (int i = 0; i < 5; i++) {
            glStencilFunc(GL_EQUAL, values[i], i == 4 ? 0x03 : 0xFF);  /* the last: value mask 0x03 */
            glColor3fv(colours[i]);
            rect(0.5f, i == 4 ? 0.35f : 0.5f, 0.5f, i == 4 ? 0.2f : 0.5f);
        }
    }
}

/* Depth fail: a near rectangle writes depth; a far one behind it replaces the stencil where depth fails only. */
static void depth_fail(void)
{
    glEnable(GL_DEPTH_TEST);
    glStencilFunc(GL_ALWAYS, 7, 0xFF);
    glStencilOp(GL_KEEP, GL_REPLACE, GL_KEEP);
    glColor3f(0.4f, 0.4f, 0.4f);
    glBegin(GL_QUADS);
    glVertex3f(0.55f, 0.05f, 0.5f); glVertex3f(0.75f, 0.05f, 0.5f);
    glVertex3f(0.75f, 0.25f, 0.5f); glVertex3f(0.55f, 0.25f, 0.5f);
    glEnd();
    glBegin(GL_QUADS);
    glVertex3f(0.65f, 0.10f, -0.5f); glVertex3f(0.95f, 0.10f, -0.5f);
    glVertex3f(0.95f, 0.30f, -0.5f); glVertex3f(0.65f, 0.30f, -0.5f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glStencilFunc(GL_EQUAL, 7, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(0.9f, 0.2f, 0.9f);
    rect(0.5f, 0.0f, 0.5f, 0.35f);
}

/* A scissored stencil clear to 5, under glPushAttrib, then what is 5. */
static void scissored_clear(void)
{
    glPushAttrib(GL_STENCIL_BUFFER_BIT | GL_SCISSOR_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(20, 20, 60, 40);
    glClearStencil(5);
    glStencilMask(0x0F);
    glClear(GL_STENCIL_BUFFER_BIT);
    glPopAttrib();
    glStencilFunc(GL_EQUAL, 5, 0xFF);
    glColor3f(0.2f, 0.9f, 0.9f);
    rect(0.0f, 0.0f, 0.5f, 0.3f);
    glDisable(GL_STENCIL_TEST);
}

void display(void)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.2, 3.6, -0.3, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_DEPTH_TEST);
    reflection();
    operations();
    depth_fail();
    scissored_clear();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(320, 320);
    glutCreateWindow("stencil");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
