/*
 * NaN depth: nothing drawn.
 */
#include "probe.h"
void display(void) {
    GLfloat m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, NAN, 1};
    for (int depth = 0; depth < 2; depth++) {
        clear_all();
        glClearDepth(1); glClear(GL_DEPTH_BUFFER_BIT);
        if (depth) glEnable(GL_DEPTH_TEST);
        glMatrixMode(GL_MODELVIEW); glPushMatrix(); glLoadMatrixf(m);
        tri();
        glPopMatrix(); glDisable(GL_DEPTH_TEST);
        summary(depth ? "z_c=NaN, depth test on" : "z_c=NaN, depth test off");
    }
    glutSwapBuffers();
}
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(W, H);
    glutCreateWindow("b3");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
