/*
 * facets — "Intensidade Constante", a figure's program
 *
 * Shows: constant (flat) shading of a polyhedron and of a curved surface,
 * side by side under one light: the dodecahedron's faces are truly flat, so
 * one intensity a face is exact (a); the sphere of 12 slices and 8 stacks
 * is only approximated by its facets, so flat shading shows them (b), and
 * as GL colours each strip triangle from its own last vertex the two
 * triangles of a quad may differ. Not a slide's program: drawn for the
 * lecture's figure (demos/figures.txt).
 */
#include <lightlab/glut.h>

void display(void)
{
    GLfloat position[] = {-2.0f, 3.0f, 4.0f, 1.0f};
    GLfloat colour[] = {0.75f, 0.55f, 0.2f, 1.0f};

    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-3.0, 3.0, -1.5, 1.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colour);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);

    glPushMatrix();
    glTranslatef(-1.5f, 0.0f, 0.0f);
    glRotatef(20.0f, 1.0f, 1.0f, 0.0f);
    glScalef(0.7f, 0.7f, 0.7f);
    glutSolidDodecahedron();
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.5f, 0.0f, 0.0f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    glutSolidSphere(1.2, 12, 8);
    glPopMatrix();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(800, 400);
    glutCreateWindow("facets");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
