/*
 * A course program as it is written for freeglut: it includes <GL/glut.h>
 * and <GL/glu.h>, not lightlab's header, and builds against lightlab with no
 * edit (tests/install/run.cmake: with pkg-config and with find_package,
 * from an installed tree whose <GL/glut.h> is lightlab's). A lit quadric
 * sphere on a rect floor.
 */
#include <GL/glut.h>
#include <GL/glu.h>

static GLUquadric *ball;

static void display(void)
{
    GLfloat light[] = {2.0f, 3.0f, 4.0f, 1.0f}, red[] = {0.8f, 0.1f, 0.1f, 1.0f}, grey[] = {0.5f, 0.5f, 0.5f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 2.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, grey);
    glPushMatrix();
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glRectf(-2.0f, -2.0f, 2.0f, 2.0f);
    glPopMatrix();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glTranslatef(0.0f, 1.0f, 0.0f);
    gluSphere(ball, 1.0, 32, 24);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("unchanged");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    ball = gluNewQuadric();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
