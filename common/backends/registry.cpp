// Which backends this build has. CMake defines LIGHTLAB_HAVE_<BACKEND> for
// each one whose package it found; the others answer nullptr here, and the
// runtime tells the user which package would bring them.
#include "backend.h"
#include "base/errors.h"

#include <cstdlib>

namespace ll {

#ifndef LIGHTLAB_HAVE_OSMESA
std::unique_ptr<Backend> make_osmesa_backend() { return nullptr; }
#endif
#ifndef LIGHTLAB_HAVE_EGL
std::unique_ptr<Backend> make_egl_backend() { return nullptr; }
#endif
#ifndef LIGHTLAB_HAVE_GLFW
std::unique_ptr<Backend> make_glfw_backend() { return nullptr; }
bool display_reachable() { return false; }
#endif

void check_gallium_driver() {
    const char *driver = std::getenv("GALLIUM_DRIVER");
    if (!driver || !*driver) return;
    const std::string d = driver;
    if (d == "llvmpipe" || d == "softpipe") return;
    throw Error(kUsageError, "GALLIUM_DRIVER=" + d +
                                 ": not a Mesa driver lightlab can render with (llvmpipe or softpipe; "
                                 "unset it for llvmpipe)");
}

std::vector<std::string> built_backends() {
    std::vector<std::string> names;
#ifdef LIGHTLAB_HAVE_GLFW
    names.push_back("glfw");
#endif
#ifdef LIGHTLAB_HAVE_OSMESA
    names.push_back("osmesa");
#endif
#ifdef LIGHTLAB_HAVE_EGL
    names.push_back("egl");
#endif
    names.push_back("reference");
    return names;
}

std::string default_mesa_backend() {
    for (const std::string &b : built_backends())
        if (b == "osmesa" || b == "egl") return b;
    return "reference";
}

void check_size(const char *backend, const WindowRequest &r, int max_width, int max_height) {
    if (r.width <= max_width && r.height <= max_height) return;
    throw Error(kUsageError, "--size " + std::to_string(r.width) + "x" + std::to_string(r.height) +
                                 ": larger than the " + backend + " backend allows (at most " +
                                 std::to_string(max_width) + "x" + std::to_string(max_height) + ")");
}

}  // namespace ll
