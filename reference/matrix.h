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

// M·v for a column vector, each row summed left to right: Q_i = M[i]·v0 +
// M[4+i]·v1 + M[8+i]·v2 + M[12+i]·v3 (Mesa's TRANSFORM_POINT, and the
// order of the vertex program's MUL/MAD chain, ffvertex_prog.c
// emit_transpose_matrix_transform_vec4). `fused`: each MAD with one
// rounding, as Mesa 26.2's vertex program does it (float_ops.h mad_vp).
Vec4 transform(const Mat4 &m, const Vec4 &v, bool fused = false);

// v·M for a row vector: component j is v · (column j of M), summed left to
// right (Mesa's _mesa_transform_vector, for clip planes).
Vec4 row_times(const Vec4 &v, const Mat4 &m);

// The stack glMatrixMode selects.
MatrixStack &current_stack(Context &ctx);

}  // namespace ll::ref

namespace ll::ref {

// How Mesa classifies a matrix before inverting it (m_matrix.c
// analyse_from_scratch): the inverse for normals depends on it.
struct MatrixKind {
    enum Type { General, Identity, NoRotation3D, Perspective, Affine2D, NoRotation2D, Affine3D } type;
    bool translation = false, rotation = false, uniform_scale = false, general_scale = false,
         general_3d = false, general = false;
    // Only rotation and translation: lengths are preserved.
    bool length_preserving() const {
        return !uniform_scale && !general_scale && !general_3d && !general;
    }
};
MatrixKind analyse(const Mat4 &m);
// Mesa's inverse for that kind (m_matrix.c inv_mat_tab); identity when singular.
Mat4 mesa_inverse(const Mat4 &m, const MatrixKind &kind);

}  // namespace ll::ref
