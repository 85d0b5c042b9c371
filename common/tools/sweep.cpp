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

}  // namespace

int main(int argc, char **argv) {
    ll::set_program_name(argv[0]);
    ll::guarded([&] {
        std::string program, output = "sweep.png", cells_dir, layout_path, title, backend = ll::default_mesa_backend();
        std::vector<std::string> sets;
        Axis rows, cols;
        bool have_rows = false, have_cols = false;
        int cw = 300, ch = 300, supersample = 1;
        std::string aspect = "stretch";
        for (int i = 1; i < argc; i++) {
            const std::string a = argv[i];
            auto value = [&]() -> std::string {
                if (i + 1 >= argc) throw Error(kUsageError, a + ": missing its value (see --help)");
                return argv[++i];
            };
            if (a == "--help") {
                std::fputs(kUsage, stdout);
                std::exit(0);
            } else if (a == "--rows") {
                rows = parse_axis(a, value());
                have_rows = true;
            } else if (a == "--cols") {
                cols = parse_axis(a, value());
                have_cols = true;
            } else if (a == "--set") {
                const std::string s = value();
                ll::parse_setting(s);
                sets.push_back(s);
            } else if (a == "--backend") {
                backend = value();
                if (backend != "osmesa" && backend != "egl" && backend != "reference")
                    throw Error(kUsageError, "--backend " + backend + ": one of osmesa, egl, reference");
            } else if (a == "--cell") {
                const std::string v = value();
                if (!ll::parse_pair(v, 'x', 9, &cw, &ch) || cw < 1 || ch < 1 || cw > 4096 || ch > 4096)
                    throw Error(kUsageError, "--cell " + v + ": not WxH with sizes from 1 to 4096 (e.g. 300x300)");
            } else if (a == "--supersample") {
                supersample = ll::parse_whole_number(a, value(), 1, 8);
            } else if (a == "--aspect") {
                aspect = value();
                if (aspect != "stretch" && aspect != "pad")
                    throw Error(kUsageError, "--aspect " + aspect + ": stretch or pad (the program's --aspect)");
            } else if (a == "--output") {
                output = value();
            } else if (a == "--cells") {
                cells_dir = value();
            } else if (a == "--layout") {
                layout_path = value();
            } else if (a == "--title") {
                title = value();
            } else if (a.rfind("--", 0) == 0) {
                throw Error(kUsageError, a + ": unknown option (see --help)");
            } else if (program.empty()) {
                program = a;
            } else {
                throw Error(kUsageError, a + ": one program only (see --help)");
            }
        }
        if (program.empty()) throw Error(kUsageError, "no program given (see --help)");
        if (!have_rows && !have_cols)
            throw Error(kUsageError, "--rows NAME=V1,V2,... or --cols NAME=V1,V2,...: give at least one (see --help)");
        if (!have_rows) rows.values = {""};
        // Two axes of one symbol (I_l for a light's diffuse and specular):
        // the headers give GL's names instead.
        if (have_rows && have_cols && rows.symbol == cols.symbol) rows.symbol = cols.symbol = "";
        if (!have_cols) cols.values = {""};
        ll::check_output_path(output);
        const std::string exe = resolve_program(program);
        std::string dir = cells_dir;
        char tmp[] = "/tmp/lightlab-sweep-XXXXXX";
        if (dir.empty()) {
            if (!mkdtemp(tmp)) throw Error(kRuntimeFailure, "cannot make a temporary directory");
            dir = tmp;
        } else if (mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST) {
            throw Error(kRuntimeFailure, "--cells " + dir + ": cannot make it (" + std::strerror(errno) + ")");
        }

        // The cells.
        const size_t nr = rows.values.size(), nc = cols.values.size();
        std::vector<ll::Image> cells;
        for (size_t r = 0; r < nr; r++)
            for (size_t c = 0; c < nc; c++) {
                const std::string path = dir + "/cell-" + std::to_string(r) + "-" + std::to_string(c) + ".png";
                std::vector<std::string> args = {
                    exe,   "--backend", backend, "--size",
                    std::to_string(cw * supersample) + "x" + std::to_string(ch * supersample), "--output", path,
                    "--quiet", "--aspect", aspect};
                for (const std::string &s : sets) args.insert(args.end(), {"--set", s});
                for (const Axis *axis : {have_rows ? &rows : nullptr, have_cols ? &cols : nullptr}) {
                    if (!axis) continue;
                    const std::string &v = axis == &rows ? rows.values[r] : cols.values[c];
                    if (axis->name != "shading") {
                        args.insert(args.end(), {"--set", axis->name + "=" + v});
                        continue;
                    }
                    args.insert(args.end(), {"--set", v == "flat" ? "GL_SHADE_MODEL=GL_FLAT" : "GL_SHADE_MODEL=GL_SMOOTH"});
                    if (v == "phong") args.insert(args.end(), {"--shading", "phong"});
                }
                run_cell(args, "cell (row " + std::to_string(r) + ", column " + std::to_string(c) + ")");
                cells.push_back(ll::read_image(path));
                if (supersample > 1) {  // rendered N times larger, averaged down
                    cells.back() = ll::box_downsample(cells.back(), supersample);
                    if (!cells_dir.empty()) ll::write_image(cells.back(), path);
                }
                if (cells_dir.empty()) std::remove(path.c_str());
            }
        if (cells_dir.empty()) rmdir(dir.c_str());

        // The grid: headers measured first, then drawn.
        cairo_surface_t *probe = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1);
        cairo_t *m = cairo_create(probe);
        cairo_select_font_face(m, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
        double row_header = 0;
        for (const std::string &v : rows.values)
            if (have_rows) row_header = std::max(row_header, text_width(m, header(rows, v)));
        cairo_destroy(m);
        cairo_surface_destroy(probe);
        const int pad = 12, gap = 8, line = static_cast<int>(kFont * 1.6);
        const int left = have_rows ? pad + static_cast<int>(row_header + 0.999) + pad : pad;
        const int top = pad + (title.empty() ? 0 : line) + (have_cols ? line : 0);
        const int width = left + static_cast<int>(nc) * cw + static_cast<int>(nc - 1) * gap + pad;
        const int height = top + static_cast<int>(nr) * ch + static_cast<int>(nr - 1) * gap + pad;
        cairo_surface_t *surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
        cairo_t *cr = cairo_create(surface);
        cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_paint(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        if (!title.empty()) draw_text(cr, title, pad, pad + kFont);
        std::string layout = "{\n  \"width\": " + std::to_string(width) + ", \"height\": " + std::to_string(height) +
                             ",\n  \"cells\": [";
        for (size_t c = 0; c < nc && have_cols; c++) {
            const std::string h = header(cols, cols.values[c]);
            const double x = left + c * (cw + gap) + (cw - text_width(cr, h)) / 2;
            draw_text(cr, h, x, top - line * 0.45);
        }
        for (size_t r = 0; r < nr && have_rows; r++) {
            const std::string h = header(rows, rows.values[r]);
            draw_text(cr, h, left - pad - text_width(cr, h), top + r * (ch + gap) + ch / 2.0 + kFont * 0.35);
        }
        // A thin grey frame around each cell, in the gap: the cell's own
        // pixels stay the program's.
        cairo_set_source_rgb(cr, 0.75, 0.75, 0.75);
        cairo_set_line_width(cr, 1);
        for (size_t r = 0; r < nr; r++)
            for (size_t c = 0; c < nc; c++) {
                cairo_rectangle(cr, left + c * (cw + gap) - 0.5, top + r * (ch + gap) - 0.5, cw + 1, ch + 1);
                cairo_stroke(cr);
            }
        cairo_surface_flush(surface);
        unsigned char *data = cairo_image_surface_get_data(surface);
        const int stride = cairo_image_surface_get_stride(surface);
        for (size_t r = 0; r < nr; r++)
            for (size_t c = 0; c < nc; c++) {
                const ll::Image &img = cells[r * nc + c];
                const int x0 = left + static_cast<int>(c) * (cw + gap), y0 = top + static_cast<int>(r) * (ch + gap);
                for (int y = 0; y < img.height && y < ch; y++)
                    for (int x = 0; x < img.width && x < cw; x++) {
                        const unsigned char *p = &img.rgb[(static_cast<size_t>(y) * img.width + x) * 3];
                        auto *q = reinterpret_cast<uint32_t *>(data + (y0 + y) * stride) + x0 + x;
                        *q = (0xFFu << 24) | (static_cast<uint32_t>(p[0]) << 16) | (static_cast<uint32_t>(p[1]) << 8) | p[2];
                    }
                layout += std::string(r || c ? "," : "") + "\n    {\"row\": " + std::to_string(r) +
                          ", \"col\": " + std::to_string(c) + ", \"x\": " + std::to_string(x0) + ", \"y\": " +
                          std::to_string(y0) + ", \"w\": " + std::to_string(cw) + ", \"h\": " + std::to_string(ch) +
                          "}";
            }
        cairo_surface_mark_dirty(surface);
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
        cairo_destroy(cr);
        cairo_surface_destroy(surface);
        ll::write_image(grid, output);
        if (!layout_path.empty()) {
            std::ofstream out(layout_path, std::ios::binary);
            out << layout << "\n  ]\n}\n";
            if (!out) throw Error(kRuntimeFailure, "--layout " + layout_path + ": cannot write it");
        }
    });
    return 0;
}
