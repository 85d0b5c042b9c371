// Every solid's vertex, normal and index arrays and its draw calls equal
// freeglut's, bit for bit: freeglut-trace records what freeglut 3.x itself
// sends to GL (under Xvfb), lightlab-trace what lightlab's solids send, and
// each case's lines must be equal. On a difference the first differing line
// of each case is printed, with its number.
#include "support.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>

namespace {

using Cases = std::map<std::string, std::vector<std::string>>;

Cases split(const std::string &trace, std::vector<std::string> *order) {
    Cases cases;
    std::string current;
    for (const std::string &l : lltest::lines(trace)) {
        if (l.rfind("case ", 0) == 0) {
            current = l.substr(5);
            if (order) order->push_back(current);
            cases[current];
        } else if (l == "end") {
            current.clear();
        } else if (!current.empty()) {
            cases[current].push_back(l);
        }
    }
    return cases;
}

class Geometry : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        auto fg = lltest::run({lltest::bin("freeglut-trace")});
        ASSERT_EQ(fg.exit_code, 0) << "freeglut-trace failed (needs an X display; ctest runs it "
                                      "under xvfb-run): "
                                   << fg.err;
        auto ll = lltest::run({lltest::bin("lightlab-trace"), "--backend", lltest::headless(), "--output",
                               std::string(LIGHTLAB_TEST_OUTPUT) + "/lightlab-trace.png"});
        ASSERT_EQ(ll.exit_code, 0) << "lightlab-trace failed: " << ll.err;
        freeglut_ = split(fg.out, &order_);
        lightlab_ = split(ll.out, nullptr);
    }
    static Cases freeglut_, lightlab_;
    static std::vector<std::string> order_;
};
Cases Geometry::freeglut_, Geometry::lightlab_;
std::vector<std::string> Geometry::order_;

TEST_F(Geometry, EveryCaseIsTraced) {
    // 47 cases in recorder.h: both programs must have run all of them.
    EXPECT_EQ(order_.size(), 47u);
    EXPECT_EQ(freeglut_.size(), lightlab_.size());
}

TEST_F(Geometry, SameCallsVerticesNormalsAndIndicesAsFreeglut) {
    for (const std::string &name : order_) {
        SCOPED_TRACE(name);
        const auto &a = freeglut_[name];
        auto it = lightlab_.find(name);
        ASSERT_NE(it, lightlab_.end()) << "lightlab-trace did not run " << name;
        const auto &b = it->second;
        size_t n = std::min(a.size(), b.size()), first = n;
        for (size_t i = 0; i < n && first == n; i++)
            if (a[i] != b[i]) first = i;
        if (first < n)
            ADD_FAILURE() << name << ": line " << first + 1 << " differs\n  freeglut: " << a[first]
                          << "\n  lightlab: " << b[first];
        EXPECT_EQ(a.size(), b.size()) << name << ": freeglut sent " << a.size()
                                      << " lines of calls and vertices, lightlab " << b.size();
    }
}

TEST_F(Geometry, RejectedArgumentsDrawNothing) {
    // freeglut draws nothing for a sphere of < 2 stacks, a cone or cylinder
    // of < 1 stack, a torus of < 2 sides and a sponge of a negative level;
    // the trace must be empty on both sides (not even the client state).
    for (const char *name : {"glutSolidSphere(1.0, 40, 1)", "glutSolidCone(1.0, 2.0, 16, 0)",
                             "glutSolidTorus(0.25, 0.75, 1, 8)", "glutSolidCylinder(1.0, 2.0, 12, 0)",
                             "glutSolidSierpinskiSponge(-1, sponge_offset, 1.0)"}) {
        EXPECT_TRUE(freeglut_[name].empty()) << name;
        EXPECT_TRUE(lightlab_[name].empty()) << name;
    }
}

TEST_F(Geometry, LectureSphereHasFreeglutsShape) {
    // glutSolidSphere(1, 40, 40): 40 strips of 2*(40+1) = 82 indices each,
    // over 40*(40-1)+2 = 1562 vertices; the first vertex is the top pole.
    const auto &t = lightlab_["glutSolidSphere(1.0, 40, 40)"];
    int strips = 0;
    for (const auto &l : t)
        if (l == "DrawElements 0x0005 82 0x1403") strips++;
    EXPECT_EQ(strips, 40);
    bool saw_pole = false;
    for (const auto &l : t)
        saw_pole |= l == "  0 v 0x0p+0 0x0p+0 0x1p+0 n 0x0p+0 0x0p+0 0x1p+0";
    EXPECT_TRUE(saw_pole);
}

TEST_F(Geometry, PolyhedraHaveFreeglutsShape) {
    // The draw calls each polyhedron makes, counted on lightlab's trace (the
    // comparison above then holds every vertex to freeglut's): triangles
    // in one glDrawArrays, squares and pentagons cut into GL_TRIANGLES
    // indices (2 and 3 triangles a face), and one GL_LINE_LOOP a face for
    // the wire forms; the sponge of level n has 4^n tetrahedra of 4 faces.
    auto count = [&](const char *name, const std::string &call) {
        int n = 0;
        for (const auto &l : lightlab_[name]) n += l == call;
        return n;
    };
    EXPECT_EQ(count("glutSolidTetrahedron()", "DrawArrays 0x0004 0 12"), 1);
    EXPECT_EQ(count("glutSolidOctahedron()", "DrawArrays 0x0004 0 24"), 1);
    EXPECT_EQ(count("glutSolidIcosahedron()", "DrawArrays 0x0004 0 60"), 1);
    EXPECT_EQ(count("glutSolidDodecahedron()", "DrawElements 0x0004 108 0x1403"), 1);     // 12 x 3 x 3
    EXPECT_EQ(count("glutSolidRhombicDodecahedron()", "DrawElements 0x0004 72 0x1403"), 1);  // 12 x 2 x 3
    EXPECT_EQ(count("glutSolidSierpinskiSponge(2, sponge_offset, 1.5)", "DrawArrays 0x0004 0 192"), 1);
    int loops = 0;
    for (const auto &l : lightlab_["glutWireSierpinskiSponge(1, sponge_offset, 0.75)"])
        loops += l.rfind("DrawArrays 0x0002 ", 0) == 0;
    EXPECT_EQ(loops, 16);
    // The cylinder: stacks + 2 strips (two disks and the side) and, wire,
    // slices lines and stacks + 1 rings.
    EXPECT_EQ(count("glutSolidCylinder(1.0, 2.0, 12, 4)", "DrawElements 0x0005 26 0x1403"), 6);
    EXPECT_EQ(count("glutWireCylinder(0.7, 1.5, 8, 3)", "DrawElements 0x0001 16 0x1403"), 1);
    EXPECT_EQ(count("glutWireCylinder(0.7, 1.5, 8, 3)", "DrawElements 0x0002 8 0x1403"), 4);
    // The tea set: 8x8 points a solid patch (49 squares, 6 indices each),
    // 10 strips each way a wire patch; the teacup's 7 patches make 26 (6
    // turned four ways, the handle mirrored), the teaspoon's 16 stay 16.
    EXPECT_EQ(count("glutSolidTeacup(1.0)", "DrawElements 0x0004 7644 0x1403"), 1);    // 26 x 49 x 6
    EXPECT_EQ(count("glutSolidTeaspoon(1.0)", "DrawElements 0x0004 4704 0x1403"), 1);  // 16 x 49 x 6
    EXPECT_EQ(count("glutWireTeacup(1.0)", "DrawElements 0x0003 10 0x1403"), 520);       // 26 x 20
    EXPECT_EQ(count("glutWireTeaspoon(1.5)", "DrawElements 0x0003 10 0x1403"), 320);     // 16 x 20
    // freeglut's icosahedron normals are the cross products of two edges,
    // 0.957 long: the first face's (0.7608452, 0.4702282, 0.3416408).
    EXPECT_EQ(count("glutSolidIcosahedron()",
                    "  0 v 0x1p+0 0x0p+0 0x0p+0 n 0x1.858d8p-1 0x1.e1838p-2 0x1.5dd716p-2"),
              1);
}

TEST(StrokeFonts, BothAreFreeglutsCallForCall) {
    // freeglut-stroke-trace and lightlab-stroke-trace print every call the
    // stroke fonts make (tests/trace/stroke_cases.h). GLUT_STROKE_ROMAN comes
    // from X11's PEX Roman.src with its NCGA spacing table, GLUT_STROKE_MONO_ROMAN
    // from Roman_M.src (gen_stroke_fonts.cpp): both must equal freeglut's
    // line for line, heights, widths, every vertex and advance, the lengths
    // and glutStrokeString's newline.
    auto fg = lltest::run({lltest::bin("freeglut-stroke-trace")});
    ASSERT_EQ(fg.exit_code, 0) << "freeglut-stroke-trace failed (needs an X display): " << fg.err;
    auto ll = lltest::run({lltest::bin("lightlab-stroke-trace"), "--backend", lltest::headless(), "--output",
                           std::string(LIGHTLAB_TEST_OUTPUT) + "/lightlab-stroke-trace.png"});
    ASSERT_EQ(ll.exit_code, 0) << ll.err;
    const auto a = lltest::lines(fg.out), b = lltest::lines(ll.out);
    ASSERT_EQ(a.size(), b.size());
    size_t mono = 0;
    while (mono < a.size() && a[mono] != "font 1 height 0x1.30c312p+7") mono++;
    ASSERT_LT(mono, a.size()) << "no mono roman section (or another height)";
    int vertices[2] = {0, 0}, chars[2] = {0, 0};
    for (size_t i = 0; i < a.size(); i++) {
        const int font = i < mono ? 0 : 1;
        ASSERT_EQ(a[i], b[i]) << (font ? "GLUT_STROKE_MONO_ROMAN" : "GLUT_STROKE_ROMAN") << ", line " << i + 1;
        chars[font] += a[i].rfind("char ", 0) == 0;
        vertices[font] += a[i].rfind("Vertex2f ", 0) == 0;
    }
    // Both traces hold every character of both fonts, and their strokes.
    EXPECT_EQ(chars[0], 256);
    EXPECT_EQ(chars[1], 256);
    EXPECT_GT(vertices[0], 1000);  // the Roman Simplex letters have 1,1xx points
    EXPECT_GT(vertices[1], 1000);
}

}  // namespace

TEST(Glu, ErrorStringsAreLibGlus) {
    // Every GL error, GLU's own and the codes around them: libGLU's words,
    // or NULL where libGLU has none.
    auto glu = lltest::run({lltest::bin("glu-errors-libglu")});
    auto ll = lltest::run({lltest::bin("glu-errors")});
    ASSERT_EQ(glu.exit_code, 0) << glu.err;
    ASSERT_EQ(ll.exit_code, 0) << ll.err;
    EXPECT_EQ(lltest::lines(ll.out).size(), 29u);  // 9 + 3 + 16 + 1 codes
    EXPECT_EQ(ll.out, glu.out);
}

TEST(Glu, ProjectAndUnProjectAreLibGlus) {
    // Six perspective and modelview pairs, five points each, there and back,
    // and a singular matrix: libGLU's doubles, bit for bit.
    auto glu = lltest::run({lltest::bin("glu-math-libglu")});
    auto ll = lltest::run({lltest::bin("glu-math")});
    ASSERT_EQ(glu.exit_code, 0) << glu.err;
    ASSERT_EQ(ll.exit_code, 0) << ll.err;
    EXPECT_EQ(lltest::lines(ll.out).size(), 32u);  // version, 6 x 5 points, singular
    EXPECT_EQ(ll.out, glu.out);
}

// The quadrics' GL calls, case by case ("case ..." to "end").
std::map<std::string, std::vector<std::string>> quadric_cases(const std::string &out, std::vector<std::string> *order) {
    std::map<std::string, std::vector<std::string>> cases;
    std::string current;
    for (const std::string &line : lltest::lines(out)) {
        if (line.compare(0, 5, "case ") == 0) {
            current = line;
            cases[current];
            if (order) order->push_back(current);
        } else if (line == "end") {
            current.clear();
        } else if (!current.empty()) {
            cases[current].push_back(line);
        }
    }
    return cases;
}

TEST(Glu, QuadricsSendLibGlusCalls) {
    // Every shape of tests/glu/quadric_cases.h under every setting: the same
    // calls, in the same order, with the same floats (hex), as libGLU 9.0;
    // and gluPickMatrix's glTranslatef and glScalef.
    // One exception, libGLU's own: with GLU_FLAT under GLU_SILHOUETTE or
    // GLU_POINT it sends normals from tables it never wrote (stack memory;
    // they change with what ran before), so there only the normals' values
    // are not compared (their number and place are).
    auto glu = lltest::run({lltest::bin("glu-trace")});
    auto ll = lltest::run({lltest::bin("lightlab-glu-trace"), "--backend", lltest::headless(), "--output",
                           std::string(LIGHTLAB_TEST_OUTPUT) + "/lightlab-glu-trace.png"});
    ASSERT_EQ(glu.exit_code, 0) << glu.err;
    ASSERT_EQ(ll.exit_code, 0) << ll.err;
    std::vector<std::string> order;
    auto a = quadric_cases(glu.out, &order), b = quadric_cases(ll.out, nullptr);
    EXPECT_EQ(order.size(), 15u * 24u + 3u);  // shapes x settings, and gluPickMatrix's 3
    int masked = 0, rejected = 0;
    for (const std::string &name : order) {
        SCOPED_TRACE(name);
        const bool unwritten = name.find("normals 100001") != std::string::npos &&
                               (name.find("style 100013") != std::string::npos ||
                                name.find("style 100010") != std::string::npos);
        masked += unwritten;
        auto mask = [&](std::vector<std::string> v) {
            if (unwritten)
                for (auto &l : v)
                    if (l.compare(0, 9, "Normal3f ") == 0) l = "Normal3f (libGLU: unwritten memory)";
            return v;
        };
        const auto x = mask(a[name]), y = mask(b[name]);
        rejected += x.empty();
        size_t first = std::min(x.size(), y.size());
        for (size_t i = 0; i < std::min(x.size(), y.size()); i++)
            if (x[i] != y[i]) {
                first = i;
                break;
            }
        if (first < std::min(x.size(), y.size()))
            ADD_FAILURE() << "line " << first + 1 << " differs\n  libGLU:   " << x[first] << "\n  lightlab: " << y[first];
        EXPECT_EQ(x.size(), y.size()) << "libGLU sent " << x.size() << " calls, lightlab " << y.size();
    }
    EXPECT_EQ(masked, 15 * 2);  // GLU_FLAT under GLU_SILHOUETTE and under GLU_POINT: one setting each
    // Nothing is sent by gluSphere(1.0, 1, 4) (one slice) under every setting
    // and by gluPickMatrix with a zero width.
    EXPECT_EQ(rejected, 24 + 1);
}
