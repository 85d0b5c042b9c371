// lightlab-fuzz [--seeds FIRST-LAST | N] [--out DIR] [--backend osmesa|egl] [--errors]
//               [--reference mesa|mesa-X.Y|spec] [--shading gouraud|phong]
//
// Differential fuzzing: for each seed, a random GL program within lightlab's
// GL (generate.cpp: a scene of solids and glBegin/glEnd primitives under
// random lights, materials, transforms and states; the values on a 1/64
// grid, so that C and the player read them alike) runs on the reference and
// on Mesa (fuzz-player, 128x128), and the two images must be the same, pixel
// for pixel. A seed that differs is shrunk (calls are dropped, a
// glBegin/glEnd block at once or a call inside one, while the images still
// differ) to a minimal program, written as a C lightlab program next to the
// images in DIR/seed-N/.
//
// --errors: the same programs with invalid calls put in (generate.cpp), each
// followed by glGetError, and the state read back (calls.h, "state"): the
// glGetError answers and the state must also be the same as Mesa's, line for
// line. A differing seed is shrunk to DIR/errors-seed-N/repro.c, which prints
// the same lines.
// Prints one line per differing seed, then "N passed, N failed".
// Exit 0 when every seed agrees, 1 otherwise, 2 for usage errors.
#include "calls.h"
#include "generate.h"

#include "../../common/backends/backend.h"
#include "../../common/image/image.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#ifndef LIGHTLAB_BIN_DIR
#error "LIGHTLAB_BIN_DIR must be set by CMake"
#endif

namespace {

using fuzz::Call;

// The command line (the usage line at the top of this file).
struct Options {
    unsigned first = 1, last = 100;  // --seeds
    std::string out = "fuzz";  // --out
    std::string backend = ll::default_mesa_backend();  // --backend: the Mesa side
    std::string reference = "mesa";  // --reference: the reference's mode
    std::string shading = "gouraud";  // --shading: both sides' (phong: Mesa's GLSL program against light_vertex)
    bool errors = false;  // --errors
};

// ---- running both sides ------------------------------------------------------
std::map<std::string, long> g_answers;  // glGetError's answers on Mesa, counted: the fuzzing is not vacuous

// Runs argv; its standard output goes to the file out (its errors nowhere).
int run(const std::vector<std::string> &argv, const std::string &out) {
    const pid_t pid = fork();
    if (pid == 0) {
        const int null = open("/dev/null", O_WRONLY);
        const int log = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
        dup2(log >= 0 ? log : null, 1);
        dup2(null, 2);
        std::vector<char *> args;
        for (const auto &a : argv) args.push_back(const_cast<char *>(a.c_str()));
        args.push_back(nullptr);
        execv(args[0], args.data());
        _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void write_calls(const std::vector<Call> &calls, const std::string &path) {
    std::ofstream f(path);
    for (const Call &c : calls) f << fuzz::format_call(c) << "\n";
}

struct Outcome {
    enum Kind { kSame, kExit, kLog, kPixels } kind = kSame;
    bool differs = false;
    long long pixels = 0;
    int max_lsb = 0, x = 0, y = 0;
    std::string why;  // a side that failed to run, or the first log line that differs
};

std::vector<std::string> read_lines(const std::string &path) {
    std::ifstream f(path);
    std::vector<std::string> lines;
    for (std::string l; std::getline(f, l);) lines.push_back(l);
    return lines;
}

// How many lines of the log a call prints (glGetError one, state one a query).
size_t log_lines(const Call &c) {
    if (c.name == "glGetError") return 1;
    if (c.name == "state") return fuzz::state_queries().size();
    if (c.name == "repeat" && c.args.size() >= 2)
        return static_cast<size_t>(std::atoi(c.args[0].c_str())) * log_lines({c.args[1], {}});
    return 0;
}

// "after glLightf GL_LIGHT0 GL_SPOT_CUTOFF 95 (call 12)": the call that
// printed log line `line`, and the last call before it that is not a query.
std::string where(const std::vector<Call> &calls, size_t line) {
    size_t printed = 0;
    for (size_t i = 0; i < calls.size(); i++) {
        printed += log_lines(calls[i]);
        if (printed > line) {
            size_t j = i;
            while (j > 0 && log_lines(calls[j]) > 0) j--;
            return "after `" + fuzz::format_call(calls[j]) + "` (call " + std::to_string(j + 1) + ")";
        }
    }
    return "at the end";
}

Outcome compare(const std::vector<Call> &calls, const std::string &dir, const Options &opt) {
    Outcome o;
    const std::string file = dir + "/calls.txt", mesa = dir + "/mesa.png", ref = dir + "/reference.png";
    const std::string mesa_log = dir + "/mesa.log", ref_log = dir + "/reference.log";
    write_calls(calls, file);
    const std::string player = std::string(LIGHTLAB_BIN_DIR) + "/fuzz-player";
    const int a = run({player, file, "--backend", opt.backend, "--shading", opt.shading, "--output", mesa}, mesa_log);
    const int b = run({player, file, "--backend", "reference", "--reference", opt.reference, "--shading", opt.shading,
                       "--output", ref},
                      ref_log);
    if (a != 0 || b != 0) {
        o.differs = a != b;
        if (o.differs) o.kind = Outcome::kExit;
        o.why = "exit " + std::to_string(a) + " on " + opt.backend + ", " + std::to_string(b) + " on the reference";
        return o;
    }
    const std::vector<std::string> la = read_lines(mesa_log), lb = read_lines(ref_log);
    for (const std::string &l : la)
        if (l.compare(0, 13, "glGetError = ") == 0) g_answers[l.substr(13)]++;
    for (size_t i = 0; i < std::max(la.size(), lb.size()); i++) {
        const std::string sa = i < la.size() ? la[i] : "(nothing)", sb = i < lb.size() ? lb[i] : "(nothing)";
        if (sa == sb) continue;
        o.differs = true;
        o.kind = Outcome::kLog;
        o.why = "log line " + std::to_string(i + 1) + " " + where(calls, i) + ": `" + sa + "` on " + opt.backend +
                ", `" + sb + "` on the reference";
        return o;
    }
    ll::Image ia, ib;
    const std::string ea = ll::read_png(mesa, &ia), eb = ll::read_png(ref, &ib);
    if (!ea.empty() || !eb.empty()) {
        o.differs = true;
        o.why = ea + eb;
        return o;
    }
    for (size_t i = 0; i < ia.rgb.size(); i += 3) {
        int worst = 0;
        for (int k = 0; k < 3; k++) worst = std::max(worst, std::abs(ia.rgb[i + k] - ib.rgb[i + k]));
        if (!worst) continue;
        o.pixels++;
        if (worst > o.max_lsb) {
            o.max_lsb = worst;
            o.x = static_cast<int>((i / 3) % ia.width);
            o.y = static_cast<int>((i / 3) / ia.width);
        }
    }
    o.differs = o.pixels > 0;
    if (o.differs) o.kind = Outcome::kPixels;
    return o;
}

// The units dropped while shrinking: each line, with a glBegin..glEnd block
// also dropped whole. Tried from the last, repeated while anything goes.
// The shrunk program differs in the same way (exit status, log, pixels) as
// the original, so that shrinking cannot wander off to another difference.
std::vector<Call> shrink(std::vector<Call> calls, Outcome::Kind kind, const std::string &dir, const Options &opt) {
    for (bool changed = true; changed;) {
        changed = false;
        for (size_t i = calls.size(); i-- > 0;) {
            size_t end = i + 1;
            if (calls[i].name == "glBegin")
                while (end < calls.size() && calls[end - 1].name != "glEnd") end++;
            if (calls[i].name == "glEnd") continue;  // goes with its glBegin
            std::vector<Call> fewer(calls.begin(), calls.begin() + static_cast<long>(i));
            fewer.insert(fewer.end(), calls.begin() + static_cast<long>(end), calls.end());
            if (compare(fewer, dir, opt).kind == kind) {
                calls = std::move(fewer);
                changed = true;
            }
        }
    }
    return calls;
}

void write_repro(const std::vector<Call> &calls, unsigned seed, const Outcome &o, const std::string &path,
                 const Options &opt) {
    bool prints = false, dumps = false, quadric = false;
    for (const Call &c : calls) {
        quadric = quadric || fuzz::uses_quadric(c);
        prints = prints || log_lines(c) > 0;
        dumps = dumps || c.name == "state" || (c.name == "repeat" && c.args.size() > 1 && c.args[1] == "state");
    }
    std::ofstream f(path);
    f << "/*\n * lightlab-fuzz " << (opt.errors ? "--errors " : "") << "seed " << seed << ", shrunk: the reference and "
      << opt.backend << " (llvmpipe) differ";
    if (o.kind == Outcome::kPixels)
        f << " on " << o.pixels << " pixels,\n * by up to " << o.max_lsb << " LSB at (" << o.x << "," << o.y
          << ") of 128x128 (image coordinates, top row 0).\n";
    else
        f << ":\n *   " << o.why << "\n";
    f << " * Build it as a lightlab program; compare with\n"
      << " *   PROGRAM --backend reference --compare " << opt.backend << "\n";
    if (prints) f << " * and its output with that of PROGRAM --backend " << opt.backend << "\n";
    f << " */\n#include <lightlab/glut.h>\n" << (prints ? "#include <stdio.h>\n" : "") << "\n";
    if (dumps) f << fuzz::state_c_function() << "\n";
    f << "void display(void)\n{\n";
    if (quadric) f << "    GLUquadric *q = gluNewQuadric();\n";
    for (const Call &c : calls) f << "    " << fuzz::c_statement(c) << "\n";
    if (quadric) f << "    gluDeleteQuadric(q);\n";
    f << "    glutSwapBuffers();\n}\n\nint main(int argc, char **argv)\n{\n"
      << "    glutInit(&argc, argv);\n    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);\n"
      << "    glutInitWindowSize(128, 128);\n    glutCreateWindow(\"fuzz " << seed << "\");\n"
      << "    glutDisplayFunc(display);\n    glutMainLoop();\n    return 0;\n}\n";
}

// ---- the command line and the run --------------------------------------------
// Reads the command line into opt. Returns -1 to go on, else the exit
// status: 0 for --help, 2 for a usage error (said on stderr).
int parse_options(int argc, char **argv, Options &opt) {
    for (int i = 1; i < argc; i++) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "lightlab-fuzz: %s: missing its value\n", a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--seeds") {
            const std::string v = value();
            const size_t dash = v.find('-');
            char *end = nullptr;
            if (dash == std::string::npos) {
                opt.first = 1;
                opt.last = static_cast<unsigned>(std::strtoul(v.c_str(), &end, 10));
            } else {
                opt.first = static_cast<unsigned>(std::strtoul(v.substr(0, dash).c_str(), &end, 10));
                opt.last = static_cast<unsigned>(std::strtoul(v.substr(dash + 1).c_str(), &end, 10));
            }
            if (!end || *end || opt.first < 1 || opt.last < opt.first) {
                std::fprintf(stderr, "lightlab-fuzz: --seeds %s: not N or FIRST-LAST (from 1)\n", v.c_str());
                return 2;
            }
        } else if (a == "--out") {
            opt.out = value();
        } else if (a == "--backend") {
            opt.backend = value();
            if (opt.backend != "osmesa" && opt.backend != "egl") {
                std::fprintf(stderr, "lightlab-fuzz: --backend %s: osmesa or egl\n", opt.backend.c_str());
                return 2;
            }
        } else if (a == "--errors") {
            opt.errors = true;
        } else if (a == "--reference") {
            // spec: the reference without its Mesa quirks, which then must
            // differ wherever a program meets one (the fuzzer's own test).
            opt.reference = value();
            if (opt.reference != "mesa" && opt.reference != "spec" && opt.reference.rfind("mesa-", 0) != 0) {
                std::fprintf(stderr, "lightlab-fuzz: --reference %s: mesa, mesa-X.Y or spec\n", opt.reference.c_str());
                return 2;
            }
        } else if (a == "--shading") {
            opt.shading = value();
            if (opt.shading != "gouraud" && opt.shading != "phong") {
                std::fprintf(stderr, "lightlab-fuzz: --shading %s: gouraud or phong\n", opt.shading.c_str());
                return 2;
            }
        } else {
            std::fprintf(stderr,
                         "usage: lightlab-fuzz [--seeds N|FIRST-LAST] [--out DIR] [--backend osmesa|egl] [--errors] "
                         "[--reference mesa|spec] [--shading gouraud|phong]\n");
            return a == "--help" ? 0 : 2;
        }
    }
    return -1;
}

// Each seed's program on both sides, a differing one shrunk to its repro;
// then the summary. Returns the exit status.
int run_seeds(const Options &opt) {
    mkdir(opt.out.c_str(), 0777);
    const std::string work = opt.out + "/work";
    mkdir(work.c_str(), 0777);
    int passed = 0, failed = 0, not_run = 0;
    for (unsigned seed = opt.first; seed <= opt.last; seed++) {
        const std::vector<Call> calls = opt.errors ? fuzz::generate_with_errors(seed) : fuzz::generate(seed);
        const Outcome o = compare(calls, work, opt);
        const std::string dir = opt.out + (opt.errors ? "/errors-seed-" : "/seed-") + std::to_string(seed);
        if (!o.differs) {
            std::filesystem::remove_all(dir);  // a repro of an earlier run, which this one no longer has
            if (o.why.empty()) passed++;
            else {  // both sides failed alike: nothing was compared, and it is said
                not_run++;
                std::printf("seed %u: not compared: %s\n", seed, o.why.c_str());
            }
            continue;
        }
        failed++;
        mkdir(dir.c_str(), 0777);
        write_calls(calls, dir + "/original.txt");
        const std::vector<Call> small = shrink(calls, o.kind, dir, opt);
        const Outcome s = compare(small, dir, opt);  // leaves the shrunk program's images in dir
        write_repro(small, seed, s, dir + "/repro.c", opt);
        std::printf("seed %u: %s; shrunk from %zu to %zu calls: %s/repro.c\n", seed,
                    o.why.empty() ? (std::to_string(o.pixels) + " pixels differ, up to " + std::to_string(o.max_lsb) +
                                     " LSB")
                                        .c_str()
                                  : o.why.c_str(),
                    calls.size(), small.size(), dir.c_str());
        std::fflush(stdout);
    }
    std::printf("lightlab-fuzz: seeds %u-%u%s%s, reference%s against %s (llvmpipe)\n%d passed, %d failed", opt.first,
                opt.last, opt.errors ? " with invalid calls" : "", opt.shading == "phong" ? " under --shading phong" : "",
                opt.reference == "spec" ? " (--reference spec)" : "", opt.backend.c_str(), passed, failed);
    if (not_run) std::printf(", %d not compared (both sides failed to run)", not_run);
    std::printf("\n");
    if (opt.errors) {
        std::printf("glGetError answers compared (shrinking runs included):");
        for (const auto &[answer, count] : g_answers) std::printf(" %s x%ld", answer.c_str(), count);
        std::printf("\n");
    }
    return failed || not_run ? 1 : 0;
}

}  // namespace

int main(int argc, char **argv) {
    // Which Mesa's quirks the reference copies: asked of Mesa once here
    // (LIGHTLAB_MESA_VERSION then tells every player), not once a seed.
    ll::resolve_reference_target("mesa", true);
    Options opt;
    const int status = parse_options(argc, argv, opt);
    return status >= 0 ? status : run_seeds(opt);
}
