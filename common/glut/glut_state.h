// What GLUT's files ask of each other: its preconditions, its options set
// by glutSetOption, its fonts' metrics.
#pragma once


namespace ll {

// glutSetOption(GLUT_STROKE_FONT_DRAW_JOIN_DOTS): the stroke fonts draw each
// strip's points again as GL_POINTS (stroke.cpp).
bool stroke_join_dots();

// GLUT's preconditions (glut.cpp): throw Error "<function>: called before
// glutInit" / "... before glutCreateWindow", as freeglut stops there.
void require_init(const char *function);
void require_window(const char *function);

// How far a GLUT bitmap font reaches below its baseline, in pixels.
int bitmap_font_descent(void *font);

}  // namespace ll
