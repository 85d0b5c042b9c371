/*
 * The GLU quadrics both quadric-trace programs draw (glu_trace.c with
 * libGLU, lightlab_glu_trace.cpp with lightlab): each shape under every
 * draw style, normal mode, orientation and texture setting, at sizes that
 * reach every branch (one stack, one loop, a sweep past 360 degrees,
 * arguments GLU rejects). X(name, shape call) with q the quadric.
 */
#ifndef LIGHTLAB_GLU_QUADRIC_CASES_H
#define LIGHTLAB_GLU_QUADRIC_CASES_H

#define LL_QUADRIC_SHAPES(X)                                       \
    X("gluSphere(1.5, 4, 3)", gluSphere(q, 1.5, 4, 3))             \
    X("gluSphere(1.0, 20, 16)", gluSphere(q, 1.0, 20, 16))         \
    X("gluSphere(0.75, 7, 2)", gluSphere(q, 0.75, 7, 2))           \
    X("gluSphere(1.0, 5, 1)", gluSphere(q, 1.0, 5, 1))             \
    X("gluSphere(1.0, 1, 4)", gluSphere(q, 1.0, 1, 4))             \
    X("gluCylinder(1.0, 0.5, 2.0, 12, 3)", gluCylinder(q, 1.0, 0.5, 2.0, 12, 3)) \
    X("gluCylinder(0.5, 0.5, 1.5, 5, 1)", gluCylinder(q, 0.5, 0.5, 1.5, 5, 1))   \
    X("gluCylinder(0.0, 1.0, 1.0, 8, 2)", gluCylinder(q, 0.0, 1.0, 1.0, 8, 2))   \
    X("gluDisk(0.5, 1.0, 10, 3)", gluDisk(q, 0.5, 1.0, 10, 3))     \
    X("gluDisk(0.0, 1.0, 6, 1)", gluDisk(q, 0.0, 1.0, 6, 1))       \
    X("gluDisk(0.0, 1.0, 6, 2)", gluDisk(q, 0.0, 1.0, 6, 2))       \
    X("gluPartialDisk(0.5, 1.0, 8, 2, 30, 120)", gluPartialDisk(q, 0.5, 1.0, 8, 2, 30.0, 120.0)) \
    X("gluPartialDisk(0.0, 1.0, 5, 1, -45, 90)", gluPartialDisk(q, 0.0, 1.0, 5, 1, -45.0, 90.0)) \
    X("gluPartialDisk(0.25, 1.0, 6, 2, 10, 400)", gluPartialDisk(q, 0.25, 1.0, 6, 2, 10.0, 400.0)) \
    X("gluPartialDisk(0.0, 1.0, 6, 2, 0, 360)", gluPartialDisk(q, 0.0, 1.0, 6, 2, 0.0, 360.0))

/* Runs every case of LL_QUADRIC_SHAPES under every LL_QUADRIC_SETTINGS,
 * then LL_PICK_CASES (glu_recorder.h), recording each; both trace programs
 * run exactly this. */
#define LL_RUN_GLU_CASES()                                                       \
    do {                                                                         \
        GLUquadric *q = gluNewQuadric();                                         \
        GLint v[4] = {0, 0, 640, 480};                                           \
        LL_QUADRIC_SETTINGS(LL_GLU_SETTING)                                      \
        gluDeleteQuadric(q);                                                     \
        LL_PICK_CASES(LL_GLU_PICK)                                               \
    } while (0)
#define LL_GLU_SHAPE(name, call) grec_case(name, style, normals, orientation, texture); call; grec_end();
#define LL_GLU_SETTING(s, n, o, t)                                               \
    {                                                                            \
        const GLenum style = s, normals = n, orientation = o;                    \
        const GLboolean texture = t;                                             \
        gluQuadricDrawStyle(q, style);                                           \
        gluQuadricNormals(q, normals);                                           \
        gluQuadricOrientation(q, orientation);                                   \
        gluQuadricTexture(q, texture);                                           \
        LL_QUADRIC_SHAPES(LL_GLU_SHAPE)                                          \
    }
#define LL_GLU_PICK(name, call) grec_case(name, 0, 0, 0, 0); call; grec_end();

#endif
