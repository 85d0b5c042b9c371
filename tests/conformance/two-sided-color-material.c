/*
 * two-sided-color-material — a known gap, kept as a test: lightlab-fuzz
 * seed 1862, shrunk. Two-sided lighting with GL_COLOR_MATERIAL tracking
 * the back face's diffuse and a glColor between glBegin and glEnd: Mesa
 * 22.3 lights the back face otherwise than the reference (which follows
 * GL 2.1 §2.14.3 here), and which of the two is right is not yet known.
 * The five seeds of the first 3000 that still differ (1561, 1862, 2368,
 * 2498, 2562) all combine these three. tests/test_conformance.cpp holds
 * the bound this program differs by today: more fails, and a fix shows as
 * fewer pixels in the report (then the bound goes).
 */
#include <lightlab/glut.h>

void display(void)
{
    glFrustum(-1, 1, -1, 1, 1.90625, 20);
    gluLookAt(-0.453125, 1.875, 5.515625, -0.15625, 0.078125, 0, 0, 1, 0);
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glBegin(GL_TRIANGLE_FAN);
    glColor4f(0.234375, 0.75, 0.3125, 1);
    glVertex3f(-1.40625, 0.40625, 0.34375);
    glVertex3f(0.34375, 0.65625, 0.4375);
    glVertex3f(0.84375, -0.59375, 0.03125);
    glEnd();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(128, 128);
    glutCreateWindow("fuzz 1862");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
