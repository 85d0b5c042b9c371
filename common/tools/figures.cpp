// lightlab-figures [--out DIR] [--only NAME] [--backend B] [--size WxH] [--cell WxH]
//                  [--supersample N] [--format F] [--list FILE] [--programs FILE]
//
// Every figure of the lecture that lightlab computes, into DIR (default
// figures/): each registered program's own image (its slide title from
// the first line of its source), and the figures of the list
// (demos/figures.txt: sweeps and renders with --set, each a section),
// with DIR/manifest.json (file, slide, kind, command) and DIR/index.html,
// a gallery giving each figure, its slide title as on the slide, what it
// shows, and the one command that regenerates it alone. The same bytes
// on every run: nothing holds a date, a path outside DIR or the clock.
#include "backends/backend.h"
#include "base/errors.h"
#include "base/process.h"
#include "diagrams.h"
#include "base/options.h"
#include "image/image.h"
#include "plots.h"
#include "slide_text.h"
#include "tool_args.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace {

using ll::Error;
using ll::kRuntimeFailure;
using ll::kUsageError;

const char *kUsage =
    "usage: lightlab-figures [--out DIR] [--only NAME] [--backend osmesa|egl|reference]\n"
    "                        [--size WxH] [--cell WxH] [--supersample N] [--format F]\n"
    "                        [--list FILE] [--programs FILE]\n"
    "\n"
    "Renders every figure of the lecture lightlab computes into DIR (default\n"
    "figures), with DIR/manifest.json and DIR/index.html (the gallery).\n"
    "  --only NAME     that figure alone (the manifest and gallery stay as they are)\n"
    "  --supersample N render N times larger and average each N x N block\n"
    "                  (antialiasing; plots are drawn antialiased already)\n"
    "  --size WxH      every program's render at WxH (the list's size = otherwise;\n"
    "                  a diagram drawn from a pixel keeps its own: the pixel is its)\n"
    "  --cell WxH      every sweep's cells at WxH (the list's cell = otherwise)\n"
    "  --format F      the drawn figures (plots, diagrams, profiles): png, svg, pdf\n"
    "                  or all (the default); the PNG is always written, for the gallery\n"
    "  --backend       where the programs render (default osmesa, egl without OSMesa)\n"
    "  --list FILE     the figure list (default: the one the registry names:\n"
    "                  lightlab_figure_list in CMake; lightlab's is demos/figures.txt)\n"
    "  --programs FILE the registry: 'name|source.c|executable' a program and\n"
    "                  'list|figures.txt' (default: this build's figure-programs.txt;\n"
    "                  an installed lightlab-figures takes BUILD/figure-programs.txt)\n";

struct Figure {
    std::string name, slide, shows, program, kind;  // kind: program, sweep, plot, diagram
    std::string rows, cols, title, size = "900x900", cell = "240x240", backend;
    std::string plot, values;  // a plot (plots.h) and its curves' parameters
    std::string diagram, pixel;  // a diagram (diagrams.h), and the pixel "X,Y" it is drawn from
    std::string shading;         // --shading (phong: per-pixel lighting)
    std::string aspect;          // --aspect (pad: a square render, padded to size)
    int profile = -1;            // a program's figure: the row whose values are plotted under it
    std::vector<std::string> sets;
    int line = 0;
};

std::string trim(const std::string &s) {
    const size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t\r");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// Where the list is read: every mistake names its line.
struct ListPlace {
    std::string path;
    int line = 0;
    [[noreturn]] void bad(const std::string &why) const {
        throw Error(kUsageError, path + ":" + std::to_string(line) + ": " + why);
    }
};

// One `key = value` line of figure f's section.
void set_key(Figure &f, const std::string &key, const std::string &value, const ListPlace &at) {
    if (value.empty()) at.bad(key + ": no value");
    if (key == "slide") f.slide = value;
    else if (key == "shows") f.shows = value;
    else if (key == "program") f.program = value;
    else if (key == "rows") f.rows = value;
    else if (key == "cols") f.cols = value;
    else if (key == "set") f.sets.push_back(value);
    else if (key == "size") f.size = value;
    else if (key == "cell") f.cell = value;
    else if (key == "title") f.title = value;
    else if (key == "backend") f.backend = value;
    else if (key == "plot") f.plot = value;
    else if (key == "values") f.values = value;
    else if (key == "diagram") f.diagram = value;
    else if (key == "pixel") {
        int x = -1, y = -1;
        if (!ll::parse_pair(value, ',', 6, &x, &y))
            at.bad("pixel = X,Y: two whole numbers, image coordinates (the top row is 0), not '" + value + "'");
        f.pixel = value;
    } else if (key == "shading") {
        if (value != "phong" && value != "gouraud") at.bad("shading = gouraud or phong, not '" + value + "'");
        f.shading = value;
    } else if (key == "aspect") {
        if (value != "pad" && value != "stretch") at.bad("aspect = stretch or pad, not '" + value + "'");
        f.aspect = value;
    } else if (key == "profile") {
        char *end = nullptr;
        const long row = std::strtol(value.c_str(), &end, 10);
        if (*end || row < 0 || row > 100000) at.bad("profile = a row of the image (a whole number, top row 0)");
        f.profile = static_cast<int>(row);
    } else at.bad("unknown key '" + key + "' (slide, shows, program, rows, cols, set, size, cell, title, backend, "
                  "plot, values, diagram, pixel, shading, profile, aspect)");
}

// A section read whole: its keys agree, and they give its kind.
void check_figure(Figure &f, const ListPlace &at) {
    const std::string name = "[" + f.name + "]: ";
    if (f.slide.empty() || f.shows.empty()) at.bad(name + "needs slide and shows");
    if (!f.plot.empty() + !f.diagram.empty() > 1) at.bad(name + "a plot or a diagram, not both");
    if (!f.plot.empty()) {
        if (!f.program.empty()) at.bad(name + "a plot is drawn by lightlab-figures itself: no program");
        f.kind = "plot";
    } else if (!f.diagram.empty()) {
        const auto &valid = ll::diagram_kinds();
        if (std::find(valid.begin(), valid.end(), f.diagram) == valid.end()) {
            std::string names;
            for (const std::string &k : valid) names += (names.empty() ? "" : ", ") + k;
            at.bad(name + "no diagram '" + f.diagram + "' (valid: " + names + ")");
        }
        if (ll::diagram_needs_pixel(f.diagram) && (f.program.empty() || f.pixel.empty()))
            at.bad(name + "diagram " + f.diagram + " is drawn from a pixel of a program: needs program and pixel");
        if (!ll::diagram_needs_pixel(f.diagram) && !(f.program.empty() && f.pixel.empty()))
            at.bad(name + "diagram " + f.diagram + " is schematic: no program nor pixel");
        f.kind = "diagram";
    } else {
        if (f.program.empty()) at.bad(name + "needs a program, a plot or a diagram");
        f.kind = f.rows.empty() && f.cols.empty() ? "program" : "sweep";
    }
    if (f.kind != "program" && (f.profile >= 0 || !f.shading.empty()))
        at.bad(name + "profile and shading are for a program's figure (no rows, cols, plot or diagram)");
    if (f.kind != "diagram" && !f.pixel.empty()) at.bad(name + "pixel is for a diagram drawn from a pixel");
    if ((f.kind == "plot" || f.kind == "diagram") && !f.aspect.empty())
        at.bad(name + "aspect is for a program's render or a sweep");
}

// The list: sections of key = value lines. Every mistake names its line.
std::vector<Figure> read_list(const std::string &path) {
    std::ifstream in(path);
    if (!in) throw Error(kUsageError, "--list " + path + ": cannot read it");
    std::vector<Figure> figures;
    std::string raw;
    ListPlace at{path, 0};
    while (std::getline(in, raw)) {
        at.line++;
        const std::string line = trim(raw);
        if (line.empty() || line[0] == '#') continue;
        if (line[0] == '[') {
            if (line.back() != ']' || line.size() < 3) at.bad("a section is [name]");
            Figure f;
            f.name = line.substr(1, line.size() - 2);
            for (char c : f.name)
                if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-'))
                    at.bad("[" + f.name + "]: a figure's name is letters, digits and '-' (it names its file)");
            for (const Figure &g : figures)
                if (g.name == f.name)
                    at.bad("[" + f.name + "]: a second figure of that name (the first is line " +
                           std::to_string(g.line) + ")");
            f.line = at.line;
            figures.push_back(f);
            continue;
        }
        const size_t eq = line.find('=');
        if (eq == std::string::npos) at.bad("not 'key = value' nor '[name]': " + line);
        if (figures.empty()) at.bad("a key before the first [name]");
        set_key(figures.back(), trim(line.substr(0, eq)), trim(line.substr(eq + 1)), at);
    }
    for (Figure &f : figures) check_figure(f, ListPlace{path, f.line});
    return figures;
}

// A registered program's figure: its slide title from its source's first
// comment line (` * name — "Title"`), what it shows from its "Shows:" lines.
Figure program_figure(const std::string &name, const std::string &source) {
    Figure f;
    f.name = name;
    f.program = name;
    f.kind = "program";
    std::ifstream in(source);
    std::string line, shows;
    bool in_shows = false;
    while (std::getline(in, line)) {
        if (f.slide.empty()) {
            const size_t a = line.find('"'), b = line.rfind('"');
            if (a != std::string::npos && b > a) f.slide = line.substr(a + 1, b - a - 1);
        }
        const size_t at = line.find("Shows:");
        if (at != std::string::npos) {
            in_shows = true;
            shows = trim(line.substr(at + 6));
            continue;
        }
        if (in_shows) {
            std::string t = trim(line);
            if (t.rfind("*/", 0) == 0) break;
            if (t.rfind("*", 0) == 0) t = trim(t.substr(1));
            if (t.empty()) break;
            shows += " " + t;
        }
        if (line.find("*/") != std::string::npos) break;
    }
    if (f.slide.empty()) f.slide = name;
    f.shows = shows.empty() ? "The program's own image." : shows;
    return f;
}

// The figure's command, as the gallery shows it (programs by name, in the
// build's bin/), and as it runs.
// `supersample` > 1: a program renders that many times larger (the
// caller averages it down); a sweep does it cell by cell itself.
std::vector<std::string> command(const Figure &f, const std::string &out, std::string backend, int supersample) {
    if (!f.backend.empty()) backend = f.backend;  // the figure needs that backend (Phong: the reference)
    std::vector<std::string> c;
    if (f.kind == "program") {
        int w = 0, h = 0;
        std::string size = f.size;
        if (supersample > 1 && ll::parse_pair(f.size, 'x', 9, &w, &h))
            size = std::to_string(w * supersample) + "x" + std::to_string(h * supersample);
        c = {f.program, "--backend", backend, "--size", size, "--quiet"};
        if (!f.shading.empty()) c.insert(c.end(), {"--shading", f.shading});
        if (!f.aspect.empty()) c.insert(c.end(), {"--aspect", f.aspect});
        for (const std::string &s : f.sets) c.insert(c.end(), {"--set", s});
        c.insert(c.end(), {"--output", out});
    } else if (f.kind == "diagram") {
        // The program on the reference, which explains the pixel: its image
        // (out) and its --explain-json (out + ".json").
        c = {f.program, "--backend", "reference", "--size", f.size, "--quiet"};
        for (const std::string &s : f.sets) c.insert(c.end(), {"--set", s});
        c.insert(c.end(), {"--explain", f.pixel, "--explain-json", out + ".json", "--output", out});
    } else {
        c = {"lightlab-sweep", f.program, "--backend", backend, "--cell", f.cell};
        if (supersample > 1) c.insert(c.end(), {"--supersample", std::to_string(supersample)});
        if (!f.aspect.empty()) c.insert(c.end(), {"--aspect", f.aspect});
        if (!f.rows.empty()) c.insert(c.end(), {"--rows", f.rows});
        if (!f.cols.empty()) c.insert(c.end(), {"--cols", f.cols});
        for (const std::string &s : f.sets) c.insert(c.end(), {"--set", s});
        if (!f.title.empty()) c.insert(c.end(), {"--title", f.title});
        c.insert(c.end(), {"--output", out});
    }
    return c;
}

std::string shell_quote(const std::string &s) {
    bool plain = !s.empty();
    for (char c : s) plain &= std::isalnum(static_cast<unsigned char>(c)) || std::strchr("-_./=,:", c);
    if (plain) return s;
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// The registered programs' executables (the registry's third field): an
// own project's programs are in its build, not beside lightlab-figures.
std::map<std::string, std::string> g_executables;

std::string program_path(const std::string &name) {
    auto it = g_executables.find(name);
    return it != g_executables.end() ? it->second : ll::beside_this_program(name);
}

void run(std::vector<std::string> argv, const std::string &what, const std::string &stdout_to = "") {
    if (argv[0] == "lightlab-sweep") {
        argv[0] = ll::beside_this_program(argv[0]);
        argv[1] = program_path(argv[1]);  // the program it sweeps
    } else {
        argv[0] = program_path(argv[0]);
    }
    if (ll::run_and_wait(argv[0], argv, stdout_to) != 0)
        throw Error(kRuntimeFailure, what + ": " + argv[0] + " failed (its message is above)");
}

// What the command line asks.
struct Run {
    std::string out = "figures", only, list, programs = LIGHTLAB_FIGURE_PROGRAMS;
    std::string backend = ll::default_mesa_backend();
    int supersample = 1;
    std::string size, cell, options;  // options: the ones given, for each figure's command
    std::vector<std::string> formats = {".png", ".svg", ".pdf"};
};

Run read_command_line(int argc, char **argv) {
    Run r;
    auto sized = [&r](const std::string &a, const std::string &v) {
        int w = 0, h = 0;
        ll::tool_size(a, v, 16384, "1200x1200", &w, &h);
        (a == "--size" ? r.size : r.cell) = v;
        r.options += " " + a + " " + v;
    };
    auto format = [&r](const std::string &, const std::string &v) {
        if (v == "all") r.formats = {".png", ".svg", ".pdf"};
        else if (v == "png" || v == "svg" || v == "pdf")
            r.formats = v == "png" ? std::vector<std::string>{".png"} : std::vector<std::string>{".png", "." + v};
        else throw Error(kUsageError, "--format " + v + ": png, svg, pdf or all (the drawn figures' files)");
        if (v != "all") r.options += " --format " + v;
    };
    ll::parse_tool_args(argc, argv, kUsage,
                        {{"--out", [&r](const std::string &, const std::string &v) { r.out = v; }},
                         {"--only", [&r](const std::string &, const std::string &v) { r.only = v; }},
                         {"--supersample",
                          [&r](const std::string &a, const std::string &v) {
                              r.supersample = ll::parse_whole_number(a, v, 1, 8);
                              r.options += " --supersample " + std::to_string(r.supersample);
                          }},
                         {"--size", sized},
                         {"--cell", sized},
                         {"--format", format},
                         {"--list", [&r](const std::string &, const std::string &v) { r.list = v; }},
                         {"--programs", [&r](const std::string &, const std::string &v) { r.programs = v; }},
                         {"--backend", [&r](const std::string &, const std::string &v) {
                              r.backend = ll::tool_backend(v);
                              r.options += " --backend " + r.backend;
                          }}});
    return r;
}

// The registry: 'name|source.c|executable' a program, 'list|figures.txt'
// the figure list (into *list).
std::vector<Figure> read_registry(const std::string &programs, std::string *list) {
    std::vector<Figure> figures;
    std::ifstream reg(programs);
    if (!reg) throw Error(kUsageError, "--programs " + programs + ": cannot read it");
    for (std::string line; std::getline(reg, line);) {
        std::vector<std::string> field;
        std::stringstream fields(line);
        for (std::string f; std::getline(fields, f, '|');) field.push_back(f);
        if (field.size() == 2 && field[0] == "list") {
            *list = field[1];
        } else if (field.size() == 2 || field.size() == 3) {
            figures.push_back(program_figure(field[0], field[1]));
            if (field.size() == 3) g_executables[field[0]] = field[2];
        } else if (!line.empty()) {
            throw Error(kUsageError, "--programs " + programs + ": '" + line +
                                         "' is not 'name|source|executable' nor 'list|file'");
        }
    }
    return figures;
}

// The figures to draw: the registry's programs, then the list's, at the
// sizes asked; --only's alone.
std::vector<Figure> figures_to_draw(const Run &r) {
    std::string registered_list;
    std::vector<Figure> figures = read_registry(r.programs, &registered_list);
    const std::string list = r.list.empty() ? registered_list : r.list;
    auto sized = [&](Figure f) {
        if (!r.size.empty() && f.kind == "program") f.size = r.size;
        if (!r.cell.empty() && f.kind == "sweep") f.cell = r.cell;
        return f;
    };
    for (Figure &f : figures) f = sized(f);
    for (const Figure &f : list.empty() ? std::vector<Figure>{} : read_list(list)) {
        for (const Figure &g : figures)
            if (g.name == f.name)
                throw Error(kUsageError, list + ":" + std::to_string(f.line) + ": [" + f.name +
                                             "]: a registered program has that name");
        figures.push_back(sized(f));
    }
    if (r.only.empty()) return figures;
    std::vector<Figure> one;
    for (const Figure &f : figures)
        if (f.name == r.only) one.push_back(f);
    if (one.empty()) {
        std::string names;
        for (const Figure &f : figures) names += (names.empty() ? "" : ", ") + f.name;
        throw Error(kUsageError, "--only " + r.only + ": no such figure (valid: " + names + ")");
    }
    return one;
}

// The command as the gallery shows it, writing `target`.
std::string shown_command(const Figure &f, const std::string &target, const Run &r) {
    std::vector<std::string> shown = command(f, target, r.backend, r.supersample);
    shown[0] = "build/bin/" + shown[0];
    std::string line;
    for (const std::string &a : shown) line += (line.empty() ? "" : " ") + shell_quote(a);
    return line;
}

// A diagram drawn from a pixel: the program on the reference explains it
// into hidden files beside the figure, gone once it is drawn.
std::string draw_pixel_diagram(const Figure &f, const Run &r, const std::string &what) {
    const std::string render = r.out + "/." + f.name + ".render.png";
    ll::DiagramPixel px{f.program, render, render + ".json", -1, -1};
    ll::parse_pair(f.pixel, ',', 6, &px.x, &px.y);  // read_list checked it
    try {
        run(command(f, render, r.backend, 1), what, "/dev/null");
        for (const std::string &ext : r.formats) ll::draw_diagram(f.diagram, px, r.out + "/" + f.name + ext, what);
    } catch (...) {
        std::remove(px.image.c_str());
        std::remove(px.explain_json.c_str());
        throw;
    }
    std::remove(px.image.c_str());
    std::remove(px.explain_json.c_str());
    return shown_command(f, "figures/." + f.name + ".render.png", r) + "  (then drawn by lightlab-figures: diagram " +
           f.diagram + ")";
}

// A program's render or a sweep; with a profile, the render and under it
// its row's values.
std::string draw_render(const Figure &f, const Run &r, const std::string &what) {
    const std::string file = f.name + ".png";
    run(command(f, r.out + "/" + file, r.backend, r.supersample), what);
    if (r.supersample > 1 && f.kind == "program")  // rendered larger: averaged down
        ll::write_image(ll::box_downsample(ll::read_image(r.out + "/" + file), r.supersample), r.out + "/" + file);
    std::string cmd = shown_command(f, "figures/" + file, r);
    if (f.profile < 0) return cmd;
    const std::string render = r.out + "/." + f.name + ".render.png";
    if (std::rename((r.out + "/" + file).c_str(), render.c_str()) != 0)
        throw Error(kRuntimeFailure, what + ": cannot rename its render");
    try {
        const std::string title =
            f.title.empty() ? "Intensidade ao longo da linha " + std::to_string(f.profile) : f.title;
        for (const std::string &ext : r.formats)
            ll::draw_profile(render, f.profile, title, r.out + "/" + f.name + ext, what);
    } catch (...) {
        std::remove(render.c_str());
        throw;
    }
    std::remove(render.c_str());
    return cmd + "  (then drawn by lightlab-figures: the profile of row " + std::to_string(f.profile) + ")";
}

// Draws figure f into r.out; what runs it, as the gallery says.
std::string draw_figure(const Figure &f, const Run &r) {
    const std::string what = "figure " + f.name;
    if (f.kind == "plot") {
        // Drawn here, as PNG for the gallery and as SVG and PDF.
        for (const std::string &ext : r.formats) ll::draw_plot(f.plot, f.values, r.out + "/" + f.name + ext, what);
        return "(drawn by lightlab-figures: plot " + f.plot + (f.values.empty() ? "" : " of " + f.values) + ")";
    }
    if (f.kind == "diagram" && f.program.empty()) {
        for (const std::string &ext : r.formats) ll::draw_diagram(f.diagram, {}, r.out + "/" + f.name + ext, what);
        return "(drawn by lightlab-figures: diagram " + f.diagram + ")";
    }
    if (f.kind == "diagram") return draw_pixel_diagram(f, r, what);
    return draw_render(f, r, what);
}

// Figure f's entry in manifest.json (the i-th) and in the gallery.
void add_entry(const Figure &f, size_t i, const std::string &cmd, const Run &r, std::string *manifest,
               std::string *gallery) {
    const std::string file = f.name + ".png";
    const bool drawn = f.kind == "plot" || f.kind == "diagram" || f.profile >= 0;
    std::string vector, links;
    for (const std::string &ext : r.formats) {
        if (ext == ".png" || !drawn) continue;
        vector += std::string(vector.empty() ? ", \"vector\": [" : ", ") + ll::json_quoted(f.name + ext);
        links += std::string(links.empty() ? "<p>" : " · ") + "<a href=\"" + ll::html_escaped(f.name + ext) + "\">" +
                 (ext == ".svg" ? "SVG" : "PDF") + "</a>";
    }
    if (!vector.empty()) vector += "]";
    if (!links.empty()) links += "</p>";
    const std::string alone = "build/bin/lightlab-figures --only " + f.name + r.options;
    *manifest += std::string(i ? "," : "") + "\n  {\"file\": " + ll::json_quoted(file) +
                 ", \"name\": " + ll::json_quoted(f.name) + ", \"slide\": " + ll::json_quoted(f.slide) +
                 ", \"kind\": " + ll::json_quoted(f.kind) + ", \"shows\": " + ll::json_quoted(f.shows) +
                 ", \"command\": " + ll::json_quoted(alone) + ", \"renders\": " + ll::json_quoted(cmd) + vector + "}";
    *gallery += "<figure id=\"" + ll::html_escaped(f.name) + "\">\n<a href=\"" + ll::html_escaped(file) +
                "\"><img src=\"" + ll::html_escaped(file) + "\" alt=\"" + ll::html_escaped(f.slide) +
                "\"></a>\n<figcaption><h2>" + ll::slide_text_html(f.slide) + "</h2>\n<p>" +
                ll::slide_text_html(f.shows) + "</p>\n<pre>" + ll::html_escaped(alone) + "</pre>\n" +
                "<details><summary>what it runs</summary><pre>" + ll::html_escaped(cmd) + "</pre></details>" + links +
                "</figcaption>\n</figure>\n";
}

// DIR/index.html: the gallery's `count` figures.
void write_gallery(const std::string &out, size_t count, const std::string &gallery) {
    ll::write_text_file(out + "/index.html",
               "<!DOCTYPE html>\n<html lang=\"pt-BR\">\n<head>\n<meta charset=\"utf-8\">\n"
               "<title>Modelos de Iluminação: as figuras</title>\n<style>\n"
               "body{font-family:'DejaVu Sans',sans-serif;margin:2em;background:#fafafa;color:#222}\n"
               "main{display:grid;grid-template-columns:repeat(auto-fill,minmax(420px,1fr));gap:1.5em}\n"
               "figure{margin:0;background:#fff;border:1px solid #ddd;padding:1em}\n"
               "img{max-width:100%;height:auto;display:block;margin:auto}\n"
               "h2{font-size:1.05em;margin:.6em 0 .3em}\n"
               "pre{white-space:pre-wrap;font-size:.8em;background:#f3f3f3;padding:.4em}\n"
               "</style>\n</head>\n<body>\n<h1>Modelos de Iluminação e Métodos para Rendering de "
               "Superfície: as figuras</h1>\n<p>" +
                   std::to_string(count) +
                   " figures, each regenerated alone by the command under it (from the project's "
                   "root, after the build). manifest.json lists them.</p>\n<main>\n" +
                   gallery +
                   "</main>\n<script>\n"
                   "// For tests/gallery.sh in headless Chromium: how many images loaded.\n"
                   "window.addEventListener('load', function () {\n"
                   "  var imgs = document.images, ok = 0, bad = [];\n"
                   "  for (var i = 0; i < imgs.length; i++)\n"
                   "    if (imgs[i].complete && imgs[i].naturalWidth > 0) ok++; else bad.push(imgs[i].getAttribute('src'));\n"
                   "  document.body.setAttribute('data-images', ok + ' of ' + imgs.length + ' loaded');\n"
                   "  if (bad.length) console.error('images that did not load: ' + bad.join(', '));\n"
                   "});\n</script>\n</body>\n</html>\n",
               out + "/index.html");
}

}  // namespace

int main(int argc, char **argv) {
    ll::set_program_name(argv[0]);
    ll::guarded([&] {
        const Run r = read_command_line(argc, argv);
        const std::vector<Figure> figures = figures_to_draw(r);
        if (mkdir(r.out.c_str(), 0755) != 0 && errno != EEXIST)
            throw Error(kRuntimeFailure, "--out " + r.out + ": cannot make it (" + std::strerror(errno) + ")");
        std::string manifest = "[", gallery;
        for (size_t i = 0; i < figures.size(); i++) {
            const std::string cmd = draw_figure(figures[i], r);
            add_entry(figures[i], i, cmd, r, &manifest, &gallery);
            std::printf("lightlab-figures: %s\n", (r.out + "/" + figures[i].name + ".png").c_str());
        }
        std::fflush(stdout);
        if (!r.only.empty()) return;
        ll::write_text_file(r.out + "/manifest.json", manifest + "\n]\n", r.out + "/manifest.json");
        write_gallery(r.out, figures.size(), gallery);
        std::printf("lightlab-figures: %zu figures, manifest.json and index.html in %s\n", figures.size(),
                    r.out.c_str());
    });
    return 0;
}
