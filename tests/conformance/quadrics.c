/*
 * quadrics — conformance: GLU's quadrics, lit, as a course program draws
 * them (a 3x2 grid): a smooth sphere with texture coordinates, a flat-shaded cone (gluCylinder with
 * a zero top), an inside-out cylinder seen through its open end, a disk
 * with a hole, a partial disk, and a wire sphere (GLU_LINE). Their GL calls
 * are libGLU's (tests/test_geometry.cpp, Glu.QuadricsSendLibGlusCalls);
 * this checks the reference draws them as Mesa does.
 */
#include <lightlab/glut.h>

static void cell(int i)
{
    glViewport((i % 3) * 120, (1 - i / 3) * 120, 120, 120);
}

void display(void)
{
    GLfloat position[] = {1.0, 1.0, 2.0, 0.0}, diffuse[] = {0.8, 0.6, 0.3, 1.0};
    GLUquadric *q = gluNewQuadric();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, -3.0, 4.0, 0.0, 0.0, 0.2, 0.0, 0.0, 1.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);

    /* with texture coordinates, as a program would send them (texturing stays off) */
    cell(0); gluQuadricTexture(q, GL_TRUE); gluSphere(q, 1.0, 24, 16); gluQuadricTexture(q, GL_FALSE);
    cell(1); gluQuadricNormals(q, GLU_FLAT); gluCylinder(q, 1.0, 0.0, 1.5, 12, 3);
    cell(2); gluQuadricNormals(q, GLU_SMOOTH); gluQuadricOrientation(q, GLU_INSIDE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1); gluCylinder(q, 0.8, 0.8, 1.2, 16, 2);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0); gluQuadricOrientation(q, GLU_OUTSIDE);
    cell(3); gluDisk(q, 0.4, 1.2, 20, 3);
    cell(4); gluPartialDisk(q, 0.2, 1.2, 10, 2, 45.0, 200.0);
    cell(5); gluQuadricDrawStyle(q, GLU_LINE); gluSphere(q, 1.0, 12, 8);
    gluDeleteQuadric(q);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(360, 240);
    glutCreateWindow("quadrics");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
