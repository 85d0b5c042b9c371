// The egl backend: an EGL context with no window, rendering into a pbuffer.
// This is OSMesa's successor: Mesa 25.1 removed OSMesa.
//
// Why a pbuffer and not a framebuffer object: Mesa draws window-system
// buffers (GLX windows, OSMesa buffers, pbuffers) with the viewport's y
// flipped, user FBOs without. The flip changes the rounding of window y by
// an ULP here and there, and with it a few pixels by 1 LSB (4 of 810000 in
// light-colors, on llvmpipe and softpipe alike). A pbuffer gives the same
// pixels as freeglut's window and OSMesa's buffer.
//
//   default                 EGL_MESA_platform_surfaceless (Mesa's llvmpipe or
//                           softpipe, GALLIUM_DRIVER picks)
//   LIGHTLAB_EGL_DEVICE=N   EGL_EXT_platform_device, device N of
//                           eglQueryDevicesEXT (a GPU, e.g. NVIDIA's EGL)
//
// libEGL is opened with dlopen for the same reasons as libOSMesa.
#include "backend.h"
#include "base/errors.h"
#include "dispatch/dispatch.h"
#include "teach/phong.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <cstdlib>
#include <cstring>

namespace ll {
namespace {

// The EGL functions create calls, looked up by name all together before
// the first of them is called (eglMakeCurrent and eglTerminate are kept in
// the backend: its destructor calls them).
struct EglEntries {
    PFNEGLQUERYSTRINGPROC query_string;
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display;
    PFNEGLINITIALIZEPROC initialize;
    PFNEGLBINDAPIPROC bind_api;
    PFNEGLCHOOSECONFIGPROC choose_config;
    PFNEGLCREATECONTEXTPROC create_context;
    PFNEGLGETCONFIGATTRIBPROC get_config_attrib;
    PFNEGLCREATEPBUFFERSURFACEPROC create_pbuffer;
};

// Whether a space-separated extension string (null: none) names ext.
bool has_extension(const char *extensions, const char *ext) {
    return extensions && std::strstr(extensions, ext) != nullptr;
}

class EglBackend final : public Backend {
public:
    ~EglBackend() override {
        if (dpy_ != EGL_NO_DISPLAY && terminate_) {
            make_current_(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            terminate_(dpy_);
        }
    }
    const char *name() const override { return "egl"; }
    bool offscreen() const override { return true; }
    std::string describe() const override { return description_; }
    void size(int *w, int *h) const override {
        *w = width_;
        *h = height_;
    }

    void create(const WindowRequest &r) override {
        load_library();
        const EglEntries egl = look_up_entries();
        open_display(egl);
        const bool depth = (r.mode & GLUT_DEPTH) != 0, stencil = (r.mode & GLUT_STENCIL) != 0;
        const EGLConfig config = choose_config(egl, depth, stencil);
        make_current_pbuffer(egl, config, r);

        const auto loader = [&](const char *n) { return reinterpret_cast<void *>(get_proc_(n)); };
        fill_gl_table("egl", loader);
        load_shader_entries("egl", loader);
        clear_new_framebuffer();
    }

private:
    // libEGL, and its eglGetProcAddress.
    void load_library() {
        // LIGHTLAB_EGL_LIBRARY names another libEGL (a Mesa build of your own).
        const char *override_lib = std::getenv("LIGHTLAB_EGL_LIBRARY");
        const std::string library = override_lib && *override_lib ? override_lib : "libEGL.so.1";
        lib_ = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!lib_)
            throw Error(kRuntimeFailure, "--backend egl: cannot load " + library +
                                             " (install libegl1 and libegl-mesa0)");
        get_proc_ = reinterpret_cast<PFNEGLGETPROCADDRESSPROC>(dlsym(lib_, "eglGetProcAddress"));
        if (!get_proc_)
            throw Error(kRuntimeFailure, "--backend egl: " + library +
                                             " has no eglGetProcAddress (is it libEGL? unset LIGHTLAB_EGL_LIBRARY)");
    }

    // An EGL function by name: eglGetProcAddress's, else libEGL's symbol.
    void *entry(const char *n) const {
        void *p = reinterpret_cast<void *>(get_proc_(n));
        if (!p) p = dlsym(lib_, n);
        if (!p) throw Error(kRuntimeFailure, std::string("--backend egl: libEGL has no ") + n);
        return p;
    }

    EglEntries look_up_entries() {
        EglEntries egl;
        egl.query_string = reinterpret_cast<PFNEGLQUERYSTRINGPROC>(entry("eglQueryString"));
        egl.get_platform_display =
            reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(entry("eglGetPlatformDisplayEXT"));
        egl.initialize = reinterpret_cast<PFNEGLINITIALIZEPROC>(entry("eglInitialize"));
        egl.bind_api = reinterpret_cast<PFNEGLBINDAPIPROC>(entry("eglBindAPI"));
        egl.choose_config = reinterpret_cast<PFNEGLCHOOSECONFIGPROC>(entry("eglChooseConfig"));
        egl.create_context = reinterpret_cast<PFNEGLCREATECONTEXTPROC>(entry("eglCreateContext"));
        egl.get_config_attrib = reinterpret_cast<PFNEGLGETCONFIGATTRIBPROC>(entry("eglGetConfigAttrib"));
        egl.create_pbuffer = reinterpret_cast<PFNEGLCREATEPBUFFERSURFACEPROC>(entry("eglCreatePbufferSurface"));
        make_current_ = reinterpret_cast<PFNEGLMAKECURRENTPROC>(entry("eglMakeCurrent"));
        terminate_ = reinterpret_cast<PFNEGLTERMINATEPROC>(entry("eglTerminate"));
        return egl;
    }

    // The display (the platform the top of this file names), initialised,
    // with desktop OpenGL bound.
    void open_display(const EglEntries &egl) {
        const char *client_ext = egl.query_string(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        const char *device_env = std::getenv("LIGHTLAB_EGL_DEVICE");
        if (device_env && *device_env)
            open_device_display(egl, client_ext, device_env);
        else
            open_surfaceless_display(egl, client_ext);
        EGLint major = 0, minor = 0;
        if (dpy_ == EGL_NO_DISPLAY || !egl.initialize(dpy_, &major, &minor)) {
            dpy_ = EGL_NO_DISPLAY;
            throw Error(kRuntimeFailure, "--backend egl: no EGL display (" + description_ +
                                             " did not initialise; install libegl-mesa0)");
        }
        description_ += ", EGL " + std::to_string(major) + "." + std::to_string(minor);
        if (!egl.bind_api(EGL_OPENGL_API))
            throw Error(kRuntimeFailure, "--backend egl: this EGL has no desktop OpenGL");
    }

    // LIGHTLAB_EGL_DEVICE=N: device N of eglQueryDevicesEXT.
    void open_device_display(const EglEntries &egl, const char *client_ext, const char *device_env) {
        if (!has_extension(client_ext, "EGL_EXT_platform_device"))
            throw Error(kRuntimeFailure, "--backend egl: LIGHTLAB_EGL_DEVICE is set but libEGL "
                                         "lacks EGL_EXT_platform_device (unset it to use Mesa)");
        auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(entry("eglQueryDevicesEXT"));
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        query_devices(16, devices, &count);
        const std::string digits = device_env;
        bool number = digits.size() <= 3;
        for (char c : digits) number &= (c >= '0' && c <= '9');
        if (!number)
            throw Error(kUsageError, "LIGHTLAB_EGL_DEVICE=" + digits +
                                         ": not a device number (0, 1, ...; unset it for Mesa's surfaceless EGL)");
        const int want = std::atoi(device_env);
        if (want >= count)
            throw Error(kUsageError, std::string("LIGHTLAB_EGL_DEVICE=") + device_env +
                                         ": no such EGL device (this machine has " +
                                         std::to_string(count) + ", numbered from 0)");
        dpy_ = egl.get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[want], nullptr);
        description_ = std::string("EGL device ") + std::to_string(want) + " of " +
                       std::to_string(count);
    }

    // The default: Mesa's surfaceless platform, its driver GALLIUM_DRIVER's.
    void open_surfaceless_display(const EglEntries &egl, const char *client_ext) {
        check_gallium_driver();
        if (!has_extension(client_ext, "EGL_MESA_platform_surfaceless"))
            throw Error(kRuntimeFailure,
                        "--backend egl: libEGL lacks EGL_MESA_platform_surfaceless (install "
                        "libegl-mesa0, or set LIGHTLAB_EGL_DEVICE=0 for a GPU's EGL device)");
        dpy_ = egl.get_platform_display(EGL_PLATFORM_SURFACELESS_MESA,
                                        reinterpret_cast<void *>(EGL_DEFAULT_DISPLAY), nullptr);
        description_ = "EGL_MESA_platform_surfaceless";
    }

    // The config a GLUT window of this mode gets: desktop OpenGL, a pbuffer,
    // 8-bit RGB, 24-bit depth or none.
    EGLConfig choose_config(const EglEntries &egl, bool depth, bool stencil) const {
        const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                         EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                         EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                                         EGL_DEPTH_SIZE, depth ? 24 : 0,
                                         EGL_STENCIL_SIZE, stencil ? 8 : 0, EGL_NONE};
        // eglChooseConfig puts deeper colour first (10-bit before 8-bit), so
        // take the first config that is exactly what a GLUT window gets.
        EGLConfig configs[256];
        EGLint n = 0;
        egl.choose_config(dpy_, config_attribs, configs, 256, &n);
        EGLConfig config = nullptr;
        for (EGLint i = 0; i < n && !config; i++) {
            EGLint red = 0, green = 0, blue = 0, z = 0;
            egl.get_config_attrib(dpy_, configs[i], EGL_RED_SIZE, &red);
            egl.get_config_attrib(dpy_, configs[i], EGL_GREEN_SIZE, &green);
            egl.get_config_attrib(dpy_, configs[i], EGL_BLUE_SIZE, &blue);
            egl.get_config_attrib(dpy_, configs[i], EGL_DEPTH_SIZE, &z);
            if (red == 8 && green == 8 && blue == 8 && z == (depth ? 24 : 0)) config = configs[i];
        }
        if (!config)
            throw Error(kRuntimeFailure, "--backend egl: no EGL config with desktop OpenGL, a "
                                         "pbuffer, 8-bit RGB and " + std::string(depth ? "24" : "no") +
                                         "-bit depth");
        return config;
    }

    // A pbuffer of the window's size (within the config's largest) and a
    // context on it, made current.
    void make_current_pbuffer(const EglEntries &egl, EGLConfig config, const WindowRequest &r) {
        EGLint max_w = 0, max_h = 0;
        egl.get_config_attrib(dpy_, config, EGL_MAX_PBUFFER_WIDTH, &max_w);
        egl.get_config_attrib(dpy_, config, EGL_MAX_PBUFFER_HEIGHT, &max_h);
        check_size("egl", r, max_w, max_h);
        width_ = r.width;
        height_ = r.height;
        const EGLint pbuffer_attribs[] = {EGL_WIDTH, width_, EGL_HEIGHT, height_, EGL_NONE};
        EGLSurface surface = egl.create_pbuffer(dpy_, config, pbuffer_attribs);
        if (surface == EGL_NO_SURFACE)
            throw Error(kRuntimeFailure, "--backend egl: cannot create a " + std::to_string(width_) +
                                             "x" + std::to_string(height_) + " pbuffer");
        // No version asked: a compatibility context, which fixed-function GL needs.
        EGLContext ctx = egl.create_context(dpy_, config, EGL_NO_CONTEXT, nullptr);
        if (ctx == EGL_NO_CONTEXT)
            throw Error(kRuntimeFailure, "--backend egl: eglCreateContext failed");
        if (!make_current_(dpy_, surface, surface, ctx))
            throw Error(kRuntimeFailure, "--backend egl: eglMakeCurrent failed");
    }

    void *lib_ = nullptr;
    PFNEGLGETPROCADDRESSPROC get_proc_ = nullptr;
    EGLDisplay dpy_ = EGL_NO_DISPLAY;
    PFNEGLMAKECURRENTPROC make_current_ = nullptr;
    PFNEGLTERMINATEPROC terminate_ = nullptr;
    std::string description_;
    int width_ = 0, height_ = 0;
};

}  // namespace

std::unique_ptr<Backend> make_egl_backend() { return std::make_unique<EglBackend>(); }

}  // namespace ll
