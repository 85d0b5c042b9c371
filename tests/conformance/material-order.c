/*
 * material-order — conformance: the order in which glMaterial,
 * glEnable(GL_COLOR_MATERIAL), glColorMaterial and glColor reach the
 * material, twelve cases in a 4x3 grid of lit spheres (found by lightlab-fuzz:
 * 12 of its first 22 differing seeds). Mesa 22.3 applies a glMaterial made
 * outside glBegin/glEnd again at the next draw, after a colour-material
 * update that came in between (GL 2.1 applies it at once), then a glColor
 * made while GL_COLOR_MATERIAL was on; and a glMaterial of a property that
 * GL_COLOR_MATERIAL tracks changes nothing.
 */
#include <lightlab/glut.h>

static const GLfloat v[] = {0.25, 0.5, 0.75, 1.0};
static const GLfloat grey[] = {0.5, 0.5, 0.5, 1.0};

/* GL's initial lighting state, and a draw, so that nothing is pending. */
static void reset(void)
{
    GLfloat ambient[] = {0.2, 0.2, 0.2, 1.0}, diffuse[] = {0.8, 0.8, 0.8, 1.0};
    glDisable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glColor4f(1.0, 1.0, 1.0, 1.0);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glBegin(GL_POINTS);
    glEnd();
}

static void tile(int i)
{
    glViewport((i % 4) * 100, (i / 4) * 100, 100, 100);
    glutSolidSphere(0.9, 24, 24);
    reset();
}

void display(void)
{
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

    glEnable(GL_COLOR_MATERIAL);                                            tile(0);
    glEnable(GL_COLOR_MATERIAL); glMaterialfv(GL_FRONT, GL_DIFFUSE, v);     tile(1);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v); glEnable(GL_COLOR_MATERIAL);     tile(2);
    glColor4fv(grey); glEnable(GL_COLOR_MATERIAL);                          tile(3);
    glEnable(GL_COLOR_MATERIAL); glColor4fv(grey);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v);                                  tile(4);
    glColor4fv(grey); glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);                                  tile(5);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v); glColor4fv(grey);
    glEnable(GL_COLOR_MATERIAL);                                            tile(6);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v); glEnable(GL_COLOR_MATERIAL);
    glColor4fv(grey);                                                       tile(7);
    glMaterialfv(GL_FRONT, GL_AMBIENT, v); glEnable(GL_COLOR_MATERIAL);     tile(8);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    glBegin(GL_POINTS);
    glEnd();
    glEnable(GL_COLOR_MATERIAL);                                            tile(9);
    glColor4f(1.0, 1.0, 1.0, 1.0); glMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    glEnable(GL_COLOR_MATERIAL);                                            tile(10);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v); glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);                                            tile(11);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(400, 300);
    glutCreateWindow("material order");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
