// --explain's two printers: the explanation (explanation.h) as text, for a
// student, and as JSON (--explain-json; its schema is in the README), for
// the tests and lightlab-figures' diagrams. Each prints the one value.
#include "explanation.h"
#include "base/process.h"

#include "gl_table.h"

#include <cstdio>
#include <sstream>

namespace ll {

std::string explain_number(double v, int digits) {
    if (v == 0) v = 0;  // no "-0"
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}
std::string explain_number(double v) { return explain_number(v, 6); }

namespace {

std::string num(double v) { return explain_number(v); }
template <class T> std::string vec(const T *v, int n) { return explain_list(v, n, "()"); }
template <class T> std::string json_vec(const T *v, int n) { return explain_list(v, n, "[]"); }
std::string vec(const glm::dvec3 &v) { return explain_list(&v[0], 3, "()"); }
std::string json_vec(const glm::dvec3 &v) { return explain_list(&v[0], 3, "[]"); }
const char *json_bool(bool b) { return b ? "true" : "false"; }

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

// ---- text

void text_light(std::ostream &t, const ref::LightTerms &l, const ExactLight &x, float shininess) {
    const std::string name = "GL_LIGHT" + std::to_string(l.light);
    t << "    " << name << ": " << (l.positional ? "positional" : "directional");
    if (l.positional)
        t << ", d = " << num(l.distance) << ", f_radatten = 1/(" << num(l.k[0]) << " + " << num(l.k[1]) << "·d + "
          << num(l.k[2]) << "·d²) = " << num(l.attenuation) << " (exact " << num(x.attenuation) << ")";
    t << "\n";
    if (l.is_spot)
        t << "      spot: cos of the angle " << num(l.cos_angle) << " against cos of the cutoff " << num(l.cos_cutoff)
          << " (" << num(l.cutoff_degrees) << "°), exponent " << num(l.spot_exponent)
          << ": f_angatten = " << num(l.spot) << " (exact " << num(x.spot) << ")\n";
    t << "      L " << vec(l.vp, 3) << ", N·L = " << num(l.n_dot_l) << " (exact " << num(x.n_dot_l) << "), ";
    if (shininess == 0)  // Mesa leaves ĥ out: (N·H)^0 is 1 wherever N·L > 0
        t << "n_s = 0: H is not needed (exact H " << vec(glm::normalize(x.half)) << ")\n";
    else
        t << "H " << vec(l.h, 3) << ", N·H = " << num(l.n_dot_h) << " (exact " << num(x.n_dot_h)
          << "), n_s = " << num(shininess) << "\n";
    t << "      ambient   a_cm·a_cli            (k_a·I_la)          = " << vec(l.ambient, 3) << "\n";
    t << "      diffuse   max(N·L,0)·d_cm·d_cli (k_d·I_l·(N·L))     = " << vec(l.diffuse, 3) << "  exact "
      << vec(x.diffuse) << "\n";
    t << "      specular  (N·H)^s_rm·s_cm·s_cli (k_s·I_l·(N·H)^n_s) = " << vec(l.specular, 3) << "  exact "
      << vec(x.specular) << "\n";
}

void text_vertex(std::ostream &t, const ExplainedFragment &f, int i) {
    const ExplainedVertex &ev = f.vertices[i];
    if (!ev.recorded) {
        t << "  vertex v" << i << ": not recorded\n";
        return;
    }
    const ref::VertexRecord &v = ev.record;
    const ref::FaceTerms &face = v.face[f.record.face];
    if (v.clipped) {
        t << "  vertex v" << i << ": made by the clipper, between vertices " << v.from << " and " << v.to
          << " of the frame's records at t = " << num(v.t) << "; colour " << vec(face.colour.data(), 4) << "\n";
        return;
    }
    t << "  vertex v" << i << " (vertex " << v.ordinal << " of " << v.call << "): object " << vec(v.object.data(), 4)
      << ", eye " << vec(v.eye.data(), 4) << "\n";
    if (!v.lit) {
        t << "    unlit (GL_LIGHTING off): the current colour, clamped: " << vec(face.colour.data(), 4) << "\n";
        return;
    }
    t << "    normal as given " << vec(v.normal_given, 3) << ", as used " << vec(v.normal_used, 3)
      << (v.eye_space ? " (eye coordinates)" : " (object coordinates: Mesa lights there)")
      << (f.record.face ? "; the back face: -n and GL_BACK's material\n" : "\n");
    t << "    emission        e_cm       (I_surfemission) = " << vec(face.emission, 3) << "\n";
    t << "    global ambient  a_cm·a_cs  (k_a·I_a)        = " << vec(face.global_ambient, 3) << "\n";
    for (size_t li = 0; li < face.lights.size(); li++) text_light(t, face.lights[li], ev.exact.lights[li], face.shininess);
    t << "    sum " << vec(face.sum, 3) << ", clamped: colour " << vec(face.colour.data(), 4) << "  exact "
      << vec(ev.exact.colour) << "\n";
}

void text_fragment(std::ostream &t, const ExplainedFragment &e, size_t index, size_t count) {
    const ref::FragmentRecord &f = e.record;
    t << "\nfragment " << index + 1 << " of " << count << ": " << f.call << ", a " << f.primitive << e.place;
    if (f.count == 0) t << " (its colour is the raster colour)";
    t << "\n";
    for (int i = 0; i < f.count; i++)
        t << "  window v" << i << ": " << vec(f.window[i], 3) << (i + 1 < f.count ? "" : "\n");
    for (int i = 0; i < f.count; i++) text_vertex(t, e, i);
    if (f.count > 0 && f.flat) {
        t << "  GL_FLAT: every fragment takes v" << f.provoking << "'s colour (the provoking vertex)\n";
    } else if (f.count > 0) {
        t << "  Gouraud: perspective-correct weights at the pixel centre " << vec(f.weights, f.count) << " give "
          << vec(&e.interpolated[0], 3) << "\n";
        if (e.phong_shaded)
            t << "  --shading phong: the fragment is lit at the interpolated position and normal instead\n";
    }
    if (e.phong)
        t << "  per-pixel (Phong) shading here, exact, from the interpolated position and normal: "
          << vec(e.phong->exact.colour) << " = " << vec(&(glm::round(e.phong->exact.colour * 255.0))[0], 3)
          << "/255\n";
    t << "  fragment colour " << vec(f.colour.data(), 4) << " (×255: " << num(f.colour[0] * 255.0f) << ", "
      << num(f.colour[1] * 255.0f) << ", " << num(f.colour[2] * 255.0f) << "), depth 0x" << std::hex << f.depth
      << std::dec << "\n";
    if (f.depth_enabled)
        t << "  depth test " << func_name(f.depth_func) << ": 0x" << std::hex << f.depth << " against 0x"
          << f.depth_stored << std::dec << ": " << (f.depth_passed ? "passes" : "fails") << "\n";
    if (!f.discarded.empty()) {
        t << "  discarded by " << f.discarded << "\n";
        return;
    }
    if (f.blend)
        t << "  blending " << gl_enum_name(f.blend_src) << ", " << gl_enum_name(f.blend_dst) << ": source "
          << vec(f.source, 4) << "·" << vec(f.source_factor, 4) << "/255 + destination " << vec(f.destination, 4)
          << "·" << vec(f.destination_factor, 4) << "/255\n";
    t << "  written " << vec(f.written, 4) << "\n";
}

// ---- JSON

void json_light(std::ostream &j, const ref::LightTerms &l, const ExactLight &x) {
    j << "{\"light\": " << json_quoted("GL_LIGHT" + std::to_string(l.light)) << ", \"ambient\": "
      << json_vec(l.ambient, 3) << ", \"diffuse\": " << json_vec(l.diffuse, 3) << ", \"specular\": "
      << json_vec(l.specular, 3) << ", \"attenuation\": " << num(l.attenuation) << ", \"spot\": " << num(l.spot)
      << ", \"n_dot_l\": " << num(l.n_dot_l) << ", \"n_dot_h\": " << num(l.n_dot_h) << ", \"L\": "
      << json_vec(l.vp, 3) << ", \"H\": " << json_vec(l.h, 3) << ", \"exact\": {\"attenuation\": "
      << num(x.attenuation) << ", \"spot\": " << num(x.spot) << ", \"n_dot_l\": " << num(x.n_dot_l)
      << ", \"n_dot_h\": " << num(x.n_dot_h) << "}}";
}

void json_vertex(std::ostream &j, const ExplainedFragment &f, int i) {
    const ExplainedVertex &ev = f.vertices[i];
    j << (i ? "," : "") << "\n        {";
    if (!ev.recorded) {
        j << "\"recorded\": false}";
        return;
    }
    const ref::VertexRecord &v = ev.record;
    const ref::FaceTerms &face = v.face[f.record.face];
    j << "\"ordinal\": " << v.ordinal << ", \"index\": " << v.array_index << ", \"call\": " << json_quoted(v.call);
    if (v.clipped) {
        j << ", \"clipped\": true, \"colour\": " << json_vec(face.colour.data(), 4) << "}";
        return;
    }
    j << ", \"object\": " << json_vec(v.object.data(), 4) << ", \"eye\": " << json_vec(v.eye.data(), 4);
    if (!v.lit) {
        j << ", \"lit\": false, \"colour\": " << json_vec(face.colour.data(), 4) << ", \"terms\": null}";
        return;
    }
    j << ", \"normal_given\": " << json_vec(v.normal_given, 3) << ", \"normal_used\": " << json_vec(v.normal_used, 3)
      << ",\n         \"terms\": {\"emission\": " << json_vec(face.emission, 3)
      << ", \"global_ambient\": " << json_vec(face.global_ambient, 3) << ", \"lights\": [";
    for (size_t li = 0; li < face.lights.size(); li++) {
        j << (li ? ", " : "");
        json_light(j, face.lights[li], ev.exact.lights[li]);
    }
    j << "]},\n         \"sum\": " << json_vec(face.sum, 3) << ", \"colour\": " << json_vec(face.colour.data(), 4)
      << ", \"exact_colour\": " << json_vec(ev.exact.colour) << "}";
}

// The slide's vectors at the pixel itself: the interpolated position and
// normal, and for each light L, V, H and R = N(2N·L) − L, exact.
void json_at_pixel(std::ostream &j, const ExplainedPhong &p) {
    const glm::dvec3 &n = p.normal;
    j << "      \"at_pixel\": {\"space\": \"" << (p.eye_space ? "eye" : "object")
      << "\", \"position\": " << json_vec(p.position) << ", \"normal\": " << json_vec(n) << ", \"lights\": [";
    for (size_t li = 0; li < p.exact.lights.size() && li < p.lights.size(); li++) {
        const ExactLight &x = p.exact.lights[li];
        const ref::LightTerms &lt = p.lights[li];
        const glm::dvec3 r = 2.0 * glm::dot(n, x.to_light) * n - x.to_light;
        j << (li ? ", " : "") << "{\"light\": \"GL_LIGHT" << lt.light << "\", \"positional\": "
          << json_bool(lt.positional) << ", \"light_position\": " << json_vec(lt.position, 3)
          << ", \"L\": " << json_vec(x.to_light) << ", \"V\": " << json_vec(x.to_eye) << ", \"H\": "
          << json_vec(x.half) << ", \"R\": " << json_vec(r) << ", \"spot\": ";
        if (lt.is_spot)
            j << "{\"direction\": " << json_vec(glm::normalize(glm::dvec3(lt.spot_direction[0], lt.spot_direction[1],
                                                                          lt.spot_direction[2])))
              << ", \"cutoff\": " << num(lt.cutoff_degrees) << ", \"exponent\": " << num(lt.spot_exponent)
              << ", \"f_angatten\": " << num(x.spot) << "}";
        else
            j << "null";
        j << "}";
    }
    j << "]},\n";
}

void json_fragment(std::ostream &j, const ExplainedFragment &e, size_t index) {
    const ref::FragmentRecord &f = e.record;
    j << (index ? "," : "") << "\n    {\n      \"call\": " << json_quoted(f.call)
      << ",\n      \"primitive\": " << json_quoted(f.primitive) << ",\n      \"vertices\": [";
    for (int i = 0; i < f.count; i++) json_vertex(j, e, i);
    j << "\n      ],\n";
    if (f.count > 0 && f.flat)
        j << "      \"weights\": null, \"provoking_vertex\": " << f.provoking << ",\n";
    else if (f.count > 0)
        j << "      \"weights\": " << explain_list(f.weights, f.count, "[]", 12) << ", \"provoking_vertex\": null,\n";
    else
        j << "      \"weights\": null, \"provoking_vertex\": null,\n";
    j << "      \"interpolated\": " << json_vec(&e.interpolated[0], 3) << ",\n";
    if (e.phong) {
        j << "      \"phong\": " << json_vec(e.phong->exact.colour) << ",\n";
        json_at_pixel(j, *e.phong);
    }
    j << "      \"colour\": " << json_vec(f.colour.data(), 4) << ",\n";
    j << "      \"depth_test\": {\"enabled\": " << json_bool(f.depth_enabled) << ", \"func\": \""
      << func_name(f.depth_func) << "\", \"depth\": " << f.depth << ", \"stored\": " << f.depth_stored
      << ", \"passed\": " << json_bool(f.depth_passed) << "},\n";
    j << "      \"blend\": {\"enabled\": " << json_bool(f.blend) << ", \"src\": "
      << json_quoted(gl_enum_name(f.blend_src)) << ", \"dst\": " << json_quoted(gl_enum_name(f.blend_dst))
      << ", \"source\": " << json_vec(f.source, 4) << ", \"destination\": " << json_vec(f.destination, 4)
      << ", \"source_factor\": " << json_vec(f.source_factor, 4) << ", \"destination_factor\": "
      << json_vec(f.destination_factor, 4) << "},\n";
    if (!f.discarded.empty())
        j << "      \"discarded\": " << json_quoted(f.discarded) << ",\n      \"written\": null\n    }";
    else
        j << "      \"discarded\": null,\n      \"written\": " << json_vec(f.written, 4) << "\n    }";
}

}  // namespace

std::string explanation_text(const Explanation &e) {
    std::ostringstream t;
    t << e.program << ": pixel (" << e.x << "," << e.y << ") of the last frame, on the reference: (" << e.value[0]
      << ", " << e.value[1] << ", " << e.value[2] << ")\n";
    for (size_t fi = 0; fi < e.fragments.size(); fi++) text_fragment(t, e.fragments[fi], fi, e.fragments.size());
    t << "\n" << e.words << "\n";
    if (e.mesa)
        t << e.program << ": on " << e.mesa->backend << " the pixel is (" << e.mesa->value[0] << ", "
          << e.mesa->value[1] << ", " << e.mesa->value[2] << "): " << (e.mesa->equal ? "equal to" : "NOT equal to")
          << " the reference's\n";
    return t.str();
}

std::string explanation_json(const Explanation &e) {
    std::ostringstream j;
    j << "{\n  \"pixel\": [" << e.x << ", " << e.y << "],\n  \"value\": " << json_vec(e.value, 3) << ",\n";
    if (e.clear.cleared) j << "  \"clear_colour\": " << json_vec(e.clear.colour.data(), 4) << ",\n";
    j << "  \"fragments\": [";
    for (size_t fi = 0; fi < e.fragments.size(); fi++) json_fragment(j, e.fragments[fi], fi);
    j << "\n  ],\n";
    j << "  \"words\": " << json_quoted(e.words);
    if (e.mesa)
        j << ",\n  \"mesa\": {\"backend\": " << json_quoted(e.mesa->backend) << ", \"value\": "
          << json_vec(e.mesa->value, 3) << ", \"equal\": " << json_bool(e.mesa->equal) << "}";
    j << "\n}\n";
    return j.str();
}

}  // namespace ll
