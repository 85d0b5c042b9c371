/*
 * color-material — conformance: GL_COLOR_MATERIAL, with glColor per vertex
 * in immediate mode and through glColorPointer/glDrawArrays, tracking
 * GL_AMBIENT_AND_DIFFUSE, then GL_DIFFUSE only, then GL_EMISSION.
 */
#include <lightlab/glut.h>

static const GLfloat grid_v[] = {-1.8f, -1.8f, 0.0f, -0.2f, -1.8f, 0.0f, -0.2f, -0.2f, 0.0f, -1.8f, -0.2f, 0.0f};
static const GLfloat grid_n[] = {0.0f, 0.0f, 1.0f, 0.3f, 0.0f, 0.95f, 0.0f, 0.3f, 0.95f, -0.3f, 0.0f, 0.95f};
static const GLfloat grid_c[] = {1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f, 0.0f};

void display(void)
{
    GLfloat pos[] = {0.5, 0.5, 2.0, 0.0};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_COLOR_MATERIAL);

    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, grid_v);
    glNormalPointer(GL_FLOAT, 0, grid_n);
    glColorPointer(3, GL_FLOAT, 0, grid_c);
    glDrawArrays(GL_QUADS, 0, 4);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    /* After a draw with the colour array on, the current colour is undefined
     * (GL 2.1 §2.8), and so are the material values it tracked: set them
     * explicitly with tracking off, then track the diffuse colour only. */
    glDisable(GL_COLOR_MATERIAL);
    {
        GLfloat ambient[] = {0.3, 0.1, 0.5, 1.0};
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, ambient);
    }
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.2, 0.8, 0.4);           /* the usual order: enable, then colour */
    glPushMatrix();
    glTranslatef(1.0, 1.0, 0.0);
    glutSolidSphere(0.8, 30, 30);
    glPopMatrix();

    glDisable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_EMISSION);
    glEnable(GL_COLOR_MATERIAL);
    glBegin(GL_TRIANGLES);
    glNormal3f(0.0, 0.0, 1.0);
    glColor3f(0.5, 0.0, 0.0); glVertex2f(0.2, -1.8);
    glColor3f(0.0, 0.5, 0.0); glVertex2f(1.8, -1.8);
    glColor3f(0.0, 0.0, 0.5); glVertex2f(1.0, -0.2);
    glEnd();
    glDisable(GL_COLOR_MATERIAL);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("color-material");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
