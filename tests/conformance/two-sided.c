/*
 * two-sided — conformance: GL_LIGHT_MODEL_TWO_SIDE with different front and
 * back materials on an open surface (a curved sheet as a GL_QUAD_STRIP and a
 * cone's side), seen from both sides; glFrontFace(GL_CW) on the second.
 */
#include <lightlab/glut.h>
#include <math.h>

void sheet(void)
{
    int i;
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 16; i++) {
        float a = -1.2f + 2.4f * i / 16.0f;
        glNormal3f(sinf(a), 0.0f, cosf(a));
        glVertex3f(sinf(a), -0.8f, cosf(a) - 0.6f);
        glVertex3f(sinf(a), 0.8f, cosf(a) - 0.6f);
    }
    glEnd();
}

void display(void)
{
    GLfloat front[] = {0.9, 0.5, 0.1, 1.0}, back[] = {0.1, 0.5, 0.9, 1.0};
    GLfloat pos[] = {0.0, 1.0, 3.0, 0.0};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glPushMatrix();
    glTranslatef(-1.0, 0.6, 0.0);
    glRotatef(150.0, 0.0, 1.0, 0.0);   /* mostly its back faces the viewer */
    sheet();
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.0, 0.6, 0.0);
    glRotatef(30.0, 0.0, 1.0, 0.0);
    glFrontFace(GL_CW);                 /* now the other side is the front */
    sheet();
    glFrontFace(GL_CCW);
    glPopMatrix();
    glTranslatef(0.0, -1.3, 0.0);
    glRotatef(-70.0, 1.0, 0.0, 0.0);
    glutSolidCone(0.6, 0.8, 20, 4);     /* its base hides nothing: look inside from below */
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("two-sided");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
