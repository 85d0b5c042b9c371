// The tea set: glutSolidTeapot, glutSolidTeacup, glutSolidTeaspoon and their
// wire forms. Newell's patches (teapot_data.h, teaset_data.h) evaluated on a
// grid with freeglut 3.4's arithmetic and layout, so that the vertices,
// normals, texture coordinates, indices and draw calls are freeglut's bit
// for bit (tests/test_geometry.cpp records both). All in float, every
// product and sum separate (the runtime is built with -ffp-contract=off), in
// this order:
//   - Bernstein weights for t = s/(n-1): B(t) = ((1-t)^3, 3t(1-t)^2,
//     3t^2(1-t), t^3) and their derivatives;
//   - a patch's control net in GL's axes (y up), scaled: ((X*s)/2,
//     ((Z - z0)*s)/2, (-Y*s)/2) for the net's (X, Y, Z), with z0 the
//     object's lift (1.575 teapot, 1.5121 teacup, -0.0315 teaspoon) and s
//     the size (divided by 2.5 for the teacup and the teaspoon);
//   - grid point (u, v): each net row i summed over its columns with the
//     weights of v, then the rows with the weights of u; the two tangents
//     likewise, with one derivative each; the normal is their cross product
//     over its length (float sum of squares, double square root);
//   - teapot only: the first row of the lid's top patch has the normal
//     (0, 1, 0), the bottom's (0, -1, 0) (the patches close to a point there);
//   - teapot and teacup: patches 0-5 are copied turned by 90, 180 and 270
//     degrees about y, the others mirrored in z (rows reversed, to keep their
//     winding); the teaspoon's patches are drawn once each.
#include "geometry.h"
#include "teapot_data.h"
#include "teaset_data.h"

#include <array>
#include <charconv>
#include <cmath>

namespace ll {
namespace {

constexpr int kSolidGrid = 8, kWireGrid = 10;

// A control net: 16 points in the data's axes (Z up), row by row.
using Net = std::array<std::array<float, 3>, 16>;

// One object of the tea set, as freeglut draws it.
struct Object {
    std::vector<Net> nets;  // freeglut's input patches, in its order
    float z_offset;         // z0 above
    bool turned;            // patches 0-5 turned four ways, the rest mirrored
    bool closing_normals;   // the teapot's lid-top and bottom normals
};

Object teapot_object() {
    Object o{{}, 1.575f, true, true};
    for (const auto &patch : teapot::kPatches) {
        Net net;
        for (int k = 0; k < 16; k++)
            for (int c = 0; c < 3; c++) net[k][c] = teapot::kPoints[patch[k]][c];
        o.nets.push_back(net);
    }
    return o;
}

// freeglut's teacup and teaspoon are Newell's archive in GLUT's teapot units:
// the archive's teapot is GLUT's divided by 3.525 (its rim at 0.397163, not
// 1.4), so each number is multiplied by 3.525 and, as freeglut's table has
// it, rounded to 5 decimals (the decimal, not a double, goes to float).
float glut_units(double archive) {
    char text[32];
    const auto printed = std::to_chars(text, text + sizeof text, 3.525 * archive, std::chars_format::fixed, 5);
    float value = 0.0f;
    std::from_chars(text, printed.ptr, value);
    return value;
}

// The teacup: freeglut keeps one quadrant (the first patch of each of the
// data's groups of four: rim, walls and foot) and the handle's first half,
// and turns Newell's Y-up data to Z-up: (X, Z, Y).
Object teacup_object() {
    constexpr int kKept[] = {0, 4, 8, 14, 18, 22, 12};  // the handle (12) last: it is the mirrored one
    Object o{{}, 1.5121f, true, false};
    for (int patch : kKept) {
        Net net;
        for (int k = 0; k < 16; k++) {
            const double *p = teaset::kCupPoints[teaset::kCupPatches[patch][k]];
            net[k] = {glut_units(p[0]), glut_units(p[2]), glut_units(p[1])};
        }
        o.nets.push_back(net);
    }
    return o;
}

// The teaspoon: all 16 patches in the data's axes, rows in reverse order,
// the second pair of the tip's four swapped; and where the four tip patches
// meet at the spoon's end (the data's row 0 of patches 0-3), freeglut puts
// every point on x = 0, closing the data's gap of 0.0002 there.
Object teaspoon_object() {
    constexpr int kOrder[] = {0, 1, 3, 2, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
    Object o{{}, -0.0315f, false, false};
    for (int patch : kOrder) {
        Net net;
        for (int row = 0; row < 4; row++)
            for (int col = 0; col < 4; col++) {
                const double *p = teaset::kSpoonPoints[teaset::kSpoonPatches[patch][4 * (3 - row) + col]];
                const bool tip = patch < 4 && row == 3;
                net[4 * row + col] = {tip ? 0.0f : glut_units(p[0]), glut_units(p[1]), glut_units(p[2])};
            }
        o.nets.push_back(net);
    }
    return o;
}

struct Weights {
    float b[4], d[4];
};
Weights weights(int s, int n) {
    const float x = static_cast<float>(s) / (static_cast<float>(n) - 1.0f);
    const float ix = 1.0f - x, ii = ix * ix, xx = x * x;
    return {{ix * ii, (3.0f * x) * ii, (3.0f * xx) * ix, x * xx},
            {-3.0f * ii, 3.0f * ii - (6.0f * x) * ix, (6.0f * x) * ix - 3.0f * xx, 3.0f * xx}};
}

struct V3 {
    float x = 0.0f, y = 0.0f, z = 0.0f;
};
void add_scaled(V3 &acc, float w, const V3 &p) {
    acc.x += w * p.x;
    acc.y += w * p.y;
    acc.z += w * p.z;
}

// What an object of one grid keeps between calls, as freeglut's does.
struct Cache {
    bool initialised = false;
    float scale = 0.0f;
    Mesh mesh;
};

// One patch's n x n points (and, when `normals`, their unit normals).
void evaluate(const Net &net, float z_offset, float scale, int n, std::vector<GLfloat> &v,
              std::vector<GLfloat> *normals) {
    V3 cp[4][4];
    for (int k = 0; k < 16; k++) {
        const auto &p = net[k];
        cp[k / 4][k % 4] = {(p[0] * scale) / 2.0f, ((p[2] - z_offset) * scale) / 2.0f, ((-p[1]) * scale) / 2.0f};
    }
    for (int u = 0; u < n; u++) {
        const Weights wu = weights(u, n);
        for (int w = 0; w < n; w++) {
            const Weights wv = weights(w, n);
            V3 point, t1, t2;
            for (int i = 0; i < 4; i++) {
                V3 a0, a1;
                for (int j = 0; j < 4; j++) {
                    add_scaled(a0, wv.b[j], cp[i][j]);
                    add_scaled(a1, wv.d[j], cp[i][j]);
                }
                add_scaled(point, wu.b[i], a0);
                add_scaled(t1, wu.b[i], a1);
                add_scaled(t2, wu.d[i], a0);
            }
            v.insert(v.end(), {point.x, point.y, point.z});
            if (!normals) continue;
            const float nx = t1.y * t2.z - t1.z * t2.y, ny = t1.z * t2.x - t1.x * t2.z, nz = t1.x * t2.y - t1.y * t2.x;
            const float length = static_cast<float>(std::sqrt(static_cast<double>((nx * nx + ny * ny) + nz * nz)));
            normals->insert(normals->end(), {nx / length, ny / length, nz / length});
        }
    }
}

// The copies of the block of n*n points starting at `first` (3 floats each).
void copy_block(std::vector<GLfloat> &a, size_t first, int n, bool turned) {
    const size_t count = static_cast<size_t>(n) * static_cast<size_t>(n);
    if (turned) {
        for (int turn = 1; turn <= 3; turn++)
            for (size_t k = 0; k < count; k++) {
                const float x = a[first + 3 * k], y = a[first + 3 * k + 1], z = a[first + 3 * k + 2];
                if (turn == 1) a.insert(a.end(), {z, y, -x});
                if (turn == 2) a.insert(a.end(), {-x, y, -z});
                if (turn == 3) a.insert(a.end(), {-z, y, x});
            }
        return;
    }
    for (int u = n - 1; u >= 0; u--)
        for (int w = 0; w < n; w++) {
            const size_t k = first + 3 * (static_cast<size_t>(u) * n + w);
            a.insert(a.end(), {a[k], a[k + 1], -a[k + 2]});
        }
}

Mesh &evaluate_object(Cache &cache, const Object &object, float scale, int n, bool solid) {
    Mesh &m = cache.mesh;
    if (cache.initialised && scale == cache.scale) return m;
    const bool first_call = !cache.initialised;
    m.vertices.clear();
    for (size_t p = 0; p < object.nets.size(); p++) {
        const size_t first_vertex = m.vertices.size(), first_normal = m.normals.size();
        evaluate(object.nets[p], object.z_offset, scale, n, m.vertices, first_call ? &m.normals : nullptr);
        if (first_call && object.closing_normals && (p == 3 || p == 5))  // the lid's top and the bottom close to a point
            for (int w = 0; w < n; w++) {
                const size_t k = first_normal + 3 * static_cast<size_t>(w);
                m.normals[k] = 0.0f, m.normals[k + 1] = p == 3 ? 1.0f : -1.0f, m.normals[k + 2] = 0.0f;
            }
        if (!object.turned) continue;
        copy_block(m.vertices, first_vertex, n, p < 6);
        if (first_call) copy_block(m.normals, first_normal, n, p < 6);
    }
    cache.scale = scale;
    if (!first_call) return m;
    cache.initialised = true;
    const int blocks = static_cast<int>(m.vertices.size() / 3) / (n * n);
    if (solid) {
        for (int b = 0; b < blocks; b++)
            for (int r = 0; r < n; r++)
                for (int c = 0; c < n; c++)
                    m.texcoords.insert(m.texcoords.end(), {static_cast<float>(r) / (static_cast<float>(n) - 1.0f),
                                                           static_cast<float>(c) / (static_cast<float>(n) - 1.0f)});
        for (int b = 0; b < blocks; b++)
            for (int r = 0; r + 1 < n; r++)
                for (int c = 0; c + 1 < n; c++) {
                    const int a = b * n * n + r * n + c, d = a + n;
                    for (int i : {a, d, d + 1, a, d + 1, a + 1}) m.indices.push_back(static_cast<GLushort>(i));
                }
        m.draws.push_back({GL_TRIANGLES, true, 0, static_cast<GLsizei>(m.indices.size())});
        return m;
    }
    // Wire: every line of constant v of every patch, then every line of constant u.
    for (int b = 0; b < blocks; b++)
        for (int c = 0; c < n; c++)
            for (int r = 0; r < n; r++) m.indices.push_back(static_cast<GLushort>(b * n * n + r * n + c));
    for (int b = 0; b < blocks; b++)
        for (int r = 0; r < n; r++)
            for (int c = 0; c < n; c++) m.indices.push_back(static_cast<GLushort>(b * n * n + r * n + c));
    for (int k = 0; k < 2 * blocks * n; k++) m.draws.push_back({GL_LINE_STRIP, true, k * n, n});
    return m;
}

}  // namespace

// freeglut's caches live as long as the program (never destroyed: a solid
// drawn from an atexit handler still finds its cache).
#define LL_TEASET(name, object, divisor, grid, solid)                              \
    const Mesh &name(GLfloat size) {                                                \
        static const Object &o = *new Object(object());                             \
        static Cache &cache = *new Cache;                                           \
        return evaluate_object(cache, o, size / (divisor), grid, solid);            \
    }
LL_TEASET(solid_teapot, teapot_object, 1.0f, kSolidGrid, true)
LL_TEASET(wire_teapot, teapot_object, 1.0f, kWireGrid, false)
LL_TEASET(solid_teacup, teacup_object, 2.5f, kSolidGrid, true)
LL_TEASET(wire_teacup, teacup_object, 2.5f, kWireGrid, false)
LL_TEASET(solid_teaspoon, teaspoon_object, 2.5f, kSolidGrid, true)
LL_TEASET(wire_teaspoon, teaspoon_object, 2.5f, kWireGrid, false)
#undef LL_TEASET

}  // namespace ll
