/*
 * A program that draws dashed lines, which Mesa draws and the reference does
 * not have yet: the reference must stop with one line naming the call and
 * the capability by its GL name, GL_LINE_STIPPLE, never 0x0B24 (test_cli's
 * CliReference).
 */
#include <lightlab/glut.h>

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(1, 0x0F0F);
    glBegin(GL_LINES);
    glVertex2f(-0.8f, 0.0f);
    glVertex2f(0.8f, 0.0f);
    glEnd();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutCreateWindow("line stipple");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
