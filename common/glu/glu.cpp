// gluErrorString, and the three GLU helpers the lecture uses, with the arithmetic of SGI's libGLU
// (Mesa's src/libutil/project.c), so that a lightlab program gets the same
// matrices, to the bit, as the slide program linked with -lGLU: gluLookAt
// builds its rotation in float and finishes with glTranslated; gluPerspective
// works in double and loads with glMultMatrixd.
#include "dispatch/dispatch.h"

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

// gluPickMatrix: libGLU's, which sends float glTranslatef and glScalef.
void gluPickMatrix(GLdouble x, GLdouble y, GLdouble delX, GLdouble delY, GLint *viewport) {
    if (delX <= 0 || delY <= 0) return;
    ll::gl.Translatef(static_cast<GLfloat>((viewport[2] - 2 * (x - viewport[0])) / delX),
                      static_cast<GLfloat>((viewport[3] - 2 * (y - viewport[1])) / delY), 0);
    ll::gl.Scalef(static_cast<GLfloat>(viewport[2] / delX), static_cast<GLfloat>(viewport[3] / delY), 1.0f);
}

// gluProject and gluUnProject in double, in libGLU's order of operations
// (tests/glu/math.c compares the results with libGLU's, bit for bit).
static void transform_point(const GLdouble m[16], const double in[4], double out[4]) {
    for (int i = 0; i < 4; i++) out[i] = in[0] * m[0 * 4 + i] + in[1] * m[1 * 4 + i] + in[2] * m[2 * 4 + i] + in[3] * m[3 * 4 + i];
}

GLint gluProject(GLdouble objX, GLdouble objY, GLdouble objZ, const GLdouble *model, const GLdouble *proj,
                 const GLint *view, GLdouble *winX, GLdouble *winY, GLdouble *winZ) {
    double in[4] = {objX, objY, objZ, 1.0}, out[4];
    transform_point(model, in, out);  // eye coordinates
    transform_point(proj, out, in);   // clip coordinates
    if (in[3] == 0.0) return GL_FALSE;
    for (int i = 0; i < 3; i++) in[i] = (in[i] / in[3]) * 0.5 + 0.5;  // normalized device, then [0, 1]
    *winX = in[0] * view[2] + view[0];
    *winY = in[1] * view[3] + view[1];
    *winZ = in[2];
    return GL_TRUE;
}

// The inverse by cofactors (the adjugate over the determinant), each
// cofactor summed in the order libGLU sums it.
static bool invert(const double m[16], double out[16]) {
    double inv[16];
    inv[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] + m[9] * m[7] * m[14] +
             m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
    inv[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] - m[8] * m[7] * m[14] -
             m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
    inv[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] + m[8] * m[7] * m[13] +
             m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
    inv[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] - m[8] * m[6] * m[13] -
              m[12] * m[5] * m[10] + m[12] * m[6] * m[9];
    inv[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] - m[9] * m[3] * m[14] -
             m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
    inv[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] + m[8] * m[3] * m[14] +
             m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
    inv[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] - m[8] * m[3] * m[13] -
             m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
    inv[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] + m[8] * m[2] * m[13] +
              m[12] * m[1] * m[10] - m[12] * m[2] * m[9];
    inv[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] + m[5] * m[3] * m[14] +
             m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
    inv[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] - m[4] * m[3] * m[14] -
             m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
    inv[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] + m[4] * m[3] * m[13] +
              m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
    inv[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] - m[4] * m[2] * m[13] -
              m[12] * m[1] * m[6] + m[12] * m[2] * m[5];
    inv[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] - m[5] * m[3] * m[10] -
             m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
    inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] + m[4] * m[3] * m[10] +
             m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
    inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] - m[4] * m[3] * m[9] -
              m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
    inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] + m[4] * m[2] * m[9] +
              m[8] * m[1] * m[6] - m[8] * m[2] * m[5];
    double det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
    if (det == 0) return false;
    det = 1.0 / det;
    for (int i = 0; i < 16; i++) out[i] = inv[i] * det;
    return true;
}

GLint gluUnProject(GLdouble winX, GLdouble winY, GLdouble winZ, const GLdouble *model, const GLdouble *proj,
                   const GLint *view, GLdouble *objX, GLdouble *objY, GLdouble *objZ) {
    // final = model x proj (libGLU's product order), then its inverse.
    double final[16];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            final[i * 4 + j] = model[i * 4 + 0] * proj[0 * 4 + j] + model[i * 4 + 1] * proj[1 * 4 + j] +
                               model[i * 4 + 2] * proj[2 * 4 + j] + model[i * 4 + 3] * proj[3 * 4 + j];
    if (!invert(final, final)) return GL_FALSE;
    double in[4] = {winX, winY, winZ, 1.0}, out[4];
    in[0] = (in[0] - view[0]) / view[2];
    in[1] = (in[1] - view[1]) / view[3];
    for (int i = 0; i < 3; i++) in[i] = in[i] * 2 - 1;
    transform_point(final, in, out);
    if (out[3] == 0.0) return GL_FALSE;
    *objX = out[0] / out[3];
    *objY = out[1] / out[3];
    *objZ = out[2] / out[3];
    return GL_TRUE;
}

// GLU 1.3, as libGLU says; lightlab has no GLU extension (no NURBS or
// tessellator).
const GLubyte *gluGetString(GLenum name) {
    if (name == GLU_VERSION) return reinterpret_cast<const GLubyte *>("1.3");
    if (name == GLU_EXTENSIONS) return reinterpret_cast<const GLubyte *>("");
    return nullptr;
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
