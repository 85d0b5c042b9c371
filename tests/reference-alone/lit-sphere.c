/* The scene of scene.inc as a GLUT program, built with the whole runtime:
 * ctest reference.alone renders it with --backend reference and compares it
 * with reference-alone's image of the same scene. */
#include <GL/glut.h>
#include <math.h>

#define GL(name) gl##name
#include "scene.inc"

static void display(void) {
    scene();
    glutSwapBuffers();
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(160, 120);
    glutCreateWindow("lit-sphere");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
