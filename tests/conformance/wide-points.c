/*
 * wide-points — conformance: glPointSize (GL 2.1 §3.3) as llvmpipe draws
 * points: an n x n square, n the size rounded to the nearest integer with
 * halves down, placed from the point snapped to 1/256. Rows of points of
 * sizes 1 to 12 in quarter steps at positions on and between pixel
 * centres and edges (where the rounding ties), points half off the
 * framebuffer, points of a lit sphere in GL_POINT polygon mode with the depth
 * test, and a glPushAttrib(GL_POINT_BIT) around a size change.
 */
#include <lightlab/glut.h>

void display(void)
{
    GLfloat light[] = {1.0f, 1.0f, 2.0f, 0.0f};
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 320.0, 0.0, 320.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Sizes 1 to 12.75 in quarters; each row a different sub-pixel offset. */
    static const float offsets[6] = {0.0f, 0.25f, 0.5f, 0.75f, 0.5f + 1.0f / 256.0f, 0.5f - 1.0f / 512.0f};
    for (int row = 0; row < 6; row++) {
        for (int i = 0; i < 24; i++) {
            const float size = 1.0f + 0.5f * i;
            glPointSize(size);
            glColor3f(0.3f + 0.03f * i, 0.9f - 0.1f * row, 0.5f);
            glBegin(GL_POINTS);
            glVertex2f(8.0f + 13.0f * i + offsets[row], 300.0f - 18.0f * row + offsets[(row + 2) % 6]);
            glEnd();
        }
    }
    /* Half off the framebuffer (their centres inside it). */
    glPointSize(9.0f);
    glColor3f(1.0f, 0.5f, 0.2f);
    glBegin(GL_POINTS);
    glVertex2f(1.5f, 160.0f);
    glVertex2f(318.75f, 150.0f);
    glVertex2f(160.0f, 0.25f);
    glVertex2f(150.0f, 319.5f);
    glEnd();
    /* glPushAttrib(GL_POINT_BIT): the size comes back. */
    glPushAttrib(GL_POINT_BIT);
    glPointSize(2.0f);
    glPopAttrib();
    glColor3f(0.2f, 0.8f, 1.0f);
    glBegin(GL_POINTS);
    glVertex2f(40.0f, 160.0f);
    glEnd();

    /* A lit sphere as points of size 3, the depth test on. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glTranslatef(0.4f, -0.7f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glPointSize(3.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glutSolidSphere(0.7, 16, 12);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
    glutInitWindowSize(320, 320);
    glutCreateWindow("wide-points");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
