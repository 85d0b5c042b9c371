// --shading phong on a backend with GLSL (phong_glsl.cpp).
#pragma once

#include <functional>
#include <string>

namespace ll {

// A Mesa or window backend calls load_shader_entries right after
// fill_gl_table (dispatch/dispatch.h), with the same loader: the GL 2.0
// shader entries go into a table of phong_glsl.cpp's own, which programs
// never see. start_phong_shading
// builds the GLSL program and puts wrappers in front of the draw calls and
// the state calls it depends on; it throws Error (a sentence with the
// compiler's info log) when the backend has no GLSL or the program does not
// build. phong_shading_language() is GL_SHADING_LANGUAGE_VERSION, for --info.
void load_shader_entries(const std::string &backend, const std::function<void *(const char *)> &loader);
void start_phong_shading(const std::string &backend);
std::string phong_shading_language();

}  // namespace ll
