/*
 * mach-bands — "Rendering de Superfície de Gouraud", a figure's program
 *
 * Shows: a cylinder of 10 slices seen from its side under one distant
 * light, Gouraud-shaded: across each face the intensity is linear and at
 * each edge its slope changes, so the eye sees light and dark stripes
 * (mach bands) along the edges that the intensity itself does not have
 * (the figure plots it along one row). With --shading phong (the
 * reference) the normal is interpolated instead and the stripes fade.
 * Not a slide's program: drawn for the lecture's figure (demos/figures.txt).
 */
#include <lightlab/glut.h>

void display(void)
{
    GLfloat direction[] = {-0.3f, 0.2f, 1.0f, 0.0f};
    GLfloat colour[] = {0.85f, 0.85f, 0.85f, 1.0f};
    GLfloat none[] = {0.0f, 0.0f, 0.0f, 1.0f};

    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.2, 1.2, -1.2, 1.2, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, direction);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colour);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    /* the cylinder's axis, z, turned to stand upright: y */
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(9.0f, 0.0f, 0.0f, 1.0f);
    glTranslatef(0.0f, 0.0f, -1.0f);
    glutSolidCylinder(1.0, 2.0, 10, 1);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(600, 600);
    glutCreateWindow("mach bands");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
