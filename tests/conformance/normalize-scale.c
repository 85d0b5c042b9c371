/*
 * normalize-scale — conformance: normals under a non-uniform glScalef with
 * GL_NORMALIZE, under a uniform glScalef with GL_RESCALE_NORMAL, and (for
 * contrast) a uniform scale with neither, where lighting brightens.
 */
#include <lightlab/glut.h>

void display(void)
{
    GLfloat pos[] = {1.0, 1.0, 2.0, 0.0};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-3.0, 3.0, -3.0, 3.0, -3.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);

    glEnable(GL_NORMALIZE);
    glPushMatrix();
    glTranslatef(-1.8, 1.2, 0.0);
    glScalef(1.5, 0.6, 1.0);
    glutSolidSphere(1.0, 30, 30);
    glPopMatrix();
    glDisable(GL_NORMALIZE);

    glEnable(GL_RESCALE_NORMAL);
    glPushMatrix();
    glTranslatef(1.2, 1.2, 0.0);
    glScalef(0.8, 0.8, 0.8);
    glutSolidTorus(0.3, 0.9, 16, 32);
    glPopMatrix();
    glDisable(GL_RESCALE_NORMAL);

    glPushMatrix();
    glTranslatef(0.0, -1.6, 0.0);
    glScalef(0.5, 0.5, 0.5);            /* normals too long: brighter, then clamped */
    glutSolidCube(2.0);
    glPopMatrix();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("normalize-scale");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
