// gluErrorString, and the three GLU helpers the lecture uses, with the arithmetic of SGI's libGLU
// (Mesa's src/libutil/project.c), so that a lightlab program gets the same
// matrices, to the bit, as the slide program linked with -lGLU: gluLookAt
// builds its rotation in float and finishes with glTranslated; gluPerspective
// works in double and loads with glMultMatrixd.
#include "runtime.h"

#include <cmath>

namespace {

void normalize(float v[3]) {
    // libGLU: float r = sqrt(x*x + y*y + z*z) with float products and sum.
    const float r = static_cast<float>(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    if (r == 0.0f) return;
    v[0] /= r;
    v[1] /= r;
    v[2] /= r;
}

void cross(const float a[3], const float b[3], float out[3]) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

}  // namespace

extern "C" {

void gluLookAt(GLdouble eyeX, GLdouble eyeY, GLdouble eyeZ, GLdouble centerX,
               GLdouble centerY, GLdouble centerZ, GLdouble upX, GLdouble upY,
               GLdouble upZ) {
    // forward = normalize(center - eye); side = normalize(forward × up);
    // up' = side × forward. The rows of the rotation are side, up', -forward.
    float forward[3] = {static_cast<float>(centerX - eyeX), static_cast<float>(centerY - eyeY),
                        static_cast<float>(centerZ - eyeZ)};
    float up[3] = {static_cast<float>(upX), static_cast<float>(upY), static_cast<float>(upZ)};
    float side[3];
    normalize(forward);
    cross(forward, up, side);
    normalize(side);
    cross(side, forward, up);

    GLfloat m[16] = {side[0], up[0], -forward[0], 0.0f,
                     side[1], up[1], -forward[1], 0.0f,
                     side[2], up[2], -forward[2], 0.0f,
                     0.0f,    0.0f,  0.0f,        1.0f};  // column-major
    ll::gl.MultMatrixf(m);
    ll::gl.Translated(-eyeX, -eyeY, -eyeZ);
}

void gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar) {
    const double radians = fovy / 2 * M_PI / 180;
    const double delta_z = zFar - zNear;
    const double sine = std::sin(radians);
    if (delta_z == 0 || sine == 0 || aspect == 0) return;  // as libGLU: no change
    const double cotangent = std::cos(radians) / sine;
    GLdouble m[16] = {cotangent / aspect, 0, 0, 0,
                      0, cotangent, 0, 0,
                      0, 0, -(zFar + zNear) / delta_z, -1,
                      0, 0, -2 * zNear * zFar / delta_z, 0};  // column-major
    ll::gl.MultMatrixd(m);
}

void gluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top) {
    ll::gl.Ortho(left, right, bottom, top, -1, 1);
}

// libGLU's words for GL's errors and GLU's own (read off libGLU 9.0: tests/
// glu/errors.c compares every code with it); NULL for any other code, as
// libGLU answers. lightlab has no tessellator or NURBS, so their errors,
// which no lightlab call can raise, are not here.
const GLubyte *gluErrorString(GLenum errorCode) {
    static const struct {
        GLenum code;
        const char *words;
    } kErrors[] = {
        {GL_NO_ERROR, "no error"},
        {GL_INVALID_ENUM, "invalid enumerant"},
        {GL_INVALID_VALUE, "invalid value"},
        {GL_INVALID_OPERATION, "invalid operation"},
        {GL_STACK_OVERFLOW, "stack overflow"},
        {GL_STACK_UNDERFLOW, "stack underflow"},
        {GL_OUT_OF_MEMORY, "out of memory"},
        {0x0506, "invalid framebuffer operation"},  // GL_INVALID_FRAMEBUFFER_OPERATION (GL 3.0)
        {0x8031, "table too large"},                // GL_TABLE_TOO_LARGE (ARB_imaging)
        {GLU_INVALID_ENUM, "invalid enumerant"},
        {GLU_INVALID_VALUE, "invalid value"},
        {GLU_OUT_OF_MEMORY, "out of memory"},
        {GLU_INCOMPATIBLE_GL_VERSION, "incompatible gl version"},
        {GLU_INVALID_OPERATION, "invalid operation"},
    };
    for (const auto &e : kErrors)
        if (e.code == errorCode) return reinterpret_cast<const GLubyte *>(e.words);
    return nullptr;
}

}  // extern "C"
