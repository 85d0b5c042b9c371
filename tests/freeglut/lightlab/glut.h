/*
 * The freeglut stand-in for <lightlab/glut.h>: compiling a demo with this
 * directory first on the include path builds the slide program exactly as a
 * student would with freeglut, libGLU and libGL. The one change: the frame
 * is saved when the program swaps buffers (capture.c), so the test suite can
 * compare freeglut's pixels with lightlab's.
 */
#ifndef LIGHTLAB_FREEGLUT_SHIM_H
#define LIGHTLAB_FREEGLUT_SHIM_H
#include <GL/freeglut.h>
#include <GL/glu.h>

void lightlab_freeglut_capture(void);
#define glutSwapBuffers() lightlab_freeglut_capture()
#endif
