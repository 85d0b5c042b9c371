/*
 * eight-lights — conformance: every light GL 2.1 guarantees (GL_MAX_LIGHTS
 * is at least 8, §2.14.1) at once, each term summed over i = 0..7:
 * eight coloured lights around a sphere and a floor, four positional with
 * their own attenuation k_0 + k_1·d + k_2·d², two directional, two spotlights
 * of different cutoff and exponent, under a specular material dim enough
 * that the sum of the eight stays mostly below 1, so each term shows.
 */
#include <lightlab/glut.h>

static void light(GLenum l, float x, float y, float z, float w, float r, float g, float b)
{
    GLfloat position[] = {x, y, z, w}, colour[] = {r, g, b, 1.0};
    glLightfv(l, GL_POSITION, position);
    glLightfv(l, GL_DIFFUSE, colour);
    glLightfv(l, GL_SPECULAR, colour);
    glEnable(l);
}

static void attenuation(GLenum l, float k0, float k1, float k2)
{
    glLightf(l, GL_CONSTANT_ATTENUATION, k0);
    glLightf(l, GL_LINEAR_ATTENUATION, k1);
    glLightf(l, GL_QUADRATIC_ATTENUATION, k2);
}

static void spot(GLenum l, float dx, float dy, float dz, float cutoff, float exponent)
{
    GLfloat direction[] = {dx, dy, dz};
    glLightfv(l, GL_SPOT_DIRECTION, direction);
    glLightf(l, GL_SPOT_CUTOFF, cutoff);
    glLightf(l, GL_SPOT_EXPONENT, exponent);
}

/* The eight lights, in eye coordinates (the modelview is the identity). */
static void lights(void)
{
    light(GL_LIGHT0, -2.0, 1.5, 1.5, 1.0, 0.6, 0.1, 0.1);
    attenuation(GL_LIGHT0, 1.0, 0.2, 0.0);
    light(GL_LIGHT1, 2.0, 1.5, 1.5, 1.0, 0.1, 0.6, 0.1);
    attenuation(GL_LIGHT1, 0.5, 0.0, 0.15);
    light(GL_LIGHT2, 0.0, -1.0, 2.0, 1.0, 0.1, 0.1, 0.6);
    attenuation(GL_LIGHT2, 0.8, 0.1, 0.05);
    light(GL_LIGHT3, 0.0, 2.5, 0.5, 1.0, 0.4, 0.4, 0.1);
    light(GL_LIGHT4, 1.0, 1.0, 1.0, 0.0, 0.15, 0.1, 0.2);
    light(GL_LIGHT5, -1.0, 0.5, 0.5, 0.0, 0.1, 0.2, 0.15);
    light(GL_LIGHT6, -1.2, 0.0, 3.0, 1.0, 0.5, 0.3, 0.0);
    spot(GL_LIGHT6, 0.35, 0.0, -1.0, 25.0, 8.0);
    light(GL_LIGHT7, 1.2, -0.3, 3.0, 1.0, 0.0, 0.3, 0.5);
    spot(GL_LIGHT7, -0.3, -0.2, -1.0, 40.0, 2.0);
}

void display(void)
{
    GLfloat grey[] = {0.35, 0.35, 0.35, 1.0}, white[] = {0.5, 0.5, 0.5, 1.0}, dim[] = {0.05, 0.05, 0.05, 1.0};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    lights();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, grey);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, dim);
    glPushMatrix();
    glTranslatef(0.0, 0.2, -4.0);
    glutSolidSphere(1.0, 48, 32);
    glPopMatrix();
    /* The floor: one quad a light's footprint can fall on. */
    glNormal3f(0.0, 1.0, 0.0);
    glBegin(GL_QUADS);
    glVertex3f(-3.0, -1.2, -2.5);
    glVertex3f(3.0, -1.2, -2.5);
    glVertex3f(3.0, -1.2, -7.0);
    glVertex3f(-3.0, -1.2, -7.0);
    glEnd();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("eight lights");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
