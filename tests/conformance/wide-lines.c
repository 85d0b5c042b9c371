/*
 * wide-lines — conformance: glLineWidth (GL 2.1 §3.4.2) as llvmpipe draws
 * lines: the width rounded to the nearest integer, halves up, and the
 * segment a parallelogram that wide across its minor axis, with the same
 * ends as a line of width 1. Fans of lines of widths 1 to 8 in half steps,
 * smooth and flat colours, a line strip and a loop, axes as labs draw them,
 * a wire sphere in GL_LINE polygon mode with width 2 and the depth test, and
 * glPushAttrib(GL_LINE_BIT).
 */
#include <lightlab/glut.h>

#include <math.h>

void display(void)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 320.0, 0.0, 320.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Two fans of 15 lines each, widths 1 to 8 in half steps. */
    for (int fan = 0; fan < 2; fan++) {
        glShadeModel(fan ? GL_FLAT : GL_SMOOTH);
        for (int i = 0; i < 15; i++) {
            const float a = 0.1f + 0.1f * i, cx = 70.0f + 150.0f * fan, cy = 230.0f;
            glLineWidth(1.0f + 0.5f * i);
            glBegin(GL_LINES);
            glColor3f(1.0f, 0.3f + 0.04f * i, 0.2f);
            glVertex2f(cx + 10.0f * cosf(a * 4.0f), cy + 10.0f * sinf(a * 4.0f));
            glColor3f(0.2f, 0.5f, 1.0f - 0.05f * i);
            glVertex2f(cx + 70.0f * cosf(a * 4.0f) + 0.3f, cy + 70.0f * sinf(a * 4.0f) + 0.7f);
            glEnd();
        }
    }
    glShadeModel(GL_SMOOTH);
    /* A strip and a loop, width 3. */
    glLineWidth(3.0f);
    glColor3f(0.9f, 0.9f, 0.3f);
    glBegin(GL_LINE_STRIP);
    glVertex2f(20.5f, 120.25f); glVertex2f(60.0f, 150.0f); glVertex2f(90.75f, 110.0f); glVertex2f(130.0f, 145.5f);
    glEnd();
    glPushAttrib(GL_LINE_BIT);
    glLineWidth(5.5f);
    glColor3f(0.3f, 0.9f, 0.6f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(30.0f, 40.0f); glVertex2f(120.0f, 30.5f); glVertex2f(100.25f, 90.0f);
    glEnd();
    glPopAttrib();
    glBegin(GL_LINES);  /* width 3 again */
    glVertex2f(20.0f, 10.0f); glVertex2f(140.0f, 15.0f);
    glEnd();

    /* Axes and a wire sphere in perspective, the depth test on. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(2.0, 1.5, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glTranslatef(0.6f, -0.6f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glLineWidth(2.0f);
    glBegin(GL_LINES);
    glColor3f(1, 0, 0); glVertex3f(0, 0, 0); glVertex3f(1.2f, 0, 0);
    glColor3f(0, 1, 0); glVertex3f(0, 0, 0); glVertex3f(0, 1.2f, 0);
    glColor3f(0, 0, 1); glVertex3f(0, 0, 0); glVertex3f(0, 0, 1.2f);
    glEnd();
    glColor3f(0.8f, 0.8f, 0.8f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_CULL_FACE);
    glutSolidSphere(0.6, 12, 8);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
    glutInitWindowSize(320, 320);
    glutCreateWindow("wide-lines");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
