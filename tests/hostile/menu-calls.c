/*
 * GLUT's menu calls offscreen, each rule freeglut has: numbers from 1, the
 * current menu, entries changed and removed, a destroyed menu's callback
 * and its attachment gone, menu data, and the calls freeglut silently
 * ignores (lightlab says why in one line each). It prints what GLUT answers;
 * test_robust compares it, and the warnings, line for line. Built against
 * freeglut 3.4 it prints the same lines, then crashes in glutSetMenuFont:
 * freeglut's entry "to a" still points at the destroyed menu (lightlab's
 * opens nothing).
 */
#include <GL/freeglut.h>

#include <stdio.h>

static void chosen(int value) { printf("chosen %d\n", value); }
static void destroyed(void) { printf("destroy callback: current menu %d\n", glutGetMenu()); }

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    static int data = 42;
    glutInit(&argc, argv);
    printf("before any menu: %d\n", glutGetMenu());
    glutAddMenuEntry("nowhere", 1);              /* no current menu: a line, nothing */
    glutCreateWindow("menu calls");
    int a = glutCreateMenu(chosen);
    glutAddMenuEntry("one", 1);
    glutAddMenuEntry("two", 2);
    glutMenuDestroyFunc(destroyed);
    int b = glutCreateMenu(chosen);
    glutAddSubMenu("to a", a);
    glutAddSubMenu("to nothing", 77);            /* no menu 77: a line */
    glutChangeToMenuEntry(1, "first", 10);
    glutChangeToMenuEntry(5, "fifth", 50);       /* no entry 5: a line */
    glutSetMenuData(&data);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    glutAttachMenu(7);                           /* not a button: a line */
    printf("menus %d %d, current %d, data %d\n", a, b, glutGetMenu(), *(int *)glutGetMenuData());
    glutSetMenu(a);
    printf("after glutSetMenu(a): current %d, data %s\n", glutGetMenu(), glutGetMenuData() ? "set" : "none");
    glutRemoveMenuItem(1);
    glutRemoveMenuItem(2);                       /* only one left: a line */
    glutSetMenu(99);                             /* no menu 99: a line, current stays */
    printf("after glutSetMenu(99): current %d\n", glutGetMenu());
    glutDestroyMenu(a);
    printf("after glutDestroyMenu(a): current %d\n", glutGetMenu());
    glutSetMenuFont(b, GLUT_BITMAP_9_BY_15);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
