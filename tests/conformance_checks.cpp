// The conformance checks other than the pixels (test_conformance.cpp says
// the form of the arguments): a program's printed lines on Mesa against the
// reference's, the quirks' panels and lines under --reference spec, the GL
// errors program, and the README's quirk table.
#include "conformance_checks.h"

#include "../common/image/image.h"
#include "../reference/quirks.h"
#include "support.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

// The Mesa this machine has, as the reference looked it up ("25.0.7").
std::string mesa_here() {
    const char *v = std::getenv("LIGHTLAB_MESA_VERSION");
    return v ? v : "";
}
// What the reference copies for this Mesa (the measured release, "25.0").
ll::ref::Target this_target() {
    bool exact = false;
    ll::ref::Target t;
    t.mesa = ll::ref::measured_release_for(ll::ref::parse_mesa_version("Mesa " + mesa_here()), &exact);
    return t;
}
std::string this_release() { return this_target().mesa.text(); }
// Whether version ("25.0.7") is of one of the releases ("25.0", or several
// separated by spaces: "25.0 26.2").
bool same_release(const char *releases, const std::string &version) {
    std::istringstream in(releases);
    for (std::string r; in >> r;)
        if (version.compare(0, r.size(), r) == 0 && (version.size() == r.size() || version[r.size()] == '.'))
            return true;
    return false;
}

// The quirks the reference noted it copied (reference/quirks.h: one stderr
// line each, "... here, and the reference copied it (quirk NAME) ..."), as
// "NAME §SECTION" for the report; empty when it copied none.
std::string quirks_noted(const std::string &err) {
    std::string out;
    for (const std::string &line : lltest::lines(err)) {
        const size_t at = line.find("(quirk ");
        if (at == std::string::npos) continue;
        const std::string name = line.substr(at + 7, line.find(')', at) - at - 7);
        for (const auto &q : ll::ref::quirk_table())
            if (name == q.name) out += (out.empty() ? "" : "; ") + name + " §" + q.section;
    }
    return out;
}

// One line of DIR/quirks.tsv for ci/report's "Where Mesa departs from GL 2.1":
// backend, program, quirk name, GL 2.1 section, what GL says, what Mesa does,
// Mesa versions, the evidence in words, Mesa's image and --reference spec's
// ("-" when the evidence is printed lines).
void write_quirk_evidence(FILE *f, const std::string &backend, const std::string &program, const ll::ref::Quirk &q,
                          const std::string &evidence, const std::string &mesa_png, const std::string &spec_png) {
    if (!f) return;
    std::fprintf(f, "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", backend.c_str(), program.c_str(), q.name, q.section,
                 q.spec, q.mesa, ll::ref::releases_text(q).c_str(), evidence.c_str(), mesa_png.c_str(), spec_png.c_str());
}

// Lines of a state-printing program that one Mesa release prints otherwise
// and the reference cannot follow, each measured, with the reason.
struct KnownLineGap {
    const char *program, *mesa;
    size_t first, last;  // the lines, from 1
    const char *reason;
};
const KnownLineGap kKnownLineGaps[] = {
    {"state-queries", "25.0 26.2", 3, 4,
     "case 3: after glGet(GL_CURRENT_COLOR) Mesa 25.0 (and 26.2) answers glGetMaterialfv with the glMaterial's blue, before and "
     "after a draw that it draws in the current colour's orange: it keeps the material it answers with apart from "
     "the one it draws, where the reference, with one material, answers orange as it draws"},
};
const KnownLineGap *known_line_gap(const std::string &program, size_t line) {
    for (const KnownLineGap &g : kKnownLineGaps)
        if (program == g.program && same_release(g.mesa, mesa_here()) && line >= g.first && line <= g.last) return &g;
    return nullptr;
}

namespace {

// Mesa's runs: GALLIUM_DRIVER as the check's configuration names it.
std::map<std::string, std::string> mesa_env(const CheckArgs &a) { return {{"GALLIUM_DRIVER", a.driver}}; }

// Panels in a 4x3 grid, left to right, top to bottom (quirks.c).
constexpr int kColumns = 4, kRows = 3, kPanels = kColumns * kRows;

// Panel `panel` of `from` alone (pw x ph), written to `path`, for the report.
std::string crop_panel(const ll::Image &from, int panel, int pw, int ph, const std::string &path) {
    ll::Image p;
    p.width = pw;
    p.height = ph;
    for (int y = 0; y < p.height; y++) {
        const size_t row = (static_cast<size_t>(y + (panel / kColumns) * ph) * from.width +
                            static_cast<size_t>((panel % kColumns) * pw)) * 3;
        p.rgb.insert(p.rgb.end(), from.rgb.begin() + static_cast<long>(row),
                     from.rgb.begin() + static_cast<long>(row + static_cast<size_t>(p.width) * 3));
    }
    ll::write_image(p, path);
    return path;
}

}  // namespace

int check_quirks_spec(const CheckArgs &args) {
    // The quirks program (tests/conformance/quirks.c): with --reference
    // spec the reference must differ from Mesa in each quirk's panel
    // (the first two, in the table's order) and nowhere else.
    const std::string &backend = args.backend, dir = lltest::fresh_dir("conformance/quirks-spec." + backend);
    const std::string mesa = dir + "/quirks." + backend + ".png", spec = dir + "/quirks.reference-spec.png";
    auto a = lltest::run({lltest::bin(args.program), "--backend", backend, "--output", mesa}, ".", mesa_env(args));
    auto b = lltest::run({lltest::bin(args.program), "--backend", "reference", "--reference", "spec", "--output", spec});
    if (a.exit_code || a.signal || b.exit_code || b.signal) {
        std::printf("FAIL: quirks exited %d on %s, %d on the reference: %s%s\n", a.exit_code, backend.c_str(),
                    b.exit_code, a.err.c_str(), b.err.c_str());
        return 1;
    }
    const ll::Image ia = lltest::load(mesa), ib = lltest::load(spec);
        const int pw = ia.width / kColumns, ph = ia.height / kRows;
    long long differing[kPanels] = {};
    for (int y = 0; y < ia.height; y++)
        for (int x = 0; x < ia.width; x++) {
            const size_t at = (static_cast<size_t>(y) * ia.width + x) * 3;
            if (std::memcmp(&ia.rgb[at], &ib.rgb[at], 3) != 0) differing[(y / ph) * kColumns + x / pw]++;
        }
    // The quirks with a panel, in the table's order (the others show
    // only in what queries read back: quirk-output state-queries).
    std::vector<ll::ref::Quirk> table;
    for (const auto &q : ll::ref::quirk_table())
        if (!q.queries_only) table.push_back(q);
    int failures = 0;
    FILE *evidence = std::fopen((dir + "/quirks.tsv").c_str(), "w");
    for (int panel = 0; panel < kPanels; panel++) {
        const bool quirk = panel < static_cast<int>(table.size());
        // A quirk this release of Mesa does not have: Mesa follows GL
        // 2.1 in its panel, as --reference spec does.
        const bool here = quirk && ll::ref::quirk_in(this_target(), table[panel].id);
        const bool ok = here ? differing[panel] > 0 : differing[panel] == 0;
        failures += !ok;
        if (quirk) {
            const std::string stem = dir + "/panel-" + std::to_string(panel + 1);
            write_quirk_evidence(evidence, backend, "quirks", table[panel],
                                 "panel " + std::to_string(panel + 1) + ": " + std::to_string(differing[panel]) +
                                     " pixels differ between " + backend + " and --reference spec",
                                 crop_panel(ia, panel, pw, ph, stem + "." + backend + ".png"),
                                 crop_panel(ib, panel, pw, ph, stem + ".spec.png"));
        }
        std::printf("%s: panel %d (%s): %lld pixels differ between %s and --reference spec (%s)\n",
                    ok ? "ok" : "FAIL", panel + 1, quirk ? table[panel].name : "no quirk", differing[panel],
                    backend.c_str(),
                    here    ? "Mesa departs from GL 2.1 here: some must"
                    : quirk ? ("Mesa " + this_release() + " follows GL 2.1 here: none may").c_str()
                            : "none may");
    }
    if (evidence) std::fclose(evidence);
    std::printf("%d passed, %d failed\n", kPanels - failures, failures);
    return failures ? 1 : 0;
}

int check_gl_errors(const CheckArgs &a) {
    // The errors program: the same lines from every backend, and GL's;
    // and lightlab's report of each error as it happens, on stderr, the
    // same lines on every backend (gl-errors.reports).
    std::ifstream in(std::string(LIGHTLAB_SOURCE_DIR "/tests/conformance/") + a.program + ".expected");
    std::stringstream expected;
    expected << in.rdbuf();
    std::ifstream rin(std::string(LIGHTLAB_SOURCE_DIR "/tests/conformance/") + a.program + ".reports");
    std::stringstream expected_reports;
    expected_reports << rin.rdbuf();
    int failures = 0;
    const std::string dir = lltest::fresh_dir("conformance/" + a.program);
    const std::vector<std::string> backends = lltest::backends({"reference"});
    for (const std::string &name : backends) {
        const char *backend = name.c_str();
        auto r = lltest::run({lltest::bin(a.program), "--backend", backend, "--output", dir + "/" + a.program + ".png"});
        if (r.exit_code != 0 || r.signal != 0) {
            std::printf("FAIL: %s --backend %s exited %d (signal %d): %s\n", a.program.c_str(), backend, r.exit_code, r.signal,
                        r.err.c_str());
            failures++;
        } else if (r.out != expected.str()) {
            std::printf("FAIL: %s --backend %s printed, where %s.expected has:\n%s\n---\n%s\n", a.program.c_str(),
                        backend, a.program.c_str(),
                        r.out.c_str(), expected.str().c_str());
            failures++;
        } else if (std::string reports; [&] {
                       for (const std::string &l : lltest::lines(r.err))
                           if (l.find(" from gl") != std::string::npos) reports += l + "\n";
                       return reports != expected_reports.str();
                   }()) {
            std::printf("FAIL: %s --backend %s reported on stderr, where %s.reports has:\n%s\n---\n%s\n",
                        a.program.c_str(), backend, a.program.c_str(), r.err.c_str(), expected_reports.str().c_str());
            failures++;
        } else {
            std::printf("ok: %s --backend %s: %zu lines as expected\n", a.program.c_str(), backend, lltest::lines(r.out).size());
        }
    }
    std::printf("%d passed, %d failed\n", static_cast<int>(backends.size()) - failures, failures);
    return failures ? 1 : 0;
}

int check_same_output(const CheckArgs &args) {
    // An absurd-input program (tests/absurd/): each line is one case's
    // pixel summary (count, box, centre, hash, glGetError); Mesa's lines
    // and the reference's must be the same, line for line.
    const std::string &program = args.program, &backend = args.backend;
    const std::string dir = lltest::fresh_dir("conformance/" + program + "." + backend);
    auto mesa = lltest::run({lltest::bin(program), "--backend", backend, "--output", dir + "/mesa.png"}, ".", mesa_env(args));
    auto ref = lltest::run({lltest::bin(program), "--backend", "reference", "--output", dir + "/reference.png"});
    if (mesa.exit_code != 0 || mesa.signal || ref.exit_code != 0 || ref.signal) {
        std::printf("FAIL: %s exited %d (signal %d) on %s, %d (signal %d) on the reference:\n%s%s\n", program.c_str(),
                    mesa.exit_code, mesa.signal, backend.c_str(), ref.exit_code, ref.signal, mesa.err.c_str(),
                    ref.err.c_str());
        std::printf("0 passed, 1 failed\n");
        return 1;
    }
    const auto a = lltest::lines(mesa.out), b = lltest::lines(ref.out);
    int passed = 0, failed = 0;
    for (size_t i = 0; i < std::max(a.size(), b.size()); i++) {
        const std::string la = i < a.size() ? a[i] : "(no line)", lb = i < b.size() ? b[i] : "(no line)";
        if (la == lb) {
            passed++;
        } else {
            failed++;
            std::printf("FAIL: case %zu differs\n  %-9s %s\n  %-9s %s\n", i + 1, backend.c_str(), la.c_str(),
                        "reference", lb.c_str());
        }
    }
    std::printf("%s on %s vs the reference: %zu cases\n%d passed, %d failed\n", program.c_str(), backend.c_str(),
                a.size(), passed, failed);
    return failed ? 1 : 0;
}

int check_readme_quirks(const CheckArgs &) {
    // The README's quirk table has one row per quirk of the table in
    // reference/quirks.cpp, "| `NAME` | §SECTION |", and no other.
    std::ifstream in(LIGHTLAB_SOURCE_DIR "/README.md");
    std::vector<std::string> rows;
    for (std::string line; std::getline(in, line);)
        if (line.compare(0, 3, "| `") == 0 && line.find("` | §") != std::string::npos) rows.push_back(line);
    int failures = 0;
    // Each row ends with one column per measured release, "yes" or
    // "no" as the table's `present` says.
    for (const auto &q : ll::ref::quirk_table()) {
        const std::string head = std::string("| `") + q.name + "` | §" + q.section + " |";
        std::string tail;
        for (int i = 0; i < ll::ref::kMeasuredReleases; i++) tail += q.present[i] ? " yes |" : " no |";
        const auto row = std::find_if(rows.begin(), rows.end(),
                                      [&](const std::string &r) { return r.compare(0, head.size(), head) == 0; });
        const bool found = row != rows.end();
        const bool releases = found && row->size() >= tail.size() &&
                              row->compare(row->size() - tail.size(), tail.size(), tail) == 0;
        std::printf("%s: %s\n", found && releases ? "ok" : "FAIL",
                    (head + (!found     ? ": no such row in README.md"
                             : releases ? tail
                                        : ": its release columns are not" + tail + " (reference/quirks.cpp)"))
                        .c_str());
        failures += !(found && releases);
    }
    if (rows.size() != ll::ref::quirk_table().size()) {
        std::printf("FAIL: README.md has %zu quirk rows, the table %zu\n", rows.size(), ll::ref::quirk_table().size());
        failures++;
    }
    std::printf("%d failed\n", failures);
    return failures ? 1 : 0;
}

int check_quirk_output(const CheckArgs &args) {
    // A program that prints state (tests/conformance/state-queries.c):
    // the reference prints Mesa's lines, each one; with --reference spec
    // it differs from Mesa exactly on the lines marked "[quirk NAME]",
    // where Mesa departs from GL 2.1, and NAME is in the quirk table.
    const std::string &program = args.program, &backend = args.backend;
    const std::string dir = lltest::fresh_dir("conformance/" + program + "-output." + backend);
    auto mesa = lltest::run({lltest::bin(program), "--backend", backend, "--output", dir + "/mesa.png"}, ".", mesa_env(args));
    auto ref = lltest::run({lltest::bin(program), "--backend", "reference", "--output", dir + "/reference.png"});
    auto spec = lltest::run(
        {lltest::bin(program), "--backend", "reference", "--reference", "spec", "--output", dir + "/spec.png"});
    for (const auto *r : {&mesa, &ref, &spec})
        if (r->exit_code || r->signal) {
            std::printf("FAIL: %s exited %d (signal %d): %s\n0 passed, 1 failed\n", program.c_str(), r->exit_code,
                        r->signal, r->err.c_str());
            return 1;
        }
    const auto a = lltest::lines(mesa.out), b = lltest::lines(ref.out), c = lltest::lines(spec.out);
    int passed = 0, failed = 0;
    std::map<std::string, int> marked, differing;  // by quirk name
    if (a.size() != b.size() || a.size() != c.size()) {
        std::printf("FAIL: %zu lines on %s, %zu on the reference, %zu on --reference spec\n", a.size(),
                    backend.c_str(), b.size(), c.size());
        failed++;
    }
    for (size_t i = 0; i < std::min({a.size(), b.size(), c.size()}); i++) {
        const size_t mark = a[i].find(" [quirk ");
        std::string name;
        if (mark != std::string::npos) name = a[i].substr(mark + 8, a[i].size() - mark - 9);
        bool known = false, here = false;  // here: this release of Mesa has the quirk
        for (const auto &q : ll::ref::quirk_table())
            if (name == q.name) known = true, here = ll::ref::quirk_in(this_target(), q.id);
        const bool same_as_mesa = b[i] == a[i], spec_differs = c[i] != a[i];
        if (!name.empty()) {
            marked[name]++;
            differing[name] += spec_differs;
        }
        const bool ok = same_as_mesa && (name.empty() ? !spec_differs : known && spec_differs == here);
        const KnownLineGap *gap = ok ? nullptr : known_line_gap(program, i + 1);
        if (gap) {
            std::printf("known gap: line %zu, Mesa %s (%s)\n  %-16s %s\n  %-16s %s\n", i + 1, gap->mesa,
                        gap->reason, backend.c_str(), a[i].c_str(), "reference", b[i].c_str());
            passed++;
            continue;
        }
        (ok ? passed : failed)++;
        if (!ok)
            std::printf("FAIL: line %zu%s\n  %-16s %s\n  %-16s %s\n  %-16s %s\n", i + 1,
                        name.empty() ? " (no quirk: all three must agree)"
                        : !known     ? " (marked with a quirk the table does not have)"
                        : here       ? " (a quirk: the reference as Mesa, --reference spec not)"
                                     : " (a quirk this Mesa release does not have: all three must agree)",
                        backend.c_str(), a[i].c_str(), "reference", b[i].c_str(), "reference spec", c[i].c_str());
    }
    if (FILE *f = std::fopen((dir + "/quirks.tsv").c_str(), "w")) {
        for (const auto &q : ll::ref::quirk_table())
            if (marked.count(q.name))
                write_quirk_evidence(f, backend, program, q,
                                     std::to_string(differing[q.name]) + " of the " + std::to_string(marked[q.name]) +
                                         " lines marked with it differ between " + backend +
                                         " and --reference spec (the reference prints " + backend + "'s)",
                                     "-", "-");
        std::fclose(f);
    }
    std::printf("%s on %s, the reference and --reference spec: %zu lines\n%d passed, %d failed\n",
                program.c_str(), backend.c_str(), a.size(), passed, failed);
    return failed ? 1 : 0;
}
