/* The teaching assistant's warnings, one case per argument:
 *   no-light   GL_LIGHTING on and no light enabled;
 *   no-normal  lit triangles with no glNormal ever given;
 *   scale      a lit solid under glScalef, without GL_NORMALIZE;
 *   clean      the same scene done right (a light, normals, GL_NORMALIZE),
 *              and state set in a display list, pushed and popped: no
 *              warning;
 *   compiled   glScalef compiled into a list with GL_COMPILE and never
 *              called: it changes nothing, so no warning. */
#include <lightlab/glut.h>
#include <string.h>

static const char *which = "clean";

static void triangle(int normals)
{
    glBegin(GL_TRIANGLES);
    if (normals) glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(-0.8f, -0.8f, 0.0f);
    glVertex3f(0.8f, -0.8f, 0.0f);
    glVertex3f(0.0f, 0.8f, 0.0f);
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    if (strcmp(which, "no-light") != 0) glEnable(GL_LIGHT0);
    if (strcmp(which, "no-normal") == 0) {
        triangle(0);
    } else if (strcmp(which, "scale") == 0) {
        glPushMatrix();
        glScalef(0.5f, 0.5f, 0.5f);
        glutSolidSphere(1.0, 16, 12);
        glPopMatrix();
    } else if (strcmp(which, "compiled") == 0) {
        GLuint list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glScalef(0.5f, 0.5f, 0.5f);
        glEndList();
        glutSolidSphere(0.5, 16, 12);
    } else {
        GLuint list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glEnable(GL_LIGHT1);
        glEndList();
        glPushAttrib(GL_ENABLE_BIT);
        glEnable(GL_NORMALIZE);
        glScalef(0.5f, 0.5f, 0.5f);
        glutSolidSphere(1.0, 16, 12);
        glPopAttrib();
        glLoadIdentity();
        triangle(1);
        glCallList(list);
        glutSolidCube(0.3);
    }
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    if (argc > 1) which = argv[1];
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(64, 64);
    glutCreateWindow("ta warnings");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
