/*
 * polygon-modes — conformance: glPolygonMode GL_LINE and GL_POINT (GL 2.1
 * §3.5.4) as llvmpipe draws them, in twelve cells: glFrontFace GL_CCW and
 * GL_CW, no culling, GL_FRONT and GL_BACK culled, and the front face in
 * lines with the back in points or the other way round. Each cell has
 *   - triangles of no area (two corners the same, as at glutSolidSphere's
 *     poles): culled as back faces, drawn with the clockwise face's mode,
 *     or with the drawn face's mode where culling is on;
 *   - a quad, a pentagon and a quad strip, whose inner diagonals are no
 *     edges (edge flags, §2.6.2);
 *   - a triangle cut by the left edge of the view volume, whose edge along
 *     it is not drawn and whose new corner there is not a point;
 *   - a lit sphere in points, two-sided, whose back faces take the back
 *     colours (in points only: where the edges of a lit sphere in GL_LINE
 *     meet, a few shared pixels still differ from llvmpipe; README, Limits).
 */
#include <lightlab/glut.h>

static void cell(int i, int front_cw, int cull, int front_lines)
{
    GLfloat position[] = {0.5f, 1.0f, 2.0f, 0.0f}, back[] = {0.9f, 0.2f, 0.2f, 1.0f};
    glViewport((i % 4) * 80, (i / 4) * 80, 80, 80);
    glFrontFace(front_cw ? GL_CW : GL_CCW);
    if (cull) {
        glEnable(GL_CULL_FACE);
        glCullFace(cull == 1 ? GL_FRONT : GL_BACK);
    } else {
        glDisable(GL_CULL_FACE);
    }
    glPolygonMode(GL_FRONT, front_lines ? GL_LINE : GL_POINT);
    glPolygonMode(GL_BACK, front_lines ? GL_POINT : GL_LINE);
    glDisable(GL_LIGHTING);
    glColor3f(1.0f, 1.0f, 0.6f);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.9f, -0.9f); glVertex2f(-0.1f, -0.3f); glVertex2f(-0.1f, -0.3f);
    glVertex2f(-0.9f, 0.9f); glVertex2f(-0.3f, 0.1f); glVertex2f(-0.9f, 0.9f);
    glVertex2f(-1.4f, 0.2f); glVertex2f(-0.6f, 0.3f); glVertex2f(-0.7f, 0.7f);  /* cut by x = -1 */
    glEnd();
    glColor3f(0.6f, 0.9f, 1.0f);
    glBegin(GL_QUADS);
    glVertex2f(0.1f, 0.5f); glVertex2f(0.5f, 0.45f); glVertex2f(0.55f, 0.9f); glVertex2f(0.15f, 0.85f);
    glEnd();
    glBegin(GL_POLYGON);
    glVertex2f(0.6f, 0.1f); glVertex2f(0.9f, 0.2f); glVertex2f(0.95f, 0.5f); glVertex2f(0.75f, 0.7f);
    glVertex2f(0.6f, 0.5f);
    glEnd();
    glBegin(GL_QUAD_STRIP);
    glVertex2f(0.1f, -0.9f); glVertex2f(0.1f, -0.6f); glVertex2f(0.4f, -0.85f); glVertex2f(0.45f, -0.55f);
    glVertex2f(0.7f, -0.9f); glVertex2f(0.65f, -0.6f);
    glEnd();
    glEnable(GL_LIGHTING);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glPushMatrix();
    glTranslatef(0.45f, 0.05f, 0.0f);
    glRotatef(70.0f, 1.0f, 0.0f, 0.0f);
    glutSolidSphere(0.3, 10, 6);
    glPopMatrix();
}

void display(void)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    for (int i = 0; i < 12; i++) cell(i, i / 6, (i / 2) % 3, i % 2);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("polygon-modes");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
