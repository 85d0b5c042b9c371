/*
 * perspective-clip — conformance: a perspective projection (glFrustum) with
 * geometry crossing the near plane, so triangles are clipped in homogeneous
 * coordinates and attributes are interpolated perspective-correctly.
 */
#include <lightlab/glut.h>

void display(void)
{
    GLfloat pos[] = {1.0, 2.0, 3.0, 1.0};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glTranslatef(0.0, 0.0, -2.2);
    glRotatef(60.0, 1.0, 0.0, 0.0);
    glutSolidTorus(0.4, 1.2, 24, 48);   /* its near side pokes through z = -1 */
    glDisable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);              /* a floor from behind the camera to far away */
    glColor3f(1.0, 0.0, 0.0); glVertex3f(-2.0, -1.5, 1.0);
    glColor3f(0.0, 1.0, 0.0); glVertex3f(2.0, -1.5, 1.0);
    glColor3f(0.0, 0.0, 1.0); glVertex3f(0.0, -1.5, -9.0);
    glEnd();
    glEnable(GL_LIGHTING);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("perspective-clip");
    glClearColor(0.2, 0.2, 0.25, 1.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
