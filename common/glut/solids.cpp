// The solids of GLUT and freeglut (freeglut's fg_geometry.c, fg_teapot.c):
// each names its draw to --explain, then draws geometry.cpp's mesh, the
// same vertices as freeglut's.
#include "glut_state.h"
#include "base/errors.h"
#include "dispatch/gl_errors.h"
#include "geometry.h"
#include "teach/explain.h"

#include <string>

using namespace ll;

extern "C" {

// The solids: freeglut exits when glutInit has not run; so does lightlab.
// A solid that freeglut refuses is a sentence naming the call.
#define LL_SOLID(fn, call)                                                    \
    guarded([&] {                                                             \
        require_window(fn);                                                   \
        try {                                                                 \
            draw(call);                                                       \
        } catch (const Error &e) {                                            \
            throw Error(e.code, std::string(fn) + ": " + e.what());           \
        }                                                                     \
        gl_error_from(fn);                                                    \
    })

void glutSolidSphere(GLdouble radius, GLint slices, GLint stacks) {
    explain_draw("glutSolidSphere",
                 {static_cast<double>(radius), static_cast<double>(slices), static_cast<double>(stacks)});
    LL_SOLID("glutSolidSphere", solid_sphere(static_cast<GLfloat>(radius), slices, stacks));
}
void glutWireSphere(GLdouble radius, GLint slices, GLint stacks) {
    explain_draw("glutWireSphere",
                 {static_cast<double>(radius), static_cast<double>(slices), static_cast<double>(stacks)});
    LL_SOLID("glutWireSphere", wire_sphere(static_cast<GLfloat>(radius), slices, stacks));
}
void glutSolidCube(GLdouble size) {
    explain_draw("glutSolidCube", {static_cast<double>(size)});
    LL_SOLID("glutSolidCube", solid_cube(static_cast<GLfloat>(size)));
}
void glutWireCube(GLdouble size) {
    explain_draw("glutWireCube", {static_cast<double>(size)});
    LL_SOLID("glutWireCube", wire_cube(static_cast<GLfloat>(size)));
}
void glutSolidCone(GLdouble base, GLdouble height, GLint slices, GLint stacks) {
    explain_draw("glutSolidCone",
                 {static_cast<double>(base), static_cast<double>(height), static_cast<double>(slices), static_cast<double>(stacks)});
    LL_SOLID("glutSolidCone", solid_cone(static_cast<GLfloat>(base), static_cast<GLfloat>(height), slices, stacks));
}
void glutWireCone(GLdouble base, GLdouble height, GLint slices, GLint stacks) {
    explain_draw("glutWireCone",
                 {static_cast<double>(base), static_cast<double>(height), static_cast<double>(slices), static_cast<double>(stacks)});
    LL_SOLID("glutWireCone", wire_cone(static_cast<GLfloat>(base), static_cast<GLfloat>(height), slices, stacks));
}
void glutSolidTorus(GLdouble inner, GLdouble outer, GLint sides, GLint rings) {
    explain_draw("glutSolidTorus",
                 {static_cast<double>(inner), static_cast<double>(outer), static_cast<double>(sides), static_cast<double>(rings)});
    LL_SOLID("glutSolidTorus", solid_torus(static_cast<GLfloat>(inner), static_cast<GLfloat>(outer), sides, rings));
}
void glutWireTorus(GLdouble inner, GLdouble outer, GLint sides, GLint rings) {
    explain_draw("glutWireTorus",
                 {static_cast<double>(inner), static_cast<double>(outer), static_cast<double>(sides), static_cast<double>(rings)});
    LL_SOLID("glutWireTorus", wire_torus(static_cast<GLfloat>(inner), static_cast<GLfloat>(outer), sides, rings));
}

void glutSolidTeapot(GLdouble size) {
    explain_draw("glutSolidTeapot", {static_cast<double>(size)});
    LL_SOLID("glutSolidTeapot", solid_teapot(static_cast<GLfloat>(size)));
}
void glutWireTeapot(GLdouble size) {
    explain_draw("glutWireTeapot", {static_cast<double>(size)});
    LL_SOLID("glutWireTeapot", wire_teapot(static_cast<GLfloat>(size)));
}
void glutSolidTeacup(GLdouble size) {
    explain_draw("glutSolidTeacup", {static_cast<double>(size)});
    LL_SOLID("glutSolidTeacup", solid_teacup(static_cast<GLfloat>(size)));
}
void glutWireTeacup(GLdouble size) {
    explain_draw("glutWireTeacup", {static_cast<double>(size)});
    LL_SOLID("glutWireTeacup", wire_teacup(static_cast<GLfloat>(size)));
}
void glutSolidTeaspoon(GLdouble size) {
    explain_draw("glutSolidTeaspoon", {static_cast<double>(size)});
    LL_SOLID("glutSolidTeaspoon", solid_teaspoon(static_cast<GLfloat>(size)));
}
void glutWireTeaspoon(GLdouble size) {
    explain_draw("glutWireTeaspoon", {static_cast<double>(size)});
    LL_SOLID("glutWireTeaspoon", wire_teaspoon(static_cast<GLfloat>(size)));
}

void glutSolidCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks) {
    explain_draw("glutSolidCylinder",
                 {static_cast<double>(radius), static_cast<double>(height), static_cast<double>(slices), static_cast<double>(stacks)});
    LL_SOLID("glutSolidCylinder",
             solid_cylinder(static_cast<GLfloat>(radius), static_cast<GLfloat>(height), slices, stacks));
}
void glutWireCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks) {
    explain_draw("glutWireCylinder",
                 {static_cast<double>(radius), static_cast<double>(height), static_cast<double>(slices), static_cast<double>(stacks)});
    LL_SOLID("glutWireCylinder",
             wire_cylinder(static_cast<GLfloat>(radius), static_cast<GLfloat>(height), slices, stacks));
}
void glutSolidTetrahedron(void) {
    explain_draw("glutSolidTetrahedron");
    LL_SOLID("glutSolidTetrahedron", solid_tetrahedron());
}
void glutWireTetrahedron(void) {
    explain_draw("glutWireTetrahedron");
    LL_SOLID("glutWireTetrahedron", wire_tetrahedron());
}
void glutSolidOctahedron(void) {
    explain_draw("glutSolidOctahedron");
    LL_SOLID("glutSolidOctahedron", solid_octahedron());
}
void glutWireOctahedron(void) {
    explain_draw("glutWireOctahedron");
    LL_SOLID("glutWireOctahedron", wire_octahedron());
}
void glutSolidDodecahedron(void) {
    explain_draw("glutSolidDodecahedron");
    LL_SOLID("glutSolidDodecahedron", solid_dodecahedron());
}
void glutWireDodecahedron(void) {
    explain_draw("glutWireDodecahedron");
    LL_SOLID("glutWireDodecahedron", wire_dodecahedron());
}
void glutSolidIcosahedron(void) {
    explain_draw("glutSolidIcosahedron");
    LL_SOLID("glutSolidIcosahedron", solid_icosahedron());
}
void glutWireIcosahedron(void) {
    explain_draw("glutWireIcosahedron");
    LL_SOLID("glutWireIcosahedron", wire_icosahedron());
}
void glutSolidRhombicDodecahedron(void) {
    explain_draw("glutSolidRhombicDodecahedron");
    LL_SOLID("glutSolidRhombicDodecahedron", solid_rhombic_dodecahedron());
}
void glutWireRhombicDodecahedron(void) {
    explain_draw("glutWireRhombicDodecahedron");
    LL_SOLID("glutWireRhombicDodecahedron", wire_rhombic_dodecahedron());
}
void glutSolidSierpinskiSponge(int num_levels, GLdouble offset[3], GLdouble scale) {
    explain_draw("glutSolidSierpinskiSponge", {static_cast<double>(num_levels), static_cast<double>(scale)});
    LL_SOLID("glutSolidSierpinskiSponge", solid_sierpinski_sponge(num_levels, offset, scale));
}
void glutWireSierpinskiSponge(int num_levels, GLdouble offset[3], GLdouble scale) {
    explain_draw("glutWireSierpinskiSponge", {static_cast<double>(num_levels), static_cast<double>(scale)});
    LL_SOLID("glutWireSierpinskiSponge", wire_sierpinski_sponge(num_levels, offset, scale));
}

#undef LL_SOLID

}  // extern "C"
