// lightlab-fuzz [--seeds FIRST-LAST | N] [--out DIR] [--backend osmesa|egl]
//
// Differential fuzzing: for each seed, a random GL program within lightlab's
// GL (a scene of solids and glBegin/glEnd primitives under random lights,
// materials, transforms and states; the values on a 1/64 grid, so that C and
// the player read them alike) runs on the reference and on Mesa (fuzz-player,
// 128x128), and the two images must be the same, pixel for pixel. A seed that
// differs is shrunk (calls are dropped, a glBegin/glEnd block at once or a
// call inside one, while the images still differ) to a minimal program,
// written as a C lightlab program next to the images in DIR/seed-N/.
// Prints one line per differing seed, then "N passed, N failed".
// Exit 0 when every seed agrees, 1 otherwise, 2 for usage errors.
#include "calls.h"

#include "../../common/image.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#ifndef LIGHTLAB_BIN_DIR
#error "LIGHTLAB_BIN_DIR must be set by CMake"
#endif

namespace {

using fuzz::Call;

// ---- the generator -----------------------------------------------------------
class Gen {
public:
    explicit Gen(unsigned seed) : rng_(seed) {}
    unsigned pick(unsigned n) { return static_cast<unsigned>(rng_() % n); }
    bool chance(int percent) { return pick(100) < static_cast<unsigned>(percent); }
    // A value on the 1/64 grid in [lo, hi]: exact in float, double and decimal.
    std::string num(double lo, double hi) {
        const long steps = std::lround((hi - lo) * 64);
        const double v = lo + static_cast<double>(pick(static_cast<unsigned>(steps + 1))) / 64.0;
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.9g", v);
        return buf;
    }
    std::string integer(int lo, int hi) { return std::to_string(lo + static_cast<int>(pick(hi - lo + 1))); }
    template <typename T>
    const T &one_of(const std::vector<T> &v) { return v[pick(static_cast<unsigned>(v.size()))]; }

private:
    std::mt19937 rng_;
};

std::vector<Call> generate(unsigned seed) {
    Gen g(seed);
    std::vector<Call> p;
    auto add = [&](const std::string &name, std::vector<std::string> args = {}) { p.push_back({name, std::move(args)}); };
    const std::string grey = g.num(0, 1);
    add("glClearColor", {grey, g.num(0, 1), g.num(0, 1), "1"});
    add("glClear");
    add("glMatrixMode", {"GL_PROJECTION"});
    add("glLoadIdentity");
    const unsigned projection = g.pick(3);
    if (projection == 0) add("glOrtho", {"-2", "2", "-2", "2", "-5", "5"});
    if (projection == 1) add("glFrustum", {"-1", "1", "-1", "1", g.num(1, 2), "20"});
    if (projection == 2) add("gluPerspective", {g.num(30, 70), "1", g.num(0.5, 2), "20"});
    add("glMatrixMode", {"GL_MODELVIEW"});
    add("glLoadIdentity");
    if (projection != 0 || g.chance(30))
        add("gluLookAt", {g.num(-3, 3), g.num(-3, 3), g.num(3, 6), g.num(-0.5, 0.5), g.num(-0.5, 0.5), "0", "0", "1", "0"});

    if (g.chance(70)) add("glEnable", {"GL_DEPTH_TEST"});
    if (g.chance(25)) add("glShadeModel", {"GL_FLAT"});
    if (g.chance(30)) add("glEnable", {"GL_NORMALIZE"});
    if (g.chance(15)) {
        add("glEnable", {"GL_CULL_FACE"});
        add("glCullFace", {g.one_of<std::string>({"GL_FRONT", "GL_BACK"})});
        if (g.chance(50)) add("glFrontFace", {"GL_CW"});
    }
    if (g.chance(20)) {
        add("glEnable", {"GL_BLEND"});
        add("glBlendFunc", {g.one_of<std::string>({"GL_SRC_ALPHA", "GL_ONE", "GL_ZERO"}),
                            g.one_of<std::string>({"GL_ONE_MINUS_SRC_ALPHA", "GL_ONE", "GL_ZERO"})});
    }
    const bool lighting = g.chance(85);
    if (lighting) {
        add("glEnable", {"GL_LIGHTING"});
        if (g.chance(50)) add("glLightModelfv", {"GL_LIGHT_MODEL_AMBIENT", g.num(0, 0.5), g.num(0, 0.5), g.num(0, 0.5), "1"});
        if (g.chance(30)) add("glLightModeli", {"GL_LIGHT_MODEL_LOCAL_VIEWER", "1"});
        if (g.chance(20)) add("glLightModeli", {"GL_LIGHT_MODEL_TWO_SIDE", "1"});
        const unsigned lights = 1 + g.pick(3);
        for (unsigned l = 0; l < lights; l++) {
            const std::string L = "GL_LIGHT" + std::to_string(l);
            add("glEnable", {L});
            add("glLightfv", {L, "GL_POSITION", g.num(-4, 4), g.num(-4, 4), g.num(-4, 4), g.chance(40) ? "0" : "1"});
            for (const char *term : {"GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR"})
                if (g.chance(term[3] == 'D' ? 90 : 50))
                    add("glLightfv", {L, term, g.num(0, 1), g.num(0, 1), g.num(0, 1), "1"});
            if (g.chance(30)) {
                add("glLightfv", {L, "GL_SPOT_DIRECTION", g.num(-1, 1), g.num(-1, 1), g.num(-1, 1)});
                add("glLightf", {L, "GL_SPOT_CUTOFF", g.chance(15) ? "180" : g.num(5, 90)});
                add("glLightf", {L, "GL_SPOT_EXPONENT", g.num(0, 64)});
            }
            if (g.chance(30)) {
                add("glLightf", {L, "GL_CONSTANT_ATTENUATION", g.num(0.5, 2)});
                add("glLightf", {L, "GL_LINEAR_ATTENUATION", g.num(0, 1)});
                add("glLightf", {L, "GL_QUADRATIC_ATTENUATION", g.num(0, 0.5)});
            }
        }
    }
    const unsigned objects = 1 + g.pick(4);
    for (unsigned o = 0; o < objects; o++) {
        add("glPushMatrix");
        add("glTranslatef", {g.num(-1.5, 1.5), g.num(-1.5, 1.5), g.num(-1, 1)});
        if (g.chance(60)) add("glRotatef", {g.num(-180, 180), g.num(-1, 1), g.num(-1, 1), g.num(0.25, 1)});
        if (g.chance(30)) add("glScalef", {g.num(0.5, 1.5), g.num(0.5, 1.5), g.num(0.5, 1.5)});
        if (lighting) {
            const std::string face = g.one_of<std::string>({"GL_FRONT", "GL_FRONT_AND_BACK", "GL_BACK"});
            for (const char *term : {"GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION"})
                if (g.chance(term[3] == 'D' ? 80 : term[3] == 'E' ? 20 : 50))
                    add("glMaterialfv", {face, term, g.num(0, 1), g.num(0, 1), g.num(0, 1), g.chance(80) ? "1" : g.num(0, 1)});
            if (g.chance(60)) add("glMaterialf", {face, "GL_SHININESS", g.num(0, 128)});
            if (g.chance(15)) {
                add("glColorMaterial", {face, g.one_of<std::string>({"GL_DIFFUSE", "GL_AMBIENT_AND_DIFFUSE", "GL_EMISSION"})});
                add("glEnable", {"GL_COLOR_MATERIAL"});
                add("glColor4f", {g.num(0, 1), g.num(0, 1), g.num(0, 1), "1"});
            }
        } else {
            add("glColor4f", {g.num(0, 1), g.num(0, 1), g.num(0, 1), g.num(0.25, 1)});
        }
        switch (g.pick(5)) {
        case 0: add("glutSolidSphere", {g.num(0.25, 1), g.integer(3, 24), g.integer(2, 24)}); break;
        case 1: add("glutSolidCube", {g.num(0.25, 1.5)}); break;
        case 2: add("glutSolidCone", {g.num(0.25, 1), g.num(0.25, 1.5), g.integer(3, 24), g.integer(1, 8)}); break;
        case 3: add("glutSolidTorus", {g.num(0.1, 0.4), g.num(0.5, 1), g.integer(3, 16), g.integer(3, 16)}); break;
        default: {
            const std::string mode = g.one_of<std::string>({"GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN",
                                                            "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON", "GL_LINES",
                                                            "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_POINTS"});
            add("glBegin", {mode});
            const unsigned n = 3 + g.pick(10);
            for (unsigned k = 0; k < n; k++) {
                if (g.chance(80)) add("glNormal3f", {g.num(-1, 1), g.num(-1, 1), g.num(-1, 1)});
                if (g.chance(40)) add("glColor4f", {g.num(0, 1), g.num(0, 1), g.num(0, 1), "1"});
                add("glVertex3f", {g.num(-1.5, 1.5), g.num(-1.5, 1.5), g.num(-1, 1)});
            }
            add("glEnd");
        }
        }
        add("glPopMatrix");
        if (lighting && g.chance(30)) add("glDisable", {"GL_COLOR_MATERIAL"});
    }
    return p;
}

// ---- running both sides ------------------------------------------------------
std::string g_out, g_backend = "osmesa";

int run(const std::vector<std::string> &argv) {
    const pid_t pid = fork();
    if (pid == 0) {
        const int null = open("/dev/null", O_WRONLY);
        dup2(null, 1);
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
    bool differs = false;
    long long pixels = 0;
    int max_lsb = 0, x = 0, y = 0;
    std::string why;  // a side that failed to run
};

Outcome compare(const std::vector<Call> &calls, const std::string &dir) {
    Outcome o;
    const std::string file = dir + "/calls.txt", mesa = dir + "/mesa.png", ref = dir + "/reference.png";
    write_calls(calls, file);
    const std::string player = std::string(LIGHTLAB_BIN_DIR) + "/fuzz-player";
    const int a = run({player, file, "--backend", g_backend, "--output", mesa});
    const int b = run({player, file, "--backend", "reference", "--output", ref});
    if (a != 0 || b != 0) {
        o.differs = a != b;
        o.why = "exit " + std::to_string(a) + " on " + g_backend + ", " + std::to_string(b) + " on the reference";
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
    return o;
}

// The units dropped while shrinking: each line, with a glBegin..glEnd block
// also dropped whole. Tried from the last, repeated while anything goes.
std::vector<Call> shrink(std::vector<Call> calls, const std::string &dir) {
    for (bool changed = true; changed;) {
        changed = false;
        for (size_t i = calls.size(); i-- > 0;) {
            size_t end = i + 1;
            if (calls[i].name == "glBegin")
                while (end < calls.size() && calls[end - 1].name != "glEnd") end++;
            if (calls[i].name == "glEnd") continue;  // goes with its glBegin
            std::vector<Call> fewer(calls.begin(), calls.begin() + static_cast<long>(i));
            fewer.insert(fewer.end(), calls.begin() + static_cast<long>(end), calls.end());
            if (compare(fewer, dir).differs) {
                calls = std::move(fewer);
                changed = true;
            }
        }
    }
    return calls;
}

void write_repro(const std::vector<Call> &calls, unsigned seed, const Outcome &o, const std::string &path) {
    std::ofstream f(path);
    f << "/*\n * lightlab-fuzz seed " << seed << ", shrunk: the reference and " << g_backend
      << " (llvmpipe) differ on " << o.pixels << " pixels,\n * by up to " << o.max_lsb << " LSB at (" << o.x << ","
      << o.y << ") of 128x128 (image coordinates, top row 0).\n"
      << " * Build it as a lightlab program; compare with\n"
      << " *   PROGRAM --backend reference --compare " << g_backend << "\n */\n"
      << "#include <lightlab/glut.h>\n\nvoid display(void)\n{\n";
    for (const Call &c : calls) f << "    " << fuzz::c_statement(c) << "\n";
    f << "    glutSwapBuffers();\n}\n\nint main(int argc, char **argv)\n{\n"
      << "    glutInit(&argc, argv);\n    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);\n"
      << "    glutInitWindowSize(128, 128);\n    glutCreateWindow(\"fuzz " << seed << "\");\n"
      << "    glutDisplayFunc(display);\n    glutMainLoop();\n    return 0;\n}\n";
}

}  // namespace

int main(int argc, char **argv) {
    unsigned first = 1, last = 100;
    g_out = "fuzz";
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
                first = 1;
                last = static_cast<unsigned>(std::strtoul(v.c_str(), &end, 10));
            } else {
                first = static_cast<unsigned>(std::strtoul(v.substr(0, dash).c_str(), &end, 10));
                last = static_cast<unsigned>(std::strtoul(v.substr(dash + 1).c_str(), &end, 10));
            }
            if (!end || *end || first < 1 || last < first) {
                std::fprintf(stderr, "lightlab-fuzz: --seeds %s: not N or FIRST-LAST (from 1)\n", v.c_str());
                return 2;
            }
        } else if (a == "--out") {
            g_out = value();
        } else if (a == "--backend") {
            g_backend = value();
            if (g_backend != "osmesa" && g_backend != "egl") {
                std::fprintf(stderr, "lightlab-fuzz: --backend %s: osmesa or egl\n", g_backend.c_str());
                return 2;
            }
        } else {
            std::fprintf(stderr, "usage: lightlab-fuzz [--seeds N|FIRST-LAST] [--out DIR] [--backend osmesa|egl]\n");
            return a == "--help" ? 0 : 2;
        }
    }
    mkdir(g_out.c_str(), 0777);
    const std::string work = g_out + "/work";
    mkdir(work.c_str(), 0777);
    int passed = 0, failed = 0;
    for (unsigned seed = first; seed <= last; seed++) {
        const std::vector<Call> calls = generate(seed);
        const Outcome o = compare(calls, work);
        if (!o.differs) {
            passed++;
            continue;
        }
        failed++;
        const std::string dir = g_out + "/seed-" + std::to_string(seed);
        mkdir(dir.c_str(), 0777);
        write_calls(calls, dir + "/original.txt");
        const std::vector<Call> small = shrink(calls, dir);
        const Outcome s = compare(small, dir);  // leaves the shrunk program's images in dir
        write_repro(small, seed, s, dir + "/repro.c");
        std::printf("seed %u: %s; shrunk from %zu to %zu calls: %s/repro.c\n", seed,
                    o.why.empty() ? (std::to_string(o.pixels) + " pixels differ, up to " + std::to_string(o.max_lsb) +
                                     " LSB")
                                        .c_str()
                                  : o.why.c_str(),
                    calls.size(), small.size(), dir.c_str());
        std::fflush(stdout);
    }
    std::printf("lightlab-fuzz: seeds %u-%u, reference against %s (llvmpipe)\n%d passed, %d failed\n", first, last,
                g_backend.c_str(), passed, failed);
    return failed ? 1 : 0;
}
