/*
 * fog — conformance: GL_FOG (GL 2.1 §3.10), as a lab fogs a scene: the
 * fog factor f from the eye distance |z_e| in each mode, and the colour
 * C = f·C_r + (1 − f)·C_f. Four panels:
 *   - GL_LINEAR (start 2, end 8): lit spheres in a row going away under a
 *     positional light (Mesa has the eye position), a smooth floor;
 *   - GL_EXP (density 0.35) with a directional light (lighting in object
 *     coordinates: the fog distance is its own dot product), unlit
 *     triangles, and separate specular (the colour sum before the fog);
 *   - GL_EXP2 (density 0.3): flat shading (the fog still varies across a
 *     face), wide lines and points, fog colour set with glFogiv;
 *   - orthographic (no perspective divide): linear fog from the integer
 *     forms, a fog colour above 1 (clamped), start equal to end (Mesa's
 *     factor is then |z_e| − end, clamped), and glPushAttrib(GL_FOG_BIT).
 */
#include <lightlab/glut.h>

static void perspective(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.2, 2.0, 0.0, 0.0, -4.0, 0.0, 1.0, 0.0);
}

static void floor_quad(void)
{
    glDisable(GL_LIGHTING);
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.8f, 0.3f); glVertex3f(-3.0f, -0.6f, 1.0f);
    glColor3f(0.2f, 0.8f, 0.4f); glVertex3f(3.0f, -0.6f, 1.0f);
    glColor3f(0.3f, 0.3f, 0.9f); glVertex3f(3.0f, -0.6f, -12.0f);
    glColor3f(0.9f, 0.3f, 0.6f); glVertex3f(-3.0f, -0.6f, -12.0f);
    glEnd();
}

static void spheres(void)
{
    GLfloat red[] = {0.9f, 0.2f, 0.2f, 1.0f}, white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    for (int i = 0; i < 5; i++) {
        glPushMatrix();
        glTranslatef(-1.2f + 0.7f * (float)i, 0.0f, -1.0f - 2.2f * (float)i);
        glutSolidSphere(0.5, 20, 14);
        glPopMatrix();
    }
}

static const GLfloat grey[] = {0.6f, 0.65f, 0.7f, 1.0f};

/* GL_LINEAR, a positional light. */
static void linear_positional(void)
{
    GLfloat lamp[] = {1.0f, 3.0f, 1.0f, 1.0f};
    glViewport(0, 200, 200, 200);
    perspective();
    glLightfv(GL_LIGHT0, GL_POSITION, lamp);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 8.0f);
    floor_quad();
    spheres();
}

/* GL_EXP, a directional light, separate specular. */
static void exp_directional(void)
{
    GLfloat sun[] = {-1.0f, 1.0f, 1.0f, 0.0f};
    glViewport(200, 200, 200, 200);
    perspective();
    glLightfv(GL_LIGHT0, GL_POSITION, sun);
    glFogf(GL_FOG_MODE, (GLfloat)GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.35f);
    spheres();
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glPushMatrix();
    glTranslatef(1.0f, 0.9f, -3.0f);
    glutSolidSphere(0.6, 20, 14);
    glPopMatrix();
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glDisable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 0.2f); glVertex3f(-2.0f, 1.0f, -1.0f);
    glColor3f(0.2f, 1.0f, 1.0f); glVertex3f(-0.5f, 1.5f, -9.0f);
    glColor3f(1.0f, 0.2f, 1.0f); glVertex3f(-2.5f, -0.5f, -6.0f);
    glEnd();
}

/* GL_EXP2, flat shading, lines and points. */
static void exp2_lines_points(void)
{
    GLint dusk[] = {0x40000000, 0x20000000, 0x50000000, 0x7fffffff};
    glViewport(0, 0, 200, 200);
    perspective();
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.3f);
    glFogiv(GL_FOG_COLOR, dusk);
    glShadeModel(GL_FLAT);
    floor_quad();
    glShadeModel(GL_SMOOTH);
    glLineWidth(3.0f);
    glBegin(GL_LINES);
    for (int i = 0; i < 6; i++) {
        glColor3f(1.0f, 0.3f + 0.1f * (float)i, 0.2f);
        glVertex3f(-1.5f + 0.6f * (float)i, 0.0f, 0.0f);
        glVertex3f(-1.0f + 0.6f * (float)i, 1.5f, -10.0f);
    }
    glEnd();
    glPointSize(5.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 8; i++) {
        glColor3f(1.0f, 1.0f, 1.0f);
        glVertex3f(1.5f - 0.2f * (float)i, 0.8f, -1.0f - 1.5f * (float)i);
    }
    glEnd();
    glLineWidth(1.0f);
    glPointSize(1.0f);
}

/* Orthographic: the integer forms, a clamped colour, start == end, and the fog state pushed and popped. */
static void orthographic(void)
{
    glViewport(200, 0, 200, 200);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, 0.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    {
        GLfloat hot[] = {1.5f, 0.4f, 0.2f, 1.0f};
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogi(GL_FOG_START, 1);
        glFogi(GL_FOG_END, 9);
        glFogfv(GL_FOG_COLOR, hot);
    }
    glBegin(GL_QUADS);
    glColor3f(0.2f, 0.4f, 1.0f); glVertex3f(-1.9f, 0.1f, -0.5f);
    glColor3f(0.2f, 1.0f, 0.4f); glVertex3f(1.9f, 0.1f, -9.5f);
    glColor3f(0.2f, 1.0f, 0.4f); glVertex3f(1.9f, 1.9f, -9.5f);
    glColor3f(0.2f, 0.4f, 1.0f); glVertex3f(-1.9f, 1.9f, -0.5f);
    glEnd();
    glPushAttrib(GL_FOG_BIT);
    glFogf(GL_FOG_START, 4.0f);
    glFogf(GL_FOG_END, 4.0f);
    glFogfv(GL_FOG_COLOR, grey);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(-1.9f, -1.9f, -2.0f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(1.9f, -1.9f, -6.0f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(1.9f, -1.1f, -6.0f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(-1.9f, -1.1f, -2.0f);
    glEnd();
    glPopAttrib();
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(-1.9f, -0.9f, -1.0f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(1.9f, -0.9f, -9.0f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(0.0f, -0.1f, -5.0f);
    glEnd();
}

void display(void)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, grey);
    linear_positional();
    exp_directional();
    exp2_lines_points();
    orthographic();
    glDisable(GL_FOG);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("fog");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
