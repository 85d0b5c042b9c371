/*
 * phong-lists — conformance: display lists that change, inside them, the
 * state a --shading phong program depends on, as course code builds a scene
 * once (common/teach/phong_glsl.cpp compiles its own choices into such lists).
 * Eight panels of lit spheres, 4x2, each drawn by one glCallList:
 *   1. a list that only draws (the caller's state decides);
 *   2. lighting off for a wire sphere inside the list, on again for a solid;
 *   3. GL_FLAT for one sphere, GL_SMOOTH for the next, inside the list;
 *   4. a red GL_LIGHT1 enabled and disabled around a sphere;
 *   5. GL_COLOR_MATERIAL with a colour per vertex (a strip of quads);
 *   6. a wire sphere, then list 1 nested, in a list called with lighting
 *      off (the nested sphere is unlit there: after the list's lines, the
 *      program draws it, with its unlit colour);
 *   7. a local viewer and two-sided lighting turned on inside the list, on a
 *      sphere cut open by a clip plane;
 *   8. GL_COMPILE_AND_EXECUTE with GL_EXP fog set inside.
 * Without --shading phong every panel is GL's fixed function, as always.
 */
#include <lightlab/glut.h>

static GLuint base;

static void material(float r, float g, float b)
{
    GLfloat c[] = {r, g, b, 1.0f}, white[] = {0.8f, 0.8f, 0.8f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, c);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
}

static void panel(int i)
{
    glLoadIdentity();
    glTranslatef(-1.5f + 1.0f * (float)(i % 4), 0.5f - 1.0f * (float)(i / 4), 0.0f);
}

static void make_lists(void)
{
    GLfloat red[] = {1.0f, 0.2f, 0.1f, 1.0f}, lamp[] = {1.0f, 1.0f, 2.0f, 1.0f};
    GLdouble cut[] = {-1.0, 0.3, 0.0, 0.1};
    base = glGenLists(8);

    glNewList(base, GL_COMPILE); /* 1 */
    material(0.2f, 0.4f, 0.9f);
    glutSolidSphere(0.4, 24, 16);
    glEndList();

    glNewList(base + 1, GL_COMPILE); /* 2 */
    glDisable(GL_LIGHTING);
    glColor3f(0.9f, 0.9f, 0.5f);
    glutWireSphere(0.42, 12, 8);
    glEnable(GL_LIGHTING);
    material(0.9f, 0.5f, 0.2f);
    glutSolidSphere(0.3, 24, 16);
    glEndList();

    glNewList(base + 2, GL_COMPILE); /* 3 */
    material(0.3f, 0.8f, 0.3f);
    glShadeModel(GL_FLAT);
    glPushMatrix();
    glTranslatef(-0.2f, 0.0f, 0.0f);
    glutSolidSphere(0.25, 16, 12);
    glPopMatrix();
    glShadeModel(GL_SMOOTH);
    glTranslatef(0.2f, 0.0f, 0.0f);
    glutSolidSphere(0.25, 16, 12);
    glEndList();

    glNewList(base + 3, GL_COMPILE); /* 4 */
    glLightfv(GL_LIGHT1, GL_POSITION, lamp);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, red);
    glLightfv(GL_LIGHT1, GL_SPECULAR, red);
    glEnable(GL_LIGHT1);
    material(0.7f, 0.7f, 0.7f);
    glutSolidSphere(0.4, 24, 16);
    glDisable(GL_LIGHT1);
    glEndList();

    glNewList(base + 4, GL_COMPILE); /* 5 */
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_QUAD_STRIP);
    for (int k = 0; k <= 4; k++) {
        const float x = -0.4f + 0.2f * (float)k;
        glColor3f(0.25f * (float)k, 1.0f - 0.25f * (float)k, 0.5f);
        glNormal3f(x, 0.0f, 0.9f);
        glVertex2f(x, -0.4f);
        glNormal3f(x, 0.4f, 0.8f);
        glVertex2f(x, 0.4f);
    }
    glEnd();
    glDisable(GL_COLOR_MATERIAL);
    glEndList();

    glNewList(base + 5, GL_COMPILE); /* 6 */
    glColor3f(0.6f, 0.3f, 0.8f);
    glutWireSphere(0.45, 10, 8);
    glCallList(base);
    glEndList();

    glNewList(base + 6, GL_COMPILE); /* 7 */
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glClipPlane(GL_CLIP_PLANE0, cut);
    glEnable(GL_CLIP_PLANE0);
    material(0.8f, 0.3f, 0.6f);
    glutSolidSphere(0.4, 24, 16);
    glDisable(GL_CLIP_PLANE0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glEndList();
}

void display(void)
{
    GLfloat fog_colour[] = {0.5f, 0.5f, 0.55f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -1.0, 1.0, -4.0, 4.0);
    glMatrixMode(GL_MODELVIEW);
    for (int i = 0; i < 7; i++) {
        panel(i);
        glEnable(GL_LIGHTING);
        if (i == 5) glDisable(GL_LIGHTING); /* list 6 runs unlit: its lists decide */
        glCallList(base + i);
    }
    panel(7);
    glEnable(GL_LIGHTING);
    glNewList(base + 7, GL_COMPILE_AND_EXECUTE); /* 8 */
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.6f);
    glFogfv(GL_FOG_COLOR, fog_colour);
    glEnable(GL_FOG);
    material(0.9f, 0.8f, 0.2f);
    glTranslatef(0.0f, 0.0f, -1.0f);
    glutSolidSphere(0.4, 24, 16);
    glDisable(GL_FOG);
    glEndList();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    GLfloat sun[] = {-1.0f, 1.0f, 1.5f, 0.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(480, 240);
    glutCreateWindow("phong-lists");
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, sun);
    make_lists();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
