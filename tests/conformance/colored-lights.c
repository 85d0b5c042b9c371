/*
 * colored-lights — conformance: three coloured lights (red positional with
 * attenuation, green directional, blue positional) with specular highlights
 * on a white sphere and a torus.
 */
#include <lightlab/glut.h>

void display(void)
{
    GLfloat red[] = {1.0, 0.1, 0.1, 1.0}, green[] = {0.1, 0.9, 0.2, 1.0}, blue[] = {0.2, 0.3, 1.0, 1.0};
    GLfloat p0[] = {-2.0, 1.5, 2.0, 1.0}, p1[] = {1.0, 1.0, 0.5, 0.0}, p2[] = {1.5, -1.5, 1.5, 1.0};
    GLfloat white[] = {1.0, 1.0, 1.0, 1.0}, spec[] = {0.8, 0.8, 0.8, 1.0};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, -3.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.3, 0.5, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, p0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, red);
    glLightfv(GL_LIGHT0, GL_SPECULAR, red);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.05);
    glLightfv(GL_LIGHT1, GL_POSITION, p1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, green);
    glLightfv(GL_LIGHT1, GL_SPECULAR, green);
    glLightfv(GL_LIGHT2, GL_POSITION, p2);
    glLightfv(GL_LIGHT2, GL_DIFFUSE, blue);
    glLightfv(GL_LIGHT2, GL_SPECULAR, blue);
    glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, 0.2);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, white);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0);
    glPushMatrix();
    glTranslatef(-0.6, 0.3, 0.0);
    glutSolidSphere(0.9, 40, 40);
    glPopMatrix();
    glTranslatef(0.9, -0.7, 0.2);
    glRotatef(40.0, 1.0, 0.3, 0.0);
    glutSolidTorus(0.25, 0.6, 20, 40);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("colored-lights");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHT2);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
