/*
 * gl-errors — conformance: the GL errors of GL 2.1 §2.5 for the calls the
 * lecture uses, and that an erroneous call changes no state. Prints one
 * line per check: the call, glGetError's answer, and the state after it.
 * The test compares this output across backends and with GL's rules.
 */
#include <lightlab/glut.h>
#include <stdio.h>

static void check(const char *what)
{
    GLenum e = glGetError();
    printf("%-44s 0x%04X\n", what, e);
}

static void light_value(GLenum pname, const char *name)
{
    GLfloat v[4] = {-1, -1, -1, -1};
    glGetLightfv(GL_LIGHT0, pname, v);
    printf("  GL_LIGHT0 %s = %g\n", name, v[0]);
}

/* glLightf's range and enum errors, and the light's values after them. */
static void light_errors(void)
{
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0);
    check("glLightf(SPOT_CUTOFF, 45)");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 95.0);
    check("glLightf(SPOT_CUTOFF, 95)");
    light_value(GL_SPOT_CUTOFF, "SPOT_CUTOFF");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, -1.0);
    check("glLightf(SPOT_CUTOFF, -1)");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0);
    check("glLightf(SPOT_CUTOFF, 180)");
    light_value(GL_SPOT_CUTOFF, "SPOT_CUTOFF");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 129.0);
    check("glLightf(SPOT_EXPONENT, 129)");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -0.5);
    check("glLightf(SPOT_EXPONENT, -0.5)");
    light_value(GL_SPOT_EXPONENT, "SPOT_EXPONENT");
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -0.1);
    check("glLightf(LINEAR_ATTENUATION, -0.1)");
    light_value(GL_LINEAR_ATTENUATION, "LINEAR_ATTENUATION");
    glLightf(GL_LIGHT0 + 8, GL_SPOT_CUTOFF, 10.0);
    check("glLightf(GL_LIGHT0 + 8, ...)");
    glLightf(GL_LIGHT0, GL_AMBIENT, 1.0);   /* GL: INVALID_ENUM; Mesa takes (1,0,0,0) */
    check("glLightf(GL_AMBIENT) (a vector)");
    light_value(GL_AMBIENT, "AMBIENT (red)");
}

/* glMaterialf's range and enum errors, the shininess after them, and glShadeModel's enum. */
static void material_errors(void)
{
    GLfloat shininess = -1;
    glMaterialf(GL_FRONT, GL_SHININESS, 200.0);
    check("glMaterialf(SHININESS, 200)");
    glGetMaterialfv(GL_FRONT, GL_SHININESS, &shininess);
    printf("  front SHININESS = %g\n", shininess);
    glMaterialf(GL_FRONT, GL_SHININESS, 128.0);
    check("glMaterialf(SHININESS, 128)");
    glMaterialf(GL_FRONT, GL_AMBIENT, 0.5);
    check("glMaterialf(GL_AMBIENT) (a vector)");
    glShadeModel(GL_LINE);
    check("glShadeModel(GL_LINE)");
}

/* glBegin and glEnd out of order, and glBegin of no primitive. */
static void begin_end_errors(void)
{
    glEnd();
    check("glEnd without glBegin");
    glBegin(GL_TRIANGLES);
    glBegin(GL_TRIANGLES);              /* the error is read after glEnd: */
    glEnd();                            /* glGetError is itself an error inside */
    check("glBegin inside glBegin, then glEnd");
    glEnd();
    check("a second glEnd");
    glBegin(0x7FFF);                    /* no primitive (GL_POLYGON + 1 is LINES_ADJACENCY in GL 3.2) */
    check("glBegin(0x7FFF)");
}

/* The matrix stacks' underflow and overflow, and glMatrixMode's enum. */
static void matrix_stack_errors(void)
{
    GLint depth = 0;
    int i;
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
    check("glPopMatrix on an empty stack");
    for (i = 0; i < 40; i++) glPushMatrix();
    check("40 glPushMatrix on the modelview stack");
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
    printf("  GL_MODELVIEW_STACK_DEPTH = %d\n", depth);
    for (i = 0; i < 40; i++) glPopMatrix();
    check("40 glPopMatrix");
    glMatrixMode(GL_PROJECTION);
    for (i = 0; i < 40; i++) glPushMatrix();
    check("40 glPushMatrix on the projection stack");
    for (i = 0; i < 40; i++) glPopMatrix();
    glGetError();
    glMatrixMode(GL_MODELVIEW);
    glMatrixMode(GL_LIGHTING);
    check("glMatrixMode(GL_LIGHTING)");
}

/* The viewport, projection, blending, depth, array and enable calls' errors. */
static void other_errors(void)
{
    glViewport(0, 0, -1, 10);
    check("glViewport(0, 0, -1, 10)");
    glOrtho(0, 0, -1, 1, -1, 1);
    check("glOrtho(left == right)");
    glFrustum(-1, 1, -1, 1, 0, 1);
    check("glFrustum(near == 0)");
    glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE + 100);
    check("glBlendFunc(..., bad)");
    glDepthFunc(GL_ONE);
    check("glDepthFunc(GL_ONE)");
    glDrawArrays(GL_TRIANGLES, 0, -1);
    check("glDrawArrays(count -1)");
    glEnable(GL_LIGHT0 + 8);
    check("glEnable(GL_LIGHT0 + 8)");
    check("(and the error is cleared)");
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    check("(no error yet)");
    light_errors();
    material_errors();
    begin_end_errors();
    matrix_stack_errors();
    other_errors();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
    glutInitWindowSize(64, 64);
    glutCreateWindow("gl-errors");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
