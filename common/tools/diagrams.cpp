// The lecture's diagrams (diagrams.h): the table of their kinds, each
// drawn by its own file (diagrams_kinds.h) with drawing.h's pen.
#include "diagrams.h"

#include "base/errors.h"
#include "diagrams_kinds.h"
#include "drawing.h"

#include <cairo.h>

#include <map>

namespace ll {

namespace {

using diagram::AtPixel;

struct Kind {
    bool pixel;
    void (*schematic)(cairo_t *);
    void (*from_pixel)(cairo_t *, const DiagramPixel &, const AtPixel &, const std::string &);
};

const std::map<std::string, Kind> &kinds() {
    static const std::map<std::string, Kind> k = {
        {"phong-vectors", {true, nullptr, diagram::phong_vectors}},
        {"halfway-vector", {true, nullptr, diagram::halfway_vector}},
        {"reflection-vector", {true, nullptr, diagram::reflection_vector}},
        {"spotlight-cone", {true, nullptr, diagram::spotlight_cone}},
        {"point-source", {false, diagram::point_source, nullptr}},
        {"distant-source", {false, diagram::distant_source, nullptr}},
        {"warn-model", {false, diagram::warn_model, nullptr}},
        {"reflection-kinds", {false, diagram::reflection_kinds, nullptr}},
        {"lambert-area", {false, diagram::lambert_area, nullptr}},
        {"diffuse-incidence", {false, diagram::diffuse_incidence, nullptr}},
        {"specular-lobes", {false, diagram::specular_lobes, nullptr}},
        {"refraction", {false, diagram::refraction, nullptr}},
        {"refraction-slab", {false, diagram::refraction_slab, nullptr}},
        {"transparency-blend", {false, diagram::transparency_blend, nullptr}},
        {"transparent-translucent", {false, diagram::transparent_translucent, nullptr}},
        {"gouraud-normals", {false, diagram::gouraud_normals, nullptr}},
        {"gouraud-scanline", {false, diagram::gouraud_scanline, nullptr}},
        {"phong-normals", {false, diagram::phong_normals, nullptr}},
    };
    return k;
}

const Kind &find(const std::string &kind, const std::string &what) {
    auto it = kinds().find(kind);
    if (it == kinds().end()) {
        std::string valid;
        for (const std::string &k : diagram_kinds()) valid += (valid.empty() ? "" : ", ") + k;
        throw Error(kUsageError, what + ": no diagram '" + kind + "' (valid: " + valid + ")");
    }
    return it->second;
}

}  // namespace

const std::vector<std::string> &diagram_kinds() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto &k : kinds()) n.push_back(k.first);
        return n;
    }();
    return names;
}

bool diagram_needs_pixel(const std::string &kind) {
    auto it = kinds().find(kind);
    return it != kinds().end() && it->second.pixel;
}

void draw_diagram(const std::string &kind, const DiagramPixel &pixel, const std::string &path,
                  const std::string &what) {
    const Kind &k = find(kind, what);
    if (k.pixel) {
        const AtPixel at = diagram::read_pixel(pixel, what);
        write_drawing(path, diagram::kW, diagram::kH, what, [&](cairo_t *cr) { k.from_pixel(cr, pixel, at, what); });
    } else {
        write_drawing(path, diagram::kW, diagram::kH, what, [&](cairo_t *cr) { k.schematic(cr); });
    }
}

}  // namespace ll
