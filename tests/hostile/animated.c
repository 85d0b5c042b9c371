/*
 * animated: a program animated as GLUT programs are, by a timer and an idle
 * callback. Every 50 ms its timer moves a square one step right and posts
 * a redisplay; its idle callback counts. Each callback prints the clock
 * (glutGet(GLUT_ELAPSED_TIME)) to stdout, so tests/test_robust.cpp
 * (VirtualTime.*) can check the order and the times of virtual time
 * offscreen. With the argument `still` the timer never posts a redisplay:
 * the window would keep showing the first frame.
 */
#include <lightlab/glut.h>
#include <stdio.h>
#include <string.h>

static int steps = 0, idles = 0, still = 0;

static void timer(int value)
{
    printf("timer %d at %d\n", value, glutGet(GLUT_ELAPSED_TIME));
    steps++;
    if (!still) glutPostRedisplay();
    glutTimerFunc(50, timer, value + 1);
}

static void idle(void)
{
    idles++;
    printf("idle %d at %d\n", idles, glutGet(GLUT_ELAPSED_TIME));
}

static void display(void)
{
    float x = -1.0f + 0.125f * steps;
    printf("display at %d\n", glutGet(GLUT_ELAPSED_TIME));
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 0.8f, 0.0f);
    glRectf(x, -0.25f, x + 0.25f, 0.25f);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    still = argc > 1 && strcmp(argv[1], "still") == 0;
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
    glutInitWindowSize(64, 32);
    glutCreateWindow("animated");
    glutDisplayFunc(display);
    glutIdleFunc(idle);
    glutTimerFunc(50, timer, 1);
    glutMainLoop();
    return 0;
}
