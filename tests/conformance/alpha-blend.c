/*
 * alpha-blend — conformance: the standard glBlendFunc(GL_SRC_ALPHA,
 * GL_ONE_MINUS_SRC_ALPHA) over overlapping smooth-shaded quads, plus
 * GL_ONE, GL_ONE (additive, saturating) and GL_DST_COLOR, GL_ZERO.
 */
#include <lightlab/glut.h>

void quad(float x, float y, float s, float r, float g, float b, float a)
{
    glBegin(GL_QUADS);
    glColor4f(r, g, b, a);        glVertex2f(x, y);
    glColor4f(g, b, r, a * 0.5f); glVertex2f(x + s, y);
    glColor4f(b, r, g, a);        glVertex2f(x + s, y + s);
    glColor4f(r, g, b, 1.0f - a); glVertex2f(x, y + s);
    glEnd();
}

void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 1.0, 0.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (i = 0; i < 5; i++) quad(0.05f + 0.08f * i, 0.5f + 0.05f * i, 0.3f, 1.0f, 0.2f * i, 0.1f, 0.2f + 0.15f * i);
    glBlendFunc(GL_ONE, GL_ONE);
    for (i = 0; i < 3; i++) quad(0.55f + 0.08f * i, 0.55f, 0.25f, 0.4f, 0.3f, 0.2f * i, 1.0f);
    glBlendFunc(GL_DST_COLOR, GL_ZERO);
    quad(0.1f, 0.05f, 0.8f, 0.9f, 0.6f, 0.3f, 1.0f);
    glDisable(GL_BLEND);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
    glutInitWindowSize(400, 400);
    glutCreateWindow("alpha-blend");
    glClearColor(0.3, 0.35, 0.4, 1.0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
