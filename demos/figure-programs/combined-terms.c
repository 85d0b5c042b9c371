/*
 * combined-terms — "Reflexão Especular e Difusa Combinadas", a figure's program
 *
 * Shows: the slide's four panels in one image, on materials' sphere and
 * material: (a) the mesh of polygons, (b) ambient light alone, k_a·I_a,
 * (c) plus the diffuse term, k_d·I_l·(N·L), (d) plus the specular term,
 * k_s·I_l·(N·H)^n_s. One distant light from the upper right, so that each
 * sphere is lit alike wherever it stands. Not a slide's program: drawn for
 * the lecture's figure (demos/figures.txt).
 */
#include <lightlab/glut.h>

static void sphere_at(float x, int diffuse, int specular)
{
    GLfloat direction[] = {1.0f, 1.0f, 2.0f, 0.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat black[] = {0.0f, 0.0f, 0.0f, 1.0f};

    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, direction);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse ? white : black);
    glLightfv(GL_LIGHT0, GL_SPECULAR, specular ? white : black);
    glTranslatef(x, 0.0f, 0.0f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    glutSolidSphere(1.5, 40, 40);
}

void display(void)
{
    GLfloat colour[] = {0.65f, 0.65f, 0.0f, 1.0f};
    GLfloat specular[] = {0.9f, 0.9f, 0.9f, 1.0f};
    GLfloat ambient[] = {0.7f, 0.7f, 0.7f, 1.0f};

    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-8.0, 8.0, -2.0, 2.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);

    /* (a) the mesh */
    glLoadIdentity();
    glTranslatef(-6.0f, 0.0f, 0.0f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    glColor3f(0.3f, 0.3f, 0.3f);
    glutWireSphere(1.5, 20, 16);

    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colour);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 65.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    sphere_at(-2.0f, 0, 0); /* (b) ambient */
    sphere_at(2.0f, 1, 0);  /* (c) + diffuse */
    sphere_at(6.0f, 1, 1);  /* (d) + specular */
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(1600, 400);
    glutCreateWindow("combined terms");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
