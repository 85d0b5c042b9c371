// Matrix arithmetic (GL 2.1 §2.11.2), in float with Mesa's operation order
// (src/mesa/math/m_matrix.c), so that the reference's matrices are Mesa's.
#pragma once

#include "context.h"

namespace ll::ref {

Mat4 identity();
// a·b: column-major, (a·b)(i,j) = Σ_k a(i,k)·b(k,j), summed k = 0..3 left to right.
Mat4 multiply(const Mat4 &a, const Mat4 &b);
Mat4 translation(float x, float y, float z);
Mat4 scaling(float x, float y, float z);
Mat4 rotation(float angle_degrees, float x, float y, float z);
Mat4 ortho(float l, float r, float b, float t, float n, float f);
Mat4 frustum(float l, float r, float b, float t, float n, float f);
// The inverse used for normals (the upper 3x3 of its transpose transforms n).
Mat4 inverse(const Mat4 &m);

// M·v for a column vector.
Vec4 transform(const Mat4 &m, const Vec4 &v);

// The stack glMatrixMode selects.
MatrixStack &current_stack(Context &ctx);

}  // namespace ll::ref
