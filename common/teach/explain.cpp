// --explain X,Y and --explain-json FILE in the runtime: what the program's
// frames and draw calls tell the explanation, and its report. The value is
// built from the reference's records (explain_build.cpp) and printed as
// text and as JSON (explain_print.cpp). On a Mesa backend the reference
// renders the same frame in a second process, given Mesa's pixel, and its
// one explanation says whether the two are equal.
#include "explain.h"
#include "base/errors.h"
#include "base/options.h"
#include "base/process.h"
#include "dispatch/dispatch.h"
#include "explanation.h"
#include "image/image.h"

#include <cstdio>
#include <cstdlib>
#include <unistd.h>

namespace ll {

namespace {

int g_begins = 0;

// --explain-mesa BACKEND,R,G,B (its form checked by parse_options): Mesa's
// pixel, beside the reference's.
MesaPixel mesa_pixel(const std::string &text, const int reference[3]) {
    MesaPixel m;
    parse_explain_mesa(text, &m.backend, m.value);
    m.equal = m.value[0] == reference[0] && m.value[1] == reference[1] && m.value[2] == reference[2];
    return m;
}

}  // namespace

int explain_begin_count() { return ++g_begins; }

void explain_draw(const std::string &function, const std::vector<double> &args) {
    if (!observing_calls()) return;
    std::string s = function + "(";
    for (size_t i = 0; i < args.size(); i++) s += (i ? ", " : "") + explain_number(args[i]);
    observe_draw(s + ")");
}

void explain_frame_start() {
    g_begins = 0;
    observe_new_frame();
}

void explain_report_reference(const Options &o, const Image &frame) {
    Explanation e = build_explanation(o.explain_x, o.explain_y, frame);
    if (!o.explain_mesa.empty()) e.mesa = mesa_pixel(o.explain_mesa, e.value);
    std::fputs(explanation_text(e).c_str(), stdout);
    std::fflush(stdout);
    if (!o.explain_json.empty())
        write_text_file(o.explain_json, explanation_json(e), "--explain-json " + o.explain_json);
}

void explain_report_mesa(const Options &o, const char *backend, const Image &frame) {
    // The reference renders the same frame in a second process, is given
    // Mesa's pixel, and explains both.
    char dir[] = "/tmp/lightlab-explain-XXXXXX";
    if (!mkdtemp(dir)) throw Error(kRuntimeFailure, "--explain: cannot make a temporary directory");
    const std::string ref_png = std::string(dir) + "/reference.png";
    const unsigned char *px = &frame.rgb[(static_cast<size_t>(o.explain_y) * frame.width + o.explain_x) * 3];
    std::vector<std::string> args = rerun_arguments(o, "reference", ref_png, frame.width, frame.height);
    args.insert(args.end(), {"--explain", std::to_string(o.explain_x) + "," + std::to_string(o.explain_y),
                             "--explain-mesa", std::string(backend) + "," + std::to_string(px[0]) + "," +
                                                   std::to_string(px[1]) + "," + std::to_string(px[2]),
                             "--quiet"});
    if (!o.explain_json.empty()) args.insert(args.end(), {"--explain-json", o.explain_json});
    const int status = run_and_wait("/proc/self/exe", args);
    std::remove(ref_png.c_str());
    rmdir(dir);
    if (status != 0) throw Error(kRuntimeFailure, "--explain: the reference's run failed (its message is above)");
}

}  // namespace ll
