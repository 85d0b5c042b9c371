/*
 * <GL/freeglut_std.h> for a program built against lightlab, unchanged: lightlab puts
 * this directory first on the include path (lightlab_add_demo, pkg-config,
 * find_package), so the program gets lightlab's GLUT, GLU and GL 1.x
 * declarations, with freeglut's and glu.h's names and values, whether or
 * not freeglut or libGLU is installed.
 */
#include <lightlab/glut.h>
