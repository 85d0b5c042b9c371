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

#endif
