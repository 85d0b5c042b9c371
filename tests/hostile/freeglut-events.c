/*
 * freeglut-events: a program that uses freeglut's other callbacks and
 * window calls, and prints each event it gets, one line each. Offscreen
 * (tests/test_robust.cpp, FreeglutCallsOffscreen) every call is accepted,
 * nothing fires, and the frame is written. In a window under Xvfb
 * (tests/window-events.sh, driven by xdotool) the events arrive as freeglut
 * delivers them; 'q' destroys the window, which runs the close callback.
 * With the argument "event-loop" it runs its own loop of glutMainLoopEvent.
 */
#include <lightlab/glut.h>
#include <stdio.h>
#include <string.h>

static void say(const char *what) { printf("%s\n", what); fflush(stdout); }

static void display(void)
{
    glClearColor(0.0f, 0.5f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    printf("key %d down\n", key); fflush(stdout);
    if (key == 'q') glutDestroyWindow(glutGetWindow());
}
static void keyboard_up(unsigned char key, int x, int y) { (void)x; (void)y; printf("key %d up\n", key); fflush(stdout); }
static void special_up(int key, int x, int y) { (void)x; (void)y; printf("special %d up\n", key); fflush(stdout); }
static void passive(int x, int y) { (void)x; (void)y; say("passive motion"); }
static void entry(int state) { say(state == GLUT_ENTERED ? "entered" : "left"); }
static void visibility(int state) { say(state == GLUT_VISIBLE ? "visible" : "not visible"); }
static void closing(void) { say("close"); }
static void wheel(int w, int direction, int x, int y) { (void)w; (void)x; (void)y; printf("wheel %d\n", direction); fflush(stdout); }

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
    glutInitWindowSize(64, 48);
    glutCreateWindow("freeglut events");
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutKeyboardUpFunc(keyboard_up);
    glutSpecialUpFunc(special_up);
    glutPassiveMotionFunc(passive);
    glutEntryFunc(entry);
    glutVisibilityFunc(visibility);
    glutCloseFunc(closing);
    glutMouseWheelFunc(wheel);
    glutIgnoreKeyRepeat(1);
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
    glutSetWindowTitle("freeglut events (renamed)");
    glutSetIconTitle("events");
    glutReshapeWindow(64, 48);
    glutPositionWindow(10, 10);
    glutSetCursor(GLUT_CURSOR_CROSSHAIR);
    glutShowWindow();
    printf("window %d, close action %d\n", glutGetWindow(), glutGet(GLUT_ACTION_ON_WINDOW_CLOSE));
    fflush(stdout);
    if (argc > 1 && strcmp(argv[1], "event-loop") == 0) {
        for (;;) glutMainLoopEvent();
    }
    glutMainLoop();
    say("glutMainLoop returned");
    return 0;
}
