// The reference backend: lightlab's CPU implementation of the GL subset
// (reference/), offscreen. Every GL call of the program runs in reference/.
#include "../runtime.h"

#include "../../reference/api.h"
#include "../../reference/context.h"

namespace ll {
namespace {

constexpr int kMaxSize = 16384;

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
        if (r.width > kMaxSize || r.height > kMaxSize)
            throw Error(kUsageError, "--size " + std::to_string(r.width) + "x" + std::to_string(r.height) +
                                         ": larger than the reference backend allows (at most " +
                                         std::to_string(kMaxSize) + "x" + std::to_string(kMaxSize) + ")");
        ctx_ = std::make_unique<ref::Context>(r.width, r.height, (r.mode & GLUT_DEPTH) != 0,
                                              (r.mode & GLUT_STENCIL) != 0);
        ref::make_current(ctx_.get());
        GlTable t{};
        ref::fill_table(t);
        set_gl_table(t);
    }

private:
    std::unique_ptr<ref::Context> ctx_;
};

}  // namespace

std::unique_ptr<Backend> make_reference_backend() { return std::make_unique<ReferenceBackend>(); }

}  // namespace ll
