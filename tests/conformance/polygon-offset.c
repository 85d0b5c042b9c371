/*
 * polygon-offset — conformance: glPolygonOffset with GL_POLYGON_OFFSET_FILL
 * (GL 2.1 §3.5.5), as labs draw a solid with its wireframe on top: a lit
 * sphere and torus pushed back by factor 1, units 1 under their own wire
 * outlines (drawn with glPolygonMode GL_LINE and no offset, depth test
 * GL_LESS), a coplanar decal pulled forward by negative units, a steep
 * slanted quad where the factor matters, and a glPushAttrib(GL_POLYGON_BIT).
 */
#include <lightlab/glut.h>

static void solid_and_wire(void (*draw)(void))
{
    glEnable(GL_LIGHTING);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    draw();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_LIGHTING);
    glColor3f(0.1f, 0.1f, 0.1f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    draw();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

static void sphere(void) { glutSolidSphere(0.7, 16, 12); }
static void torus(void) { glutSolidTorus(0.2, 0.5, 12, 18); }

void display(void)
{
    GLfloat light[] = {1.0f, 2.0f, 3.0f, 0.0f};
    glClearColor(0.9f, 0.9f, 0.95f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);

    glPushMatrix();
    glTranslatef(-0.9f, 0.5f, 0.0f);
    solid_and_wire(sphere);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.9f, 0.5f, 0.0f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    solid_and_wire(torus);
    glPopMatrix();

    /* A floor and a decal in its plane, pulled forward by units only. */
    glColor3f(0.3f, 0.6f, 0.3f);
    glBegin(GL_QUADS);
    glVertex3f(-1.8f, -0.8f, 1.0f); glVertex3f(1.8f, -0.8f, 1.0f);
    glVertex3f(1.8f, -0.8f, -1.5f); glVertex3f(-1.8f, -0.8f, -1.5f);
    glEnd();
    glPushAttrib(GL_POLYGON_BIT);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0.0f, -4.0f);
    glColor3f(0.9f, 0.3f, 0.2f);
    glBegin(GL_TRIANGLES);
    glVertex3f(-1.2f, -0.8f, 0.6f); glVertex3f(-0.2f, -0.8f, 0.6f); glVertex3f(-0.7f, -0.8f, -0.6f);
    glEnd();
    /* The same with factor -2: the floor's slope pulls it further. */
    glPolygonOffset(-2.0f, 0.0f);
    glColor3f(0.2f, 0.3f, 0.9f);
    glBegin(GL_TRIANGLES);
    glVertex3f(0.2f, -0.8f, 0.6f); glVertex3f(1.2f, -0.8f, 0.6f); glVertex3f(0.7f, -0.8f, -0.6f);
    glEnd();
    glPopAttrib();
    /* After the pop: no offset; a coplanar yellow strip loses to the floor. */
    glColor3f(0.9f, 0.9f, 0.2f);
    glBegin(GL_QUADS);
    glVertex3f(-1.6f, -0.8f, 0.9f); glVertex3f(1.6f, -0.8f, 0.9f);
    glVertex3f(1.6f, -0.8f, 0.8f); glVertex3f(-1.6f, -0.8f, 0.8f);
    glEnd();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
    glutInitWindowSize(320, 320);
    glutCreateWindow("polygon-offset");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
