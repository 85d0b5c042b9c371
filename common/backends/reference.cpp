// The reference backend: lightlab's CPU implementation of the GL subset
// (reference/), offscreen. Every GL call of the program runs in reference/.
#include "backend.h"
#include "base/errors.h"
#include "dispatch/dispatch.h"

#include "reference/api.h"
#include "reference/context.h"
#include "reference/explain.h"
#include "reference/quirks.h"

#include <cstdlib>

namespace ll {
namespace {

// GL_VERSION of the Mesa on this machine, from a 1x1 context of the first
// Mesa backend that starts (about 80 ms with llvmpipe); "" when none does.
std::string installed_mesa_gl_version() {
    for (auto make : {make_egl_backend, make_osmesa_backend}) {
        try {
            std::unique_ptr<Backend> b = make();
            if (!b) continue;
            WindowRequest r;
            r.width = r.height = 1;
            b->create(r);
            const GLubyte *s = gl.GetString(GL_VERSION);
            if (s) return reinterpret_cast<const char *>(s);
        } catch (const Error &) {
            // this backend cannot start here: try the next
        }
    }
    return "";
}

constexpr int kMaxSize = 16384;

// What resolve_reference_target chose, for the next context.
ref::Target g_target;

// The context this process draws on: its quirk notes are said at exit.
const ref::Context *g_drawn = nullptr;
void say_quirk_notes() {
    if (!g_drawn) return;
    for (const std::string &note : ref::quirk_notes(*g_drawn))
        std::fprintf(stderr, "%s: %s\n", program_name().c_str(), note.c_str());
}

class ReferenceBackend final : public Backend {
public:
    const char *name() const override { return "reference"; }
    bool offscreen() const override { return true; }
    std::string describe() const override { return "lightlab's CPU reference, reference/"; }
    void size(int *w, int *h) const override {
        *w = ctx_ ? ctx_->width : 0;
        *h = ctx_ ? ctx_->height : 0;
    }
    void create(const WindowRequest &r) override {
        check_size("reference", r, kMaxSize, kMaxSize);
        // The reference's settings (reference/config.h), from lightlab's options.
        ref::Config config;
        config.target = g_target;
        if (r.options) {
            config.phong = r.options->shading == "phong";
            config.explain_x = r.options->explain_x;
            config.explain_y = r.options->explain_y;
        }
        config.fail = [](const std::string &sentence) { die(kRuntimeFailure, sentence); };
        ctx_ = std::make_unique<ref::Context>(r.width, r.height, (r.mode & GLUT_DEPTH) != 0,
                                              (r.mode & GLUT_STENCIL) != 0, std::move(config));
        ref::make_current(ctx_.get());
        if (!g_drawn) {
            // The quirk table (a function's static) is made before the
            // handler is registered, so it is destroyed after the handler runs.
            (void)ref::quirk_table();
            std::atexit(say_quirk_notes);
        }
        g_drawn = ctx_.get();
        GlTable t{};
        ref::fill_table(t);
        set_gl_table(t);
        // --explain: the draw calls' labels (dispatch.cpp, lightlab's GLUT
        // and GLU) go to the context's records.
        if (ctx_->explain) {
            CallObserver o;
            o.draw = [](const std::string &call) { ref::explain_call(call); };
            o.new_frame = [] { ref::explain_new_frame(); };
            set_call_observer(std::move(o));
        }
    }

private:
    std::unique_ptr<ref::Context> ctx_;
};

}  // namespace

std::unique_ptr<Backend> make_reference_backend() { return std::make_unique<ReferenceBackend>(); }

std::string quirk_set_for(const std::string &gl_version, bool *measured) {
    const ref::MesaVersion v = ref::parse_mesa_version(gl_version);
    return "mesa-" + ref::measured_release_for(v, measured).text();
}

std::string resolve_reference_target(const std::string &mode, bool quiet) {
    ref::Target t;
    t.follow_mesa = mode != "spec";
    if (mode.rfind("mesa-", 0) == 0) {
        bool exact = false;
        t.mesa = ref::measured_release_for(ref::parse_mesa_version("Mesa " + mode.substr(5)), &exact);
        if (!exact) {  // options.cpp accepts only measured releases
            throw Error(kUsageError, "--reference " + mode + ": not a Mesa release the quirk table has measured");
        }
        g_target = t;
        return mode;
    }
    // The Mesa on this machine: named by the environment (as this runtime
    // names it for the programs it starts), or asked.
    const char *env = std::getenv("LIGHTLAB_MESA_VERSION");
    std::string version = env && *env ? std::string(env) : "";
    if (version.empty()) {
        const ref::MesaVersion v = ref::parse_mesa_version(installed_mesa_gl_version());
        version = v.major ? v.text() : "none";
        setenv("LIGHTLAB_MESA_VERSION", version.c_str(), 1);
    }
    const ref::MesaVersion v = ref::parse_mesa_version("Mesa " + version);
    bool exact = false;
    t.mesa = ref::measured_release_for(v, &exact);
    g_target = t;
    if (!exact && !quiet) {
        std::string measured;
        for (const ref::MesaVersion &m : ref::kMeasuredMesa) measured += (measured.empty() ? "" : ", ") + m.text();
        std::fprintf(stderr, "%s: note: %s; the reference follows the newest Mesa it was measured against, %s "
                             "(measured: %s; --reference mesa-X.Y names one)\n",
                     program_name().c_str(),
                     v.major ? ("the quirk table has not measured Mesa " + version).c_str()
                             : "no Mesa answers on this machine (egl and osmesa)",
                     t.mesa.text().c_str(), measured.c_str());
    }
    return t.follow_mesa ? "mesa-" + t.mesa.text() : "spec (Mesa " + t.mesa.text() + "'s rasterization)";
}

}  // namespace ll
