// GLUT's solids, built exactly as freeglut 3.x builds them (src/fg_geometry.c):
// the same float arrays, the same GLushort indices, the same draw calls.
// Each generator returns a Mesh; draw() issues it through the dispatch table.
#pragma once

#include <GL/gl.h>

#include <vector>

namespace ll {

struct DrawCall {
    GLenum mode;
    bool indexed;          // glDrawElements (true) or glDrawArrays (false)
    GLint first;           // glDrawArrays: first vertex; glDrawElements: first index
    GLsizei count;
};

struct Mesh {
    std::vector<GLfloat> vertices;   // 3 per vertex
    std::vector<GLfloat> normals;    // 3 per vertex
    std::vector<GLfloat> texcoords;  // 2 per vertex, or none (only the solid tea set has them)
    std::vector<GLushort> indices;   // shared by all indexed draws
    std::vector<DrawCall> draws;     // in freeglut's order
};

// Each returns an empty Mesh (no draws) where freeglut draws nothing.
Mesh solid_sphere(GLfloat radius, GLint slices, GLint stacks);
Mesh wire_sphere(GLfloat radius, GLint slices, GLint stacks);
Mesh solid_cube(GLfloat size);
Mesh wire_cube(GLfloat size);
Mesh solid_cone(GLfloat base, GLfloat height, GLint slices, GLint stacks);
Mesh wire_cone(GLfloat base, GLfloat height, GLint slices, GLint stacks);
Mesh solid_torus(GLfloat inner, GLfloat outer, GLint sides, GLint rings);
Mesh wire_torus(GLfloat inner, GLfloat outer, GLint sides, GLint rings);
Mesh solid_cylinder(GLfloat radius, GLfloat height, GLint slices, GLint stacks);
Mesh wire_cylinder(GLfloat radius, GLfloat height, GLint slices, GLint stacks);

// The polyhedra (polyhedra.cpp): fixed size, as freeglut's; the sponge
// stops with a sentence beyond 10 levels (4^levels tetrahedra).
Mesh solid_tetrahedron();
Mesh wire_tetrahedron();
Mesh solid_octahedron();
Mesh wire_octahedron();
Mesh solid_dodecahedron();
Mesh wire_dodecahedron();
Mesh solid_icosahedron();
Mesh wire_icosahedron();
Mesh solid_rhombic_dodecahedron();
Mesh wire_rhombic_dodecahedron();
Mesh solid_sierpinski_sponge(int levels, const GLdouble offset[3], GLdouble scale);
Mesh wire_sierpinski_sponge(int levels, const GLdouble offset[3], GLdouble scale);

// The tea set (teaset.cpp), evaluated from Newell's patches as freeglut 3.4
// evaluates them (8x8 points a patch solid, 10x10 wire). Like freeglut's,
// each keeps what it computed: the vertices are computed again when the size
// changes, the normals, texture coordinates and indices only once, at the
// first call, so a later call of another size draws the first call's normals
// (freeglut's bits, call for call).
// The mesh is the cache itself, valid until the next call of the same one.
const Mesh &solid_teapot(GLfloat size);
const Mesh &wire_teapot(GLfloat size);
const Mesh &solid_teacup(GLfloat size);
const Mesh &wire_teacup(GLfloat size);
const Mesh &solid_teaspoon(GLfloat size);
const Mesh &wire_teaspoon(GLfloat size);

// freeglut's GL 1.1 drawing: enable the vertex and normal arrays, point them
// at the mesh, issue the draws, disable the arrays. Nothing when draws is empty.
void draw(const Mesh &mesh);

}  // namespace ll
