// The window's parameter panel: F1 opens it over the scene. It lists the GL
// state the program sets (parameters.h's table: lights, materials, the
// light model, the shade model, the enables), one row per number, with the
// slide's symbol and the value now. Up and Down choose a row, Left and
// Right change it (as --set would, so the image updates at once), R goes
// back to where the panel started, P prints the --set command line that
// renders this view headless, and F1 or Esc closes it. The panel is drawn
// in its own state, every attribute pushed and popped around it: the
// program's state is untouched.
#include "panel.h"
#include "base/errors.h"
#include "dispatch/dispatch.h"
#include "parameters.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace ll {

namespace {

bool g_open = false;
int g_selected = 0;

struct Row {
    State state;
    int component;  // which number of the value
};

std::vector<Row> rows() {
    std::vector<Row> out;
    for (const State &st : used_states())
        for (int k = 0; k < state_components(st); k++) out.push_back({st, k});
    return out;
}

bool is_colour(const ParamInfo &p) {
    return p.components == 4 && p.pname != GL_POSITION;
}

// "GL_LIGHT0.GL_DIFFUSE g": the number a row changes.
std::string row_label(const Row &r) {
    const ParamInfo &p = *r.state.info;
    std::string label = state_name(r.state);
    if (p.components > 1) {
        const char *names = is_colour(p) ? "rgba" : "xyzw";
        label += std::string(" ") + names[r.component];
    }
    return label;
}

// The symbol in the bitmap font's Latin-1: Greek letters by name.
std::string latin1(const std::string &utf8) {
    std::string out;
    for (size_t i = 0; i < utf8.size(); i++) {
        const unsigned char c = static_cast<unsigned char>(utf8[i]);
        if (c < 0x80) {
            out += static_cast<char>(c);
        } else if ((c & 0xE0) == 0xC0 && i + 1 < utf8.size()) {
            const unsigned cp = ((c & 0x1Fu) << 6) | (static_cast<unsigned char>(utf8[++i]) & 0x3Fu);
            if (cp < 0x100) out += static_cast<char>(cp);
            else if (cp == 0x3B8) out += "theta";
            else if (cp == 0x3C6) out += "phi";
            else out += '?';
        } else {
            out += '?';
            while (i + 1 < utf8.size() && (static_cast<unsigned char>(utf8[i + 1]) & 0xC0) == 0x80) i++;
        }
    }
    return out;
}

// One step of a row's number, in `direction` (+1 or -1), within GL's range
// (colours within the slide's 0..1).
float stepped(const ParamInfo &p, float v, int direction) {
    if (p.kind == ParamKind::Capability || p.components == 0 || (p.lo == 0 && p.hi == 1 && p.components == 1))
        return v;  // toggles: see change()
    double step = 0.05, lo = p.lo, hi = p.hi;
    if (is_colour(p)) lo = 0, hi = 1;
    if (p.pname == GL_POSITION || p.pname == GL_SPOT_DIRECTION) step = 0.25;
    if (p.pname == GL_SPOT_EXPONENT) step = 1;
    if (p.pname == GL_SHININESS || p.pname == GL_SPOT_CUTOFF) step = 5;
    if (p.kind == ParamKind::Light && p.pname == GL_SPOT_CUTOFF) {
        if (v == 180) return direction < 0 ? 90.0f : 180.0f;
        if (v >= 90 && direction > 0) return 180.0f;
    }
    // Rounded to 6 decimals: 0.65 + 0.05 is 0.7, as the --set line prints it.
    double n = std::round((static_cast<double>(v) + direction * step) * 1e6) / 1e6;
    if (n < lo) n = lo;
    if (n > hi) n = hi;
    return static_cast<float>(n);
}

void change(const Row &r, int direction) {
    const ParamInfo &p = *r.state.info;
    float v[4];
    state_value(r.state, v);
    if (p.kind == ParamKind::Capability || (p.lo == 0 && p.hi == 1 && p.components == 1)) {
        v[0] = v[0] != 0 ? 0.0f : 1.0f;
    } else if (p.kind == ParamKind::ShadeModel) {
        v[0] = static_cast<float>(v[0] == GL_FLAT ? GL_SMOOTH : GL_FLAT);
    } else if (p.pname == GL_LIGHT_MODEL_COLOR_CONTROL) {
        v[0] = static_cast<float>(v[0] == GL_SINGLE_COLOR ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    } else {
        const float before = v[r.component];
        v[r.component] = stepped(p, before, direction);
        if (v[r.component] == before) return;
    }
    panel_set(r.state, v);
}

// The row's value as the panel shows it: the one number it changes.
std::string shown_value(const Row &r) {
    float v[4];
    state_value(r.state, v);
    const std::string all = value_text(r.state, v);
    if (r.state.info->components <= 1) return all;
    size_t start = 0;
    for (int k = 0; k < r.component; k++) start = all.find(',', start) + 1;
    return all.substr(start, all.find(',', start) - start);
}

void text(int x, int y, const std::string &s) {
    gl.RasterPos2i(x, y);
    glutBitmapString(GLUT_BITMAP_8_BY_13, reinterpret_cast<const unsigned char *>(s.c_str()));
}

std::string padded(std::string s, size_t width) {
    if (s.size() < width) s.append(width - s.size(), ' ');
    return s;
}

}  // namespace

bool panel_open() { return g_open; }

void panel_key(PanelKey key) {
    const std::vector<Row> r = rows();
    const int n = static_cast<int>(r.size());
    switch (key) {
        case PanelKey::Toggle:
            g_open = !g_open;
            break;
        case PanelKey::Close:
            g_open = false;
            break;
        case PanelKey::Up:
            if (n) g_selected = (g_selected + n - 1) % n;
            break;
        case PanelKey::Down:
            if (n) g_selected = (g_selected + 1) % n;
            break;
        case PanelKey::Left:
        case PanelKey::Right:
            if (n) change(r[std::min(g_selected, n - 1)], key == PanelKey::Right ? 1 : -1);
            break;
        case PanelKey::Reset:
            panel_reset();
            break;
        case PanelKey::Print: {
            const std::string sets = set_command_line();
            std::printf("%s%s%s\n", program_name().c_str(), sets.empty() ? "" : " ", sets.c_str());
            std::fflush(stdout);
            return;  // the view does not change
        }
    }
    glutPostRedisplay();
}

void panel_draw(int width, int height) {
    const std::vector<Row> r = rows();
    if (g_selected >= static_cast<int>(r.size())) g_selected = r.empty() ? 0 : static_cast<int>(r.size()) - 1;
    const int line = 15, left = 8, top = 8;
    const int fits = std::max(1, (height - 2 * top) / line - 2);
    const int count = static_cast<int>(r.size());
    const int first = std::max(0, std::min(g_selected - fits / 2, count - fits));
    const int shown = std::min(fits, count);
    // The values first: drawing changes GL state (in its own pushed copy).
    std::vector<std::string> lines;
    for (int i = 0; i < shown; i++) {
        const Row &row = r[first + i];
        lines.push_back(padded(row_label(row), 36) + padded(latin1(row.state.info->symbol), 15) + shown_value(row));
    }

    gl.PushAttrib(GL_ALL_ATTRIB_BITS);
    gl.PushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    gl.MatrixMode(GL_TEXTURE);
    gl.PushMatrix();
    gl.LoadIdentity();
    gl.MatrixMode(GL_PROJECTION);
    gl.PushMatrix();
    gl.LoadIdentity();
    gl.Ortho(0, width, height, 0, -1, 1);  // y down, in pixels
    gl.MatrixMode(GL_MODELVIEW);
    gl.PushMatrix();
    gl.LoadIdentity();
    gl.Viewport(0, 0, width, height);
    for (GLenum cap : {GL_LIGHTING, GL_DEPTH_TEST, GL_FOG, GL_TEXTURE_1D, GL_TEXTURE_2D, GL_CULL_FACE, GL_ALPHA_TEST,
                       GL_STENCIL_TEST, GL_SCISSOR_TEST, GL_COLOR_LOGIC_OP, GL_POLYGON_STIPPLE, GL_COLOR_MATERIAL,
                       GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE2, GL_CLIP_PLANE3, GL_CLIP_PLANE4,
                       GL_CLIP_PLANE5})
        gl.Disable(cap);
    gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.Enable(GL_BLEND);
    gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);

    const std::string title = "F1 close  Up/Down choose  Left/Right change  R reset  P print --set";
    const int box_w = std::min(width - 2 * left, 8 * 68 + 16);
    const int box_h = (shown + 2) * line + 8;
    gl.Color4f(0.0f, 0.0f, 0.0f, 0.78f);
    gl.Rectf(static_cast<GLfloat>(left), static_cast<GLfloat>(top), static_cast<GLfloat>(left + box_w),
             static_cast<GLfloat>(top + box_h));
    gl.Color4f(1.0f, 0.85f, 0.3f, 1.0f);
    text(left + 8, top + line, title);
    if (r.empty()) {
        gl.Color4f(1.0f, 1.0f, 1.0f, 1.0f);
        text(left + 8, top + 2 * line + 4, "the program has set no lighting state yet");
    }
    for (int i = 0; i < shown; i++) {
        const int k = first + i;
        const int y = top + (i + 2) * line + 4;
        if (k == g_selected) {
            gl.Color4f(0.2f, 0.35f, 0.8f, 0.9f);
            gl.Rectf(static_cast<GLfloat>(left + 4), static_cast<GLfloat>(y - line + 3),
                     static_cast<GLfloat>(left + box_w - 4), static_cast<GLfloat>(y + 3));
        }
        gl.Color4f(1.0f, 1.0f, 1.0f, 1.0f);
        text(left + 8, y, lines[i]);
    }

    gl.MatrixMode(GL_MODELVIEW);
    gl.PopMatrix();
    gl.MatrixMode(GL_PROJECTION);
    gl.PopMatrix();
    gl.MatrixMode(GL_TEXTURE);
    gl.PopMatrix();
    gl.PopClientAttrib();
    gl.PopAttrib();
    gl.GetError();  // none of the panel's reaches the program's glGetError
}

}  // namespace ll
