/*
 * Stroke text, as labs label a scene in world space: a lit sphere with a
 * title in the proportional GLUT_STROKE_ROMAN scaled into the scene, a
 * tilted caption of two lines drawn by glutStrokeString in
 * GLUT_STROKE_MONO_ROMAN, single characters, and a line width of 1. It
 * includes <GL/freeglut.h> (glutStrokeString is freeglut's, not GLUT 3.7's)
 * and builds unchanged against freeglut and against lightlab.
 */
#include <GL/freeglut.h>

static void label(void *font, float x, float y, float size, float angle, const char *text)
{
    glPushMatrix();
    glTranslatef(x, y, 0.0f);
    glRotatef(angle, 0.0f, 0.0f, 1.0f);
    glScalef(size, size, size);
    glutStrokeString(font, (const unsigned char *)text);
    glPopMatrix();
}

static void display(void)
{
    GLfloat key[] = {1.0f, 2.0f, 3.0f, 0.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, key);
    glEnable(GL_LIGHTING);
    glutSolidSphere(0.9, 32, 32);
    glDisable(GL_LIGHTING);
    glColor3f(1.0f, 0.9f, 0.4f);
    label(GLUT_STROKE_ROMAN, -2.3f, 1.4f, 0.0029f, 0.0f, "Phong & Gouraud");
    glColor3f(0.6f, 0.9f, 1.0f);
    label(GLUT_STROKE_MONO_ROMAN, -2.3f, -1.3f, 0.0022f, 12.0f, "n_s = 65\nk_d = 0.8");
    glColor3f(0.9f, 0.5f, 0.9f);
    glPushMatrix();
    glTranslatef(1.0f, -0.2f, 1.0f);
    glScalef(0.004f, 0.004f, 0.004f);
    glutStrokeCharacter(GLUT_STROKE_ROMAN, 'N');
    glutStrokeCharacter(GLUT_STROKE_ROMAN, '.');
    glutStrokeCharacter(GLUT_STROKE_MONO_ROMAN, 'L');
    glPopMatrix();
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
    glutInitWindowSize(480, 360);
    glutCreateWindow("stroke text");
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
