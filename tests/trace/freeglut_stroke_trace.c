/*
 * freeglut-stroke-trace: what freeglut's stroke fonts send to GL. The
 * program defines the GL calls they make, which take precedence over
 * libGL's for libglut's calls (as in freeglut_trace.c). Run under xvfb-run.
 */
#include <GL/freeglut.h>

#include "stroke_cases.h"

void APIENTRY glBegin(GLenum m) { rec_stroke_Begin(m); }
void APIENTRY glEnd(void) { rec_stroke_End(); }
void APIENTRY glVertex2f(GLfloat x, GLfloat y) { rec_stroke_Vertex2f(x, y); }
void APIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) { rec_stroke_Translatef(x, y, z); }

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitWindowSize(64, 64);
    glutCreateWindow("freeglut-stroke-trace");
    stroke_cases();
    return 0;
}
