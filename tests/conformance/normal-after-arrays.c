/*
 * normal-after-arrays — conformance: the current normal after a draw from a
 * normal array (glutSolidSphere draws with glNormalPointer). GL 2.1 §2.8
 * leaves it undefined; Mesa 22.3 keeps the normal it had, so the triangles
 * drawn after the sphere with no glNormal of their own are lit with
 * (0, 0, 1) (found by lightlab-fuzz: 22 of its first 55 differing seeds).
 */
#include <lightlab/glut.h>

void display(void)
{
    GLfloat pos[] = {1.0, 1.0, 2.0, 0.0};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glNormal3f(0.0, 0.6, 0.8);
    glPushMatrix();
    glTranslatef(-1.0, 1.0, 0.0);
    glutSolidSphere(0.8, 16, 16);
    glPopMatrix();
    glBegin(GL_TRIANGLES);
    glVertex3f(-1.8, -1.8, 0.0);
    glVertex3f(1.8, -1.8, 0.0);
    glVertex3f(1.8, 0.2, 0.0);
    glEnd();
    glutSolidCube(0.6);
    glBegin(GL_LINES);
    glVertex3f(0.2, 1.8, 0.0);
    glVertex3f(1.8, 0.6, 0.0);
    glEnd();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("normal after arrays");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
