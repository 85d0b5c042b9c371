/*
 * ambient-emission — conformance: the light-independent terms alone. Lighting
 * is on and every light off, so each colour is e_cm + a_cm·a_cs (GL 2.1
 * §2.14.1): four spheres of different emission and ambient under a grey
 * global ambient, a fifth with GL_COLOR_MATERIAL tracking GL_EMISSION, and a
 * sixth two-sided, its back face (seen through a clip plane) of its own.
 */
#include <lightlab/glut.h>

static void sphere_at(float x, float y, const GLfloat *emission, const GLfloat *ambient)
{
    glPushMatrix();
    glTranslatef(x, y, 0.0);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, emission);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
    glutSolidSphere(0.55, 32, 24);
    glPopMatrix();
}

void display(void)
{
    GLfloat scene[] = {0.35, 0.3, 0.25, 1.0}, none[] = {0.0, 0.0, 0.0, 1.0};
    GLfloat red_glow[] = {0.5, 0.05, 0.0, 1.0}, blue[] = {0.1, 0.3, 0.9, 1.0};
    GLfloat half[] = {0.5, 0.5, 0.5, 1.0}, bright[] = {1.2, 1.1, 1.0, 1.0};
    GLfloat back_emission[] = {0.0, 0.4, 0.1, 1.0};
    GLdouble cut[] = {0.0, -1.0, -1.0, 0.0}; /* keeps y <= -z: the front's top cut, the back's inside seen */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.1, 2.1, -1.4, 1.4, -3.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, scene);
    sphere_at(-1.4, 0.7, none, half);        /* a_cm·a_cs only */
    sphere_at(0.0, 0.7, red_glow, none);     /* e_cm only */
    sphere_at(1.4, 0.7, red_glow, blue);     /* both */
    sphere_at(-1.4, -0.7, none, bright);     /* a_cm over 1: clamped after the sum */
    /* GL_COLOR_MATERIAL on GL_EMISSION: the current colour is e_cm. */
    glColorMaterial(GL_FRONT_AND_BACK, GL_EMISSION);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.2, 0.6, 0.3);
    sphere_at(0.0, -0.7, none, half);
    glDisable(GL_COLOR_MATERIAL);
    /* Two-sided: the back face's emission seen through the cut-away top. */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_BACK, GL_EMISSION, back_emission);
    glPushMatrix();
    glTranslatef(1.4, -0.7, 0.0);
    glClipPlane(GL_CLIP_PLANE0, cut);
    glEnable(GL_CLIP_PLANE0);
    glMaterialfv(GL_FRONT, GL_EMISSION, none);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, half);
    glutSolidSphere(0.55, 32, 24);
    glDisable(GL_CLIP_PLANE0);
    glPopMatrix();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(420, 280);
    glutCreateWindow("ambient-emission");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
