/*
 * A program that enables fog, which Mesa draws and the reference does not
 * have yet: the reference must stop with one line naming the call and the
 * capability by its GL name, GL_FOG, never 0x0B60 (test_cli's CliReference).
 */
#include <lightlab/glut.h>

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_FOG);
    glutSolidSphere(0.5, 16, 16);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutCreateWindow("fog");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
