// --explain's value (explanation.h), built from the reference's records of
// the last frame: each fragment that reached the pixel, its primitive's
// vertices with their colour term by term, the weights that interpolate
// them, the per-fragment operations, and the exact side of each number.
#include "explanation.h"
#include "base/errors.h"

#include "reference/context.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ll {

void Shares::add(const std::string &what, double v) {
    for (auto &p : parts)
        if (p.first == what) {
            p.second += v;
            return;
        }
    parts.push_back({what, v});
}

namespace {

glm::dvec3 d3(const float *v) { return glm::dvec3(v[0], v[1], v[2]); }

// §2.14.1 in double, from the inputs the reference kept: V and n in
// lighting space (n as used: normalised or not, as GL would).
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

double rgb_sum(const float *v, double scale = 1) { return (v[0] + v[1] + v[2]) * scale; }

// A lit vertex's terms, weighted, in the fragment's shares.
void add_shares(Shares &s, const ref::FaceTerms &face, double w) {
    s.add("emission", w * rgb_sum(face.emission));
    s.add("global ambient", w * rgb_sum(face.global_ambient));
    for (const ref::LightTerms &l : face.lights) {
        const std::string name = "GL_LIGHT" + std::to_string(l.light);
        const double factor = static_cast<double>(l.attenuation) * l.spot;
        s.add("ambient of " + name, w * rgb_sum(l.ambient, factor));
        s.add("diffuse of " + name, w * rgb_sum(l.diffuse, factor));
        s.add("specular of " + name, w * rgb_sum(l.specular, factor));
    }
}

// The per-pixel (Phong) view: the material and the position and normal
// interpolated with the vertices' weights, the equation exact there.
struct PhongSums {
    glm::dvec3 V{0}, n{0}, emission{0}, ambient{0}, diffuse{0}, specular{0};
    double w = 0;
};
ExplainedPhong phong_at_pixel(const ref::VertexRecord &first_lit, int face, PhongSums s) {
    ExplainedPhong p;
    p.normal = glm::normalize(s.n);
    ref::FaceTerms at = first_lit.face[face];
    if (s.w > 0) s.emission /= s.w, s.ambient /= s.w, s.diffuse /= s.w, s.specular /= s.w;
    for (int k = 0; k < 3; k++) {
        at.emission[k] = static_cast<float>(s.emission[k]);
        at.material_ambient[k] = static_cast<float>(s.ambient[k]);
        at.material_diffuse[k] = static_cast<float>(s.diffuse[k]);
        at.material_specular[k] = static_cast<float>(s.specular[k]);
    }
    p.exact = exact_face(at, s.V, p.normal);
    p.position = s.V;
    p.eye_space = first_lit.eye_space;
    p.lights = first_lit.face[face].lights;
    return p;
}

ExplainedFragment explain_fragment(const ref::FragmentRecord &f, const std::vector<ref::VertexRecord> &vertices) {
    ExplainedFragment e;
    e.record = f;
    e.place = place_in_call(f, vertices);
    PhongSums sums;
    const ref::VertexRecord *first_lit = nullptr;
    for (int i = 0; i < f.count; i++) {
        ExplainedVertex ev;
        const int id = f.vertices[i];
        ev.weight = f.flat ? (i == f.provoking ? 1.0 : 0.0) : f.weights[i];
        if (id >= 0 && id < static_cast<int>(vertices.size())) {
            const ref::VertexRecord &v = vertices[id];
            const ref::FaceTerms &face = v.face[f.face];
            const double w = ev.weight;
            ev.recorded = true;
            ev.record = v;
            e.interpolated += w * glm::dvec3(face.colour[0], face.colour[1], face.colour[2]);
            if (!v.clipped && !v.lit) e.shares.add("the current colour (unlit)", w * rgb_sum(face.colour.data()));
            if (!v.clipped && v.lit) {
                if (!first_lit) first_lit = &v;
                const glm::dvec3 V = lighting_position(v), n = d3(v.normal_used);
                sums.V += w * V;
                sums.n += w * n;
                sums.emission += w * d3(face.emission);
                sums.ambient += w * d3(face.material_ambient);
                sums.diffuse += w * d3(face.material_diffuse);
                sums.specular += w * d3(face.material_specular);
                sums.w += w;
                ev.exact = exact_face(face, V, n);
                add_shares(e.shares, face, w);
            }
        }
        e.vertices.push_back(ev);
    }
    if (f.count > 0 && f.flat) {
        e.how = "flat: the colour of its provoking vertex";
    } else if (f.count > 0) {
        e.how = "Gouraud-interpolated from " + std::to_string(f.count) + " vertices";
        if (ref::current().config.phong && first_lit && f.primitive == "triangle") {
            e.phong_shaded = true;
            e.how = "Phong-shaded: the equation at the interpolated position and normal";
        }
    } else {
        e.how = "the raster colour of a bitmap or pixel rectangle";
    }
    if (first_lit && f.count > 1 && glm::length(sums.n) > 0) e.phong = phong_at_pixel(*first_lit, f.face, sums);
    return e;
}

// The last line: the pixel's colour by term (of the last fragment
// written), or why no fragment gave it one.
std::string in_words(const Explanation &e) {
    std::string words = "(" + std::to_string(e.value[0]) + "," + std::to_string(e.value[1]) + "," +
                        std::to_string(e.value[2]) + "): ";
    const ExplainedFragment *written = nullptr;
    for (const ExplainedFragment &f : e.fragments)
        if (f.record.discarded.empty()) written = &f;
    if (!written) {
        words += e.fragments.empty() ? "no fragment reached this pixel"
                                     : "no fragment that reached this pixel was written";
        if (e.clear.cleared) {
            words += ": it keeps the clear colour, glClearColor" + explain_list(e.clear.colour.data(), 4, "()");
        } else {
            words += " and the program did not clear it";
        }
        return words;
    }
    double total = 0;
    for (auto &p : written->shares.parts) total += std::max(p.second, 0.0);
    std::vector<std::pair<std::string, double>> parts = written->shares.parts;
    std::stable_sort(parts.begin(), parts.end(), [](auto &a, auto &b) { return a.second > b.second; });
    std::string list;
    for (auto &p : parts) {
        const long pct = total > 0 ? std::lround(100.0 * p.second / total) : 0;
        if (pct <= 0) continue;
        list += (list.empty() ? "" : ", ") + std::to_string(pct) + "% " + p.first;
    }
    words += (list.empty() ? std::string("black: every term is 0") : list) + "; " + written->how +
             (written->record.blend ? ", blended over the colour already there" : "");
    if (e.fragments.size() > 1)
        words += " (the last written of " + std::to_string(e.fragments.size()) + " fragments)";
    return words;
}

}  // namespace

Explanation build_explanation(int x, int y, const Image &frame) {
    Explanation e;
    e.program = program_name();
    e.x = x;
    e.y = y;
    const unsigned char *px = &frame.rgb[(static_cast<size_t>(y) * frame.width + x) * 3];
    for (int k = 0; k < 3; k++) e.value[k] = px[k];
    e.clear = ref::explain_clear();
    const auto &vertices = ref::explain_vertices();
    for (const ref::FragmentRecord &f : ref::explain_fragments()) e.fragments.push_back(explain_fragment(f, vertices));
    e.words = in_words(e);
    return e;
}

}  // namespace ll
