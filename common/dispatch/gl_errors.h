// GL errors by name, as they happen (gl_errors.cpp).
#pragma once

#include <lightlab/glut.h>

#include <string>
#include <vector>

namespace ll {

// One argument of a GL
// call, as the exported function saw it.
struct GlArg {
    enum Kind { Integer, Float, Pointer } kind;
    long long i;
    double f;
};
// After a call that left `error`: keep it for the program's next glGetError,
// and the first time this function gives this error, one line on stderr.
void gl_error_after(const char *function, const char *params_text, GLenum error, const std::vector<GlArg> &args);
// The call as a student writes it: "glMaterialf(GL_FRONT, GL_SHININESS, 200.0)".
std::string call_text(const char *function, const char *params_text, const std::vector<GlArg> &args);
// The same for GL work lightlab's GLUT did for `call` ("glutSolidSphere").
void gl_error_from(const char *call);
// What the program's glGetError returns: the error kept, else the backend's.
GLenum take_gl_error();

}  // namespace ll
