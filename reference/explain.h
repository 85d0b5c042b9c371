// --explain X,Y: the reference's own intermediate values for one pixel,
// kept as the stages compute them (docs/ARCHITECTURE.md: "the explanation is the
// reference's own intermediate values, not a second computation"). While
// a pixel is explained, every vertex the vertex stage lights keeps its
// terms here, and every fragment that reaches the pixel keeps its
// primitive's vertices, its weights and what the per-fragment operations
// did. common/teach/explain.cpp turns them into the text and the JSON.
#pragma once

#include "context.h"

#include <string>
#include <vector>

namespace ll::ref {

// One light's part of one vertex's colour (GL 2.1 §2.14.1; the slide's
// f_radatten · f_angatten · (ambient + diffuse + specular)), for one face.
struct LightTerms {
    int light;               // i of GL_LIGHTi
    bool positional, is_spot;  // w ≠ 0; a spotlight (cutoff ≠ 180)
    float vp[3];             // VP_i (the slide's L), unit, in lighting space
    float distance;          // d, |VP_i| before normalising (positional lights)
    float attenuation;       // f_radatten = 1/(k_0 + k_1·d + k_2·d²), or 1
    float cos_angle;         // −VP_i·ŝ_dli (spotlights)
    float cos_cutoff;        // cos c_rli
    float spot;              // f_angatten = (−VP_i·ŝ_dli)^s_rli, 0 outside the cone, or 1
    float h[3];              // ĥ_i (the slide's H)
    float n_dot_l, n_dot_h;  // n·VP_i and n·ĥ_i
    float ambient[3];        // a_cm·a_cli                  (k_a·I_la)
    float diffuse[3];        // max(n·VP_i, 0)·d_cm·d_cli   (k_d·I_l·(N·L))
    float specular[3];       // f_i·(n·ĥ_i)^s_rm·s_cm·s_cli  (k_s·I_l·(N·H)^n_s)
    // The inputs, for the exact (double) evaluation beside these floats.
    float position[4];       // the light in lighting space (positional: xyz/w)
    float spot_direction[3];
    float spot_exponent, cutoff_degrees;
    float k[3];              // k_0, k_1, k_2
    float light_ambient[3], light_diffuse[3], light_specular[3];
};

// (Every member starts at zero: an unlit vertex's record keeps only its colour.)
struct FaceTerms {
    float emission[3] = {};        // e_cm                (I_surfemission)
    float global_ambient[3] = {};  // a_cm·a_cs            (k_a·I_a)
    std::vector<LightTerms> lights;
    float sum[3] = {};             // before the clamp of §2.14.8
    Vec4 colour{};                 // the primary colour, clamped
    Vec4 secondary{};              // GL_SEPARATE_SPECULAR_COLOR's, else 0
    bool separate = false;
    // The material and the eye, for the exact evaluation.
    float material_ambient[3] = {}, material_diffuse[3] = {}, material_specular[3] = {}, shininess = 0;
    float light_model_ambient[3] = {};  // a_cs
    bool local_viewer = false;
    // The viewer's direction when it is not local: eye z, (0, 0, 1) in eye
    // coordinates, M's third row in object coordinates (transform.cpp eye_z).
    float eye_direction[3] = {0, 0, 1};
};

struct VertexRecord {
    std::string call;         // the draw it came from
    int ordinal = 0;          // its place among the call's vertices, from 0
    int array_index = -1;     // from a vertex array: its index there
    Vec4 object{}, eye{};
    float normal_given[3] = {0, 0, 1}, normal_used[3] = {0, 0, 1};
    bool lit = false, two_sided = false, eye_space = true;
    Vec4 current_colour{};    // the colour when unlit
    FaceTerms face[2];
    // A vertex the clipper made, between two others at parameter t.
    bool clipped = false;
    int from = -1, to = -1;
    float t = 0;
};

struct FragmentRecord {
    std::string call;
    std::string primitive;     // "triangle", "line", "point"
    int vertices[3] = {-1, -1, -1};  // indices into explain_vertices()
    int count = 0;
    float window[3][3] = {};   // the vertices' window x, y (top row 0), z
    int face = 0;              // the colours used: 0 front, 1 back
    bool flat = false;
    int provoking = -1;        // under GL_FLAT, the vertex (0..count-1) whose colour it takes
    double weights[3] = {0, 0, 0};  // perspective-correct, at the pixel centre
    Vec4 colour{};             // the fragment's colour, before 8-bit conversion
    uint32_t depth = 0;
    std::string discarded;     // "" when written; else the test that dropped it
    bool depth_enabled = false;
    GLenum depth_func = GL_LESS;
    uint32_t depth_stored = 0;
    bool depth_passed = true;
    bool blend = false;
    GLenum blend_src = GL_ONE, blend_dst = GL_ZERO;
    int source[4] = {}, destination[4] = {}, source_factor[4] = {}, destination_factor[4] = {};
    int written[4] = {};
    bool mask[4] = {true, true, true, true};
};

// The last glClear of the colour buffer in the frame, and its colour.
struct ClearRecord {
    bool cleared = false;
    Vec4 colour{};
};

// What a context keeps for --explain (Context::explain, made when its
// Config names a pixel): the last frame's records, and where the next
// vertex comes from.
struct ExplainRecords {
    ClearRecord clear;
    std::vector<VertexRecord> vertices;
    std::vector<FragmentRecord> fragments;
    std::string call = "a GL call before the first frame";
    int ordinal = 0;
    int array_index = -1;
    bool pending = false;  // explain_primitive's record waits for its fragment
};

// Whether the current context explains a pixel (Config::explain_x, _y).
inline bool explaining() {
    const Context *c = current_or_null();
    return c && c->explain;
}
// Whether (x, y) is the pixel the context explains.
inline bool explained_pixel(const Context &ctx, long long x, long long y) {
    return x == ctx.config.explain_x && y == ctx.config.explain_y;
}
ClearRecord &explain_clear();

// Each frame's records start again (the explanation is of the last frame).
void explain_new_frame();
std::vector<VertexRecord> &explain_vertices();
std::vector<FragmentRecord> &explain_fragments();

// The draw the following vertices come from ("glutSolidSphere(1, 40, 40)",
// "glBegin(GL_QUADS) #3"); its vertices count from 0.
void explain_call(const std::string &call);
// A new vertex record of the current call; returns its index.
int explain_new_vertex();
// The vertex array element the next vertex comes from (-1: none).
void explain_array_index(int index);

// The rasterizer found the explained pixel inside a primitive (`count`
// vertices, `v` as it rasterizes them; colours of `face`; under `flat`
// every fragment takes vertex `provoking`'s colour): a fragment record
// with the vertices and the perspective-correct weights at the pixel centre.
struct WindowVertex;
void explain_primitive(const Context &ctx, const char *primitive, const WindowVertex *const *v, int count, int face,
                       bool flat, int provoking, int px, int py);
// fragment.cpp: the record of the fragment now at the explained pixel (the
// one explain_primitive made, or a new one for a bitmap or pixel rectangle).
FragmentRecord &explain_fragment_record();

}  // namespace ll::ref
