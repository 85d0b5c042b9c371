// GLU's quadrics inside (quadric.cpp, sphere.cpp, cylinder.cpp, disk.cpp):
// the quadric object and what the three draws share, as libGLU 9.0 rounds
// it (quadric.cpp says which facts of libGLU's calls this follows).
#pragma once

#include "dispatch/dispatch.h"

#include <lightlab/glut.h>

#include <cmath>

struct GLUquadric {
    GLenum draw_style = GLU_FILL;
    GLenum normals = GLU_SMOOTH;
    GLenum orientation = GLU_OUTSIDE;
    GLboolean texture = GL_FALSE;
    void(APIENTRY *error)(GLenum) = nullptr;
};

namespace ll::glu {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxSubdivisions = 239;  // libGLU's CACHE_SIZE - 1

inline void quadric_error(GLUquadric *q, GLenum error) {
    if (q->error) q->error(error);
}

inline float f(double v) { return static_cast<float>(v); }

// scale times the sin and cos of an angle rounded to float: the products in
// double, stored as float (libGLU's tables; a scale of 1 or -1 is exact).
inline void polar(double scale, float angle, float *sin_out, float *cos_out) {
    *sin_out = f(scale * std::sin(static_cast<double>(angle)));
    *cos_out = f(scale * std::cos(static_cast<double>(angle)));
}

inline void begin(GLenum mode) { ll::gl.Begin(mode); }
inline void end() { ll::gl.End(); }
inline void vertex(float x, float y, float z) { ll::gl.Vertex3f(x, y, z); }
inline void normal(float x, float y, float z) { ll::gl.Normal3f(x, y, z); }
inline void texcoord(float s, float t) { ll::gl.TexCoord2f(s, t); }

// The texture coordinate of index i of n, going down from 1: 1 - i / n in float.
inline float down(int i, int n) { return 1.0f - static_cast<float>(i) / static_cast<float>(n); }

// A quadric's settings as one draw reads them.
struct Settings {
    bool outside;
    GLenum normals, style;
    bool tex;
};

inline Settings settings_of(const GLUquadric *q) {
    return {q->orientation == GLU_OUTSIDE, q->normals, q->draw_style, static_cast<bool>(q->texture)};
}

}  // namespace ll::glu
