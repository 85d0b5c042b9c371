/*
 * two-sided-color-material — a known Mesa bug, kept as a test: lightlab-fuzz
 * seed 1862, shrunk. Two-sided lighting with GL_COLOR_MATERIAL tracking
 * the back face's diffuse and a glColor between glBegin and glEnd, in a
 * primitive Mesa 22.3 draws through its clipping pipeline (here a fan;
 * quads, quad strips, polygons, triangle strips too; not GL_TRIANGLES).
 * Mesa lights the back face with the right red channel and green and blue
 * saturated: at (60,60) Mesa writes (88, 255, 255), the reference (88, 255,
 * 114), which is GL 2.1 §2.14.3's value (0.04 + d_cm * 1.31 per channel,
 * the normal unnormalised by the projective modelview); in seed 4577 Mesa
 * writes (33, 255, 255) for the reference's (33, 2, 11). No lighting of
 * these inputs gives 255 there. (softpipe's image of it once changed
 * between two builds of lightlab, 478 and 1502 differing pixels: this
 * program never clears, and Mesa left a new framebuffer as the allocator
 * gave it; the backends clear it now, and both builds give 478 on
 * llvmpipe and softpipe.) The reference keeps GL's value. Of seeds 1-10000, all but one of the
 * differing seeds combine these three (see README: Differential fuzzing).
 * tests/test_conformance.cpp holds the bound this program differs by
 * today: more fails, and a Mesa that fixes it shows as fewer pixels in the
 * report (then the bound goes).
 */
#include <lightlab/glut.h>

void display(void)
{
    glFrustum(-1, 1, -1, 1, 1.90625, 20);
    gluLookAt(-0.453125, 1.875, 5.515625, -0.15625, 0.078125, 0, 0, 1, 0);
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glBegin(GL_TRIANGLE_FAN);
    glColor4f(0.234375, 0.75, 0.3125, 1);
    glVertex3f(-1.40625, 0.40625, 0.34375);
    glVertex3f(0.34375, 0.65625, 0.4375);
    glVertex3f(0.84375, -0.59375, 0.03125);
    glEnd();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(128, 128);
    glutCreateWindow("fuzz 1862");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
