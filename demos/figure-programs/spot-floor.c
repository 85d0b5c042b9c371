/*
 * spot-floor — "Fontes de Luz Direcionais (Holofotes)", a figure's program
 *
 * Shows: a spotlight's footprint on a finely tessellated floor, seen from
 * above at an angle: GL_LIGHT0 at (0,3,0,1) aims straight down, so the lit
 * disc's radius is 3·tan θ_l and its edge softens as a_l grows
 * (f_angatten = cos^a_l φ). Per-vertex lighting needs the 120 x 120 quads
 * to draw the cone's edge; no slide program has such a floor. Not a
 * slide's program: drawn for the lecture's spotlight figures
 * (demos/figures.txt).
 */
#include <lightlab/glut.h>

static void floor_grid(int n)
{
    int i, j;
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (i = 0; i < n; i++) {
        float z0 = -2.0f + 4.0f * i / n, z1 = -2.0f + 4.0f * (i + 1) / n;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= n; j++) {
            float x = -2.0f + 4.0f * j / n;
            glVertex3f(x, 0.0f, z1);
            glVertex3f(x, 0.0f, z0);
        }
        glEnd();
    }
}

void display(void)
{
    GLfloat position[] = {0.0f, 3.0f, 0.0f, 1.0f};
    GLfloat down[] = {0.0f, -1.0f, 0.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat floor_colour[] = {0.8f, 0.8f, 0.8f, 1.0f};

    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 3.0, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, down);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floor_colour);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    floor_grid(120);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(600, 600);
    glutCreateWindow("spot floor");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
