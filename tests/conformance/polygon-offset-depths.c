/*
 * polygon-offset-depths — conformance: the depths polygon offset gives
 * (GL 2.1 §3.5.5), read back with glReadPixels: for each case, the 24-bit
 * depth of every pixel drawn, summed into one line
 *   case 3: fill, GL_POLYGON_OFFSET_FILL: 812 pixels, depths 0x1f3a9c0e
 * that the reference must print as Mesa does (tests/CMakeLists.txt compares
 * the lines). Random triangles (clipped ones too) with random factors and
 * units, each case drawn alone with the depth test GL_LESS:
 *   1-10  filled, GL_POLYGON_OFFSET_FILL (llvmpipe offsets each fragment);
 *   11-15 as lines, GL_POLYGON_OFFSET_LINE (Mesa's draw module offsets the
 *         vertices before the triangle becomes lines);
 *   16-18 as points, GL_POLYGON_OFFSET_POINT;
 *   19-21 filled, with GL_POLYGON_OFFSET_LINE or _POINT only: GL 2.1 does not
 *         offset them, Mesa does (quirk polygon-offset-any-enable);
 *   22-23 one draw, front faces filled and back faces as lines, the back face
 *         first: GL 2.1 offsets each by its own mode's enable, Mesa all as
 *         the first one says (quirk polygon-offset-first-triangle);
 *   24    the same as two glDrawArrays calls: each call decides alone;
 *   25    a triangle of no area as lines: its offset is not a number, and
 *         llvmpipe's depth clamp makes it 0.
 * A line marked [quirk NAME] is where Mesa departs from GL 2.1 (with
 * --reference spec the reference prints something else there).
 */
#include <lightlab/glut.h>
#include <stdio.h>

static unsigned seed = 12345u;
static float rnd(float a, float b)
{
    seed = seed * 1103515245u + 12345u;
    return a + (b - a) * (float)((seed >> 8) & 0xffff) / 65535.0f;
}

/* The depths now: how many pixels were drawn and a hash of their values. */
static void report(int n, const char *what, const char *quirk)
{
    static GLfloat depth[96 * 96];
    unsigned hash = 2166136261u;
    int drawn = 0;
    glReadPixels(0, 0, 96, 96, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    for (int i = 0; i < 96 * 96; i++) {
        unsigned d = (unsigned)(depth[i] * 16777215.0 + 0.5);
        if (d == 0xffffffu) continue;
        drawn++;
        hash = (hash ^ (d + (unsigned)i * 16777216u)) * 16777619u;
    }
    printf("case %d: %s: %d pixels, depths 0x%08x%s%s%s\n", n, what, drawn, hash, quirk ? " [quirk " : "",
           quirk ? quirk : "", quirk ? "]" : "");
}

static void random_triangles(int count)
{
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 3 * count; k++)
        glVertex3f(rnd(-1.6f, 1.6f), rnd(-1.6f, 1.6f), rnd(-4.0f, -1.5f));
    glEnd();
}

static void begin_case(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPolygonOffset(rnd(-3.0f, 3.0f), rnd(-20.0f, 20.0f));
}

static void end_case(void)
{
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glDisable(GL_POLYGON_OFFSET_POINT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

/* A front face (counter-clockwise on the screen) and a back face. */
static GLfloat faces[18] = {-1.2f, -1.2f, -2.0f, 1.2f, -1.2f, -3.5f, 0.0f, 1.2f, -2.5f,
                            -1.2f, 1.0f, -3.0f, 1.2f, 1.0f, -2.0f, 0.0f, -1.0f, -2.6f};

static void mixed_modes(void)
{
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    glPolygonOffset(-2.0f, -10.0f);
}

/* Cases 1-10: filled, GL_POLYGON_OFFSET_FILL; returns the next case's number. */
static int filled(int n)
{
    for (int i = 0; i < 10; i++, n++) {
        begin_case();
        glEnable(GL_POLYGON_OFFSET_FILL);
        random_triangles(2);
        report(n, "fill, GL_POLYGON_OFFSET_FILL", NULL);
        end_case();
    }
    return n;
}

/* Cases 11-15: as lines, GL_POLYGON_OFFSET_LINE. */
static int as_lines(int n)
{
    for (int i = 0; i < 5; i++, n++) {
        begin_case();
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glEnable(GL_POLYGON_OFFSET_LINE);
        random_triangles(2);
        report(n, "lines, GL_POLYGON_OFFSET_LINE", NULL);
        end_case();
    }
    return n;
}

/* Cases 16-18: as points, GL_POLYGON_OFFSET_POINT. */
static int as_points(int n)
{
    glPointSize(3.0f);
    for (int i = 0; i < 3; i++, n++) {
        begin_case();
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
        glEnable(GL_POLYGON_OFFSET_POINT);
        random_triangles(3);
        report(n, "points, GL_POLYGON_OFFSET_POINT", NULL);
        end_case();
    }
    glPointSize(1.0f);
    return n;
}

/* Cases 19-21: filled, with GL_POLYGON_OFFSET_LINE or _POINT only (quirk polygon-offset-any-enable). */
static int filled_other_enable(int n)
{
    for (int i = 0; i < 3; i++, n++) {
        begin_case();
        glEnable(i == 2 ? GL_POLYGON_OFFSET_POINT : GL_POLYGON_OFFSET_LINE);
        random_triangles(2);
        report(n, i == 2 ? "fill, GL_POLYGON_OFFSET_POINT only" : "fill, GL_POLYGON_OFFSET_LINE only",
               "polygon-offset-any-enable");
        end_case();
    }
    return n;
}

/* Case 22: one draw, the back face first, as lines, GL_POLYGON_OFFSET_LINE off. */
static void back_face_first(int n)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    mixed_modes();
    glEnable(GL_POLYGON_OFFSET_FILL);
    glBegin(GL_TRIANGLES);
    for (int k = 3; k < 6; k++) glVertex3fv(faces + 3 * k);
    for (int k = 0; k < 3; k++) glVertex3fv(faces + 3 * k);
    glEnd();
    report(n, "back face as lines, then front face filled, GL_POLYGON_OFFSET_FILL", "polygon-offset-first-triangle");
    end_case();
}

/* Case 23: one draw, the front face first, filled; the lines after it move too. */
static void front_face_first(int n)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    mixed_modes();
    glEnable(GL_POLYGON_OFFSET_FILL);
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 6; k++) glVertex3fv(faces + 3 * k);
    glEnd();
    report(n, "front face filled, then back face as lines, GL_POLYGON_OFFSET_FILL", "polygon-offset-first-triangle");
    end_case();
}

/* Case 24: the same as two calls: each is offset by its own mode. */
static void two_calls(int n)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    mixed_modes();
    glEnable(GL_POLYGON_OFFSET_FILL);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, faces);
    glDrawArrays(GL_TRIANGLES, 3, 3);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableClientState(GL_VERTEX_ARRAY);
    report(n, "the same in two glDrawArrays calls", NULL);
    end_case();
}

/* Case 25: no area: two corners at one point. */
static void no_area(int n)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(1.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    glVertex3f(-1.0f, -1.0f, -3.0f);
    glVertex3f(1.0f, 0.5f, -2.0f);
    glVertex3f(1.0f, 0.5f, -2.0f);
    glEnd();
    report(n, "lines of a triangle of no area, GL_POLYGON_OFFSET_LINE", NULL);
    end_case();
}

void display(void)
{
    int n = 1;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 1.0, 0.5, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.9f, 0.5f, 0.1f);
    n = filled(n);
    n = as_lines(n);
    n = as_points(n);
    n = filled_other_enable(n);
    back_face_first(n++);
    front_face_first(n++);
    two_calls(n++);
    no_area(n);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
    glutInitWindowSize(96, 96);
    glutCreateWindow("polygon-offset-depths");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
