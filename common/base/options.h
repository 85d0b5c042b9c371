// lightlab's command-line options, taken out of argv by glutInit (options.cpp).
#pragma once

#include <string>
#include <vector>

namespace ll {

struct Options {
    std::string backend;      // "" = choose: glfw with a display, else osmesa, else egl
    int width = 0, height = 0;  // 0 = the program's glutInitWindowSize
    std::string aspect = "stretch";  // --aspect stretch|pad (pad: render square, pad to --size)
    std::string output;       // "" = <program>.png offscreen, none in a window
    bool info = false;
    bool quiet = false;       // --quiet: no warnings (GL errors are still reported)
    // --compare BACKEND: render here and on BACKEND, compare the two images.
    std::string compare_backend;
    std::string diff_path;     // --diff FILE: the error image of --compare
    int fail_lsb = 0;          // --fail LSB
    double fail_percent = 0;   // --fail-percent P
    int frames = 1;            // --frames N: offscreen, N frames of virtual time
    double fps = 30;           // --fps F: the virtual frame rate of --frames
    bool time = false;         // --time: display every frame and print the median frame time
    std::string reference = "mesa";  // --reference mesa|mesa-X.Y|spec: which Mesa's quirks the reference copies
    std::vector<std::string> sets;  // --set NAME=VALUE, in order (parameters.h)
    int explain_x = -1, explain_y = -1;  // --explain X,Y (image coordinates, top row 0)
    std::string explain_json;            // --explain-json FILE
    std::string explain_mesa;            // internal: Mesa's pixel "BACKEND,R,G,B" (teach/explain.cpp)
    std::string shading = "gouraud";     // --shading gouraud|phong (phong: phong_glsl.cpp on Mesa)
    std::vector<std::string> program_args;  // argv[0] and the program's own arguments
};

// --explain-mesa's "BACKEND,R,G,B" (the pixel a Mesa backend's --explain
// gives its run on the reference): false when it is not of that form.
bool parse_explain_mesa(const std::string &text, std::string *backend, int rgb[3]);

// The arguments that run this program again as it runs now (the same
// program arguments, --reference, --set, --shading, --frames and --fps),
// on `backend` at width x height into `output`: --compare's second run and
// --explain's run on the reference (options.cpp).
std::vector<std::string> rerun_arguments(const Options &o, const std::string &backend, const std::string &output,
                                         int width, int height);

// Takes lightlab's options out of argv (as glutInit takes -display). Throws
// Error(kUsageError) for anything malformed; prints usage and exits 0 on
// --help. `built`: the backends this build has (backends/backend.h's
// built_backends()), for the usage text.
Options parse_options(int *argcp, char **argv, const std::vector<std::string> &built);
std::string usage_text(const std::vector<std::string> &built);

// The number `text` given to option `opt`, which must lie in [lo, hi];
// throws Error(kUsageError) with a sentence otherwise.
double parse_number(const std::string &opt, const std::string &text, double lo, double hi);
// The same for a whole number.
int parse_whole_number(const std::string &opt, const std::string &text, int lo, int hi);
// Two whole numbers joined by `sep`: "900x900" (sizes), "450,609" (pixels);
// digits only (no sign, space or suffix), at most `digits` each.
bool parse_pair(const std::string &s, char sep, size_t digits, int *a, int *b);

// --output with a frame number ("frame-%03d.png"): every frame to its own
// file. frame_file() puts frame k's number in; a path without one is itself.
bool has_frame_number(const std::string &path);
std::string frame_file(const std::string &path, int k);


}  // namespace ll
