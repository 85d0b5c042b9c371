// The teaching assistant's warnings (gl_warnings.cpp).
#pragma once

#include <lightlab/glut.h>

namespace ll {

// The teaching assistant's warnings (gl_warnings.cpp): what the program's
// calls do to the state they watch, and each draw (`gives_normals`: a GLUT
// or GLU solid, which gives every vertex a normal).
void ta_enable(GLenum cap, bool on);
void ta_normal_given();
void ta_matrix_mode(GLenum mode);
void ta_load();  // glLoadIdentity or glLoadMatrix
void ta_scale(double x, double y, double z);
void ta_push_matrix();
void ta_pop_matrix();
void ta_push_attrib(GLbitfield mask);
void ta_pop_attrib();
void ta_new_list(GLenum mode);
void ta_end_list();
void ta_call_list();
void ta_draw(bool gives_normals);

}  // namespace ll
