/*
 * push-attrib — conformance: glPushAttrib/glPopAttrib and
 * glPushClientAttrib/glPopClientAttrib (GL 2.1 §6.1.14) as course programs
 * use them: an unlit label drawn between a push and a pop of the enables and
 * the current colour, a light and a material changed for one sphere only,
 * blending, polygon mode, culling, the viewport, the depth test, the scissor
 * test, the colour-material state, nested pushes, GL_ALL_ATTRIB_BITS, and
 * the vertex arrays. After each pop the next draw must look as before the
 * push. The stacks' errors are drawn too: a green square where glGetError
 * says GL_STACK_OVERFLOW after 17 pushes and GL_STACK_UNDERFLOW after a pop
 * too many, red where it says anything else.
 */
#include <lightlab/glut.h>

static void sphere(float x, float y)
{
    glPushMatrix();
    glTranslatef(x, y, 0.0f);
    glutSolidSphere(0.45, 24, 24);
    glPopMatrix();
}

static void square(float x, float y, int ok)
{
    glColor3f(ok ? 0.0f : 1.0f, ok ? 1.0f : 0.0f, 0.0f);
    glRectf(x, y, x + 0.2f, y + 0.2f);
}

/* A label: lighting and depth off, another colour, then all back. */
static void enable_and_current(void)
{
    glPushAttrib(GL_ENABLE_BIT | GL_CURRENT_BIT);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glColor3f(1.0f, 1.0f, 0.3f);
    glRectf(-1.9f, 1.7f, -0.5f, 1.9f);
    glPopAttrib();
    sphere(-1.4f, 1.1f);                 /* lit, with the default material */
}

/* A red light and a gold material for one sphere. */
static void lighting(void)
{
    GLfloat red[] = {1.0f, 0.2f, 0.2f, 1.0f}, gold[] = {0.9f, 0.7f, 0.2f, 1.0f};
    glPushAttrib(GL_LIGHTING_BIT);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, red);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, gold);
    glShadeModel(GL_FLAT);
    sphere(-0.4f, 1.1f);
    glPopAttrib();
    sphere(0.6f, 1.1f);                  /* white light, smooth, default diffuse */
}

/* Colour material on inside the push, off after it. */
static void color_material(void)
{
    glPushAttrib(GL_LIGHTING_BIT | GL_ENABLE_BIT);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.2f, 0.9f, 0.3f);
    sphere(1.5f, 1.1f);
    glPopAttrib();
    sphere(1.5f, 0.1f);                  /* the material as before: no green */
}

/* Blending and a colour mask. */
static void color_buffer(void)
{
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glDisable(GL_LIGHTING);
    glColor4f(1.0f, 0.5f, 0.2f, 0.5f);
    glRectf(-1.9f, 0.0f, -0.9f, 0.6f);
    glEnable(GL_LIGHTING);
    glPopAttrib();
    sphere(-0.4f, 0.1f);                 /* opaque, all channels */
}

/* Front-face culling (the sphere's inside shows), an outlined square; then filled, both faces, again. */
static void polygon(void)
{
    /* (A lit sphere in GL_LINE mode is left out: llvmpipe's unfilled
     * triangles at the sphere's poles are not yet the reference's, a gap
     * apart from the attribute stack.) */
    glPushAttrib(GL_POLYGON_BIT);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    sphere(0.6f, 0.1f);
    glDisable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glDisable(GL_LIGHTING);
    glColor3f(0.9f, 0.9f, 0.9f);
    glRectf(-1.9f, -0.6f, -1.6f, -0.3f);
    glEnable(GL_LIGHTING);
    glPopAttrib();
    sphere(0.6f, -0.9f);
}

/* A viewport in the corner and a scissor, nested, depth test off: each pop restores its own group. */
static void viewport_scissor_depth(void)
{
    glPushAttrib(GL_VIEWPORT_BIT);
    glViewport(0, 0, 100, 100);
    glPushAttrib(GL_SCISSOR_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 70, 100);
    glDisable(GL_DEPTH_TEST);
    sphere(0.0f, 0.0f);
    glPopAttrib();
    sphere(1.0f, 1.0f);                  /* still in the corner viewport, not scissored */
    glPopAttrib();
    sphere(-1.4f, -0.9f);                /* the whole window again */
}

/* Everything at once. */
static void all_attrib_bits(void)
{
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glDisable(GL_LIGHTING);
    glColor3f(0.9f, 0.2f, 0.9f);
    glShadeModel(GL_FLAT);
    glViewport(300, 300, 100, 100);
    glRectf(-1.0f, -1.0f, 1.0f, 1.0f);
    glPopAttrib();
    sphere(-0.4f, -0.9f);
}

/* The vertex array state; leaves one GL_ENABLE_BIT push for the stacks' errors. */
static void client_vertex_array(void)
{
    static const GLfloat strip[] = {-1.9f, -1.9f, -1.5f, -1.9f, -1.9f, -1.5f, -1.5f, -1.5f};
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, strip);
    glDisable(GL_LIGHTING);
    glColor3f(0.8f, 0.8f, 0.8f);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glPopClientAttrib();
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_LIGHTING);
    {
        GLboolean on = GL_TRUE;
        glGetBooleanv(GL_VERTEX_ARRAY, &on);
        square(-1.3f, -1.9f, on == GL_FALSE);
    }
}

/* The stacks' errors. */
static void stack_errors(void)
{
    while (glGetError() != GL_NO_ERROR) {}
    for (int i = 0; i < 16; i++) glPushAttrib(GL_CURRENT_BIT);  /* 17 with the one above */
    square(-1.0f, -1.9f, glGetError() == GL_STACK_OVERFLOW);
    for (int i = 0; i < 16; i++) glPopAttrib();
    glPopAttrib();
    square(-0.7f, -1.9f, glGetError() == GL_STACK_UNDERFLOW);
    {
        GLint depth = -1;
        glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
        square(-0.4f, -1.9f, depth == 0);
    }
    glPopClientAttrib();
    square(-0.1f, -1.9f, glGetError() == GL_STACK_UNDERFLOW);
}

void display(void)
{
    GLfloat position[] = {1.0f, 1.0f, 2.0f, 0.0f}, white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    glColor3f(0.3f, 0.6f, 0.9f);
    enable_and_current();
    lighting();
    color_material();
    color_buffer();
    polygon();
    viewport_scissor_depth();
    all_attrib_bits();
    client_vertex_array();
    stack_errors();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("push-attrib");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
