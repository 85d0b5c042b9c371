/*
 * state-queries — conformance: what GL reads back where Mesa departs from
 * GL 2.1 (found by lightlab-fuzz --errors, which compares glGetError answers
 * and state dumps with Mesa's). Cases 1-6: glGetMaterialfv after glMaterial,
 * glEnable(GL_COLOR_MATERIAL) and glColor, and what a query in between does
 * to the next draw. Cases 7-11: a vector parameter through a scalar call.
 * Cases 12-14: a glMaterial inside glPushAttrib/glPopAttrib.
 * Prints one line a case:
 *   case 3: GL_FRONT GL_DIFFUSE = 0.25 0.5 0.75 1 [quirk material-query-pending]
 * A line marked [quirk NAME] is one where Mesa departs from GL 2.1 and the
 * reference copies it: with --reference spec it must print something else.
 * Unmarked lines are the same everywhere. Each case also draws a lit sphere
 * in a tile of a 3x2 grid, so the pixels show the same.
 *
 * What Mesa 22.3 does (the quirk material-at-next-draw, GL 2.1 §2.14.3):
 * a glMaterial outside glBegin/glEnd stays pending until a draw or a query
 * applies it. glGetMaterialfv applies it as a draw does, then a glColor made
 * while GL_COLOR_MATERIAL was on (case 4); glGetFloatv(GL_CURRENT_COLOR)
 * applies the glColor first and the glMaterial over it, and nothing is left
 * for the next draw (case 3).
 * Mesa 25.0 draws what GL says (the draws' tiles are GL's), yet answers
 * these queries as 22.3 does, line for line: the quirk material-query-pending,
 * which marks the query lines; 22.3 has both.
 *
 * The quirk scalar-call-vector-pname (§2.14.1-2: GL_INVALID_ENUM): Mesa
 * takes glLightf(L, GL_DIFFUSE, v) as (v, 0, 0, 0), and glLighti and
 * glLightModeli pass (v, 0, 0, 0) to their iv call, where a colour converts
 * as an integer colour. glMaterialf and glMateriali take it too, but read
 * the three floats after their one argument (stack memory: a Mesa bug), so
 * only their glGetError answer is printed here.
 */
#include <lightlab/glut.h>
#include <stdio.h>

static const GLfloat blue[] = {0.25, 0.5, 0.75, 1.0};

/* GL's initial lighting state, and a draw, so that nothing is pending. */
static void reset(void)
{
    GLfloat ambient[] = {0.2, 0.2, 0.2, 1.0}, diffuse[] = {0.8, 0.8, 0.8, 1.0};
    glDisable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glColor4f(1.0, 1.0, 1.0, 1.0);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glBegin(GL_POINTS);
    glEnd();
}

static void query(int n, const char *quirk)
{
    GLfloat d[4] = {-7, -7, -7, -7};
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, d);
    printf("case %d: GL_FRONT GL_DIFFUSE = %g %g %g %g", n, d[0], d[1], d[2], d[3]);
    if (quirk) printf(" [quirk %s]", quirk);
    printf("\n");
}

static void show4(int n, const char *what, const GLfloat *v)
{
    printf("case %d: %s = %g %g %g %g, glGetError = 0x%04X [quirk scalar-call-vector-pname]\n", n, what, v[0], v[1],
           v[2], v[3], glGetError());
}

/* Cases 7-11, with GL_LIGHT1 (which the lit tiles do not use). */
static void scalar_calls(void)
{
    GLfloat v[4] = {-7, -7, -7, -7}, ambient[4];
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightf(GL_LIGHT1, GL_DIFFUSE, 0.5);
    glGetLightfv(GL_LIGHT1, GL_DIFFUSE, v);
    show4(7, "glLightf(GL_LIGHT1, GL_DIFFUSE, 0.5), then GL_DIFFUSE", v);
    glLighti(GL_LIGHT1, GL_POSITION, 2);
    glGetLightfv(GL_LIGHT1, GL_POSITION, v);
    show4(8, "glLighti(GL_LIGHT1, GL_POSITION, 2), then GL_POSITION", v);
    glLighti(GL_LIGHT1, GL_SPECULAR, 1);
    glGetLightfv(GL_LIGHT1, GL_SPECULAR, v);
    show4(9, "glLighti(GL_LIGHT1, GL_SPECULAR, 1), then GL_SPECULAR", v);
    glLightModeli(GL_LIGHT_MODEL_AMBIENT, 1);
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v);
    show4(10, "glLightModeli(GL_LIGHT_MODEL_AMBIENT, 1), then it", v);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glGetError();
    glMaterialf(GL_BACK, GL_EMISSION, 0.5);
    printf("case 11: glMaterialf(GL_BACK, GL_EMISSION, 0.5): glGetError = 0x%04X [quirk scalar-call-vector-pname]\n",
           glGetError());
}

/* Cases 12-14: a glMaterial between glPushAttrib(GL_LIGHTING_BIT) and its
 * pop. Mesa keeps it pending over the pop only when no glMaterial came
 * before the push since the last such pop (found by lightlab-fuzz --errors,
 * seed 738); GL 2.1 applies it at once, and the pop undoes it. */
static void attrib_stack(void)
{
    GLfloat grey[] = {0.5, 0.5, 0.5, 1.0};
    glPushAttrib(GL_LIGHTING_BIT);
    glPopAttrib();
    glPushAttrib(GL_LIGHTING_BIT);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
    glPopAttrib();
    query(12, "material-query-pending");
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glPushAttrib(GL_LIGHTING_BIT);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
    glPopAttrib();
    query(13, NULL);
    glBegin(GL_POINTS); /* a draw; case 13's pop has ended its glMaterial's hold */
    glEnd();
    glPushAttrib(GL_LIGHTING_BIT);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
    glPopAttrib();
    query(14, "material-query-pending");
}

static void tile(int i)
{
    glViewport((i % 3) * 100, (1 - i / 3) * 100, 100, 100);
    glutSolidSphere(0.9, 24, 24);
}

void display(void)
{
    GLfloat current[4];
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    reset();

    /* 1: GL 2.1 makes the diffuse the current colour (white) at the enable. */
    glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
    glEnable(GL_COLOR_MATERIAL);
    query(1, "material-query-pending");
    tile(0);
    reset();

    /* 2: a glColor after the enable: its colour, everywhere. */
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(1.0, 0.5, 0.0);
    query(2, NULL);
    tile(1);
    reset();

    /* 3: GL 2.1: orange, and an orange sphere. Mesa: reading the current
     * colour applies the pending blue over the orange, and the orange is
     * lost for the draw too. */
    glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(1.0, 0.5, 0.0);
    glGetFloatv(GL_CURRENT_COLOR, current);
    query(3, "material-query-pending");
    tile(2);
    query(3, "material-query-pending");
    reset();

    /* 4: the same, read with glGetMaterialfv: Mesa applies the blue and then
     * the orange, as a draw does, so orange everywhere. */
    glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(1.0, 0.5, 0.0);
    query(4, NULL);
    tile(3);
    query(4, NULL);
    reset();

    /* 5: a glColor before the enable: its colour, everywhere. */
    glColor3f(1.0, 0.5, 0.0);
    glEnable(GL_COLOR_MATERIAL);
    query(5, NULL);
    tile(4);
    reset();

    /* 6: glMaterial of a tracked property changes nothing (§2.14.3). */
    glEnable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
    query(6, NULL);
    tile(5);
    reset();

    scalar_calls();
    attrib_stack();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(300, 200);
    glutCreateWindow("state queries");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
