/*
 * quad-split — conformance: how llvmpipe splits quads into triangles.
 * GL 2.1 §2.6.1 leaves the split to the implementation; the reference
 * follows llvmpipe, whose split depends on its draw (lightlab-fuzz found
 * it: 22 of the first 1000 seeds):
 *   - a GL_QUADS draw with no vertex outside the view volume: (a,b,c), (a,c,d);
 *   - one with any vertex outside, or under GL_FLAT: (a,b,d), (b,c,d) for
 *     every quad of it, the quads that are wholly inside too;
 *   - consecutive glBegin(GL_QUADS)/glEnd are one draw until a command
 *     that changes state ends it (glPushMatrix, glMatrixMode, a glColor
 *     or a glEnable of what is already enabled do not);
 *   - a dart-shaped quad shows the split under GL_FLAT too;
 *   - a GL_QUAD_STRIP draws each quad's two triangles in the other order
 *     when any of its vertices is outside.
 * The quads are not planar and each corner has its own colour, so each
 * split shows; depth testing is off, so the folded strip shows which
 * triangle came last.
 */
#include <lightlab/glut.h>

static void corner(float r, float g, float b, float x, float y, float z)
{
    glColor3f(r, g, b);
    glVertex3f(x, y, z);
}

/* A non-planar quad with four colours, its lower left corner at (x, y). */
static void quad(float x, float y, float w, float h)
{
    corner(1.0, 0.0, 0.0, x, y, 0.4);
    corner(0.0, 1.0, 0.0, x + w, y, -0.4);
    corner(0.0, 0.0, 1.0, x + w, y + h, 0.4);
    corner(1.0, 1.0, 1.0, x, y + h, -0.4);
}

/* A dart: its third corner is inside the triangle of the other three, so
 * the diagonal (b,d) lies outside it and only (a,c) covers the dart
 * itself: under GL_FLAT, where both triangles take d's colour, the split
 * shows in what is covered. */
static void dart(float x, float y, float w, float h)
{
    corner(1.0, 0.0, 0.0, x, y, 0.0);
    corner(0.0, 1.0, 0.0, x + w, y, 0.0);
    corner(0.0, 0.0, 1.0, x + 0.3f * w, y + 0.3f * h, 0.0);
    corner(1.0, 1.0, 1.0, x, y + h, 0.0);
}

void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    /* Row 1: two draws inside the view (one glBegin each, a glTranslatef
     * between ends the first), then a draw of two blocks whose second
     * quad reaches outside the view on the right: the first quad of it is
     * split the other way, though it lies inside. */
    glBegin(GL_QUADS);
    quad(-1.6, 0.8, 0.6, 0.6);
    glEnd();
    glTranslatef(0.0, 0.0, 0.0);
    glBegin(GL_QUADS);
    quad(-0.9, 0.8, 0.6, 0.6);
    glEnd();
    glTranslatef(0.0, 0.0, 0.0);
    glBegin(GL_QUADS);
    quad(-0.2, 0.8, 0.6, 0.6);
    glEnd();
    glPushMatrix();         /* none of these ends the draw: */
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glDisable(GL_DEPTH_TEST);
    glBegin(GL_QUADS);
    quad(0.5, 0.8, 2.0, 0.6);
    glEnd();
    glTranslatef(0.0, 0.0, 0.0);

    /* Row 2: under GL_FLAT every quad goes through llvmpipe's pipeline. */
    glShadeModel(GL_FLAT);
    glBegin(GL_QUADS);
    dart(-1.6, 0.0, 0.6, 0.6);
    quad(-0.9, 0.0, 0.6, 0.6);
    glEnd();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    dart(-0.2, 0.0, 0.6, 0.6);
    quad(0.5, 0.0, 0.6, 0.6);
    glEnd();

    /* Row 3: quad strips folded over themselves, inside the view and
     * reaching outside it on the left. */
    for (i = 0; i < 2; i++) {
        float x = i == 0 ? 0.2f : -1.6f, reach = i == 0 ? 0.0f : -2.0f;
        glBegin(GL_QUAD_STRIP);
        corner(1.0, 0.0, 0.0, x + reach, -0.9, 0.0);
        corner(0.0, 1.0, 0.0, x, -0.3, 0.0);
        corner(0.0, 0.0, 1.0, x + 1.2, -0.4, 0.3);
        corner(1.0, 1.0, 0.0, x + 0.6, -1.0, -0.3);
        corner(0.0, 1.0, 1.0, x + 1.4, -1.4, 0.0);
        corner(1.0, 0.0, 1.0, x + 0.9, -1.5, 0.0);
        glEnd();
    }
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("quad split");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
