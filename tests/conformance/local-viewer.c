/*
 * local-viewer — conformance: GL_LIGHT_MODEL_LOCAL_VIEWER, so the half
 * vector uses the direction to the eye at each vertex, under gluPerspective.
 */
#include <lightlab/glut.h>

void display(void)
{
    GLfloat pos[] = {-2.0, 3.0, 4.0, 1.0};
    GLfloat spec[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat diff[] = {0.2, 0.4, 0.8, 1.0};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diff);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glTranslatef(-0.8, 0.0, 0.0);
    glutSolidSphere(0.7, 32, 32);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);  /* the infinite viewer beside it */
    glTranslatef(1.6, 0.0, 0.0);
    glutSolidSphere(0.7, 32, 32);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("local-viewer");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
