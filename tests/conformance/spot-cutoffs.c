/*
 * spot-cutoffs — conformance: spotlights with cutoff 90 (a half space) and
 * 180 (no spot: the exponent is ignored), and a narrow 12° cone with a high
 * exponent, over a finely tessellated floor and a sphere.
 */
#include <lightlab/glut.h>

void floor_grid(void)
{
    int i, j;
    glNormal3f(0.0, 1.0, 0.0);
    for (i = 0; i < 40; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= 40; j++) {
            glVertex3f(-2.0f + 0.1f * j, -1.0f, -2.0f + 0.1f * i);
            glVertex3f(-2.0f + 0.1f * j, -1.0f, -2.0f + 0.1f * (i + 1));
        }
        glEnd();
    }
}

void display(void)
{
    GLfloat p0[] = {-1.0, 0.5, 0.0, 1.0}, d0[] = {1.0, -1.0, 0.0};
    GLfloat p1[] = {1.2, 0.2, 1.0, 1.0}, d1[] = {0.0, -1.0, 0.0};
    GLfloat p2[] = {0.5, 1.5, -1.0, 1.0}, d2[] = {-0.2, -1.0, 0.4};
    GLfloat c0[] = {1.0, 0.8, 0.5, 1.0}, c1[] = {0.4, 0.6, 1.0, 1.0}, c2[] = {1.0, 1.0, 1.0, 1.0};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, -4.0, 4.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.0, 1.5, 0.0, -0.5, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, p0);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3.0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, c0);
    glLightfv(GL_LIGHT1, GL_POSITION, p1);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, d1);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 180.0);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 50.0);   /* ignored at 180 */
    glLightfv(GL_LIGHT1, GL_DIFFUSE, c1);
    glLightfv(GL_LIGHT2, GL_POSITION, p2);
    glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, d2);
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 12.0);
    glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 100.0);
    glLightfv(GL_LIGHT2, GL_DIFFUSE, c2);
    floor_grid();
    glTranslatef(0.3, -0.5, 0.0);
    glutSolidSphere(0.5, 30, 30);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("spot-cutoffs");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHT2);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
