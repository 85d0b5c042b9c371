// The float operations of the vertex stage, each rounded as Mesa's llvmpipe
// rounds it. The lighting equation is the same whatever the order of its
// additions; its last bits are not, and a pixel whose 255·c lies near a
// half-integer rounds by them. So the reference adds in llvmpipe's order
// (the facts are cited from Mesa 22.3 beside each function).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace ll::ref {

// Denormals flushed to zero, as Mesa's draw module runs the vertex stage
// (draw_pt.c draw_vbo: util_fpstate_set_denorms_to_zero, util/u_math.c)
// and llvmpipe its setup (lp_rast.c): for the scope of one of these, float
// results and inputs below 2^-126 are 0. It shows only at the extremes: a
// clip parameter 1.5/1.6e38 flushes to 0 and the clipped triangle collapses.
class FlushDenormals {
public:
    FlushDenormals();
    ~FlushDenormals();
    FlushDenormals(const FlushDenormals &) = delete;
    FlushDenormals &operator=(const FlushDenormals &) = delete;

private:
    unsigned long saved_ = 0;
};

// llvmpipe's JIT fuses a·b + c (llvm.fmuladd) only where gallivm asks for
// it, and only on a CPU with FMA (lp_bld_arit.c lp_build_fmuladd).
bool cpu_has_fma();
inline float fmuladd(float a, float b, float c) {
    return cpu_has_fma() ? std::fma(a, b, c) : a * b + c;
}

// DP3 as NIR's lower_fdot leaves it: summed from the last component to the
// first, no fusing (nir_lower_alu_width.c): (z·z' + y·y') + x·x'.
inline float dp3(const float *a, const float *b) {
    return (a[2] * b[2] + a[1] * b[1]) + a[0] * b[0];
}

// A MAD of Mesa's fixed-function programs (ffvertex_prog.c nir_fmad,
// st_nir_lower_position_invariant's, st_nir_lower_fog's): a·b + c. Up to
// Mesa 26.1 llvmpipe asks NIR to lower ffma (lp_screen.c
// gallivm_nir_options: lower_ffma32, in 26.1.6's source), so it is a
// multiply, then an add. On Mesa 26.2 it is fused, one rounding on a CPU
// with FMA (`fused`: llvmpipe_at_least({26, 2})), as gallivm emits an ffma
// (lp_bld_nir_soa.c nir_op_ffma: lp_build_fmuladd, llvm.fmuladd); a later
// lp_screen.c than 26.1.6's keeps such ffma (float_mul_add32 =
// nir_float_muladd_support_keep_weak_ffma in place of lower_ffma32).
// Measured on 26.2.6 where the sources disagree: a vertex's clip y 1 ulp
// from the unfused chain's moved its window y by an ulp and the colours
// interpolated over its triangle by up to 40 ulps (perspective-clip,
// polygon-offset's coplanar depths and 20 more programs, 62 pixels in all,
// are bit-identical with the MADs fused and not otherwise). The DP3 and DP4
// of the same programs stay unfused (dp3 below: fusing them makes 34
// pixels differ), and lightlab's GLSL program for --shading phong
// (common/teach/phong_glsl.cpp) is unaffected.
inline float mad_vp(float a, float b, float c, bool fused) { return fused ? fmuladd(a, b, c) : a * b + c; }

// RSQ: 1/sqrt(|x|), two roundings (lp_build_rsqrt = rcp(sqrt)).
inline float rsq(float x) { return 1.0f / std::sqrt(std::fabs(x)); }

// The vertex program's normalize: v·RSQ(DP3(v,v)) (ffvertex_prog.c emit_normalize_vec3).
inline void normalize_vp(float *v) {
    const float s = rsq(dp3(v, v));
    v[0] *= s;
    v[1] *= s;
    v[2] *= s;
}

// Mesa's CPU-side NORMALIZE_3FV: len = x·x + y·y + z·z (left to right);
// if len ≠ 0, v·(1/sqrtf(len)) (macros.h).
inline void normalize_cpu(float *v) {
    float len = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if (len != 0.0f) {
        len = 1.0f / std::sqrt(len);
        v[0] *= len;
        v[1] *= len;
        v[2] *= len;
    }
}

// gallivm's exp2 (lp_build_exp2, EXP_POLY_DEGREE 5): 2^ip · P(f).
inline float exp2_llvmpipe(float v) {
    v = std::fmin(128.0f, v);
    v = std::fmax(-126.99999f, v);
    const float ip = std::floor(v);
    const float f = v - ip;
    const int32_t e_bits = (static_cast<int32_t>(ip) + 127) << 23;
    float e;
    std::memcpy(&e, &e_bits, 4);
    const float c0 = 1.0f, c1 = 0.693153073200168932794f, c2 = 0.240153617044375388211f,
                c3 = 0.0558263180532956664775f, c4 = 0.00898934009049466391101f,
                c5 = 0.00187757667519147912699f;
    const float x2 = f * f;
    const float even = fmuladd(x2, fmuladd(x2, c4, c2), c0);
    const float odd = fmuladd(x2, fmuladd(x2, c5, c3), c1);
    return e * fmuladd(odd, f, even);
}

// gallivm's log2 (lp_build_log2_approx, LOG_POLY_DEGREE 4, edge cases on).
inline float log2_llvmpipe(float x) {
    if (std::isnan(x) || x < 0.0f) return NAN;
    if (x == 0.0f) return -INFINITY;
    if (std::isinf(x)) return INFINITY;
    int32_t i;
    std::memcpy(&i, &x, 4);
    const float logexp = static_cast<float>(static_cast<int32_t>(((i & 0x7f800000) >> 23) - 127));
    const int32_t mant_bits = (i & 0x007fffff) | 0x3f800000;
    float mant;
    std::memcpy(&mant, &mant_bits, 4);
    const float y = (mant - 1.0f) / (mant + 1.0f);
    const float z = y * y;
    const float c0 = 2.88539009343309178325f, c1 = 0.961791550404184197881f, c2 = 0.577440339438736392009f,
                c3 = 0.403343858251329912514f, c4 = 0.406718052498846252698f;
    const float z2 = z * z;
    const float even = fmuladd(z2, fmuladd(z2, c4, c2), c0);
    const float odd = fmuladd(z2, c3, c1);
    const float p = fmuladd(odd, z, even);
    return fmuladd(y, p, logexp);
}

// POW: (x == 0) ? 0 : exp2(log2(x)·y) (lp_build_pow). Note 0^0 = 0.
inline float pow_llvmpipe(float x, float y) {
    if (x == 0.0f || std::isnan(x)) return 0.0f;
    return exp2_llvmpipe(log2_llvmpipe(x) * y);
}

// maxps/minps keep the second operand on NaN: clamp(c) = max(min(c, 1), 0).
inline float clamp01(float c) {
    const float m = (c < 1.0f) ? c : 1.0f;  // minps(c, 1): NaN → 1
    return (m > 0.0f) ? m : 0.0f;            // maxps(m, 0)
}

}  // namespace ll::ref
