/*
 * scissor-alpha — conformance: the scissor test (GL 2.1 §4.1.2) and the
 * alpha test (§4.1.4), as course programs use them: a glClear limited to
 * the scissor rectangle (§4.2.3), a lit sphere, lines and points cut by it,
 * and triangles whose alpha runs from 0 to 1 under each alpha function. The
 * alpha test comes before the depth test: a rejected fragment in front
 * writes no depth, so what is drawn behind it afterwards shows.
 */
#include <lightlab/glut.h>

static void alpha_triangle(float x, float y, GLenum func, float ref)
{
    glAlphaFunc(func, ref);
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.8f, 0.2f, 0.0f);
    glVertex3f(x, y, 0.5f);
    glColor4f(0.2f, 0.8f, 1.0f, 1.0f);
    glVertex3f(x + 0.9f, y, 0.5f);
    glColor4f(0.9f, 0.3f, 0.9f, 0.5f);
    glVertex3f(x + 0.45f, y + 0.8f, 0.5f);
    glEnd();
}

void display(void)
{
    GLfloat position[] = {1.0f, 1.0f, 2.0f, 0.0f};
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);

    /* The left half: a scissored clear, then a lit sphere, lines and points
     * that cross the rectangle's edges. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(20, 110, 150, 170);
    glClearColor(0.25f, 0.2f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glPushMatrix();
    glTranslatef(-1.1f, 0.3f, 0.0f);
    glutSolidSphere(0.8, 32, 32);
    glPopMatrix();
    glDisable(GL_LIGHTING);
    glColor3f(0.9f, 0.9f, 0.9f);
    glBegin(GL_LINES);
    glVertex2f(-1.95f, -0.3f);
    glVertex2f(0.1f, 1.4f);
    glVertex2f(-1.9f, 1.2f);
    glVertex2f(-0.2f, -0.5f);
    glEnd();
    glBegin(GL_POINTS);
    for (int i = 0; i < 40; i++) glVertex2f(-1.95f + 0.05f * i, 0.9f - 0.03f * i);
    glEnd();
    /* An empty rectangle: nothing passes. */
    glScissor(0, 0, 0, 0);
    glColor3f(1.0f, 0.0f, 0.0f);
    glRectf(-2.0f, -2.0f, 2.0f, 2.0f);
    glDisable(GL_SCISSOR_TEST);

    /* The right half: the alpha functions, alpha 0 to 1 across each. */
    glEnable(GL_ALPHA_TEST);
    alpha_triangle(0.05f, 1.0f, GL_GREATER, 0.5f);
    alpha_triangle(1.05f, 1.0f, GL_LESS, 0.5f);
    alpha_triangle(0.05f, 0.0f, GL_GEQUAL, 0.25f);
    alpha_triangle(1.05f, 0.0f, GL_LEQUAL, 0.75f);
    alpha_triangle(0.05f, -1.0f, GL_NOTEQUAL, 0.5f);
    alpha_triangle(1.05f, -1.0f, GL_NEVER, 0.5f);
    /* A constant alpha of exactly the reference: GL_EQUAL passes it. */
    glAlphaFunc(GL_EQUAL, 0.5f);
    glColor4f(0.3f, 1.0f, 0.3f, 0.5f);
    glRectf(0.1f, -1.9f, 0.6f, -1.6f);
    /* Out of range: the reference value is clamped to 1, so GL_LESS keeps
     * everything below alpha 1. */
    glAlphaFunc(GL_LESS, 7.0f);
    glColor4f(1.0f, 0.3f, 0.3f, 0.99f);
    glRectf(0.8f, -1.9f, 1.3f, -1.6f);
    /* Rejected in front (z = 1.5, alpha 0 fails GL_GREATER 0), then a quad
     * behind it (z = -1): it must show where the rejected one was. */
    glAlphaFunc(GL_GREATER, 0.0f);
    glColor4f(1.0f, 1.0f, 1.0f, 0.0f);
    glBegin(GL_QUADS);
    glVertex3f(1.5f, -1.9f, -1.5f);
    glVertex3f(1.95f, -1.9f, -1.5f);
    glVertex3f(1.95f, -1.5f, -1.5f);
    glVertex3f(1.5f, -1.5f, -1.5f);
    glEnd();
    glColor4f(0.2f, 0.9f, 0.9f, 1.0f);
    glBegin(GL_QUADS);
    glVertex3f(1.45f, -1.95f, 1.0f);
    glVertex3f(1.98f, -1.95f, 1.0f);
    glVertex3f(1.98f, -1.45f, 1.0f);
    glVertex3f(1.45f, -1.45f, 1.0f);
    glEnd();
    glDisable(GL_ALPHA_TEST);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("scissor-alpha");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
