/*
 * glGetError and other commands that GL 2.1 section 2.6.3 forbids between
 * glBegin and glEnd: the error each gives, and what is still drawn.
 */
#include "probe.h"
static void verts(void) {
    glColor3f(1, 0, 0); glVertex3f(-0.8f, -0.8f, 0);
    glColor3f(0, 1, 0); glVertex3f(0.8f, -0.8f, 0);
    glColor3f(0, 0, 1); glVertex3f(0.0f, 0.8f, 0);
}
/* glGetError inside glBegin/glEnd with an INVALID_ENUM pending. */
static void pending_error(void) {
    GLenum e1, e2, e3;
    clear_all();
    glEnable(12345);
    glBegin(GL_TRIANGLES);
    e1 = glGetError();
    verts();
    e2 = glGetError();
    glEnd();
    e3 = glGetError();
    printf("pending INVALID_ENUM: inside=0x%04X inside2=0x%04X afterEnd=0x%04X next=0x%04X\n", e1, e2, e3, glGetError());
    summary("  drawn?");
}
/* glGetError inside glBegin/glEnd with no error pending. */
static void no_pending_error(void) {
    GLenum e1, e2;
    clear_all();
    glBegin(GL_TRIANGLES);
    e1 = glGetError();
    verts();
    glEnd();
    e2 = glGetError();
    printf("no pending: inside=0x%04X afterEnd=0x%04X next=0x%04X\n", e1, e2, glGetError());
    summary("  drawn?");
}
/* glEnable of an invalid enum inside glBegin/glEnd. */
static void invalid_enable_inside(void) {
    clear_all();
    glBegin(GL_TRIANGLES);
    glEnable(12345);      /* an invalid enum inside begin/end */
    verts();
    glEnd();
    printf("glEnable(12345) inside: afterEnd=0x%04X next=0x%04X\n", glGetError(), glGetError());
    summary("  drawn?");
}
/* glEnable(GL_LIGHTING), a valid enum, inside glBegin/glEnd. */
static void valid_enable_inside(void) {
    clear_all();
    glBegin(GL_TRIANGLES);
    glEnable(GL_LIGHTING);      /* valid enum inside begin/end */
    verts();
    glEnd();
    printf("glEnable(LIGHTING) inside: afterEnd=0x%04X next=0x%04X lighting=%d\n", glGetError(), glGetError(), glIsEnabled(GL_LIGHTING));
    glDisable(GL_LIGHTING);
    summary("  drawn?");
}
/* glGetFloatv and glIsEnabled inside glBegin/glEnd: what they give into f and ie. */
static void queries_inside(GLfloat *f) {
    clear_all();
    glBegin(GL_TRIANGLES);
    glGetFloatv(GL_CURRENT_COLOR, f);
    GLboolean ie = glIsEnabled(GL_DEPTH_TEST);
    verts();
    glEnd();
    printf("glGetFloatv/IsEnabled inside: f=%g ie=%d afterEnd=0x%04X\n", f[0], ie, glGetError());
    summary("  drawn?");
}
/* glBegin inside glBegin, then a glEnd too many. */
static void nested_begin(void) {
    clear_all();
    glBegin(GL_TRIANGLES);
    glBegin(GL_TRIANGLES);
    verts();
    glEnd();
    printf("nested glBegin: afterEnd=0x%04X\n", glGetError());
    summary("  drawn?");
    glEnd();
    printf("extra glEnd: 0x%04X\n", glGetError());
}
/* glBegin of no primitive. */
static void bad_begin_mode(void) {
    clear_all();
    glBegin(12345);
    verts();
    glEnd();
    printf("glBegin(12345): 0x%04X next=0x%04X\n", glGetError(), glGetError());
    summary("  drawn?");
}
/* glViewport, glMatrixMode and glClear inside glBegin/glEnd, and the state after them. */
static void state_calls_inside(void) {
    clear_all();
    glBegin(GL_TRIANGLES);
    glViewport(0, 0, 10, 10);
    glMatrixMode(GL_PROJECTION);
    glClear(GL_COLOR_BUFFER_BIT);
    verts();
    glEnd();
    printf("glViewport/MatrixMode/Clear inside: 0x%04X next=0x%04X\n", glGetError(), glGetError());
    GLint vp[4]; glGetIntegerv(GL_VIEWPORT, vp); GLint mm; glGetIntegerv(GL_MATRIX_MODE, &mm);
    printf("  viewport=(%d,%d,%d,%d) matrixmode=0x%04X\n", vp[0], vp[1], vp[2], vp[3], mm);
    glMatrixMode(GL_MODELVIEW);
    summary("  drawn?");
}
/* glVertexPointer (to f) and glEnableClientState inside glBegin/glEnd. */
static void client_state_inside(GLfloat *f) {
    clear_all();
    glBegin(GL_TRIANGLES);
    glVertexPointer(3, GL_FLOAT, 0, f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    verts();
    glEnd();
    printf("VertexPointer/EnableClientState inside: 0x%04X\n", glGetError());
    summary("  drawn?");
}
void display(void) {
    GLfloat f[4] = {-7, -7, -7, -7};  /* queried inside glBegin/glEnd, then pointed to there */
    pending_error();
    no_pending_error();
    invalid_enable_inside();
    valid_enable_inside();
    queries_inside(f);
    nested_begin();
    bad_begin_mode();
    state_calls_inside();
    client_state_inside(f);
    glutSwapBuffers();
}
MAIN("e")
