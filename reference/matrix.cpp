// Matrix stacks and matrix arithmetic (GL 2.1 §2.11.2).
//
// GL: "the current matrix C is replaced by C·M" for every command that
// multiplies; glLoadMatrix replaces C. Arguments given as double are
// converted to float first (Mesa keeps float matrices), and every product is
// formed in float, summing left to right, as src/mesa/math/m_matrix.c does.
#include "matrix.h"

#include <cmath>

namespace ll::ref {

#define M(m, row, col) m[(col) * 4 + (row)]

Mat4 identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

Mat4 multiply(const Mat4 &a, const Mat4 &b) {
    Mat4 p{};
    for (int i = 0; i < 4; i++) {
        const float ai0 = M(a, i, 0), ai1 = M(a, i, 1), ai2 = M(a, i, 2), ai3 = M(a, i, 3);
        for (int j = 0; j < 4; j++)
            M(p, i, j) = ai0 * M(b, 0, j) + ai1 * M(b, 1, j) + ai2 * M(b, 2, j) + ai3 * M(b, 3, j);
    }
    return p;
}

Mat4 translation(float x, float y, float z) {
    Mat4 m = identity();
    M(m, 0, 3) = x;
    M(m, 1, 3) = y;
    M(m, 2, 3) = z;
    return m;
}

Mat4 scaling(float x, float y, float z) {
    Mat4 m = identity();
    M(m, 0, 0) = x;
    M(m, 1, 1) = y;
    M(m, 2, 2) = z;
    return m;
}

// §2.11.2: R = u·uᵀ + cos θ·(I − u·uᵀ) + sin θ·S, u = (x,y,z)/|(x,y,z)|.
// Rotations about a coordinate axis are built directly (as Mesa does), so
// that their zeros are exact.
Mat4 rotation(float angle, float x, float y, float z) {
    const float s = static_cast<float>(std::sin(angle * M_PI / 180.0));
    const float c = static_cast<float>(std::cos(angle * M_PI / 180.0));
    Mat4 m = identity();
    if (x == 0.0f && y == 0.0f && z != 0.0f) {
        M(m, 0, 0) = c;
        M(m, 1, 1) = c;
        M(m, 0, 1) = z < 0 ? s : -s;
        M(m, 1, 0) = z < 0 ? -s : s;
        return m;
    }
    if (x == 0.0f && z == 0.0f && y != 0.0f) {
        M(m, 0, 0) = c;
        M(m, 2, 2) = c;
        M(m, 0, 2) = y < 0 ? -s : s;
        M(m, 2, 0) = y < 0 ? s : -s;
        return m;
    }
    if (y == 0.0f && z == 0.0f && x != 0.0f) {
        M(m, 1, 1) = c;
        M(m, 2, 2) = c;
        M(m, 1, 2) = x < 0 ? s : -s;
        M(m, 2, 1) = x < 0 ? -s : s;
        return m;
    }
    const float mag = std::sqrt(x * x + y * y + z * z);
    if (mag <= 1.0e-4f) return m;  // no axis: no rotation (Mesa)
    x /= mag;
    y /= mag;
    z /= mag;
    const float xx = x * x, yy = y * y, zz = z * z, xy = x * y, yz = y * z, zx = z * x;
    const float xs = x * s, ys = y * s, zs = z * s, one_c = 1.0f - c;
    M(m, 0, 0) = (one_c * xx) + c;
    M(m, 0, 1) = (one_c * xy) - zs;
    M(m, 0, 2) = (one_c * zx) + ys;
    M(m, 1, 0) = (one_c * xy) + zs;
    M(m, 1, 1) = (one_c * yy) + c;
    M(m, 1, 2) = (one_c * yz) - xs;
    M(m, 2, 0) = (one_c * zx) - ys;
    M(m, 2, 1) = (one_c * yz) + xs;
    M(m, 2, 2) = (one_c * zz) + c;
    return m;
}

// §2.11.2, glOrtho: the parallel projection of the box [l,r]×[b,t]×[−n,−f].
Mat4 ortho(float l, float r, float b, float t, float n, float f) {
    Mat4 m = identity();
    M(m, 0, 0) = 2.0f / (r - l);
    M(m, 0, 3) = -(r + l) / (r - l);
    M(m, 1, 1) = 2.0f / (t - b);
    M(m, 1, 3) = -(t + b) / (t - b);
    M(m, 2, 2) = -2.0f / (f - n);
    M(m, 2, 3) = -(f + n) / (f - n);
    return m;
}

// §2.11.2, glFrustum: the perspective projection of the frustum.
Mat4 frustum(float l, float r, float b, float t, float n, float f) {
    Mat4 m{};
    M(m, 0, 0) = (2.0f * n) / (r - l);
    M(m, 0, 2) = (r + l) / (r - l);
    M(m, 1, 1) = (2.0f * n) / (t - b);
    M(m, 1, 2) = (t + b) / (t - b);
    M(m, 2, 2) = -(f + n) / (f - n);
    M(m, 2, 3) = -(2.0f * f * n) / (f - n);
    M(m, 3, 2) = -1.0f;
    return m;
}

// The general inverse by cofactors (Gaussian elimination would round
// differently); a singular matrix gives the identity, as Mesa's does.
Mat4 inverse(const Mat4 &m) {
    Mat4 inv{};
    inv[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] + m[9] * m[7] * m[14] + m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
    inv[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] - m[8] * m[7] * m[14] - m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
    inv[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] + m[8] * m[7] * m[13] + m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
    inv[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] - m[8] * m[6] * m[13] - m[12] * m[5] * m[10] + m[12] * m[6] * m[9];
    inv[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] - m[9] * m[3] * m[14] - m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
    inv[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] + m[8] * m[3] * m[14] + m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
    inv[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] - m[8] * m[3] * m[13] - m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
    inv[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] + m[8] * m[2] * m[13] + m[12] * m[1] * m[10] - m[12] * m[2] * m[9];
    inv[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] + m[5] * m[3] * m[14] + m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
    inv[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] - m[4] * m[3] * m[14] - m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
    inv[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] + m[4] * m[3] * m[13] + m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
    inv[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] - m[4] * m[2] * m[13] - m[12] * m[1] * m[6] + m[12] * m[2] * m[5];
    inv[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] - m[5] * m[3] * m[10] - m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
    inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] + m[4] * m[3] * m[10] + m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
    inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] - m[4] * m[3] * m[9] - m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
    inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] + m[4] * m[2] * m[9] + m[8] * m[1] * m[6] - m[8] * m[2] * m[5];
    const float det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
    if (det == 0.0f) return identity();
    const float inv_det = 1.0f / det;
    for (float &v : inv) v *= inv_det;
    return inv;
}

Vec4 transform(const Mat4 &m, const Vec4 &v) {
    Vec4 out;
    for (int i = 0; i < 4; i++)
        out[i] = M(m, i, 0) * v[0] + M(m, i, 1) * v[1] + M(m, i, 2) * v[2] + M(m, i, 3) * v[3];
    return out;
}

MatrixStack &current_stack(Context &ctx) {
    switch (ctx.matrix_mode) {
    case GL_PROJECTION: return ctx.projection;
    case GL_TEXTURE: return ctx.texture;
    default: return ctx.modelview;
    }
}

#undef M

}  // namespace ll::ref
