// freeglut's polyhedra: the five Platonic solids, the rhombic dodecahedron
// and the Sierpinski sponge, as freeglut 3.4 sends them to GL.
//
// Each solid is a table of corners and a list of faces, every face with one
// normal. The corners are the usual closed forms (phi, 1/sqrt 5, ...),
// computed in double and rounded to float; the faces, the order of their
// corners and the normals are what freeglut draws (tests/trace records
// freeglut's calls, and geometry.freeglut compares them with these bit for
// bit). freeglut gives each corner of a face the face's normal, so the
// polyhedra are flat-shaded whatever glShadeModel says.
//
// Not every normal is of length 1: the icosahedron's are 0.957 long and
// eight of the rhombic dodecahedron's 0.707 (see below). Under lighting that
// darkens those faces unless the program enables GL_NORMALIZE, in freeglut
// and in lightlab alike.
#include "geometry.h"

#include "base/errors.h"

#include <array>
#include <cmath>
#include <string>

namespace ll {

namespace {

struct Vec3 {
    double x, y, z;
};

struct Polyhedron {
    std::vector<Vec3> corners;
    std::vector<std::vector<int>> faces;  // corner numbers, in freeglut's order
    std::vector<Vec3> normals;            // one per face
};

// 0 − a rather than −a: a zero stays +0, as in freeglut's tables (the
// trace compares the bits, sign included).
Vec3 neg(Vec3 a) { return {0 - a.x, 0 - a.y, 0 - a.z}; }
Vec3 sub(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

const double kSqrt5 = std::sqrt(5.0);
const double kPhi = (1 + kSqrt5) / 2;  // the golden ratio, 1.618...

// The tetrahedron, corners in freeglut's order (the sponge recurses in it):
// one corner on +x, the other three at x = -1/3 around the x axis.
const Polyhedron &tetrahedron() {
    static const Polyhedron p = [] {
        const double a = 1.0 / 3, b = std::sqrt(8.0) / 3, c = std::sqrt(2.0) / 3, d = std::sqrt(2.0 / 3);
        Polyhedron t;
        t.corners = {{1, 0, 0}, {-a, b, 0}, {-a, -c, d}, {-a, -c, -d}};
        t.faces = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};
        // Face k leaves out corner k and faces away from it: its normal is
        // minus that corner (the tetrahedron is centred on the origin).
        for (int k = 0; k < 4; k++) t.normals.push_back(neg(t.corners[k]));
        return t;
    }();
    return p;
}

// The octahedron: the six unit points on the axes; each face's normal
// points at its centre, (±1, ±1, ±1)/sqrt 3.
const Polyhedron &octahedron() {
    static const Polyhedron p = [] {
        Polyhedron o;
        o.corners = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {-1, 0, 0}};
        o.faces = {{0, 1, 2}, {0, 3, 1}, {0, 2, 4}, {0, 4, 3}, {5, 2, 1}, {5, 1, 3}, {5, 4, 2}, {5, 3, 4}};
        const double s = 1 / std::sqrt(3.0);
        for (const auto &f : o.faces) {
            const Vec3 &a = o.corners[f[0]], &b = o.corners[f[1]], &c = o.corners[f[2]];
            o.normals.push_back({(a.x + b.x + c.x) * s, (a.y + b.y + c.y) * s, (a.z + b.z + c.z) * s});
        }
        return o;
    }();
    return p;
}

// The dodecahedron: the cube's corners (±1, ±1, ±1) and the twelve points
// (0, ±phi, ±1/phi) with their cyclic permutations; radius sqrt 3. Its face
// normals are the unit vectors (0, ±1, ±phi)/sqrt(1 + phi²), cyclically:
// (0, ±0.526, ±0.851).
const Polyhedron &dodecahedron() {
    static const Polyhedron p = [] {
        const double f = kPhi, g = 1 / kPhi;
        const double n1 = std::sqrt((5 - kSqrt5) / 10), n2 = std::sqrt((5 + kSqrt5) / 10);
        Polyhedron d;
        d.corners = {{0, f, g},   {-1, 1, 1},  {-g, 0, f},  {g, 0, f},    {1, 1, 1},    {0, f, -g},  {1, 1, -1},
                     {g, 0, -f},  {-g, 0, -f}, {-1, 1, -1}, {0, -f, g},   {1, -1, 1},   {-1, -1, 1}, {0, -f, -g},
                     {-1, -1, -1}, {1, -1, -1}, {f, -g, 0}, {f, g, 0},    {-f, g, 0},   {-f, -g, 0}};
        d.faces = {{0, 1, 2, 3, 4},     {5, 6, 7, 8, 9},     {10, 11, 3, 2, 12},  {13, 14, 8, 7, 15},
                   {3, 11, 16, 17, 4},  {2, 1, 18, 19, 12},  {7, 6, 17, 16, 15},  {8, 14, 19, 18, 9},
                   {17, 6, 5, 0, 4},    {16, 11, 10, 13, 15}, {18, 1, 0, 5, 9},   {19, 14, 13, 10, 12}};
        d.normals = {{0, n1, n2},  {0, n1, -n2},  {0, -n1, n2}, {0, -n1, -n2}, {n2, 0, n1},  {-n2, 0, n1},
                     {n2, 0, -n1}, {-n2, 0, -n1}, {n1, n2, 0},  {n1, -n2, 0},  {-n1, n2, 0}, {-n1, -n2, 0}};
        return d;
    }();
    return p;
}

// The icosahedron: two poles on the x axis and two rings of five at
// x = ±1/sqrt 5; radius 1. freeglut's normal of face (a, b, c) is the
// cross product (b − a) × (c − a), not normalised: 0.957 long, twice the
// face's area.
const Polyhedron &icosahedron() {
    static const Polyhedron p = [] {
        const double a = 1 / kSqrt5, b = 2 / kSqrt5, c = (1 - a) / 2, d = (1 + a) / 2;
        const double e = std::sqrt((5 + kSqrt5) / 10), f = std::sqrt((5 - kSqrt5) / 10);
        Polyhedron ico;
        ico.corners = {{1, 0, 0},  {a, b, 0},   {a, c, e},   {a, -d, f},  {a, -d, -f},  {a, c, -e},
                       {-a, d, f}, {-a, -c, e}, {-a, -b, 0}, {-a, -c, -e}, {-a, d, -f}, {-1, 0, 0}};
        ico.faces = {{0, 1, 2},  {0, 2, 3},  {0, 3, 4},   {0, 4, 5},  {0, 5, 1},  {1, 6, 2},  {2, 7, 3},
                     {3, 8, 4},  {4, 9, 5},  {5, 10, 1},  {1, 10, 6}, {2, 6, 7},  {3, 7, 8},  {4, 8, 9},
                     {5, 9, 10}, {11, 10, 9}, {11, 6, 10}, {11, 7, 6}, {11, 8, 7}, {11, 9, 8}};
        for (const auto &t : ico.faces)
            ico.normals.push_back(
                cross(sub(ico.corners[t[1]], ico.corners[t[0]]), sub(ico.corners[t[2]], ico.corners[t[0]])));
        return ico;
    }();
    return p;
}

// The rhombic dodecahedron: two apexes on the z axis, four corners around
// the equator and eight at z = ±1/2. The four equatorial faces have unit
// normals; freeglut gives the eight faces around the apexes (±sqrt2/4,
// ±sqrt2/4, ±1/2), which is 0.707 long.
const Polyhedron &rhombic_dodecahedron() {
    static const Polyhedron p = [] {
        const double r = std::sqrt(0.5), q = std::sqrt(2.0) / 4;
        Polyhedron rd;
        rd.corners = {{0, 0, 1},    {r, 0, .5},  {r, r, 0},    {0, r, .5},   {-r, r, 0},   {-r, 0, .5},  {-r, -r, 0},
                      {0, -r, .5},  {r, -r, 0},  {0, r, -.5},  {-r, 0, -.5}, {0, -r, -.5}, {r, 0, -.5},  {0, 0, -1}};
        rd.faces = {{0, 1, 2, 3},  {0, 3, 4, 5},   {0, 5, 6, 7},    {0, 7, 8, 1},
                    {2, 9, 4, 3},  {4, 10, 6, 5},  {6, 11, 8, 7},   {8, 12, 2, 1},
                    {2, 12, 13, 9}, {4, 9, 13, 10}, {6, 10, 13, 11}, {8, 11, 13, 12}};
        rd.normals = {{q, q, .5},  {-q, q, .5},  {-q, -q, .5},  {q, -q, .5},  {0, 1, 0},    {-1, 0, 0},
                      {0, -1, 0},  {1, 0, 0},    {q, q, -.5},   {-q, q, -.5}, {-q, -q, -.5}, {q, -q, -.5}};
        return rd;
    }();
    return p;
}

void push(std::vector<GLfloat> &v, Vec3 a) {
    v.push_back(static_cast<GLfloat>(a.x));
    v.push_back(static_cast<GLfloat>(a.y));
    v.push_back(static_cast<GLfloat>(a.z));
}

// Every face's corners one after another, each with its face's normal.
Mesh face_arrays(const Polyhedron &p) {
    Mesh m;
    for (size_t f = 0; f < p.faces.size(); f++) {
        for (int c : p.faces[f]) {
            push(m.vertices, p.corners[c]);
            push(m.normals, p.normals[f]);
        }
    }
    return m;
}

// Solid: triangles go straight to glDrawArrays(GL_TRIANGLES); a square or
// pentagon face is cut into triangles and drawn with glDrawElements: the
// square as (0,1,2) (0,2,3), the pentagon as (0,1,2) (0,2,4) (4,2,3).
Mesh solid(const Polyhedron &p) {
    Mesh m = face_arrays(p);
    const int n = static_cast<int>(p.faces[0].size());
    const int corners = static_cast<int>(p.faces.size()) * n;
    if (n == 3) {
        m.draws.push_back({GL_TRIANGLES, false, 0, corners});
        return m;
    }
    static const std::vector<int> square = {0, 1, 2, 0, 2, 3}, pentagon = {0, 1, 2, 0, 2, 4, 4, 2, 3};
    const std::vector<int> &cut = n == 4 ? square : pentagon;
    for (int base = 0; base < corners; base += n)
        for (int k : cut) m.indices.push_back(static_cast<GLushort>(base + k));
    m.draws.push_back({GL_TRIANGLES, true, 0, static_cast<GLsizei>(m.indices.size())});
    return m;
}

// Wire: one glDrawArrays(GL_LINE_LOOP) per face.
Mesh wire(const Polyhedron &p) {
    Mesh m = face_arrays(p);
    const int n = static_cast<int>(p.faces[0].size());
    for (size_t f = 0; f < p.faces.size(); f++) m.draws.push_back({GL_LINE_LOOP, false, static_cast<GLint>(f) * n, n});
    return m;
}

// The sponge: level 0 is the tetrahedron scaled by `scale` and moved to
// `offset`; level n is four sponges of level n−1 at half the scale, one at
// each corner of the tetrahedron, in the order of its corners. The
// arithmetic is freeglut's (the trace checks it bit for bit): the scale is a
// float, a corner times the scale a float product, the offsets double
// sums, and a vertex the float sum of its offset rounded to float and the
// scaled corner.
constexpr int kMaxSpongeLevels = 10;  // 4^10 tetrahedra, 12.6 million vertices

void sponge_faces(Mesh &m, int levels, const double offset[3], float scale) {
    const Polyhedron &t = tetrahedron();
    auto corner = [&t](int i) {
        return std::array<float, 3>{static_cast<float>(t.corners[i].x), static_cast<float>(t.corners[i].y),
                                    static_cast<float>(t.corners[i].z)};
    };
    if (levels == 0) {
        for (size_t f = 0; f < t.faces.size(); f++) {
            for (int c : t.faces[f]) {
                const auto v = corner(c);
                for (int k = 0; k < 3; k++) m.vertices.push_back(static_cast<float>(offset[k]) + scale * v[k]);
                push(m.normals, t.normals[f]);
            }
        }
        return;
    }
    scale /= 2;
    for (int i = 0; i < 4; i++) {
        const auto v = corner(i);
        const double local[3] = {offset[0] + scale * v[0], offset[1] + scale * v[1], offset[2] + scale * v[2]};
        sponge_faces(m, levels - 1, local, scale);
    }
}

// Returns false where freeglut draws nothing (a negative level).
bool sponge(Mesh &m, int levels, const GLdouble offset[3], GLdouble scale) {
    if (levels < 0) return false;
    if (levels > kMaxSpongeLevels)
        throw Error(kRuntimeFailure, "num_levels = " + std::to_string(levels) + " is more than lightlab draws (at most " +
                                std::to_string(kMaxSpongeLevels) +
                                " levels: 4^10 tetrahedra, 12.6 million vertices; each level is 4 times the last)");
    if (offset == nullptr) throw Error(kRuntimeFailure, "offset is a null pointer (give an array of 3 doubles)");
    sponge_faces(m, levels, offset, static_cast<float>(scale));
    return true;
}

}  // namespace

Mesh solid_tetrahedron() { return solid(tetrahedron()); }
Mesh wire_tetrahedron() { return wire(tetrahedron()); }
Mesh solid_octahedron() { return solid(octahedron()); }
Mesh wire_octahedron() { return wire(octahedron()); }
Mesh solid_dodecahedron() { return solid(dodecahedron()); }
Mesh wire_dodecahedron() { return wire(dodecahedron()); }
Mesh solid_icosahedron() { return solid(icosahedron()); }
Mesh wire_icosahedron() { return wire(icosahedron()); }
Mesh solid_rhombic_dodecahedron() { return solid(rhombic_dodecahedron()); }
Mesh wire_rhombic_dodecahedron() { return wire(rhombic_dodecahedron()); }

Mesh solid_sierpinski_sponge(int levels, const GLdouble offset[3], GLdouble scale) {
    Mesh m;
    if (!sponge(m, levels, offset, scale)) return m;
    m.draws.push_back({GL_TRIANGLES, false, 0, static_cast<GLsizei>(m.vertices.size() / 3)});
    return m;
}

Mesh wire_sierpinski_sponge(int levels, const GLdouble offset[3], GLdouble scale) {
    Mesh m;
    if (!sponge(m, levels, offset, scale)) return m;
    const GLsizei faces = static_cast<GLsizei>(m.vertices.size() / 9);
    for (GLsizei f = 0; f < faces; f++) m.draws.push_back({GL_LINE_LOOP, false, 3 * f, 3});
    return m;
}

}  // namespace ll
