/*
 * lines-points — conformance: lines and points of width and size 1: a wire
 * sphere and cube (GL_LINE_STRIP, GL_LINE_LOOP), GL_LINES with flat and
 * smooth colour, GL_POINTS, and glPolygonMode(GL_LINE / GL_POINT) with
 * back-face culling.
 */
#include <lightlab/glut.h>

void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0, 1.0, 0.3);
    glPushMatrix();
    glTranslatef(-1.0, 1.0, 0.0);
    glRotatef(20.0, 1.0, 1.0, 0.0);
    glutWireSphere(0.8, 12, 8);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.0, 1.0, 0.0);
    glRotatef(30.0, 1.0, 1.0, 1.0);
    glutWireCube(1.0);
    glPopMatrix();

    glBegin(GL_LINES);                  /* a fan of smooth lines at many slopes */
    for (i = 0; i < 24; i++) {
        float t = i / 24.0f;
        glColor3f(1.0f, t, 0.0f);
        glVertex2f(-1.0f, -1.0f);
        glColor3f(0.0f, 1.0f - t, 1.0f);
        glVertex2f(-1.9f + 1.8f * t, -1.9f + 1.8f * (1.0f - t) * (1.0f - t));
    }
    glEnd();
    glShadeModel(GL_FLAT);              /* flat: each line takes its second vertex's colour */
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 10; i++) {
        glColor3f(i / 10.0f, 0.5f, 1.0f - i / 10.0f);
        glVertex2f(0.1f + 0.17f * i, -1.1f + ((i & 1) ? 0.3f : -0.3f));
    }
    glEnd();
    glShadeModel(GL_SMOOTH);
    glPointSize(1.0);
    glBegin(GL_POINTS);
    for (i = 0; i < 100; i++) {
        glColor3f(1.0f, 1.0f, 1.0f);
        glVertex2f(0.1f + 0.0177f * i * 1.03f, -1.9f + 0.0041f * (i * 7 % 100));
    }
    glEnd();
    glEnable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(0.3, 1.0, 0.3);
    glPushMatrix();
    glTranslatef(1.0, -0.3, 0.0);
    glRotatef(-30.0, 1.0, 0.0, 0.0);
    glutSolidTorus(0.15, 0.45, 6, 12);
    glPopMatrix();
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glColor3f(1.0, 0.3, 1.0);
    glPushMatrix();
    glTranslatef(-0.1, -0.1, 0.0);
    glutSolidSphere(0.3, 8, 6);
    glPopMatrix();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_CULL_FACE);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("lines-points");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
