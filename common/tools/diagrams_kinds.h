// The diagrams' kinds, one function each, by file (diagrams.cpp keeps
// the table of them): drawn from a pixel's --explain-json
// (diagrams_vectors.cpp), and schematic: light sources and reflection
// (diagrams_lights.cpp), refraction and transparency (diagrams_blend.cpp),
// Gouraud's and Phong's shading (diagrams_shading.cpp).
#pragma once

#include "diagrams.h"
#include "drawing.h"

#include <string>
#include <vector>

namespace ll {
namespace diagram {

// ---- the pixel: what --explain-json says there.
struct AtPixel {
    dvec3 position, normal;
    struct Light {
        std::string name;
        bool positional = false;
        dvec3 light_position, L, V, H, R;
        bool spot = false;
        dvec3 spot_direction;
        double cutoff = 180, exponent = 0, f_angatten = 1;
    };
    std::vector<Light> lights;
    std::string space, call;
    int value[3] = {0, 0, 0};
};

// What --explain-json says at `px` (its lit fragment and the lights that
// reach it). `what` starts its error sentences.
AtPixel read_pixel(const DiagramPixel &px, const std::string &what);

// diagrams_vectors.cpp: N, L, V, H, R and the spotlight's cone at a pixel.
void phong_vectors(cairo_t *cr, const DiagramPixel &px, const AtPixel &a, const std::string &what);
void halfway_vector(cairo_t *cr, const DiagramPixel &px, const AtPixel &a, const std::string &what);
void reflection_vector(cairo_t *cr, const DiagramPixel &px, const AtPixel &a, const std::string &what);
void spotlight_cone(cairo_t *cr, const DiagramPixel &px, const AtPixel &a, const std::string &what);

// diagrams_lights.cpp: the sources of light and the kinds of reflection.
void point_source(cairo_t *cr);
void distant_source(cairo_t *cr);
void warn_model(cairo_t *cr);
void reflection_kinds(cairo_t *cr);
void lambert_area(cairo_t *cr);
void diffuse_incidence(cairo_t *cr);
void specular_lobes(cairo_t *cr);

// diagrams_blend.cpp: refraction (Snell's law) and transparency.
void refraction(cairo_t *cr);
void refraction_slab(cairo_t *cr);
void transparency_blend(cairo_t *cr);
void transparent_translucent(cairo_t *cr);

// diagrams_shading.cpp: the normals and intensities of Gouraud and Phong.
void gouraud_normals(cairo_t *cr);
void gouraud_scanline(cairo_t *cr);
void phong_normals(cairo_t *cr);

}  // namespace diagram
}  // namespace ll
