// lightlab's command-line options, taken out of argv by glutInit.
#include "base/options.h"
#include "base/errors.h"

#include "reference/quirks.h"

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unistd.h>
#include <sys/stat.h>

namespace ll {

namespace {

std::string join(const std::vector<std::string> &v, const char *sep) {
    std::string out;
    for (size_t i = 0; i < v.size(); i++) out += (i ? sep : "") + v[i];
    return out;
}

}  // namespace

bool parse_pair(const std::string &s, char sep, size_t digits, int *a, int *b) {
    const size_t at = s.find(sep);
    if (at == std::string::npos) return false;
    auto number = [digits](const std::string &t, int *out) {
        if (t.empty() || t.size() > digits) return false;
        for (char c : t)
            if (c < '0' || c > '9') return false;
        *out = std::atoi(t.c_str());
        return true;
    };
    return number(s.substr(0, at), a) && number(s.substr(at + 1), b);
}

std::string usage_text(const std::vector<std::string> &built) {
    std::string backends = join(built, "|");
    return "usage: " + program_name() +
           " [--backend " + backends + "] [--size WxH] [--output FILE] [--set NAME=VALUE] [--info] [--quiet] [--help]\n"
           "\n"
           "A lecture program on lightlab's GLUT runtime.\n"
           "\n"
           "  --backend NAME  where to render: osmesa (Mesa, offscreen), egl (EGL\n"
           "                  surfaceless or device, offscreen), glfw (a window),\n"
           "                  reference (lightlab's CPU implementation, offscreen).\n"
           "                  Default: glfw when a display answers, else osmesa, else egl.\n"
           "                  This build has: " + join(built, ", ") + ".\n"
           "  --size WxH      framebuffer size in pixels (default: the program's\n"
           "                  glutInitWindowSize)\n"
           "  --aspect stretch|pad  at a non-square --size: stretch (the default) gives the\n"
           "                  program that window, as a window would; pad renders it a\n"
           "                  square of the smaller side and pads the image to WxH with\n"
           "                  its clear colour (the slides' glOrtho assume a square)\n"
           "  --output FILE   write the first frame to FILE (.png .tif .exr .jpg ...,\n"
           "                  chosen by extension); offscreen the default is\n"
           "                  ./<program>.png, in a window the frame is saved and the\n"
           "                  program exits\n"
           "  --info          print the backend, GL vendor, renderer and version to stderr\n"
           "  --quiet         no warnings on stderr (GL errors are still reported)\n"
           "  --compare BACKEND  also render on BACKEND (in a second process) and compare:\n"
           "                  identical pixels, pixels off > 1 LSB, largest error and where,\n"
           "                  mean, RMS, PSNR; exit 1 beyond the thresholds below\n"
           "  --diff FILE     with --compare: write the error image (green equal, yellow\n"
           "                  1 LSB, red more)\n"
           "  --fail LSB, --fail-percent P   with --compare: allow P% of the pixels to be\n"
           "                  off by more than LSB (defaults 0 and 0: identical)\n"
           "  --frames N      offscreen: run N frames of virtual time (GLUT_ELAPSED_TIME\n"
           "                  starts at 0), with the program's timers, idle callback\n"
           "                  and glutPostRedisplay; --output writes the last frame, or\n"
           "                  every frame when its name has a frame number (frame-%03d.png),\n"
           "                  or all of them as one animation when it ends in .gif\n"
           "  --fps F         the virtual frame rate of --frames (default 30)\n"
           "  --time          display every frame and print the median time of a frame\n"
           "                  (the first is a warm-up)\n"
           "  --reference mesa|mesa-X.Y|spec  the reference backend copies where Mesa\n"
           "                  departs from GL 2.1: the Mesa on this machine (mesa, the\n"
           "                  default), one release of the quirk table in the README\n"
           "                  (mesa-22.3, mesa-25.0, mesa-26.2), or none (spec)\n"
           "  --set NAME=VALUE  override GL state the program sets (repeatable), e.g.\n"
           "                  GL_LIGHT1.GL_SPOT_CUTOFF=30, GL_FRONT.GL_SHININESS=10,\n"
           "                  GL_LIGHT0.GL_DIFFUSE=1,0,0,1, GL_LIGHT_MODEL_AMBIENT=0.5,0.5,0.5,1,\n"
           "                  GL_SHADE_MODEL=GL_SMOOTH, GL_LIGHT2=off; case-insensitive,\n"
           "                  GL_ optional (light1.spot_cutoff=30); every name in the README\n"
           "  --shading gouraud|phong  phong: every fragment of a lit, smooth-shaded\n"
           "                  triangle is lit at its interpolated position and normal: on\n"
           "                  the reference by its own lighting function, on osmesa, egl\n"
           "                  and glfw by a GLSL program made from the fixed-function state\n"
           "                  (GL_FLAT, unlit draws, points and lines stay GL's)\n"
           "  --explain X,Y   why pixel (X, Y) (top row 0) has its colour: every fragment,\n"
           "                  its vertices' lighting terms, weights and fragment operations,\n"
           "                  from the reference (on a Mesa backend: compared with its pixel)\n"
           "  --explain-json FILE  the same explanation as JSON (schema in the README)\n"
           "  --help          print this and exit\n"
           "\n"
           "Mesa's driver: GALLIUM_DRIVER=llvmpipe (default) or GALLIUM_DRIVER=softpipe.\n"
           "Exit status: 0 ok, 1 the machine can't (library, display, disk), 2 bad usage.\n";
}

double parse_number(const std::string &opt, const std::string &text, double lo, double hi) {
    // Decimal only: strtod would also take "0x10", "inf" and leading blanks.
    bool decimal = !text.empty() && ((text[0] >= '0' && text[0] <= '9') || text[0] == '.');
    for (char c : text) decimal &= (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-';
    char *end = nullptr;
    const double v = decimal ? std::strtod(text.c_str(), &end) : 0.0;
    if (!decimal || *end || !(v >= lo && v <= hi))
        throw Error(kUsageError, opt + " " + text + ": not a number from " +
                                     std::to_string(static_cast<long long>(lo)) + " to " +
                                     std::to_string(static_cast<long long>(hi)));
    return v;
}

int parse_whole_number(const std::string &opt, const std::string &text, int lo, int hi) {
    const double v = parse_number(opt, text, lo, hi);
    if (v != static_cast<int>(v)) throw Error(kUsageError, opt + " " + text + ": not a whole number");
    return static_cast<int>(v);
}

bool parse_explain_mesa(const std::string &text, std::string *backend, int rgb[3]) {
    const size_t comma = text.find(',');
    char end = 0;
    if (comma == 0 || comma == std::string::npos ||
        std::sscanf(text.c_str() + comma + 1, "%d,%d,%d%c", &rgb[0], &rgb[1], &rgb[2], &end) != 3)
        return false;
    *backend = text.substr(0, comma);
    return true;
}

namespace {

const std::vector<std::string> kBackends = {"osmesa", "egl", "glfw", "reference"};

// One option's value into `o` (`key` as given, for the sentence); throws
// Error(kUsageError) with the valid values when it is not one.
using Take = void (*)(Options &o, const std::string &key, const std::string &value);

std::string known_backend(const std::string &key, const std::string &value) {
    for (const std::string &b : kBackends)
        if (b == value) return value;
    throw Error(kUsageError, key + " " + value + ": unknown backend (valid: " + join(kBackends, ", ") + ")");
}

void take_size(Options &o, const std::string &, const std::string &value) {
    int w = 0, h = 0;
    if (!parse_pair(value, 'x', 9, &w, &h))
        throw Error(kUsageError, "--size " + value +
                                     ": not of the form WxH with positive whole numbers "
                                     "(e.g. --size 900x900)");
    if (w < 1 || h < 1) throw Error(kUsageError, "--size " + value + ": width and height must be at least 1");
    o.width = w;
    o.height = h;
}

void take_reference(Options &o, const std::string &, const std::string &value) {
    bool measured = value == "mesa" || value == "spec";
    std::string releases;
    for (const ref::MesaVersion &m : ref::kMeasuredMesa) {
        releases += ", mesa-" + m.text();
        measured = measured || value == "mesa-" + m.text();
    }
    if (!measured)
        throw Error(kUsageError, "--reference " + value +
                                     ": mesa (copy the departures from GL 2.1 of the Mesa on this machine)" +
                                     releases + " (those of that release) or spec (follow GL 2.1)");
    o.reference = value;
}

void take_explain(Options &o, const std::string &, const std::string &value) {
    if (!parse_pair(value, ',', 6, &o.explain_x, &o.explain_y)) {
        o.explain_x = o.explain_y = -1;
        throw Error(kUsageError, "--explain " + value + ": not X,Y in image coordinates (whole numbers, "
                                 "the top row is 0; e.g. --explain 450,609)");
    }
}

// Not in --help: the Mesa backend's --explain gives its run on the
// reference Mesa's pixel, "BACKEND,R,G,B", for the one explanation that
// run prints (teach/explain.cpp).
void take_explain_mesa(Options &o, const std::string &, const std::string &value) {
    std::string backend;
    int rgb[3];
    if (!parse_explain_mesa(value, &backend, rgb))
        throw Error(kUsageError, "--explain-mesa " + value + ": not BACKEND,R,G,B");
    o.explain_mesa = value;
}

void take_file(std::string &to, const std::string &key, const std::string &value) {
    if (value.empty()) throw Error(kUsageError, key + ": empty file name");
    to = value;
}

struct OptionRule {
    const char *name;
    bool value;  // takes a value (--size 900x900 or --size=900x900)
    Take take;
};
const OptionRule kOptions[] = {
    {"--info", false, [](Options &o, const std::string &, const std::string &) { o.info = true; }},
    {"--quiet", false, [](Options &o, const std::string &, const std::string &) { o.quiet = true; }},
    {"--time", false, [](Options &o, const std::string &, const std::string &) { o.time = true; }},
    {"--backend", true, [](Options &o, const std::string &k, const std::string &v) { o.backend = known_backend(k, v); }},
    {"--size", true, take_size},
    {"--aspect", true,
     [](Options &o, const std::string &, const std::string &v) {
         if (v != "stretch" && v != "pad")
             throw Error(kUsageError, "--aspect " + v + ": stretch (the window --size asks for, the default) "
                                      "or pad (a square, padded to --size)");
         o.aspect = v;
     }},
    {"--output", true, [](Options &o, const std::string &k, const std::string &v) { take_file(o.output, k, v); }},
    {"--compare", true,
     [](Options &o, const std::string &k, const std::string &v) { o.compare_backend = known_backend(k, v); }},
    {"--diff", true, [](Options &o, const std::string &, const std::string &v) { o.diff_path = v; }},
    {"--fail", true,
     [](Options &o, const std::string &k, const std::string &v) {
         o.fail_lsb = static_cast<int>(parse_number(k, v, 0, 255));
     }},
    {"--fail-percent", true,
     [](Options &o, const std::string &k, const std::string &v) { o.fail_percent = parse_number(k, v, 0, 100); }},
    {"--reference", true, take_reference},
    {"--explain", true, take_explain},
    {"--shading", true,
     [](Options &o, const std::string &, const std::string &v) {
         if (v != "gouraud" && v != "phong")
             throw Error(kUsageError, "--shading " + v + ": gouraud (GL's, the default) or phong (the "
                                      "lighting equation at every fragment)");
         o.shading = v;
     }},
    {"--explain-mesa", true, take_explain_mesa},
    {"--explain-json", true,
     [](Options &o, const std::string &k, const std::string &v) { take_file(o.explain_json, k, v); }},
    {"--set", true, [](Options &o, const std::string &, const std::string &v) { o.sets.push_back(v); }},
    {"--frames", true,
     [](Options &o, const std::string &k, const std::string &v) { o.frames = parse_whole_number(k, v, 1, 100000); }},
    {"--fps", true, [](Options &o, const std::string &k, const std::string &v) { o.fps = parse_number(k, v, 1, 1000); }},
};

// The options that do not go together.
void check_combinations(const Options &o) {
    if (!o.output.empty()) frame_file(o.output, 0);  // a malformed frame number is a usage error
    if (!o.compare_backend.empty() && (o.frames > 1 || has_frame_number(o.output)))
        throw Error(kUsageError, "--compare " + o.compare_backend + ": compares one frame (leave out --frames and "
                                 "the frame number of --output)");
    if (!o.explain_json.empty() && o.explain_x < 0)
        throw Error(kUsageError, "--explain-json " + o.explain_json + ": only with --explain X,Y");
    if (o.explain_x >= 0 && !o.compare_backend.empty())
        throw Error(kUsageError, "--explain: not with --compare (--explain on a Mesa backend compares its pixel "
                                 "with the reference's already)");
    if (o.aspect == "pad" && (o.explain_x >= 0 || !o.compare_backend.empty()))
        throw Error(kUsageError, std::string("--aspect pad: not with ") +
                                     (o.explain_x >= 0 ? "--explain" : "--compare") +
                                     " (their pixels are the program's own: leave out --aspect pad)");
    if (!o.diff_path.empty() && o.compare_backend.empty())
        throw Error(kUsageError, "--diff " + o.diff_path + ": only with --compare BACKEND");
}

}  // namespace

Options parse_options(int *argcp, char **argv, const std::vector<std::string> &built) {
    Options o;
    if (!argcp || !argv) return o;
    set_program_name(argv[0]);
    std::vector<char *> rest;
    if (*argcp > 0) rest.push_back(argv[0]);
    for (int i = 1; i < *argcp; i++) {
        const std::string arg = argv[i];
        if (arg.rfind("--", 0) != 0 || arg == "--") {
            // Not ours (or the end of options): the program's own argument.
            rest.push_back(argv[i]);
            continue;
        }
        const size_t eq = arg.find('=');
        const std::string key = arg.substr(0, eq);
        if (key == "--help") {
            std::fputs(usage_text(built).c_str(), stdout);
            leave(0);
        }
        const OptionRule *rule = nullptr;
        for (const OptionRule &r : kOptions)
            if (key == r.name) rule = &r;
        if (!rule) throw Error(kUsageError, arg + ": unknown option (see --help)");
        std::string value;
        if (eq != std::string::npos) {
            value = arg.substr(eq + 1);
        } else if (rule->value) {
            if (i + 1 >= *argcp) throw Error(kUsageError, key + ": missing its value (see --help)");
            value = argv[++i];
        }
        rule->take(o, key, value);
    }
    check_combinations(o);
    for (char *a : rest) o.program_args.push_back(a);
    for (size_t k = 0; k < rest.size(); k++) argv[k] = rest[k];
    if (static_cast<int>(rest.size()) < *argcp) argv[rest.size()] = nullptr;
    *argcp = static_cast<int>(rest.size());
    return o;
}

namespace {
// Where `path` has its frame number: a printf conversion %d or %0Nd (N at
// most 9), found by scanning; "%%" is a percent sign. Throws for any other
// conversion, and for two. npos when there is none.
size_t frame_number_at(const std::string &path, size_t *length, int *width) {
    size_t at = std::string::npos;
    for (size_t i = 0; i < path.size(); i++) {
        if (path[i] != '%') continue;
        if (i + 1 < path.size() && path[i + 1] == '%') {
            i++;
            continue;
        }
        size_t j = i + 1;  // %d, or %0Nd with N from 1 to 9
        int w = 0;
        if (j + 2 < path.size() && path[j] == '0' && path[j + 1] >= '1' && path[j + 1] <= '9') {
            w = path[j + 1] - '0';
            j += 2;
        }
        if (j >= path.size() || path[j] != 'd')
            throw Error(kUsageError, "--output " + path + ": a '%' starts the frame number, which is %d or %03d "
                                     "(write %% for a percent sign)");
        if (at != std::string::npos)
            throw Error(kUsageError, "--output " + path + ": two frame numbers; give one (%d or %03d)");
        at = i;
        *length = j + 1 - i;
        *width = w;
        i = j;
    }
    return at;
}

std::string percent_signs(const std::string &s) {
    std::string out;
    for (size_t i = 0; i < s.size(); i++) {
        out += s[i];
        if (s[i] == '%' && i + 1 < s.size() && s[i + 1] == '%') i++;
    }
    return out;
}
}  // namespace

bool has_frame_number(const std::string &path) {
    size_t length = 0;
    int width = 0;
    return frame_number_at(path, &length, &width) != std::string::npos;
}

std::string frame_file(const std::string &path, int k) {
    size_t length = 0;
    int width = 0;
    const size_t at = frame_number_at(path, &length, &width);
    if (at == std::string::npos) return percent_signs(path);
    std::string n = std::to_string(k);
    if (static_cast<int>(n.size()) < width) n.insert(0, width - n.size(), '0');
    return percent_signs(path.substr(0, at)) + n + percent_signs(path.substr(at + length));
}

std::vector<std::string> rerun_arguments(const Options &o, const std::string &backend, const std::string &output,
                                         int width, int height) {
    std::vector<std::string> args = o.program_args;
    for (const std::string &a : {std::string("--backend"), backend, std::string("--reference"), o.reference,
                                 std::string("--output"), output, std::string("--size"),
                                 std::to_string(width) + "x" + std::to_string(height)})
        args.push_back(a);
    for (const std::string &set : o.sets) args.push_back("--set=" + set);
    if (o.shading != "gouraud") args.push_back("--shading=" + o.shading);
    if (o.frames != 1) args.push_back("--frames=" + std::to_string(o.frames));
    if (o.fps != 30) {
        char fps[32];
        std::snprintf(fps, sizeof fps, "%.17g", o.fps);
        args.push_back(std::string("--fps=") + fps);
    }
    return args;
}

}  // namespace ll
