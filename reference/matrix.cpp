// Matrix stacks and matrix arithmetic (GL 2.1 §2.11.2).
//
// GL: "the current matrix C is replaced by C·M" for every command that
// multiplies; glLoadMatrix replaces C. Arguments given as double are
// converted to float first (Mesa keeps float matrices), and every product is
// formed in float, summing left to right, as src/mesa/math/m_matrix.c does.
#include "matrix.h"

#include "float_ops.h"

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
    // Mesa: the angle in radians is formed in double and rounded to float,
    // then sinf and cosf (m_matrix.c _math_matrix_rotate).
    const float radians = static_cast<float>(angle * M_PI / 180.0);
    const float s = std::sin(radians), c = std::cos(radians);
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

Vec4 row_times(const Vec4 &v, const Mat4 &m) {
    Vec4 u;
    for (int j = 0; j < 4; j++) u[j] = v[0] * m[4 * j] + v[1] * m[4 * j + 1] + v[2] * m[4 * j + 2] + v[3] * m[4 * j + 3];
    return u;
}

Vec4 transform(const Mat4 &m, const Vec4 &v, bool fused) {
    Vec4 out;
    for (int i = 0; i < 4; i++) {
        float q = M(m, i, 0) * v[0];
        for (int j = 1; j < 4; j++) q = mad_vp(M(m, i, j), v[j], q, fused);
        out[i] = q;
    }
    return out;
}

MatrixStack &current_stack(Context &ctx) {
    switch (ctx.transform.matrix_mode) {
    case GL_PROJECTION: return ctx.projection;
    case GL_TEXTURE: return ctx.texture;
    default: return ctx.modelview;
    }
}

#undef M

}  // namespace ll::ref

namespace ll::ref {

#define MAT(m, r, c) m[(c) * 4 + (r)]

namespace {
float dot2(const float *a, const float *b) { return a[0] * b[0] + a[1] * b[1]; }
float dot3lr(const float *a, const float *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
float sq(float x) { return x * x; }
}  // namespace

MatrixKind analyse(const Mat4 &m) {
    uint32_t mask = 0;
    for (int i = 0; i < 16; i++)
        if (m[i] == 0.0f) mask |= 1u << i;
    if (m[0] == 1.0f) mask |= 1u << 16;
    if (m[5] == 1.0f) mask |= 1u << 21;
    if (m[10] == 1.0f) mask |= 1u << 26;
    if (m[15] == 1.0f) mask |= 1u << 31;
    auto Z = [](int x) { return 1u << x; };
    auto O = [](int x) { return 1u << (x + 16); };
    const uint32_t no_trx = Z(12) | Z(13) | Z(14), no_2d_scale = O(0) | O(5);
    const uint32_t identity_m = O(0) | Z(4) | Z(8) | Z(12) | Z(1) | O(5) | Z(9) | Z(13) | Z(2) | Z(6) | O(10) | Z(14) |
                                Z(3) | Z(7) | Z(11) | O(15);
    const uint32_t m2d_no_rot = Z(4) | Z(8) | Z(1) | Z(9) | Z(2) | Z(6) | O(10) | Z(14) | Z(3) | Z(7) | Z(11) | O(15);
    const uint32_t m2d = Z(8) | Z(9) | Z(2) | Z(6) | O(10) | Z(14) | Z(3) | Z(7) | Z(11) | O(15);
    const uint32_t m3d_no_rot = Z(4) | Z(8) | Z(1) | Z(9) | Z(2) | Z(6) | Z(3) | Z(7) | Z(11) | O(15);
    const uint32_t m3d = Z(3) | Z(7) | Z(11) | O(15);
    const uint32_t persp = Z(4) | Z(12) | Z(1) | Z(13) | Z(2) | Z(6) | Z(3) | Z(7) | Z(15);
    const float eps2 = sq(1e-6f);

    MatrixKind k{MatrixKind::General};
    k.translation = (mask & no_trx) != no_trx;
    if (mask == identity_m) {
        k.type = MatrixKind::Identity;
    } else if ((mask & m2d_no_rot) == m2d_no_rot) {
        k.type = MatrixKind::NoRotation2D;
        if ((mask & no_2d_scale) != no_2d_scale) k.general_scale = true;
    } else if ((mask & m2d) == m2d) {
        const float mm = dot2(&m[0], &m[0]), m4m4 = dot2(&m[4], &m[4]), mm4 = dot2(&m[0], &m[4]);
        k.type = MatrixKind::Affine2D;
        if (sq(mm - 1) > eps2 || sq(m4m4 - 1) > eps2) k.general_scale = true;
        if (sq(mm4) > eps2) k.general_3d = true;
        else k.rotation = true;
    } else if ((mask & m3d_no_rot) == m3d_no_rot) {
        k.type = MatrixKind::NoRotation3D;
        if (sq(m[0] - m[5]) < eps2 && sq(m[0] - m[10]) < eps2) {
            if (sq(m[0] - 1.0f) > eps2) k.uniform_scale = true;
        } else {
            k.general_scale = true;
        }
    } else if ((mask & m3d) == m3d) {
        const float c1 = dot3lr(&m[0], &m[0]), c2 = dot3lr(&m[4], &m[4]), c3 = dot3lr(&m[8], &m[8]);
        const float d1 = dot3lr(&m[0], &m[4]);
        k.type = MatrixKind::Affine3D;
        if (sq(c1 - c2) < eps2 && sq(c1 - c3) < eps2) {
            if (sq(c1 - 1.0f) > eps2) k.uniform_scale = true;
        } else {
            k.general_scale = true;
        }
        if (sq(d1) < eps2) {
            float cp[3] = {m[1] * m[6] - m[2] * m[5], m[2] * m[4] - m[0] * m[6], m[0] * m[5] - m[1] * m[4]};
            for (int i = 0; i < 3; i++) cp[i] = cp[i] - m[8 + i];
            if (dot3lr(cp, cp) < eps2) k.rotation = true;
            else k.general_3d = true;
        } else {
            k.general_3d = true;
        }
    } else if ((mask & persp) == persp && m[11] == -1.0f) {
        k.type = MatrixKind::Perspective;
        k.general = true;
    } else {
        k.general = true;
    }
    return k;
}

namespace {

// The translation column of an affine inverse: −(t·R⁻¹ rows), left to right.
void inverse_translation(const Mat4 &in, Mat4 &out) {
    for (int r = 0; r < 3; r++)
        MAT(out, r, 3) = -(MAT(in, 0, 3) * MAT(out, r, 0) + MAT(in, 1, 3) * MAT(out, r, 1) +
                           MAT(in, 2, 3) * MAT(out, r, 2));
}

bool invert_3d_general(const Mat4 &in, Mat4 &out) {
    float pos = 0, neg = 0, t;
    auto acc = [&](float v) { (v >= 0.0f ? pos : neg) += v; };
    t = MAT(in, 0, 0) * MAT(in, 1, 1) * MAT(in, 2, 2); acc(t);
    t = MAT(in, 1, 0) * MAT(in, 2, 1) * MAT(in, 0, 2); acc(t);
    t = MAT(in, 2, 0) * MAT(in, 0, 1) * MAT(in, 1, 2); acc(t);
    t = -MAT(in, 2, 0) * MAT(in, 1, 1) * MAT(in, 0, 2); acc(t);
    t = -MAT(in, 1, 0) * MAT(in, 0, 1) * MAT(in, 2, 2); acc(t);
    t = -MAT(in, 0, 0) * MAT(in, 2, 1) * MAT(in, 1, 2); acc(t);
    float det = pos + neg;
    if (std::fabs(det) < 1e-25f) return false;
    det = 1.0f / det;
    MAT(out, 0, 0) = ((MAT(in, 1, 1) * MAT(in, 2, 2) - MAT(in, 2, 1) * MAT(in, 1, 2)) * det);
    MAT(out, 0, 1) = (-(MAT(in, 0, 1) * MAT(in, 2, 2) - MAT(in, 2, 1) * MAT(in, 0, 2)) * det);
    MAT(out, 0, 2) = ((MAT(in, 0, 1) * MAT(in, 1, 2) - MAT(in, 1, 1) * MAT(in, 0, 2)) * det);
    MAT(out, 1, 0) = (-(MAT(in, 1, 0) * MAT(in, 2, 2) - MAT(in, 2, 0) * MAT(in, 1, 2)) * det);
    MAT(out, 1, 1) = ((MAT(in, 0, 0) * MAT(in, 2, 2) - MAT(in, 2, 0) * MAT(in, 0, 2)) * det);
    MAT(out, 1, 2) = (-(MAT(in, 0, 0) * MAT(in, 1, 2) - MAT(in, 1, 0) * MAT(in, 0, 2)) * det);
    MAT(out, 2, 0) = ((MAT(in, 1, 0) * MAT(in, 2, 1) - MAT(in, 2, 0) * MAT(in, 1, 1)) * det);
    MAT(out, 2, 1) = (-(MAT(in, 0, 0) * MAT(in, 2, 1) - MAT(in, 2, 0) * MAT(in, 0, 1)) * det);
    MAT(out, 2, 2) = ((MAT(in, 0, 0) * MAT(in, 1, 1) - MAT(in, 1, 0) * MAT(in, 0, 1)) * det);
    inverse_translation(in, out);
    return true;
}

bool invert_3d(const Mat4 &in, const MatrixKind &k, Mat4 &out) {
    const bool angle_preserving = !k.general_scale && !k.general_3d && !k.general;
    if (!angle_preserving) return invert_3d_general(in, out);
    if (k.uniform_scale) {
        float scale = MAT(in, 0, 0) * MAT(in, 0, 0) + MAT(in, 0, 1) * MAT(in, 0, 1) + MAT(in, 0, 2) * MAT(in, 0, 2);
        if (scale == 0.0f) return false;
        scale = 1.0f / scale;
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) MAT(out, r, c) = scale * MAT(in, c, r);
    } else if (k.rotation) {
        // The transpose, although the matrix is only nearly orthonormal.
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) MAT(out, r, c) = MAT(in, c, r);
    } else {
        out = identity();
        for (int r = 0; r < 3; r++) MAT(out, r, 3) = -MAT(in, r, 3);
        return true;
    }
    if (k.translation) inverse_translation(in, out);
    else MAT(out, 0, 3) = MAT(out, 1, 3) = MAT(out, 2, 3) = 0.0f;
    return true;
}

}  // namespace

Mat4 mesa_inverse(const Mat4 &in, const MatrixKind &k) {
    Mat4 out = identity();
    bool ok = true;
    switch (k.type) {
    case MatrixKind::Identity: return out;
    case MatrixKind::NoRotation3D:
    case MatrixKind::NoRotation2D: {
        const int n = k.type == MatrixKind::NoRotation3D ? 3 : 2;
        for (int i = 0; i < n; i++)
            if (MAT(in, i, i) == 0) return identity();
        for (int i = 0; i < n; i++) MAT(out, i, i) = 1.0f / MAT(in, i, i);
        if (k.translation)
            for (int i = 0; i < n; i++) MAT(out, i, 3) = -(MAT(in, i, 3) * MAT(out, i, i));
        return out;
    }
    case MatrixKind::Affine2D:
    case MatrixKind::Affine3D: ok = invert_3d(in, k, out); break;
    default:
        // Mesa uses util_invert_mat4x4 (Gauss-Jordan) here; the reference's
        // cofactor inverse may differ from it in the last bits.
        out = inverse(in);
        return out;
    }
    return ok ? out : identity();
}

#undef MAT

}  // namespace ll::ref
