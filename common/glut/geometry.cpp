// GLUT's solids as freeglut 3.4 builds them. The arithmetic is float where
// freeglut's is float and double where it is double, operation by operation,
// because the test suite compares these arrays bit for bit with freeglut's
// (tests/freeglut_trace.c records what freeglut itself sends to GL).
// The file is compiled with -ffp-contract=off: a fused multiply-add would
// round differently from freeglut's separate multiply and add.
#include "geometry.h"

#include "base/errors.h"
#include "dispatch/dispatch.h"
#include "dispatch/gl_warnings.h"

#include <cmath>
#include <cstdlib>

namespace ll {

namespace {

constexpr float kPi = static_cast<float>(M_PI);

// Sines and cosines of n equal steps around a full circle (or a half circle
// for the sphere's stacks). The step is a float; each sample is the double
// sin/cos of the float product step*i, rounded back to float. A negative n
// runs the circle clockwise (the sines change sign). Entry |n| closes the
// circle; none of the solids reads it, but it is kept as freeglut keeps it.
void circle_table(std::vector<float> &sint, std::vector<float> &cost, int n,
                  bool half_circle) {
    const int size = std::abs(n);
    const float angle = (half_circle ? 1 : 2) * kPi / static_cast<float>(n == 0 ? 1 : n);
    sint.assign(size + 1, 0.0f);
    cost.assign(size + 1, 0.0f);
    sint[0] = 0.0f;
    cost[0] = 1.0f;
    for (int i = 1; i < size; i++) {
        const float a = angle * static_cast<float>(i);
        sint[i] = static_cast<float>(std::sin(static_cast<double>(a)));
        cost[i] = static_cast<float>(std::cos(static_cast<double>(a)));
    }
    if (half_circle) {
        sint[size] = 0.0f;
        cost[size] = -1.0f;
    } else {
        sint[size] = sint[0];
        cost[size] = cost[0];
    }
}

void push3(std::vector<GLfloat> &v, float x, float y, float z) {
    v.push_back(x);
    v.push_back(y);
    v.push_back(z);
}

void push_pair(std::vector<GLushort> &v, int a, int b) {
    v.push_back(static_cast<GLushort>(a));
    v.push_back(static_cast<GLushort>(b));
}

// `parts` draws of `per_part` indices each, one after the other.
void add_indexed_parts(Mesh &m, GLenum mode, int parts, int per_part, int first = 0) {
    for (int i = 0; i < parts; i++)
        m.draws.push_back({mode, true, first + i * per_part, per_part});
}

// The sphere's vertices: the top pole, stacks-1 rings of `slices` vertices
// from the top down, the bottom pole. Returns false where freeglut draws nothing.
// Negative slices: freeglut 3.4's vertex count slices·(stacks−1)+2 (or its
// index count) turns negative, its malloc fails, and fgError ends the
// program with exit 1 (fg_geometry.c fghGenerateSphere, fghGenerateCone,
// fghSphere). lightlab stops the same way, in a sentence.
[[noreturn]] void negative_slices(const char *freeglut_function, int slices) {
    throw Error(kRuntimeFailure, "slices = " + std::to_string(slices) +
                                     ": freeglut stops here (\"Failed to allocate memory in " + freeglut_function +
                                     "\"), and so does lightlab (give at least 1 slice)");
}

bool sphere_vertices(Mesh &m, float radius, int slices, int stacks) {
    if (slices == 0 || stacks < 2) return false;
    if (slices < 0) negative_slices("fghGenerateSphere", slices);
    std::vector<float> sint1, cost1, sint2, cost2;
    circle_table(sint1, cost1, -slices, false);
    circle_table(sint2, cost2, stacks, true);

    push3(m.vertices, 0.0f, 0.0f, radius);
    push3(m.normals, 0.0f, 0.0f, 1.0f);
    for (int i = 1; i < stacks; i++) {
        for (int j = 0; j < slices; j++) {
            const float x = cost1[j] * sint2[i];
            const float y = sint1[j] * sint2[i];
            const float z = cost2[i];
            push3(m.vertices, x * radius, y * radius, z * radius);
            push3(m.normals, x, y, z);
        }
    }
    push3(m.vertices, 0.0f, 0.0f, -radius);
    push3(m.normals, 0.0f, 0.0f, -1.0f);
    return true;
}

// The base disk of the cone and the cylinder, at z = 0: its centre, then
// its rim of `slices` vertices, all facing -z.
void base_disk(Mesh &m, const std::vector<float> &sint, const std::vector<float> &cost, int slices, float r) {
    push3(m.vertices, 0.0f, 0.0f, 0.0f);
    push3(m.normals, 0.0f, 0.0f, -1.0f);
    for (int j = 0; j < slices; j++) {
        push3(m.vertices, cost[j] * r, sint[j] * r, 0.0f);
        push3(m.normals, 0.0f, 0.0f, -1.0f);
    }
}

// The cone's side normal leans outwards by the slope: (cos·h/L, sin·h/L, b/L)
// with L = sqrt(h² + b²); the squares are float, the root and quotients double.
bool cone_vertices(Mesh &m, float base, float height, int slices, int stacks) {
    const float z_step = height / static_cast<float>(stacks > 0 ? stacks : 1);
    const float r_step = base / static_cast<float>(stacks > 0 ? stacks : 1);
    const double len = std::sqrt(static_cast<double>(height * height + base * base));
    const float cosn = static_cast<float>(static_cast<double>(height) / len);
    const float sinn = static_cast<float>(static_cast<double>(base) / len);
    if (slices == 0 || stacks < 1) return false;
    if (slices < 0) negative_slices("fghGenerateCone", slices);

    std::vector<float> sint, cost;
    circle_table(sint, cost, -slices, false);
    float z = 0.0f;
    float r = base;

    base_disk(m, sint, cost, slices, r);
    // stacks+1 side rings from the base to the apex; z and r are stepped,
    // not multiplied, exactly as freeglut steps them.
    for (int i = 0; i < stacks + 1; i++) {
        for (int j = 0; j < slices; j++) {
            push3(m.vertices, cost[j] * r, sint[j] * r, z);
            push3(m.normals, cost[j] * cosn, sint[j] * cosn, sinn);
        }
        z += z_step;
        r -= r_step;
    }
    return true;
}

// The cylinder: the base disk (centre, then rim, facing -z), stacks+1 side
// rings from z = 0 up (z stepped, not multiplied), the top rim at the last
// ring's height (stepped z, which can be off by a bit) and the top centre
// at `height` itself, both facing +z: slices·(stacks+3)+2
// vertices. Like the cone, it runs clockwise.
bool cylinder_vertices(Mesh &m, float radius, float height, int slices, int stacks) {
    const float z_step = height / static_cast<float>(stacks > 0 ? stacks : 1);
    if (slices == 0 || stacks < 1) return false;
    if (slices < 0) negative_slices("fghGenerateCylinder", slices);

    std::vector<float> sint, cost;
    circle_table(sint, cost, -slices, false);
    base_disk(m, sint, cost, slices, radius);
    float z = 0.0f;
    for (int i = 0; i < stacks + 1; i++) {
        for (int j = 0; j < slices; j++) {
            push3(m.vertices, cost[j] * radius, sint[j] * radius, z);
            push3(m.normals, cost[j], sint[j], 0.0f);
        }
        z += z_step;
    }
    z -= z_step;  // back to the last ring
    for (int j = 0; j < slices; j++) {
        push3(m.vertices, cost[j] * radius, sint[j] * radius, z);
        push3(m.normals, 0.0f, 0.0f, 1.0f);
    }
    push3(m.vertices, 0.0f, 0.0f, height);  // the centre at the height asked for
    push3(m.normals, 0.0f, 0.0f, 1.0f);
    return true;
}

// The torus: nRings rings around the z axis (angle psi), each a circle of
// nSides vertices around the tube (angle phi, clockwise).
bool torus_vertices(Mesh &m, float inner, float outer, int sides, int rings) {
    if (sides < 2 || rings < 2) return false;
    std::vector<float> spsi, cpsi, sphi, cphi;
    circle_table(spsi, cpsi, rings, false);
    circle_table(sphi, cphi, -sides, false);
    for (int j = 0; j < rings; j++) {
        for (int i = 0; i < sides; i++) {
            const float t = outer + cphi[i] * inner;
            push3(m.vertices, cpsi[j] * t, spsi[j] * t, sphi[i] * inner);
            push3(m.normals, cpsi[j] * cphi[i], spsi[j] * cphi[i], sphi[i]);
        }
    }
    return true;
}

// The cube: 6 faces of 4 corners each, every corner carrying its face's
// normal, so the cube is flat-shaded whatever the shade model.
Mesh cube_mesh(float size) {
    static const float corner[8][3] = {
        {.5f, .5f, .5f},  {-.5f, .5f, .5f},  {-.5f, -.5f, .5f},  {.5f, -.5f, .5f},
        {.5f, -.5f, -.5f}, {.5f, .5f, -.5f}, {-.5f, .5f, -.5f}, {-.5f, -.5f, -.5f}};
    static const float face_normal[6][3] = {{0, 0, 1}, {1, 0, 0},  {0, 1, 0},
                                            {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
    static const int face_corners[6][4] = {{0, 1, 2, 3}, {0, 3, 4, 5}, {0, 5, 6, 1},
                                           {1, 6, 7, 2}, {7, 4, 3, 2}, {4, 7, 6, 5}};
    Mesh m;
    for (int f = 0; f < 6; f++) {
        for (int j = 0; j < 4; j++) {
            const float *c = corner[face_corners[f][j]];
            // freeglut scales a copy only when size != 1; 1·x == x, so
            // multiplying always gives the same floats.
            push3(m.vertices, size * c[0], size * c[1], size * c[2]);
            push3(m.normals, face_normal[f][0], face_normal[f][1], face_normal[f][2]);
        }
    }
    return m;
}

}  // namespace

Mesh solid_sphere(GLfloat radius, GLint slices, GLint stacks) {
    Mesh m;
    if (!sphere_vertices(m, radius, slices, stacks)) return Mesh{};
    const int n_vert = slices * (stacks - 1) + 2;
    // Top strip: each rim vertex paired with the pole (degenerate triangles).
    for (int j = 0; j < slices; j++) push_pair(m.indices, j + 1, 0);
    push_pair(m.indices, 1, 0);
    // Middle strips: ring i+1 below ring i.
    for (int i = 0; i < stacks - 2; i++) {
        const int offset = 1 + i * slices;
        for (int j = 0; j < slices; j++) push_pair(m.indices, offset + j + slices, offset + j);
        push_pair(m.indices, offset + slices, offset);
    }
    // Bottom strip: the bottom pole paired with the last ring.
    const int offset = 1 + (stacks - 2) * slices;
    for (int j = 0; j < slices; j++) push_pair(m.indices, n_vert - 1, offset + j);
    push_pair(m.indices, n_vert - 1, offset);
    add_indexed_parts(m, GL_TRIANGLE_STRIP, stacks, (slices + 1) * 2);
    return m;
}

Mesh wire_sphere(GLfloat radius, GLint slices, GLint stacks) {
    Mesh m;
    if (!sphere_vertices(m, radius, slices, stacks)) return Mesh{};
    const int n_vert = slices * (stacks - 1) + 2;
    // Meridians first (pole to pole), then the latitude rings.
    for (int i = 0; i < slices; i++) {
        m.indices.push_back(0);
        for (int j = 0; j < stacks - 1; j++)
            m.indices.push_back(static_cast<GLushort>(1 + i + j * slices));
        m.indices.push_back(static_cast<GLushort>(n_vert - 1));
    }
    const int rings_first = static_cast<int>(m.indices.size());
    for (int i = 0; i < stacks - 1; i++)
        for (int j = 0; j < slices; j++)
            m.indices.push_back(static_cast<GLushort>(1 + i * slices + j));
    add_indexed_parts(m, GL_LINE_STRIP, slices, stacks + 1);
    add_indexed_parts(m, GL_LINE_LOOP, stacks - 1, slices, rings_first);
    return m;
}

Mesh solid_cube(GLfloat size) {
    Mesh m = cube_mesh(size);
    for (int f = 0; f < 6; f++) {
        const int b = 4 * f;
        for (int k : {0, 1, 2, 0, 2, 3}) m.indices.push_back(static_cast<GLushort>(b + k));
    }
    m.draws.push_back({GL_TRIANGLES, true, 0, 36});
    return m;
}

Mesh wire_cube(GLfloat size) {
    Mesh m = cube_mesh(size);
    for (int f = 0; f < 6; f++) m.draws.push_back({GL_LINE_LOOP, false, 4 * f, 4});
    return m;
}

Mesh solid_cone(GLfloat base, GLfloat height, GLint slices, GLint stacks) {
    Mesh m;
    if (!cone_vertices(m, base, height, slices, stacks)) return Mesh{};
    // The base disk as a strip around its centre.
    for (int j = 0; j < slices; j++) push_pair(m.indices, 0, j + 1);
    push_pair(m.indices, 0, 1);
    // The side, one strip per stack.
    for (int i = 0; i < stacks; i++) {
        const int offset = 1 + (i + 1) * slices;
        for (int j = 0; j < slices; j++) push_pair(m.indices, offset + j, offset + j + slices);
        push_pair(m.indices, offset, offset + slices);
    }
    add_indexed_parts(m, GL_TRIANGLE_STRIP, stacks + 1, (slices + 1) * 2);
    return m;
}

Mesh wire_cone(GLfloat base, GLfloat height, GLint slices, GLint stacks) {
    Mesh m;
    if (!cone_vertices(m, base, height, slices, stacks)) return Mesh{};
    // One line per slice from the base ring to the apex ring...
    for (int i = 0; i < slices; i++)
        push_pair(m.indices, 1 + i + slices, 1 + i + (stacks + 1) * slices);
    // ...then a loop for every side ring but the apex.
    const int rings_first = static_cast<int>(m.indices.size());
    for (int i = 0; i < stacks; i++) {
        const int offset = 1 + (i + 1) * slices;
        for (int j = 0; j < slices; j++) m.indices.push_back(static_cast<GLushort>(offset + j));
    }
    m.draws.push_back({GL_LINES, true, 0, 2 * slices});
    add_indexed_parts(m, GL_LINE_LOOP, stacks, slices, rings_first);
    return m;
}

Mesh solid_cylinder(GLfloat radius, GLfloat height, GLint slices, GLint stacks) {
    Mesh m;
    if (!cylinder_vertices(m, radius, height, slices, stacks)) return Mesh{};
    const int n_vert = slices * (stacks + 3) + 2;
    // The base disk as a strip around its centre...
    for (int j = 0; j < slices; j++) push_pair(m.indices, 0, j + 1);
    push_pair(m.indices, 0, 1);
    // ...the side, one strip per stack...
    for (int i = 0; i < stacks; i++) {
        const int offset = 1 + (i + 1) * slices;
        for (int j = 0; j < slices; j++) push_pair(m.indices, offset + j, offset + j + slices);
        push_pair(m.indices, offset, offset + slices);
    }
    // ...and the top disk, rim to centre.
    const int top = 1 + (stacks + 2) * slices;
    for (int j = 0; j < slices; j++) push_pair(m.indices, top + j, n_vert - 1);
    push_pair(m.indices, top, n_vert - 1);
    add_indexed_parts(m, GL_TRIANGLE_STRIP, stacks + 2, (slices + 1) * 2);
    return m;
}

Mesh wire_cylinder(GLfloat radius, GLfloat height, GLint slices, GLint stacks) {
    Mesh m;
    if (!cylinder_vertices(m, radius, height, slices, stacks)) return Mesh{};
    // One line per slice from the lowest side ring to the highest...
    for (int i = 0; i < slices; i++) push_pair(m.indices, 1 + slices + i, 1 + slices + i + stacks * slices);
    // ...then a loop for every side ring.
    const int rings_first = static_cast<int>(m.indices.size());
    for (int i = 0; i < stacks + 1; i++) {
        const int offset = 1 + (i + 1) * slices;
        for (int j = 0; j < slices; j++) m.indices.push_back(static_cast<GLushort>(offset + j));
    }
    m.draws.push_back({GL_LINES, true, 0, 2 * slices});
    add_indexed_parts(m, GL_LINE_LOOP, stacks + 1, slices, rings_first);
    return m;
}

Mesh solid_torus(GLfloat inner, GLfloat outer, GLint sides, GLint rings) {
    Mesh m;
    if (!torus_vertices(m, inner, outer, sides, rings)) return Mesh{};
    // One strip per side, going once around the main axis; the last side
    // pairs with side 0 to close the tube.
    for (int i = 0; i < sides; i++) {
        const int next = (i == sides - 1) ? -i : 1;
        for (int j = 0; j < rings; j++) push_pair(m.indices, j * sides + i, j * sides + i + next);
        push_pair(m.indices, i, i + next);
    }
    add_indexed_parts(m, GL_TRIANGLE_STRIP, sides, (rings + 1) * 2);
    return m;
}

Mesh wire_torus(GLfloat inner, GLfloat outer, GLint sides, GLint rings) {
    Mesh m;
    if (!torus_vertices(m, inner, outer, sides, rings)) return Mesh{};
    // Loops around the tube (one per ring), then around the axis (one per side).
    for (int k = 0; k < sides * rings; k++) m.indices.push_back(static_cast<GLushort>(k));
    const int sides_first = static_cast<int>(m.indices.size());
    for (int i = 0; i < sides; i++)
        for (int j = 0; j < rings; j++) m.indices.push_back(static_cast<GLushort>(j * sides + i));
    add_indexed_parts(m, GL_LINE_LOOP, rings, sides);
    add_indexed_parts(m, GL_LINE_LOOP, sides, rings, sides_first);
    return m;
}

void draw(const Mesh &m) {
    if (m.draws.empty()) return;
    ta_draw(true);  // a solid gives every vertex its normal
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.EnableClientState(GL_NORMAL_ARRAY);
    gl.VertexPointer(3, GL_FLOAT, 0, m.vertices.data());
    gl.NormalPointer(GL_FLOAT, 0, m.normals.data());
    if (!m.texcoords.empty()) {
        gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
        gl.TexCoordPointer(2, GL_FLOAT, 0, m.texcoords.data());
    }
    for (const DrawCall &d : m.draws) {
        if (d.count <= 0) continue;
        if (d.indexed)
            gl.DrawElements(d.mode, d.count, GL_UNSIGNED_SHORT, m.indices.data() + d.first);
        else
            gl.DrawArrays(d.mode, d.first, d.count);
    }
    gl.DisableClientState(GL_VERTEX_ARRAY);
    gl.DisableClientState(GL_NORMAL_ARRAY);
    if (!m.texcoords.empty()) gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
}

}  // namespace ll
