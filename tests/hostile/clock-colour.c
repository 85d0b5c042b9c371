/*
 * clock-colour: a program whose frame depends on the clock, as animations
 * do: it waits 50 ms, then clears to a grey of glutGet(GLUT_ELAPSED_TIME).
 * Offscreen the clock is virtual and the one frame is at 0, so every run writes the
 * same black image (tests/test_robust.cpp, OffscreenTimeIsVirtual).
 */
#include <lightlab/glut.h>
#include <time.h>

void display(void)
{
    int ms = glutGet(GLUT_ELAPSED_TIME);
    float grey = (ms % 256) / 255.0f;
    glClearColor(grey, grey, grey, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    struct timespec wait = {0, 50 * 1000 * 1000};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
    glutInitWindowSize(16, 16);
    glutCreateWindow("clock colour");
    glutDisplayFunc(display);
    nanosleep(&wait, NULL);
    glutMainLoop();
    return 0;
}
