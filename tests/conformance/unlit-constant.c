/*
 * unlit-constant — conformance: an unlit colour given once, before the
 * draw, is the fragment colour exactly. GL 2.1 §3.5.1 interpolates it, and
 * interpolating a constant gives the constant; the reference's
 * perspective-correct interpolation, c·(1/w) interpolated times w, gives
 * 0.49999997 for 0.5 at some pixels and so 127 for 128 (lightlab-fuzz:
 * 11 of its first 1000 seeds). Mesa reads such a colour as a constant.
 * The colour is per vertex, and interpolated, once a glColor is called
 * between glBegin and glEnd — until the next command that changes state.
 */
#include <lightlab/glut.h>

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(1.0, 2.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glEnable(GL_DEPTH_TEST);

    /* From arrays (glutSolidSphere has no colour array). */
    glColor3f(1.0, 0.5, 0.0);
    glPushMatrix();
    glTranslatef(-0.8, 0.6, 0.0);
    glutSolidSphere(0.9, 24, 24);
    glPopMatrix();

    /* glBegin/glEnd, the colour given before it. */
    glColor3f(0.5, 0.5, 1.0);
    glBegin(GL_TRIANGLES);
    glVertex3f(0.2, -1.5, -1.0);
    glVertex3f(1.8, -1.2, 0.5);
    glVertex3f(1.2, 1.6, -0.5);
    glEnd();
    glBegin(GL_LINES);
    glVertex3f(-1.8, -1.8, 1.0);
    glVertex3f(1.8, -0.2, -1.0);
    glEnd();
    glPointSize(1.0);
    glBegin(GL_POINTS);
    glVertex3f(-1.5, -1.0, 0.5);
    glVertex3f(-1.2, -1.1, 0.0);
    glEnd();

    /* A colour between glBegin and glEnd: per vertex, in this draw and in
     * the next one, which calls none (nothing changed state between). */
    glTranslatef(0.0, 0.0, 0.5);
    glBegin(GL_TRIANGLES);
    glColor3f(0.5, 1.0, 0.5);
    glVertex3f(-1.9, -1.9, 0.0);
    glVertex3f(-0.3, -1.9, 0.0);
    glVertex3f(-1.1, -0.6, 0.0);
    glEnd();
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.2, -1.9, -0.5);
    glVertex3f(1.0, -1.9, -0.5);
    glVertex3f(0.4, -0.9, -0.5);
    glEnd();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("unlit constant");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
