// --explain X,Y and --explain-json FILE: why the pixel (X, Y) has its colour.
//
// The numbers are the reference's own (reference/explain.h keeps them as
// the stages compute them): each fragment that reached the pixel, the draw
// it came from, its primitive's vertices with their colour term by term
// (GL 2.1 §2.14.1's names beside the slide's symbols), the weights that
// interpolate them, and the per-fragment operations. Beside the
// reference's floats stands the exact value: the same equation in double
// precision with GLM, an independent computation from the same inputs, so
// that the mathematics and the rounding can be told apart. On a Mesa
// backend the reference renders the same frame in a second process, and
// the explanation says whether Mesa's pixel equals the reference's.
#include "explain.h"
#include "base/errors.h"
#include "base/process.h"
#include "dispatch/dispatch.h"
#include "base/options.h"
#include "image/image.h"

#include "reference/explain.h"
#include "reference/pipeline.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace ll {

namespace {

int g_begins = 0;

std::string num(double v) {
    if (v == 0) v = 0;  // no "-0"
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

// "(1, 0.5, 0)" for the text, "[1, 0.5, 0]" for the JSON; `digits`
// significant digits (weights get 12, to sum to 1 within 1e-9).
template <class T> std::string listed(const T *v, int n, const char *brackets, int digits = 6) {
    std::string s(1, brackets[0]);
    char buf[32];
    for (int k = 0; k < n; k++) {
        double d = static_cast<double>(v[k]);
        if (d == 0) d = 0;  // no "-0"
        std::snprintf(buf, sizeof buf, "%.*g", digits, d);
        s += (k ? ", " : "") + std::string(buf);
    }
    return s + brackets[1];
}
template <class T> std::string vec(const T *v, int n) { return listed(v, n, "()"); }
template <class T> std::string json_vec(const T *v, int n) { return listed(v, n, "[]"); }
std::string vec(const glm::dvec3 &v) { return listed(&v[0], 3, "()"); }
std::string json_vec(const glm::dvec3 &v) { return listed(&v[0], 3, "[]"); }
std::string json_weights(const double *v, int n) { return listed(v, n, "[]", 12); }

glm::dvec3 d3(const float *v) { return glm::dvec3(v[0], v[1], v[2]); }

// ---- the exact side: §2.14.1 in double, from the inputs the reference kept.
struct ExactLight {
    double attenuation = 1, spot = 1, n_dot_l = 0, n_dot_h = 0;
    glm::dvec3 half{0, 0, 1}, ambient{0}, diffuse{0}, specular{0};
    glm::dvec3 to_light{0}, to_eye{0, 0, 1};  // the slide's L and V, unit
};
struct Exact {
    glm::dvec3 sum{0}, colour{0};
    std::vector<ExactLight> lights;
};

// V and n in lighting space (n as used: normalised or not, as GL would).
Exact exact_face(const ref::FaceTerms &f, const glm::dvec3 &V, const glm::dvec3 &n) {
    Exact e;
    e.sum = d3(f.emission) + d3(f.light_model_ambient) * d3(f.material_ambient);
    for (const ref::LightTerms &t : f.lights) {
        ExactLight x;
        glm::dvec3 vp;
        if (t.positional) {
            vp = glm::dvec3(t.position[0], t.position[1], t.position[2]) - V;
            const double d = glm::length(vp);
            vp = d > 0 ? vp / d : vp;
            x.attenuation = 1.0 / (t.k[0] + t.k[1] * d + t.k[2] * d * d);
        } else {
            vp = glm::normalize(glm::dvec3(t.position[0], t.position[1], t.position[2]));
        }
        if (t.is_spot) {
            const double c = glm::dot(-vp, glm::normalize(d3(t.spot_direction)));
            x.spot = c >= std::cos(glm::radians(static_cast<double>(t.cutoff_degrees)))
                         ? std::pow(std::max(c, 0.0), static_cast<double>(t.spot_exponent))
                         : 0.0;
        }
        // Not local: eye z in the lighting space ((0, 0, 1) in eye
        // coordinates; in object coordinates the modelview's third row).
        const glm::dvec3 eye_dir = f.local_viewer ? glm::normalize(-V) : glm::normalize(d3(f.eye_direction));
        const glm::dvec3 h = glm::normalize(vp + eye_dir);
        x.half = h;
        x.to_light = vp;
        x.to_eye = eye_dir;
        x.n_dot_l = glm::dot(n, vp);
        x.n_dot_h = glm::dot(n, h);
        x.ambient = d3(t.light_ambient) * d3(f.material_ambient);
        x.diffuse = std::max(x.n_dot_l, 0.0) * d3(t.light_diffuse) * d3(f.material_diffuse);
        const double power = x.n_dot_l > 0 ? std::pow(std::max(x.n_dot_h, 0.0), static_cast<double>(f.shininess)) : 0;
        x.specular = power * d3(t.light_specular) * d3(f.material_specular);
        e.sum += x.attenuation * x.spot * (x.ambient + x.diffuse + x.specular);
        e.lights.push_back(x);
    }
    e.colour = glm::clamp(e.sum, 0.0, 1.0);
    return e;
}

// The vertex in lighting space, and its normal as lighting used it.
glm::dvec3 lighting_position(const ref::VertexRecord &v) {
    const ref::Vec4 &p = v.eye_space ? v.eye : v.object;
    return p[3] != 0 ? glm::dvec3(p[0], p[1], p[2]) / static_cast<double>(p[3]) : glm::dvec3(p[0], p[1], p[2]);
}

const char *func_name(GLenum f) {
    switch (f) {
    case GL_NEVER: return "GL_NEVER";
    case GL_LESS: return "GL_LESS";
    case GL_EQUAL: return "GL_EQUAL";
    case GL_LEQUAL: return "GL_LEQUAL";
    case GL_GREATER: return "GL_GREATER";
    case GL_NOTEQUAL: return "GL_NOTEQUAL";
    case GL_GEQUAL: return "GL_GEQUAL";
    default: return "GL_ALWAYS";
    }
}

// Where in its call a primitive is: "of its vertices 6, 1, 7", and for a
// glutSolidSphere the stack and slice (freeglut draws one triangle strip a
// stack from the top, two vertices a slice: geometry.cpp solid_sphere).
std::string place_in_call(const ref::FragmentRecord &f, const std::vector<ref::VertexRecord> &vertices) {
    std::string out;
    int last = -1;
    for (int i = 0; i < f.count; i++) {
        const int id = f.vertices[i];
        if (id < 0 || id >= static_cast<int>(vertices.size()) || vertices[id].clipped) continue;
        out += std::string(out.empty() ? " of its vertices " : ", ") + std::to_string(vertices[id].ordinal);
        last = std::max(last, vertices[id].ordinal);
    }
    double radius = 0;
    int slices = 0, stacks = 0;
    if (last >= 0 && std::sscanf(f.call.c_str(), "glutSolidSphere(%lf, %d, %d)", &radius, &slices, &stacks) == 3 &&
        slices > 0) {
        const int strip = 2 * (slices + 1);
        out += " (stack " + std::to_string(last / strip) + " of " + std::to_string(stacks) + " from the top, slice " +
               std::to_string((last % strip) / 2 % slices) + " of " + std::to_string(slices) + ")";
    }
    return out;
}

// One fragment's share of the pixel, by term, for the last line in words.
struct Shares {
    std::vector<std::pair<std::string, double>> parts;
    void add(const std::string &what, double v) {
        for (auto &p : parts)
            if (p.first == what) {
                p.second += v;
                return;
            }
        parts.push_back({what, v});
    }
};

double rgb_sum(const float *v, double scale = 1) { return (v[0] + v[1] + v[2]) * scale; }

struct Explained {
    std::string text, json, words;
};

Explained explain(int x, int y, const Image &frame) {
    const auto &vertices = ref::explain_vertices();
    const auto &fragments = ref::explain_fragments();
    const unsigned char *px = &frame.rgb[(static_cast<size_t>(y) * frame.width + x) * 3];
    const int value[3] = {px[0], px[1], px[2]};
    std::ostringstream t, j;
    t << program_name() << ": pixel (" << x << "," << y << ") of the last frame, on the reference: (" << value[0]
      << ", " << value[1] << ", " << value[2] << ")\n";
    j << "{\n  \"pixel\": [" << x << ", " << y << "],\n  \"value\": " << json_vec(value, 3) << ",\n";
    const ref::ClearRecord &clear = ref::explain_clear();
    if (clear.cleared)
        j << "  \"clear_colour\": " << json_vec(clear.colour.data(), 4) << ",\n";
    j << "  \"fragments\": [";
    Shares shares;
    std::string how, written_how;
    int written_count = 0;
    for (size_t fi = 0; fi < fragments.size(); fi++) {
        const ref::FragmentRecord &f = fragments[fi];
        Shares frag;  // this fragment's terms; the pixel's are the last written fragment's
        t << "\nfragment " << fi + 1 << " of " << fragments.size() << ": " << f.call << ", a " << f.primitive
          << place_in_call(f, vertices);
        j << (fi ? "," : "") << "\n    {\n      \"call\": " << json_quoted(f.call)
          << ",\n      \"primitive\": " << json_quoted(f.primitive) << ",\n      \"vertices\": [";
        if (f.count == 0) t << " (its colour is the raster colour)";
        t << "\n";
        for (int i = 0; i < f.count; i++)
            t << "  window v" << i << ": " << vec(f.window[i], 3) << (i + 1 < f.count ? "" : "\n");
        glm::dvec3 interpolated(0), phong_V(0), phong_n(0);
        // The material interpolated too: under GL_COLOR_MATERIAL with a
        // colour per vertex each vertex has its own (reference/raster.cpp).
        glm::dvec3 phong_emission(0), phong_ambient(0), phong_diffuse(0), phong_specular(0);
        double phong_w = 0;
        const ref::VertexRecord *first_lit = nullptr;
        for (int i = 0; i < f.count; i++) {
            const int id = f.vertices[i];
            const double w = f.flat ? (i == f.provoking ? 1.0 : 0.0) : f.weights[i];
            j << (i ? "," : "") << "\n        {";
            if (id < 0 || id >= static_cast<int>(vertices.size())) {
                t << "  vertex v" << i << ": not recorded\n";
                j << "\"recorded\": false}";
                continue;
            }
            const ref::VertexRecord &v = vertices[id];
            const ref::FaceTerms &face = v.face[f.face];
            interpolated += w * glm::dvec3(face.colour[0], face.colour[1], face.colour[2]);
            j << "\"ordinal\": " << v.ordinal << ", \"index\": " << v.array_index << ", \"call\": " << json_quoted(v.call);
            if (v.clipped) {
                t << "  vertex v" << i << ": made by the clipper, between vertices " << v.from << " and " << v.to
                  << " of the frame's records at t = " << num(v.t) << "; colour " << vec(face.colour.data(), 4)
                  << "\n";
                j << ", \"clipped\": true, \"colour\": " << json_vec(face.colour.data(), 4) << "}";
                continue;
            }
            t << "  vertex v" << i << " (vertex " << v.ordinal << " of " << v.call << "): object "
              << vec(v.object.data(), 4) << ", eye " << vec(v.eye.data(), 4) << "\n";
            j << ", \"object\": " << json_vec(v.object.data(), 4) << ", \"eye\": " << json_vec(v.eye.data(), 4);
            if (!v.lit) {
                t << "    unlit (GL_LIGHTING off): the current colour, clamped: " << vec(face.colour.data(), 4) << "\n";
                j << ", \"lit\": false, \"colour\": " << json_vec(face.colour.data(), 4) << ", \"terms\": null}";
                frag.add("the current colour (unlit)", w * rgb_sum(face.colour.data()));
                continue;
            }
            if (!first_lit) first_lit = &v;
            const glm::dvec3 V = lighting_position(v), n = d3(v.normal_used);
            phong_V += w * V;
            phong_n += w * n;
            phong_emission += w * d3(face.emission);
            phong_ambient += w * d3(face.material_ambient);
            phong_diffuse += w * d3(face.material_diffuse);
            phong_specular += w * d3(face.material_specular);
            phong_w += w;
            const Exact exact = exact_face(face, V, n);
            t << "    normal as given " << vec(v.normal_given, 3) << ", as used " << vec(v.normal_used, 3)
              << (v.eye_space ? " (eye coordinates)" : " (object coordinates: Mesa lights there)")
              << (f.face ? "; the back face: -n and GL_BACK's material\n" : "\n");
            t << "    emission        e_cm       (I_surfemission) = " << vec(face.emission, 3) << "\n";
            t << "    global ambient  a_cm·a_cs  (k_a·I_a)        = " << vec(face.global_ambient, 3) << "\n";
            j << ", \"normal_given\": " << json_vec(v.normal_given, 3) << ", \"normal_used\": "
              << json_vec(v.normal_used, 3) << ",\n         \"terms\": {\"emission\": " << json_vec(face.emission, 3)
              << ", \"global_ambient\": " << json_vec(face.global_ambient, 3) << ", \"lights\": [";
            frag.add("emission", w * rgb_sum(face.emission));
            frag.add("global ambient", w * rgb_sum(face.global_ambient));
            for (size_t li = 0; li < face.lights.size(); li++) {
                const ref::LightTerms &l = face.lights[li];
                const ExactLight &x = exact.lights[li];
                const std::string name = "GL_LIGHT" + std::to_string(l.light);
                const double factor = static_cast<double>(l.attenuation) * l.spot;
                t << "    " << name << ": " << (l.positional ? "positional" : "directional");
                if (l.positional)
                    t << ", d = " << num(l.distance) << ", f_radatten = 1/(" << num(l.k[0]) << " + " << num(l.k[1])
                      << "·d + " << num(l.k[2]) << "·d²) = " << num(l.attenuation) << " (exact " << num(x.attenuation)
                      << ")";
                t << "\n";
                if (l.is_spot)
                    t << "      spot: cos of the angle " << num(l.cos_angle) << " against cos of the cutoff "
                      << num(l.cos_cutoff) << " (" << num(l.cutoff_degrees) << "°), exponent " << num(l.spot_exponent)
                      << ": f_angatten = " << num(l.spot) << " (exact " << num(x.spot) << ")\n";
                t << "      L " << vec(l.vp, 3) << ", N·L = " << num(l.n_dot_l) << " (exact " << num(x.n_dot_l) << "), ";
                if (face.shininess == 0)  // Mesa leaves ĥ out: (N·H)^0 is 1 wherever N·L > 0
                    t << "n_s = 0: H is not needed (exact H " << vec(glm::normalize(x.half)) << ")\n";
                else
                    t << "H " << vec(l.h, 3) << ", N·H = " << num(l.n_dot_h) << " (exact " << num(x.n_dot_h)
                      << "), n_s = " << num(face.shininess) << "\n";
                t << "      ambient   a_cm·a_cli            (k_a·I_la)          = " << vec(l.ambient, 3) << "\n";
                t << "      diffuse   max(N·L,0)·d_cm·d_cli (k_d·I_l·(N·L))     = " << vec(l.diffuse, 3)
                  << "  exact " << vec(x.diffuse) << "\n";
                t << "      specular  (N·H)^s_rm·s_cm·s_cli (k_s·I_l·(N·H)^n_s) = " << vec(l.specular, 3)
                  << "  exact " << vec(x.specular) << "\n";
                j << (li ? ", " : "") << "{\"light\": " << json_quoted(name) << ", \"ambient\": "
                  << json_vec(l.ambient, 3) << ", \"diffuse\": " << json_vec(l.diffuse, 3) << ", \"specular\": "
                  << json_vec(l.specular, 3) << ", \"attenuation\": " << num(l.attenuation) << ", \"spot\": "
                  << num(l.spot) << ", \"n_dot_l\": " << num(l.n_dot_l) << ", \"n_dot_h\": " << num(l.n_dot_h)
                  << ", \"L\": " << json_vec(l.vp, 3) << ", \"H\": " << json_vec(l.h, 3)
                  << ", \"exact\": {\"attenuation\": " << num(x.attenuation) << ", \"spot\": " << num(x.spot)
                  << ", \"n_dot_l\": " << num(x.n_dot_l) << ", \"n_dot_h\": " << num(x.n_dot_h) << "}}";
                frag.add("ambient of " + name, w * rgb_sum(l.ambient, factor));
                frag.add("diffuse of " + name, w * rgb_sum(l.diffuse, factor));
                frag.add("specular of " + name, w * rgb_sum(l.specular, factor));
            }
            t << "    sum " << vec(face.sum, 3) << ", clamped: colour " << vec(face.colour.data(), 4) << "  exact "
              << vec(exact.colour) << "\n";
            j << "]},\n         \"sum\": " << json_vec(face.sum, 3) << ", \"colour\": "
              << json_vec(face.colour.data(), 4) << ", \"exact_colour\": " << json_vec(exact.colour) << "}";
        }
        j << "\n      ],\n";
        // How the pixel takes its colour.
        if (f.count > 0 && f.flat) {
            t << "  GL_FLAT: every fragment takes v" << f.provoking << "'s colour (the provoking vertex)\n";
            j << "      \"weights\": null, \"provoking_vertex\": " << f.provoking << ",\n";
            how = "flat: the colour of its provoking vertex";
        } else if (f.count > 0) {
            t << "  Gouraud: perspective-correct weights at the pixel centre " << vec(f.weights, f.count)
              << " give " << vec(&interpolated[0], 3) << "\n";
            j << "      \"weights\": " << json_weights(f.weights, f.count) << ", \"provoking_vertex\": null,\n";
            how = "Gouraud-interpolated from " + std::to_string(f.count) + " vertices";
            if (ref::current().config.phong && first_lit && f.primitive == "triangle") {
                t << "  --shading phong: the fragment is lit at the interpolated position and normal instead\n";
                how = "Phong-shaded: the equation at the interpolated position and normal";
            }
        } else {
            j << "      \"weights\": null, \"provoking_vertex\": null,\n";
            how = "the raster colour of a bitmap or pixel rectangle";
        }
        j << "      \"interpolated\": " << json_vec(&interpolated[0], 3) << ",\n";
        if (first_lit && f.count > 1 && glm::length(phong_n) > 0) {
            const glm::dvec3 n = glm::normalize(phong_n);
            ref::FaceTerms at = first_lit->face[f.face];
            if (phong_w > 0) phong_emission /= phong_w, phong_ambient /= phong_w, phong_diffuse /= phong_w,
                             phong_specular /= phong_w;
            for (int k = 0; k < 3; k++) {
                at.emission[k] = static_cast<float>(phong_emission[k]);
                at.material_ambient[k] = static_cast<float>(phong_ambient[k]);
                at.material_diffuse[k] = static_cast<float>(phong_diffuse[k]);
                at.material_specular[k] = static_cast<float>(phong_specular[k]);
            }
            const Exact phong = exact_face(at, phong_V, n);
            t << "  per-pixel (Phong) shading here, exact, from the interpolated position and normal: "
              << vec(phong.colour) << " = " << vec(&(glm::round(phong.colour * 255.0))[0], 3) << "/255\n";
            j << "      \"phong\": " << json_vec(phong.colour) << ",\n";
            // The slide's vectors at the pixel itself (the diagrams of
            // lightlab-figures are drawn from them): the interpolated
            // position and normal, and for each light L, V, H and
            // R = N(2N·L) − L, exact.
            const ref::FaceTerms &face = first_lit->face[f.face];
            j << "      \"at_pixel\": {\"space\": \"" << (first_lit->eye_space ? "eye" : "object")
              << "\", \"position\": " << json_vec(phong_V) << ", \"normal\": " << json_vec(n) << ", \"lights\": [";
            for (size_t li = 0; li < phong.lights.size() && li < face.lights.size(); li++) {
                const ExactLight &x = phong.lights[li];
                const ref::LightTerms &lt = face.lights[li];
                const glm::dvec3 r = 2.0 * glm::dot(n, x.to_light) * n - x.to_light;
                j << (li ? ", " : "") << "{\"light\": \"GL_LIGHT" << lt.light << "\", \"positional\": "
                  << (lt.positional ? "true" : "false") << ", \"light_position\": " << json_vec(lt.position, 3)
                  << ", \"L\": " << json_vec(x.to_light) << ", \"V\": " << json_vec(x.to_eye)
                  << ", \"H\": " << json_vec(x.half) << ", \"R\": " << json_vec(r) << ", \"spot\": ";
                if (lt.is_spot)
                    j << "{\"direction\": " << json_vec(glm::normalize(d3(lt.spot_direction)))
                      << ", \"cutoff\": " << num(lt.cutoff_degrees) << ", \"exponent\": " << num(lt.spot_exponent)
                      << ", \"f_angatten\": " << num(x.spot) << "}";
                else
                    j << "null";
                j << "}";
            }
            j << "]},\n";
        }
        t << "  fragment colour " << vec(f.colour.data(), 4) << " (×255: " << num(f.colour[0] * 255.0f) << ", "
          << num(f.colour[1] * 255.0f) << ", " << num(f.colour[2] * 255.0f) << "), depth 0x" << std::hex
          << f.depth << std::dec << "\n";
        j << "      \"colour\": " << json_vec(f.colour.data(), 4) << ",\n";
        j << "      \"depth_test\": {\"enabled\": " << (f.depth_enabled ? "true" : "false") << ", \"func\": \""
          << func_name(f.depth_func) << "\", \"depth\": " << f.depth << ", \"stored\": " << f.depth_stored
          << ", \"passed\": " << (f.depth_passed ? "true" : "false") << "},\n";
        if (f.depth_enabled)
            t << "  depth test " << func_name(f.depth_func) << ": 0x" << std::hex << f.depth << " against 0x"
              << f.depth_stored << std::dec << ": " << (f.depth_passed ? "passes" : "fails") << "\n";
        j << "      \"blend\": {\"enabled\": " << (f.blend ? "true" : "false") << ", \"src\": "
          << json_quoted(gl_enum_name(f.blend_src)) << ", \"dst\": " << json_quoted(gl_enum_name(f.blend_dst))
          << ", \"source\": " << json_vec(f.source, 4) << ", \"destination\": " << json_vec(f.destination, 4)
          << ", \"source_factor\": " << json_vec(f.source_factor, 4) << ", \"destination_factor\": "
          << json_vec(f.destination_factor, 4) << "},\n";
        if (!f.discarded.empty()) {
            t << "  discarded by " << f.discarded << "\n";
            j << "      \"discarded\": " << json_quoted(f.discarded) << ",\n      \"written\": null\n    }";
            continue;
        }
        if (f.blend)
            t << "  blending " << gl_enum_name(f.blend_src) << ", " << gl_enum_name(f.blend_dst) << ": source "
              << vec(f.source, 4) << "·" << vec(f.source_factor, 4) << "/255 + destination " << vec(f.destination, 4)
              << "·" << vec(f.destination_factor, 4) << "/255\n";
        t << "  written " << vec(f.written, 4) << "\n";
        shares = frag;
        written_how = how + (f.blend ? ", blended over the colour already there" : "");
        written_count++;
        j << "      \"discarded\": null,\n      \"written\": " << json_vec(f.written, 4) << "\n    }";
    }
    j << "\n  ],\n";
    std::string words = "(" + std::to_string(value[0]) + "," + std::to_string(value[1]) + "," +
                        std::to_string(value[2]) + "): ";
    if (written_count == 0) {
        words += fragments.empty() ? "no fragment reached this pixel"
                                   : "no fragment that reached this pixel was written";
        if (clear.cleared)
            words += ": it keeps the clear colour, glClearColor" + vec(clear.colour.data(), 4);
        else
            words += " and the program did not clear it";
    } else {
        double total = 0;
        for (auto &p : shares.parts) total += std::max(p.second, 0.0);
        std::vector<std::pair<std::string, double>> parts = shares.parts;
        std::stable_sort(parts.begin(), parts.end(), [](auto &a, auto &b) { return a.second > b.second; });
        std::string list;
        for (auto &p : parts) {
            const long pct = total > 0 ? std::lround(100.0 * p.second / total) : 0;
            if (pct <= 0) continue;
            list += (list.empty() ? "" : ", ") + std::to_string(pct) + "% " + p.first;
        }
        words += (list.empty() ? std::string("black: every term is 0") : list) + "; " + written_how;
        if (fragments.size() > 1)
            words += " (the last written of " + std::to_string(fragments.size()) + " fragments)";
    }
    t << "\n" << words << "\n";
    j << "  \"words\": " << json_quoted(words) << "\n}\n";
    return {t.str(), j.str(), words};
}

}  // namespace

int explain_begin_count() { return ++g_begins; }

void explain_draw(const std::string &function, const std::vector<double> &args) {
    if (!observing_calls()) return;
    std::string s = function + "(";
    for (size_t i = 0; i < args.size(); i++) s += (i ? ", " : "") + num(args[i]);
    observe_draw(s + ")");
}

void explain_frame_start() {
    g_begins = 0;
    observe_new_frame();
}

void explain_report_reference(const Options &o, const Image &frame) {
    const Explained e = explain(o.explain_x, o.explain_y, frame);
    std::fputs(e.text.c_str(), stdout);
    std::fflush(stdout);
    if (!o.explain_json.empty()) write_text_file(o.explain_json, e.json, "--explain-json " + o.explain_json);
}

void explain_report_mesa(const Options &o, const char *backend, const Image &frame) {
    // The reference renders the same frame in a second process and explains it.
    char dir[] = "/tmp/lightlab-explain-XXXXXX";
    if (!mkdtemp(dir)) throw Error(kRuntimeFailure, "--explain: cannot make a temporary directory");
    const std::string ref_png = std::string(dir) + "/reference.png", ref_json = std::string(dir) + "/explain.json";
    std::vector<std::string> args = rerun_arguments(o, "reference", ref_png, frame.width, frame.height);
    for (const std::string &a : {std::string("--explain"), std::to_string(o.explain_x) + "," + std::to_string(o.explain_y),
                                 std::string("--explain-json"), ref_json, std::string("--quiet")})
        args.push_back(a);
    const int status = run_and_wait("/proc/self/exe", args);
    auto cleanup = [&] {
        std::remove(ref_png.c_str());
        std::remove(ref_json.c_str());
        rmdir(dir);
    };
    if (status != 0) {
        cleanup();
        throw Error(kRuntimeFailure, "--explain: the reference's run failed (its message is above)");
    }
    const size_t at = (static_cast<size_t>(o.explain_y) * frame.width + o.explain_x) * 3;
    int mesa[3], reference[3];
    const Image r = read_image(ref_png);
    for (int k = 0; k < 3; k++) {
        mesa[k] = frame.rgb[at + k];
        reference[k] = r.rgb[at + k];
    }
    const bool equal = mesa[0] == reference[0] && mesa[1] == reference[1] && mesa[2] == reference[2];
    std::printf("%s: on %s the pixel is (%d, %d, %d): %s the reference's\n", program_name().c_str(), backend, mesa[0],
                mesa[1], mesa[2], equal ? "equal to" : "NOT equal to");
    std::fflush(stdout);
    if (!o.explain_json.empty()) {
        std::ifstream in(ref_json, std::ios::binary);
        std::stringstream ss;
        ss << in.rdbuf();
        std::string json = ss.str();
        const size_t end = json.rfind('}');
        if (end == std::string::npos) {
            cleanup();
            throw Error(kRuntimeFailure, "--explain-json: the reference's explanation is not there");
        }
        std::string mesa_part = ",\n  \"mesa\": {\"backend\": " + json_quoted(backend) +
                                ", \"value\": " + json_vec(mesa, 3) + ", \"equal\": " + (equal ? "true" : "false") +
                                "}\n";
        const size_t last = json.find_last_not_of(" \n", end - 1);
        json = json.substr(0, last + 1) + mesa_part + "}\n";
        write_text_file(o.explain_json, json, "--explain-json " + o.explain_json);
    }
    cleanup();
}

}  // namespace ll
