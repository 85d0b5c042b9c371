/*
 * Newell's whole tea set, as freeglut draws it: a teapot, a teacup with
 * its teaspoon in it, and a second cup and spoon in wire, under a warm
 * point light and a cool directional one. The cup on the right is drawn
 * twice at two sizes, since freeglut recomputes the vertices for a new
 * size but keeps the first call's normals. It includes <GL/freeglut.h>
 * (the teacup and teaspoon are freeglut's, not GLUT 3.7's) and builds
 * unchanged against freeglut and against lightlab.
 */
#include <GL/freeglut.h>

static void material(float r, float g, float b, float shininess)
{
    GLfloat diffuse[] = {r, g, b, 1.0f}, ambient[] = {0.25f * r, 0.25f * g, 0.25f * b, 1.0f};
    GLfloat specular[] = {0.8f, 0.8f, 0.8f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    material(0.85f, 0.85f, 0.8f, 60.0f); /* porcelain */
    glPushMatrix();
    glTranslatef(-1.7f, 0.35f, 0.0f);
    glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);
    glutSolidTeapot(0.9);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.0f, -0.3f, 0.8f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    glutSolidTeacup(1.2);
    material(0.75f, 0.7f, 0.6f, 100.0f); /* silver */
    glTranslatef(0.1f, 0.3f, 0.0f);
    glRotatef(-60.0f, 0.0f, 0.0f, 1.0f);
    glRotatef(90.0f, 0.0f, 1.0f, 0.0f);
    glutSolidTeaspoon(1.2);
    glPopMatrix();

    material(0.3f, 0.5f, 0.9f, 20.0f); /* a blue cup, smaller */
    glPushMatrix();
    glTranslatef(2.4f, 1.1f, -1.0f);
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
    glutSolidTeacup(0.8);
    glPopMatrix();

    glDisable(GL_LIGHTING);
    glColor3f(0.9f, 0.8f, 0.4f);
    glPushMatrix();
    glTranslatef(0.2f, 1.5f, -1.5f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glutWireTeacup(1.0);
    glTranslatef(-1.1f, -0.2f, 0.0f);
    glRotatef(-70.0f, 0.0f, 0.0f, 1.0f);
    glutWireTeaspoon(2.0);
    glPopMatrix();
    glEnable(GL_LIGHTING);

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)w / (double)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.5, 7.0, 0.0, 0.3, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
    GLfloat lamp[] = {2.0f, 3.0f, 3.0f, 1.0f}, warm[] = {1.0f, 0.85f, 0.7f, 1.0f};
    GLfloat sky[] = {-1.0f, 0.5f, 1.0f, 0.0f}, cool[] = {0.35f, 0.4f, 0.55f, 1.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(560, 400);
    glutCreateWindow("tea set");
    glClearColor(0.12f, 0.1f, 0.1f, 1.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT0, GL_POSITION, lamp);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT0, GL_SPECULAR, warm);
    glLightfv(GL_LIGHT1, GL_POSITION, sky);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, cool);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
