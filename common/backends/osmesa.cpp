// The osmesa backend: Mesa's libOSMesa (gallium llvmpipe by default,
// GALLIUM_DRIVER=softpipe for softpipe), rendering into a buffer in memory.
//
// libOSMesa is opened with dlopen, not linked: the program then runs (on the
// other backends) where it is missing, says which package brings it, and its
// gl* symbols can never capture a demo's calls (docs/ARCHITECTURE.md, rule 2).
#include "backend.h"
#include "base/errors.h"
#include "dispatch/dispatch.h"
#include "teach/phong.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdlib>

namespace ll {
namespace {

class OSMesaBackend final : public Backend {
public:
    ~OSMesaBackend() override {
        if (ctx_ && destroy_) destroy_(ctx_);
        // The library stays loaded: exit handlers inside it may still run.
    }
    const char *name() const override { return "osmesa"; }
    bool offscreen() const override { return true; }
    std::string describe() const override { return library_; }
    void size(int *w, int *h) const override {
        *w = width_;
        *h = height_;
    }

    void create(const WindowRequest &r) override {
        check_gallium_driver();
        // LIGHTLAB_OSMESA_LIBRARY names another libOSMesa (a Mesa build of your own).
        const char *override_lib = std::getenv("LIGHTLAB_OSMESA_LIBRARY");
        std::vector<const char *> candidates = {"libOSMesa.so.8", "libOSMesa.so"};
        if (override_lib && *override_lib) candidates = {override_lib};
        for (const char *candidate : candidates) {
            lib_ = dlopen(candidate, RTLD_NOW | RTLD_LOCAL);
            if (lib_) {
                library_ = candidate;
                break;
            }
        }
        if (!lib_)
            throw Error(kRuntimeFailure,
                        std::string("--backend osmesa: cannot load ") + candidates[0] +
                            " (install libosmesa6; Mesa 25.1 and later have no OSMesa: use "
                            "--backend egl)");
        auto sym = [&](const char *s) {
            void *p = dlsym(lib_, s);
            if (!p)
                throw Error(kRuntimeFailure, std::string("--backend osmesa: ") + library_ +
                                                 " has no " + s + " (a broken Mesa install?)");
            return p;
        };
        auto create_ext = reinterpret_cast<decltype(&OSMesaCreateContextExt)>(sym("OSMesaCreateContextExt"));
        auto make_current = reinterpret_cast<decltype(&OSMesaMakeCurrent)>(sym("OSMesaMakeCurrent"));
        auto get_integer = reinterpret_cast<decltype(&OSMesaGetIntegerv)>(sym("OSMesaGetIntegerv"));
        auto get_proc = reinterpret_cast<decltype(&OSMesaGetProcAddress)>(sym("OSMesaGetProcAddress"));
        destroy_ = reinterpret_cast<decltype(&OSMesaDestroyContext)>(sym("OSMesaDestroyContext"));

        const GLint depth = (r.mode & GLUT_DEPTH) ? 24 : 0;
        const GLint stencil = (r.mode & GLUT_STENCIL) ? 8 : 0;
        ctx_ = create_ext(OSMESA_RGBA, depth, stencil, 0, nullptr);
        if (!ctx_)
            throw Error(kRuntimeFailure, "--backend osmesa: OSMesaCreateContextExt failed (is "
                                         "GALLIUM_DRIVER set to a driver Mesa has?)");

        GLint max_w = 0, max_h = 0;
        get_integer(OSMESA_MAX_WIDTH, &max_w);
        get_integer(OSMESA_MAX_HEIGHT, &max_h);
        if (max_w <= 0 || max_h <= 0) max_w = max_h = 16384;  // llvmpipe's limit
        check_size("osmesa", r, max_w, max_h);
        width_ = r.width;
        height_ = r.height;
        buffer_.assign(static_cast<size_t>(width_) * static_cast<size_t>(height_) * 4, 0);
        if (!make_current(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
            throw Error(kRuntimeFailure, "--backend osmesa: OSMesaMakeCurrent failed for " +
                                             std::to_string(width_) + "x" + std::to_string(height_));
        const auto loader = [&](const char *n) { return reinterpret_cast<void *>(get_proc(n)); };
        fill_gl_table("osmesa", loader);
        load_shader_entries("osmesa", loader);
        clear_new_framebuffer();
    }

private:
    void *lib_ = nullptr;
    std::string library_;
    OSMesaContext ctx_ = nullptr;
    decltype(&OSMesaDestroyContext) destroy_ = nullptr;
    std::vector<unsigned char> buffer_;
    int width_ = 0, height_ = 0;
};

}  // namespace

std::unique_ptr<Backend> make_osmesa_backend() { return std::make_unique<OSMesaBackend>(); }

}  // namespace ll
