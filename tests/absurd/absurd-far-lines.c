/*
 * Triangles and lines with one end far away (1e36 to 3e38): Mesa's line
 * clipper drops a line whose clip parameters meet, and the flushed denormal
 * collapses a clipped triangle.
 */
#include "probe.h"
void display(void) {
    const float xs[] = {1e36f, 5e36f, 1.0e37f, 1.05e37f, 1.07e37f, 2e37f, 1e38f, 1.6e38f, 1.8e38f, 3e38f};
    char tag[64];
    for (int i = 0; i < 10; i++) {
        clear_all();
        glBegin(GL_TRIANGLES);
        glColor3f(1, 0, 0); glVertex3f(-0.5f, -0.5f, 0);
        glColor3f(0, 1, 0); glVertex3f(xs[i], -0.5f, 0);
        glColor3f(0, 0, 1); glVertex3f(0, 0.5f, 0);
        glEnd();
        snprintf(tag, sizeof tag, "tri x=%g", xs[i]); summary(tag);
        clear_all(); glColor3f(1, 1, 1);
        glBegin(GL_LINES); glVertex3f(-0.5f, 0.1f, 0); glVertex3f(xs[i], 0.1f, 0); glEnd();
        snprintf(tag, sizeof tag, "line x=%g", xs[i]); summary(tag);
    }
    glutSwapBuffers();
}
MAIN("g2")
