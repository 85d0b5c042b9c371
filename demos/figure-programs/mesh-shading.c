/*
 * mesh-shading — "Rendering de Superfície de Gouraud", a figure's program
 *
 * Shows: one sphere of 16 slices and 12 stacks three times: (a) its mesh of
 * polygons, (b) constant intensity (GL_FLAT, one colour a triangle) and
 * (c) Gouraud (GL_SMOOTH, the vertex intensities interpolated), under one
 * light with a highlight, where Gouraud's highlight takes the mesh's odd
 * shapes. Not a slide's program: drawn for the lecture's figure
 * (demos/figures.txt).
 */
#include <lightlab/glut.h>

void display(void)
{
    GLfloat position[] = {-2.0f, 3.0f, 4.0f, 1.0f};
    GLfloat colour[] = {0.2f, 0.45f, 0.8f, 1.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};

    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4.5, 4.5, -1.5, 1.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colour);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    glEnable(GL_DEPTH_TEST);

    /* (a) the mesh */
    glPushMatrix();
    glTranslatef(-3.0f, 0.0f, 0.0f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    glColor3f(0.2f, 0.2f, 0.2f);
    glutWireSphere(1.3, 16, 12);
    glPopMatrix();

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    /* (b) constant intensity */
    glShadeModel(GL_FLAT);
    glPushMatrix();
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    glutSolidSphere(1.3, 16, 12);
    glPopMatrix();
    /* (c) Gouraud */
    glShadeModel(GL_SMOOTH);
    glPushMatrix();
    glTranslatef(3.0f, 0.0f, 0.0f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    glutSolidSphere(1.3, 16, 12);
    glPopMatrix();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(900, 300);
    glutCreateWindow("mesh shading");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
