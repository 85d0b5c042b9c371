// --explain's one value: why pixel (x, y) has its colour, built once from
// the reference's records (reference/explain.h: the numbers as the stages
// computed them) and printed by one printer each as text and as JSON
// (explain_print.cpp). Beside each record stands the exact side: the same
// equation (GL 2.1 §2.14.1) in double precision with GLM from the same
// inputs, so that the mathematics and the rounding can be told apart.
#pragma once

#include "image/image.h"

#include "reference/explain.h"

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ll {

// One light's terms, exact.
struct ExactLight {
    double attenuation = 1, spot = 1, n_dot_l = 0, n_dot_h = 0;
    glm::dvec3 half{0, 0, 1}, ambient{0}, diffuse{0}, specular{0};
    glm::dvec3 to_light{0}, to_eye{0, 0, 1};  // the slide's L and V, unit
};
// One face's colour, exact: the sum of its terms, and clamped.
struct Exact {
    glm::dvec3 sum{0}, colour{0};
    std::vector<ExactLight> lights;
};

// What each term gives the pixel, in the order the terms first came.
struct Shares {
    std::vector<std::pair<std::string, double>> parts;
    void add(const std::string &what, double v);
};

// A vertex of a fragment's primitive.
struct ExplainedVertex {
    bool recorded = false;   // the reference kept it
    ref::VertexRecord record;
    double weight = 0;       // its weight at the pixel (GL_FLAT: 1 for the provoking vertex)
    Exact exact;             // lit vertices: the equation, exact
};

// --shading phong's view at the pixel: the equation, exact, at the
// interpolated position and normal, with the slide's vectors (the
// diagrams of lightlab-figures are drawn from them).
struct ExplainedPhong {
    Exact exact;
    glm::dvec3 position{0}, normal{0};
    bool eye_space = true;
    std::vector<ref::LightTerms> lights;  // the first lit vertex's, for each light's setup
};

// A fragment that reached the pixel.
struct ExplainedFragment {
    ref::FragmentRecord record;
    std::string place;         // "of its vertices 6, 1, 7 (stack 3 of 20 ...)"
    std::vector<ExplainedVertex> vertices;
    glm::dvec3 interpolated{0};
    bool phong_shaded = false;  // lit per fragment (--shading phong on the reference)
    std::optional<ExplainedPhong> phong;
    std::string how;           // how the pixel takes its colour, in words
    Shares shares;
};

// Mesa's pixel beside the reference's, on a Mesa backend.
struct MesaPixel {
    std::string backend;
    int value[3] = {0, 0, 0};
    bool equal = false;
};

struct Explanation {
    std::string program;
    int x = 0, y = 0;
    int value[3] = {0, 0, 0};  // the reference's pixel
    ref::ClearRecord clear;
    std::vector<ExplainedFragment> fragments;
    std::string words;         // the last line: the pixel's colour by term
    std::optional<MesaPixel> mesa;
};

// Numbers as --explain writes them: %.6g, never "-0"; a list of `n` in
// `brackets` ("()" for the text, "[]" for the JSON), `digits` significant
// digits (weights get 12, to sum to 1 within 1e-9).
std::string explain_number(double v, int digits);
std::string explain_number(double v);
template <class T> std::string explain_list(const T *v, int n, const char *brackets, int digits = 6) {
    std::string s(1, brackets[0]);
    for (int k = 0; k < n; k++) s += (k ? ", " : "") + explain_number(static_cast<double>(v[k]), digits);
    return s + brackets[1];
}

// explain_build.cpp: the explanation of pixel (x, y) of `frame`, from the
// reference's records of the frame.
Explanation build_explanation(int x, int y, const Image &frame);
// explain_print.cpp: the two printers.
std::string explanation_text(const Explanation &e);
std::string explanation_json(const Explanation &e);

}  // namespace ll
