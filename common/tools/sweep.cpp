// lightlab-sweep PROGRAM --rows NAME=V1,V2,... [--cols NAME=V1,...] [options]
//
// A parameter sweep of any lightlab program, as the lecture's figures are
// ("variando k_d entre 0 e 1"): the program renders once per cell with the
// cell's --set overrides (parameters.h: the same names, ranges and checks),
// and the cells go into one grid with row and column headers that give
// each parameter's slide symbol (n_s, k_d, with subscripts) and value.
// cairo draws the headers (DejaVu Sans); the grid is written as every
// lightlab image is (image.cpp: the same bytes every run).
#include "backends/backend.h"
#include "base/errors.h"
#include "base/process.h"
#include "base/options.h"
#include "image/image.h"
#include "slide_text.h"
#include "teach/parameters.h"
#include "tool_args.h"

#include <cairo.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace {

using ll::Error;
using ll::kRuntimeFailure;
using ll::kUsageError;

const char *kUsage =
    "usage: lightlab-sweep PROGRAM --rows NAME=V1,V2,... [--cols NAME=V1,V2,...] [--set NAME=VALUE]...\n"
    "                      [--backend osmesa|egl|reference] [--cell WxH] [--output GRID.png]\n"
    "                      [--cells DIR] [--layout FILE.json] [--title TEXT]\n"
    "\n"
    "Renders PROGRAM once per cell, with that row's and column's value as --set\n"
    "(the names of --set: see the README), into one labelled grid.\n"
    "  --rows, --cols  a parameter and its values, separated by ',', or by ';' when\n"
    "                  they are vectors (GL_FRONT.GL_DIFFUSE=1,0,0;0,1,0); one number\n"
    "                  is a grey for a colour (GL_FRONT.GL_DIFFUSE=0,0.5,1)\n"
    "                  shading=flat,gouraud,phong compares the shadings (phong:\n"
    "                  --shading phong, on every backend)\n"
    "  --set           a fixed override for every cell (repeatable)\n"
    "  --backend       where the cells render (default osmesa, egl without OSMesa)\n"
    "  --cell WxH      each cell's size in pixels (default 300x300)\n"
    "  --aspect pad    at a non-square cell, render each a square and pad it (the\n"
    "                  program's --aspect; default stretch)\n"
    "  --supersample N render each cell N times larger and average each N x N block\n"
    "                  (antialiasing; default 1)\n"
    "  --output FILE   the grid (default sweep.png; any lightlab image format)\n"
    "  --cells DIR     also keep each cell as DIR/cell-ROW-COL.png\n"
    "  --layout FILE   write where each cell is in the grid, as JSON\n"
    "  --title TEXT    a line above the grid (UTF-8)\n";

struct Axis {
    std::string name;                 // as given: GL_FRONT.GL_SHININESS
    std::vector<std::string> values;  // as given: "10"
    std::string symbol;               // the slide's: n_s
};

// NAME=V1,V2,... : each value checked as --set would check NAME=Vi.
Axis parse_axis(const std::string &option, const std::string &text) {
    const size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
        throw Error(kUsageError, option + " " + text + ": not of the form NAME=V1,V2,... (e.g. " + option +
                                     " GL_FRONT.GL_SHININESS=5,10,20,65,128)");
    Axis a;
    a.name = text.substr(0, eq);
    const std::string list = text.substr(eq + 1);
    if (a.name == "shading") {  // not GL state: how the fragments take their colour
        size_t start = 0;
        for (;;) {
            const size_t at = list.find(',', start);
            const std::string v = list.substr(start, at == std::string::npos ? std::string::npos : at - start);
            if (v != "flat" && v != "gouraud" && v != "phong")
                throw Error(kUsageError, option + " shading=" + v + ": flat (GL_FLAT), gouraud (GL_SMOOTH) or phong "
                                         "(GL_SMOOTH and --shading phong)");
            a.values.push_back(v);
            if (at == std::string::npos) return a;
            start = at + 1;
        }
    }
    // Values are separated by ';' when there is one (vectors:
    // GL_FRONT.GL_DIFFUSE=1,0,0;0,1,0), else by ',' (numbers, and colours
    // as greys: GL_FRONT.GL_DIFFUSE=0,0.5,1).
    const char sep = list.find(';') != std::string::npos ? ';' : ',';
    size_t start = 0;
    for (;;) {
        const size_t at = list.find(sep, start);
        a.values.push_back(list.substr(start, at == std::string::npos ? std::string::npos : at - start));
        if (at == std::string::npos) break;
        start = at + 1;
    }
    for (const std::string &v : a.values) {
        try {
            const std::vector<ll::Setting> s = ll::parse_setting(a.name + "=" + v);
            const ll::ParamInfo *p = ll::param_info(s.at(0));
            a.symbol = p && p->symbol[0] ? p->symbol : "";
        } catch (const Error &e) {
            std::string why = e.what();
            if (why.rfind("--set ", 0) == 0) why = option + " " + why.substr(6);
            throw Error(kUsageError, why);
        }
    }
    return a;
}

constexpr double kFont = 18;

double text_width(cairo_t *cr, const std::string &s) { return ll::slide_text_width(cr, s, kFont); }
void draw_text(cairo_t *cr, const std::string &s, double x, double baseline) {
    ll::draw_slide_text(cr, s, x, baseline, kFont);
}

std::string header(const Axis &a, const std::string &value) {
    return (a.symbol.empty() ? a.name : a.symbol) + " = " + value;
}

std::string resolve_program(const std::string &program) {
    if (program.find('/') != std::string::npos) return program;
    const std::string beside = ll::beside_this_program(program);
    if (access(beside.c_str(), X_OK) == 0) return beside;
    throw Error(kUsageError, program + ": no such program beside lightlab-sweep (give its path, e.g. ./build/bin/" +
                                 program + ")");
}

void run_cell(const std::vector<std::string> &argv, const std::string &what) {
    if (ll::run_and_wait(argv[0], argv) != 0)
        throw Error(kRuntimeFailure, what + ": " + argv[0] + " failed (its message is above)");
}

// What the command line asks.
struct Sweep {
    std::string program, output = "sweep.png", cells_dir, layout_path, title, backend = ll::default_mesa_backend();
    std::vector<std::string> sets;
    Axis rows, cols;
    bool have_rows = false, have_cols = false;
    int cw = 300, ch = 300, supersample = 1;
    std::string aspect = "stretch";
};

Sweep read_command_line(int argc, char **argv) {
    Sweep s;
    using Value = const std::string &;
    ll::parse_tool_args(
        argc, argv, kUsage,
        {{"--rows",
          [&s](Value a, Value v) {
              s.rows = parse_axis(a, v);
              s.have_rows = true;
          }},
         {"--cols",
          [&s](Value a, Value v) {
              s.cols = parse_axis(a, v);
              s.have_cols = true;
          }},
         {"--set",
          [&s](Value, Value v) {
              ll::parse_setting(v);
              s.sets.push_back(v);
          }},
         {"--backend", [&s](Value, Value v) { s.backend = ll::tool_backend(v); }},
         {"--cell", [&s](Value a, Value v) { ll::tool_size(a, v, 4096, "300x300", &s.cw, &s.ch); }},
         {"--supersample", [&s](Value a, Value v) { s.supersample = ll::parse_whole_number(a, v, 1, 8); }},
         {"--aspect",
          [&s](Value, Value v) {
              s.aspect = v;
              if (s.aspect != "stretch" && s.aspect != "pad")
                  throw Error(kUsageError, "--aspect " + s.aspect + ": stretch or pad (the program's --aspect)");
          }},
         {"--output", [&s](Value, Value v) { s.output = v; }},
         {"--cells", [&s](Value, Value v) { s.cells_dir = v; }},
         {"--layout", [&s](Value, Value v) { s.layout_path = v; }},
         {"--title", [&s](Value, Value v) { s.title = v; }}},
        [&s](Value a) {
            if (!s.program.empty()) throw Error(kUsageError, a + ": one program only (see --help)");
            s.program = a;
        });
    if (s.program.empty()) throw Error(kUsageError, "no program given (see --help)");
    if (!s.have_rows && !s.have_cols)
        throw Error(kUsageError, "--rows NAME=V1,V2,... or --cols NAME=V1,V2,...: give at least one (see --help)");
    if (!s.have_rows) s.rows.values = {""};
    // Two axes of one symbol (I_l for a light's diffuse and specular):
    // the headers give GL's names instead.
    if (s.have_rows && s.have_cols && s.rows.symbol == s.cols.symbol) s.rows.symbol = s.cols.symbol = "";
    if (!s.have_cols) s.cols.values = {""};
    return s;
}

// Cell (r, c)'s run of the program, writing `path`.
std::vector<std::string> cell_arguments(const Sweep &s, const std::string &exe, const std::string &path, size_t r,
                                        size_t c) {
    std::vector<std::string> args = {
        exe,   "--backend", s.backend, "--size",
        std::to_string(s.cw * s.supersample) + "x" + std::to_string(s.ch * s.supersample), "--output", path,
        "--quiet", "--aspect", s.aspect};
    for (const std::string &set : s.sets) args.insert(args.end(), {"--set", set});
    for (const Axis *axis : {s.have_rows ? &s.rows : nullptr, s.have_cols ? &s.cols : nullptr}) {
        if (!axis) continue;
        const std::string &v = axis == &s.rows ? s.rows.values[r] : s.cols.values[c];
        if (axis->name != "shading") {
            args.insert(args.end(), {"--set", axis->name + "=" + v});
            continue;
        }
        args.insert(args.end(), {"--set", v == "flat" ? "GL_SHADE_MODEL=GL_FLAT" : "GL_SHADE_MODEL=GL_SMOOTH"});
        if (v == "phong") args.insert(args.end(), {"--shading", "phong"});
    }
    return args;
}

// The cells, row by row, each rendered into `dir` (kept there with --cells).
std::vector<ll::Image> render_cells(const Sweep &s, const std::string &exe, const std::string &dir) {
    std::vector<ll::Image> cells;
    for (size_t r = 0; r < s.rows.values.size(); r++)
        for (size_t c = 0; c < s.cols.values.size(); c++) {
            const std::string path = dir + "/cell-" + std::to_string(r) + "-" + std::to_string(c) + ".png";
            run_cell(cell_arguments(s, exe, path, r, c),
                     "cell (row " + std::to_string(r) + ", column " + std::to_string(c) + ")");
            cells.push_back(ll::read_image(path));
            if (s.supersample > 1) {  // rendered N times larger, averaged down
                cells.back() = ll::box_downsample(cells.back(), s.supersample);
                if (!s.cells_dir.empty()) ll::write_image(cells.back(), path);
            }
            if (s.cells_dir.empty()) std::remove(path.c_str());
        }
    return cells;
}

// Where the grid's parts go: the cells' corner (left, top) and the whole.
struct GridSize {
    int pad = 12, gap = 8, line = static_cast<int>(kFont * 1.6);
    int left = 0, top = 0, width = 0, height = 0;
};

// The headers measured first, the grid sized around them.
GridSize grid_size(const Sweep &s) {
    cairo_surface_t *probe = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1);
    cairo_t *m = cairo_create(probe);
    cairo_select_font_face(m, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    double row_header = 0;
    for (const std::string &v : s.rows.values)
        if (s.have_rows) row_header = std::max(row_header, text_width(m, header(s.rows, v)));
    cairo_destroy(m);
    cairo_surface_destroy(probe);
    GridSize g;
    const int nr = static_cast<int>(s.rows.values.size()), nc = static_cast<int>(s.cols.values.size());
    g.left = s.have_rows ? g.pad + static_cast<int>(row_header + 0.999) + g.pad : g.pad;
    g.top = g.pad + (s.title.empty() ? 0 : g.line) + (s.have_cols ? g.line : 0);
    g.width = g.left + nc * s.cw + (nc - 1) * g.gap + g.pad;
    g.height = g.top + nr * s.ch + (nr - 1) * g.gap + g.pad;
    return g;
}

// The title, the headers and a thin grey frame around each cell, in the
// gap: the cell's own pixels stay the program's.
void draw_headers(cairo_t *cr, const Sweep &s, const GridSize &g) {
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    if (!s.title.empty()) draw_text(cr, s.title, g.pad, g.pad + kFont);
    const size_t nr = s.rows.values.size(), nc = s.cols.values.size();
    for (size_t c = 0; c < nc && s.have_cols; c++) {
        const std::string h = header(s.cols, s.cols.values[c]);
        const double x = g.left + c * (s.cw + g.gap) + (s.cw - text_width(cr, h)) / 2;
        draw_text(cr, h, x, g.top - g.line * 0.45);
    }
    for (size_t r = 0; r < nr && s.have_rows; r++) {
        const std::string h = header(s.rows, s.rows.values[r]);
        draw_text(cr, h, g.left - g.pad - text_width(cr, h),
                  g.top + r * (s.ch + g.gap) + s.ch / 2.0 + kFont * 0.35);
    }
    cairo_set_source_rgb(cr, 0.75, 0.75, 0.75);
    cairo_set_line_width(cr, 1);
    for (size_t r = 0; r < nr; r++)
        for (size_t c = 0; c < nc; c++) {
            cairo_rectangle(cr, g.left + c * (s.cw + g.gap) - 0.5, g.top + r * (s.ch + g.gap) - 0.5, s.cw + 1,
                            s.ch + 1);
            cairo_stroke(cr);
        }
}

// The cells copied into the surface's pixels; where each went, as JSON.
std::string paste_cells(cairo_surface_t *surface, const Sweep &s, const GridSize &g,
                        const std::vector<ll::Image> &cells) {
    std::string layout = "{\n  \"width\": " + std::to_string(g.width) + ", \"height\": " +
                         std::to_string(g.height) + ",\n  \"cells\": [";
    cairo_surface_flush(surface);
    unsigned char *data = cairo_image_surface_get_data(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    const size_t nr = s.rows.values.size(), nc = s.cols.values.size();
    for (size_t r = 0; r < nr; r++)
        for (size_t c = 0; c < nc; c++) {
            const ll::Image &img = cells[r * nc + c];
            const int x0 = g.left + static_cast<int>(c) * (s.cw + g.gap);
            const int y0 = g.top + static_cast<int>(r) * (s.ch + g.gap);
            for (int y = 0; y < img.height && y < s.ch; y++)
                for (int x = 0; x < img.width && x < s.cw; x++) {
                    const unsigned char *p = &img.rgb[(static_cast<size_t>(y) * img.width + x) * 3];
                    auto *q = reinterpret_cast<uint32_t *>(data + (y0 + y) * stride) + x0 + x;
                    *q = (0xFFu << 24) | (static_cast<uint32_t>(p[0]) << 16) | (static_cast<uint32_t>(p[1]) << 8) | p[2];
                }
            layout += std::string(r || c ? "," : "") + "\n    {\"row\": " + std::to_string(r) +
                      ", \"col\": " + std::to_string(c) + ", \"x\": " + std::to_string(x0) + ", \"y\": " +
                      std::to_string(y0) + ", \"w\": " + std::to_string(s.cw) + ", \"h\": " + std::to_string(s.ch) +
                      "}";
        }
    cairo_surface_mark_dirty(surface);
    return layout;
}

// The surface's pixels as an image.
ll::Image surface_image(cairo_surface_t *surface, int width, int height) {
    const unsigned char *data = cairo_image_surface_get_data(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    ll::Image grid;
    grid.width = width;
    grid.height = height;
    grid.rgb.resize(static_cast<size_t>(width) * height * 3);
    for (int y = 0; y < height; y++)
        for (int x = 0; x < width; x++) {
            const uint32_t v = reinterpret_cast<const uint32_t *>(data + y * stride)[x];
            unsigned char *o = &grid.rgb[(static_cast<size_t>(y) * width + x) * 3];
            o[0] = (v >> 16) & 0xFF, o[1] = (v >> 8) & 0xFF, o[2] = v & 0xFF;
        }
    return grid;
}

// The grid of `cells` with its headers; *layout: where each cell is.
ll::Image draw_grid(const Sweep &s, const std::vector<ll::Image> &cells, std::string *layout) {
    const GridSize g = grid_size(s);
    cairo_surface_t *surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, g.width, g.height);
    cairo_t *cr = cairo_create(surface);
    draw_headers(cr, s, g);
    *layout = paste_cells(surface, s, g, cells);
    ll::Image grid = surface_image(surface, g.width, g.height);
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
    return grid;
}

}  // namespace

int main(int argc, char **argv) {
    ll::set_program_name(argv[0]);
    ll::guarded([&] {
        const Sweep s = read_command_line(argc, argv);
        ll::check_output_path(s.output);
        const std::string exe = resolve_program(s.program);
        std::string dir = s.cells_dir;
        char tmp[] = "/tmp/lightlab-sweep-XXXXXX";
        if (dir.empty()) {
            if (!mkdtemp(tmp)) throw Error(kRuntimeFailure, "cannot make a temporary directory");
            dir = tmp;
        } else if (mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST) {
            throw Error(kRuntimeFailure, "--cells " + dir + ": cannot make it (" + std::strerror(errno) + ")");
        }
        const std::vector<ll::Image> cells = render_cells(s, exe, dir);
        if (s.cells_dir.empty()) rmdir(dir.c_str());
        std::string layout;
        ll::write_image(draw_grid(s, cells, &layout), s.output);
        if (!s.layout_path.empty()) {
            std::ofstream out(s.layout_path, std::ios::binary);
            out << layout << "\n  ]\n}\n";
            if (!out) throw Error(kRuntimeFailure, "--layout " + s.layout_path + ": cannot write it");
        }
    });
    return 0;
}
