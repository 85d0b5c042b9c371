// The lecture's diagrams (diagrams.cpp's table, each kind drawn by a
// diagrams_*.cpp), drawn with cairo as PNG, SVG or PDF by the file's
// extension. Two kinds:
//   - drawn from a real pixel of a real program: the vectors --explain-json
//     computes there (at_pixel: N, L, V, H, R, the spotlight's axis), beside
//     the program's image with the pixel marked, so that the diagram is
//     true to the image;
//   - schematic: the slide's construction with its numbers computed by the
//     slide's formula (Snell's law, Gouraud's scan line, averaged normals).
#pragma once

#include <string>
#include <vector>

namespace ll {

// The diagrams there are, and whether each is drawn from a pixel.
const std::vector<std::string> &diagram_kinds();
bool diagram_needs_pixel(const std::string &kind);

// What a pixel diagram is drawn from: the program's image (PNG) and its
// --explain-json of pixel (x, y).
struct DiagramPixel {
    std::string program, image, explain_json;
    int x = -1, y = -1;
};

// Draws diagram `kind` into `path`. `what` starts its error sentences.
void draw_diagram(const std::string &kind, const DiagramPixel &pixel, const std::string &path,
                  const std::string &what);

}  // namespace ll
