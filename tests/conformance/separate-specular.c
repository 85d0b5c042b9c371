/*
 * separate-specular — conformance: GL_LIGHT_MODEL_COLOR_CONTROL =
 * GL_SEPARATE_SPECULAR_COLOR (the highlight is added after interpolation as
 * a second colour) beside GL_SINGLE_COLOR, on dark red spheres.
 */
#include <lightlab/glut.h>

void display(void)
{
    GLfloat pos[] = {1.0, 1.0, 1.5, 0.0};
    GLfloat diff[] = {0.5, 0.05, 0.05, 1.0}, spec[] = {1.0, 1.0, 1.0, 1.0};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diff);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glPushMatrix();
    glTranslatef(-1.0, 0.0, 0.0);
    glutSolidSphere(0.9, 12, 12);       /* coarse, so interpolation differs visibly */
    glPopMatrix();
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glTranslatef(1.0, 0.0, 0.0);
    glutSolidSphere(0.9, 12, 12);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("separate-specular");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
