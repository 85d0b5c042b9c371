/*
 * A lighting lab with GLUT menus, as course programs use them: the right
 * button opens a menu of materials with a submenu of shininess values and
 * an entry that quits; the middle button a menu that toggles the light.
 * Each choice is printed, so a test driving the window can read it. It
 * includes <GL/glut.h> and builds unchanged against freeglut and lightlab;
 * offscreen (and so in its first frame) no menu opens.
 */
#include <GL/glut.h>

#include <stdio.h>
#include <stdlib.h>

static GLfloat colour[4] = {0.8f, 0.3f, 0.2f, 1.0f};
static GLfloat shininess = 20.0f;
static int light_on = 1;
static int material_menu, shininess_menu, light_menu;

static void choose_material(int value)
{
    static const GLfloat colours[3][3] = {{0.8f, 0.3f, 0.2f}, {0.2f, 0.7f, 0.3f}, {0.3f, 0.4f, 0.9f}};
    printf("menu %d value %d\n", glutGetMenu(), value);
    fflush(stdout);
    if (value == 99) exit(0);
    colour[0] = colours[value - 1][0];
    colour[1] = colours[value - 1][1];
    colour[2] = colours[value - 1][2];
    glutPostRedisplay();
}

static void choose_shininess(int value)
{
    printf("menu %d value %d\n", glutGetMenu(), value);
    fflush(stdout);
    shininess = (GLfloat)value;
    glutPostRedisplay();
}

static void toggle_light(int value)
{
    printf("menu %d value %d\n", glutGetMenu(), value);
    fflush(stdout);
    light_on = !light_on;
    glutChangeToMenuEntry(1, light_on ? "Light off" : "Light on", 1);
    glutPostRedisplay();
}

static void status(int state, int x, int y)
{
    printf("menu status %s at %d %d\n", state == GLUT_MENU_IN_USE ? "in use" : "not in use", x, y);
    fflush(stdout);
}

static void display(void)
{
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (light_on) glEnable(GL_LIGHT0); else glDisable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colour);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
    glutSolidSphere(1.0, 40, 40);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)w / (double)h, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 320);
    glutCreateWindow("menu lab");
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);

    shininess_menu = glutCreateMenu(choose_shininess);
    glutAddMenuEntry("Dull (5)", 5);
    glutAddMenuEntry("Plastic (20)", 20);
    glutAddMenuEntry("Mirror-like (100)", 100);
    material_menu = glutCreateMenu(choose_material);
    glutAddMenuEntry("Red", 1);
    glutAddMenuEntry("Green", 2);
    glutAddMenuEntry("Blue", 3);
    glutAddSubMenu("Shininess", shininess_menu);
    glutAddMenuEntry("Quit", 99);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    light_menu = glutCreateMenu(toggle_light);
    glutAddMenuEntry("Light off", 1);
    glutAttachMenu(GLUT_MIDDLE_BUTTON);
    glutMenuStatusFunc(status);
    printf("menus %d %d %d\n", shininess_menu, material_menu, light_menu);
    fflush(stdout);

    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
