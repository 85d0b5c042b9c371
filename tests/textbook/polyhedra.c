/*
 * freeglut's other solids, as a course's "shapes" lab shows them: the five
 * Platonic solids, the rhombic dodecahedron, a Sierpinski sponge and a
 * cylinder, solid in the top rows, wire in the third, the cylinders below, under two
 * lights. The icosahedron's and the rhombic dodecahedron's normals are not
 * of length 1 in freeglut, so the left half runs with GL_NORMALIZE and the
 * right half without. It includes <GL/freeglut.h> and builds unchanged
 * against freeglut and against lightlab.
 */
#include <GL/freeglut.h>

static void material(float r, float g, float b)
{
    GLfloat diffuse[] = {r, g, b, 1.0f}, specular[] = {0.6f, 0.6f, 0.6f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
}

static void place(float x, float y, float scale, float angle)
{
    glLoadIdentity();
    glTranslatef(x, y, -12.0f);
    glRotatef(angle, 1.0f, 1.0f, 0.0f);
    glScalef(scale, scale, scale);
}

static void display(void)
{
    GLdouble offset[3] = {0.0, 0.0, 0.0};
    GLfloat key[] = {-3.0f, 4.0f, 5.0f, 0.0f}, fill[] = {4.0f, -2.0f, 3.0f, 1.0f};
    GLfloat fill_colour[] = {0.4f, 0.4f, 0.7f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, key);
    glLightfv(GL_LIGHT1, GL_POSITION, fill);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, fill_colour);

    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    material(0.9f, 0.3f, 0.2f); place(-4.5f, 3.3f, 1.0f, 70.0f); glutSolidTetrahedron();
    material(0.3f, 0.8f, 0.3f); place(-1.5f, 3.3f, 1.0f, 35.0f); glutSolidOctahedron();
    material(0.3f, 0.5f, 0.9f); place(1.5f, 3.3f, 0.55f, 15.0f); glutSolidDodecahedron();
    material(0.9f, 0.8f, 0.3f); place(4.5f, 3.3f, 1.1f, 50.0f); glutSolidIcosahedron();
    material(0.8f, 0.4f, 0.8f); place(-4.5f, 0.9f, 1.0f, 25.0f); glutSolidRhombicDodecahedron();
    material(0.4f, 0.8f, 0.8f); place(-1.5f, 0.9f, 1.2f, 10.0f); glutSolidSierpinskiSponge(3, offset, 1.0);
    glDisable(GL_NORMALIZE);
    material(0.9f, 0.8f, 0.3f); place(1.5f, 0.9f, 1.1f, 50.0f); glutSolidIcosahedron();
    material(0.8f, 0.4f, 0.8f); place(4.5f, 0.9f, 1.0f, 25.0f); glutSolidRhombicDodecahedron();

    glDisable(GL_LIGHTING);
    glColor3f(0.9f, 0.9f, 0.6f);
    place(-4.5f, -1.5f, 1.0f, 70.0f); glutWireTetrahedron();
    place(-2.7f, -1.5f, 0.9f, 35.0f); glutWireOctahedron();
    place(-0.9f, -1.5f, 0.5f, 15.0f); glutWireDodecahedron();
    place(0.9f, -1.5f, 0.9f, 50.0f); glutWireIcosahedron();
    place(2.7f, -1.5f, 0.9f, 25.0f); glutWireRhombicDodecahedron();
    place(4.5f, -1.5f, 1.0f, 10.0f); glutWireSierpinskiSponge(2, offset, 1.0);
    glEnable(GL_LIGHTING);

    material(0.8f, 0.6f, 0.4f);
    place(-1.5f, -3.7f, 1.0f, -60.0f);
    glutSolidCylinder(0.4, 1.2, 16, 3);
    glDisable(GL_LIGHTING);
    place(1.5f, -3.7f, 1.0f, -60.0f);
    glutWireCylinder(0.4, 1.2, 12, 2);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / (double)h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(560, 480);
    glutCreateWindow("polyhedra");
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
