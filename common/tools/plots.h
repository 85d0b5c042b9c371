// The lecture's plots (plots.cpp): drawn with cairo from the reference's
// own functions, as PNG, SVG or PDF by the file's extension.
#pragma once

#include <string>
#include <vector>

namespace ll {

// The plots there are: "cos-ns", "radial-attenuation", "lambert",
// "spot-attenuation" (θ_l,a_l pairs), "fresnel" (n,κ pairs).
const std::vector<std::string> &plot_kinds();
// Draws plot `kind` with its curves' parameters `values` ("" for the
// default ones: n_s values "1,5,20"; attenuations "a0,a1,a2;..."; k_d
// values) into `path`. `what` starts its error sentences.
void draw_plot(const std::string &kind, const std::string &values, const std::string &path, const std::string &what);

// The image `image` (PNG) with row `row` marked, and under it the plot of
// that row's values (R, G and B, or one curve when they are equal), a
// column of the image over its value: Mach bands' figure. `title` heads
// the plot.
void draw_profile(const std::string &image, int row, const std::string &title, const std::string &path,
                  const std::string &what);

}  // namespace ll
