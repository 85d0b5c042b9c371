/*
 * glDrawArrays and glDrawElements with absurd counts and firsts (CASE=1..7):
 * near INT_MAX, 10^9 vertices with no array, negative values, inside
 * glBegin/glEnd.
 */
#include "probe.h"
static float arr[] = {-0.8f, -0.8f, 0, 0.8f, -0.8f, 0, 0, 0.8f, 0};
void display(void) {
    clear_all();
    glColor3f(1, 0, 0);
    const char *which = getenv("CASE") ? getenv("CASE") : "1";
    printf("CASE=%s\n", which); fflush(stdout);
    if (!strcmp(which, "1")) {   /* no client array enabled */
        glDrawArrays(GL_TRIANGLES, INT_MAX - 2, 6);
        summary("TRIANGLES first=INT_MAX-2 count=6 (no array)");
    } else if (!strcmp(which, "2")) {
        glDrawArrays(GL_POINTS, 0, 1000000000);
        summary("POINTS 0 1e9 (no array)");
    } else if (!strcmp(which, "3")) {  /* vertex array on, small array, huge first */
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, arr);
        glDrawArrays(GL_TRIANGLES, INT_MAX - 2, 6);
        summary("TRIANGLES first=INT_MAX-2 count=6 (array)");
    } else if (!strcmp(which, "4")) {
        glDrawArrays(GL_TRIANGLES, -1, 3);
        summary("first=-1");
        glDrawArrays(GL_TRIANGLES, 0, -1);
        summary("count=-1");
        glDrawArrays(12345, 0, 3);
        summary("mode=12345");
        glDrawArrays(GL_TRIANGLES, INT_MAX, 1);
        summary("first=INT_MAX count=1");
        glDrawArrays(GL_TRIANGLES, INT_MAX, INT_MAX);
        summary("first=INT_MAX count=INT_MAX");
        glBegin(GL_TRIANGLES);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glEnd();
        summary("DrawArrays inside Begin/End");
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, arr);
        glBegin(GL_TRIANGLES);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glEnd();
        summary("DrawArrays inside Begin/End (array)");
        glBegin(GL_TRIANGLES);
        GLushort idx[3] = {0, 1, 2};
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, idx);
        glEnd();
        summary("DrawElements inside Begin/End");
        glDisableClientState(GL_VERTEX_ARRAY);
    } else if (!strcmp(which, "7")) {
        glDrawArrays(GL_POINTS, 0, 10);
        summary("POINTS 0 10 (no array, no glVertex yet)");
        clear_all();
        glBegin(GL_POINTS); glVertex2f(0.5f, 0.5f); glEnd();
        clear_all();
        glColor3f(0, 1, 0);
        glDrawArrays(GL_POINTS, 0, 10);
        summary("POINTS 0 10 (no array, after glVertex2f(.5,.5))");
        glEnableClientState(GL_NORMAL_ARRAY);
        glNormalPointer(GL_FLOAT, 0, arr);
        glDrawArrays(GL_POINTS, 0, 3);
        summary("POINTS 0 3 (normal array only)");
        glDisableClientState(GL_NORMAL_ARRAY);
        GLushort ix[3] = {0, 1, 2};
        glDrawElements(GL_POINTS, 3, GL_UNSIGNED_SHORT, ix);
        summary("DrawElements POINTS (no array)");
    } else if (!strcmp(which, "5")) {
        glDrawArrays(GL_TRIANGLES, 0, INT_MAX);
        summary("TRIANGLES 0 INT_MAX (no array)");
    } else if (!strcmp(which, "6")) {
        glEnableClientState(GL_NORMAL_ARRAY);
        glNormalPointer(GL_FLOAT, 0, arr);
        glDrawArrays(GL_TRIANGLES, 0, 100000000);
        summary("TRIANGLES 0 1e8 (normal array only)");
    }
    glutSwapBuffers();
}
MAIN("c")
