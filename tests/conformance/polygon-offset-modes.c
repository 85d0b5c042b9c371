/*
 * polygon-offset-modes — conformance: polygon offset for polygons drawn as
 * lines and points (GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT, GL 2.1
 * §3.5.5), as a lab draws a wireframe over its own solid: the wire pulled
 * forward instead of the solid pushed back. Mesa offsets these in its draw
 * module, per vertex, before the triangles become lines or points; and in a
 * draw with one face filled and the other not, the first triangle's mode
 * decides the offset of every triangle of the draw. Four panels:
 *   - a lit sphere, its wire drawn over it with GL_POLYGON_OFFSET_LINE
 *     (factor -1, units -1) and the depth test GL_LESS;
 *   - a cube's corners as points (GL_POINT mode, size 5) pulled in front of
 *     the solid cube, and a plane's vertices pushed behind it;
 *   - a torus, front faces filled and back faces as lines, with
 *     GL_POLYGON_OFFSET_FILL in one draw: llvmpipe offsets the filled faces
 *     in the draw module then, per vertex, and the lines as the first
 *     triangle says;
 *   - two glBegin/glEnd blocks drawn by Mesa as one call, the back face
 *     first (as lines, GL_POLYGON_OFFSET_LINE off): the front face after it
 *     is not offset either, though GL_POLYGON_OFFSET_FILL is on; and
 *     glPushAttrib(GL_POLYGON_BIT) restoring the line offset's enable.
 */
#include <lightlab/glut.h>

static void panel(int i)
{
    glViewport((i % 2) * 200, (1 - i / 2) * 200, 200, 200);
}

static void camera(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.5, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

/* A lit sphere, its wire drawn over it with GL_POLYGON_OFFSET_LINE. */
static void wire_over_sphere(void)
{
    GLfloat light[] = {1.0f, 2.0f, 3.0f, 0.0f};
    panel(0);
    camera();
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_LIGHTING);
    glutSolidSphere(1.0, 18, 12);
    glDisable(GL_LIGHTING);
    glColor3f(0.1f, 0.1f, 0.5f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0f, -1.0f);
    glutSolidSphere(1.0, 18, 12);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

/* A cube's corners as points pulled in front of the solid cube, a plane's vertices pushed behind it. */
static void points_around_cube(void)
{
    panel(1);
    camera();
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glEnable(GL_LIGHTING);
    glutSolidCube(1.4);
    glDisable(GL_LIGHTING);
    glPointSize(5.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glEnable(GL_POLYGON_OFFSET_POINT);
    glColor3f(0.9f, 0.1f, 0.1f);
    glPolygonOffset(0.0f, -20.0f);
    glutSolidCube(1.4);
    glColor3f(0.1f, 0.6f, 0.1f);
    glPolygonOffset(2.0f, 50.0f); /* behind the cube's faces: hidden where they are */
    glBegin(GL_QUADS);
    for (int i = 0; i < 5; i++)
        for (int j = 0; j < 5; j++) {
            float x = -1.2f + 0.5f * (float)i, z = -1.2f + 0.5f * (float)j;
            glVertex3f(x, 0.0f, z); glVertex3f(x + 0.4f, 0.0f, z);
            glVertex3f(x + 0.4f, 0.0f, z + 0.4f); glVertex3f(x, 0.0f, z + 0.4f);
        }
    glEnd();
    glDisable(GL_POLYGON_OFFSET_POINT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPointSize(1.0f);
}

/* A torus, front faces filled and back faces as lines, with GL_POLYGON_OFFSET_FILL in one draw. */
static void torus_mixed_modes(void)
{
    panel(2);
    camera();
    glRotatef(70.0f, 1.0f, 0.0f, 0.0f);
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(4.0f, 8.0f);
    glEnable(GL_LIGHTING);
    glutSolidTorus(0.35, 0.9, 10, 16);
    glDisable(GL_LIGHTING);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glColor3f(0.8f, 0.3f, 0.1f);
    glBegin(GL_QUADS);
    glVertex3f(-1.5f, -0.01f, -1.5f); glVertex3f(1.5f, -0.01f, -1.5f);
    glVertex3f(1.5f, -0.01f, 1.5f); glVertex3f(-1.5f, -0.01f, 1.5f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

/* Two glBegin/glEnd blocks drawn by Mesa as one call, the back face first; glPushAttrib(GL_POLYGON_BIT). */
static void first_triangle_decides(void)
{
    panel(3);
    camera();
    glColor3f(0.2f, 0.5f, 0.9f);
    glBegin(GL_QUADS); /* the floor the faces below lie on */
    glVertex3f(-1.5f, 0.0f, 1.5f); glVertex3f(1.5f, 0.0f, 1.5f);
    glVertex3f(1.5f, 0.0f, -1.5f); glVertex3f(-1.5f, 0.0f, -1.5f);
    glEnd();
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-2.0f, -4.0f);
    glColor3f(0.9f, 0.8f, 0.1f);
    glBegin(GL_TRIANGLES); /* a back face (clockwise from above), as lines */
    glVertex3f(-1.2f, 0.0f, -1.0f); glVertex3f(-0.2f, 0.0f, -1.0f); glVertex3f(-0.7f, 0.0f, 0.4f);
    glEnd();
    glBegin(GL_TRIANGLES); /* a front face, drawn in the same call: not offset */
    glVertex3f(0.2f, 0.0f, 0.4f); glVertex3f(1.2f, 0.0f, 0.4f); glVertex3f(0.7f, 0.0f, -1.0f);
    glEnd();
    glPushAttrib(GL_POLYGON_BIT);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glColor3f(0.9f, 0.2f, 0.2f);
    glBegin(GL_TRIANGLES); /* a new call (glPushAttrib flushes): the back face first, offset */
    glVertex3f(-1.2f, 0.0f, 0.6f); glVertex3f(-0.2f, 0.0f, 0.6f); glVertex3f(-0.7f, 0.0f, 1.3f);
    glVertex3f(0.2f, 0.0f, 1.3f); glVertex3f(1.2f, 0.0f, 1.3f); glVertex3f(0.7f, 0.0f, 0.6f);
    glEnd();
    glPopAttrib();
    /* After the pop the line offset is off again: a back face whose lines,
     * in the floor's plane, show only where their depth rounds below it. */
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, 0.0f, -1.4f); glVertex3f(0.5f, 0.0f, -1.4f); glVertex3f(0.0f, 0.0f, -1.1f);
    glEnd();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

void display(void)
{
    glClearColor(0.95f, 0.95f, 0.9f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    wire_over_sphere();
    points_around_cube();
    torus_mixed_modes();
    first_triangle_decides();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("polygon-offset-modes");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
