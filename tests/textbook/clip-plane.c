/*
 * A cutaway, as lighting labs show the inside of a solid: a sphere cut by a
 * clip plane given in world coordinates (after gluLookAt), a torus cut by a
 * second plane given inside its own rotated frame, and a teapot cut by a
 * third under a perspective that moves the planes' clip-space form. Two-sided
 * lighting shows the inner surfaces in another colour; the wire cube is
 * clipped by the same plane as the sphere. It includes <GL/glut.h> and
 * builds unchanged against freeglut and against lightlab.
 */
#include <GL/glut.h>

static void display(void)
{
    GLdouble across[] = {-1.0, -0.2, 0.0, -1.3};  /* keeps x + 0.2y <= -1.3 */
    GLdouble slanted[] = {0.0, -1.0, 0.5, 0.0};
    GLdouble top[] = {0.3, -1.0, 0.2, 0.35};
    GLfloat inside[] = {0.9f, 0.3f, 0.2f, 1.0f}, outside[] = {0.3f, 0.6f, 0.9f, 1.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f}, key[] = {-2.0f, 3.0f, 4.0f, 0.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(1.5, 2.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, key);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, outside);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, inside);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);

    /* The sphere and the wire cube: a plane in world coordinates. */
    glClipPlane(GL_CLIP_PLANE0, across);
    glEnable(GL_CLIP_PLANE0);
    glPushMatrix();
    glTranslatef(-1.6f, 0.4f, 0.0f);
    glutSolidSphere(1.0, 40, 40);
    glDisable(GL_LIGHTING);
    glColor3f(0.9f, 0.9f, 0.5f);
    glutWireCube(1.6);
    glEnable(GL_LIGHTING);
    glPopMatrix();
    glDisable(GL_CLIP_PLANE0);

    /* The torus: the plane given in its own rotated frame. */
    glPushMatrix();
    glTranslatef(1.3f, 0.6f, 0.0f);
    glRotatef(60.0f, 1.0f, 0.3f, 0.0f);
    glClipPlane(GL_CLIP_PLANE1, slanted);
    glEnable(GL_CLIP_PLANE1);
    glutSolidTorus(0.3, 0.9, 24, 48);
    glPopMatrix();

    /* The teapot: two planes at once. */
    glClipPlane(GL_CLIP_PLANE2, top);
    glEnable(GL_CLIP_PLANE2);
    glPushMatrix();
    glTranslatef(0.0f, -1.3f, 0.8f);
    glutSolidTeapot(0.8);
    glPopMatrix();
    glDisable(GL_CLIP_PLANE1);
    glDisable(GL_CLIP_PLANE2);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)w / (double)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(480, 400);
    glutCreateWindow("clip plane");
    glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
