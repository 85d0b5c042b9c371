// Every solid's vertex, normal and index arrays and its draw calls equal
// freeglut's, bit for bit: freeglut-trace records what freeglut 3.x itself
// sends to GL (under Xvfb), lightlab-trace what lightlab's solids send, and
// each case's lines must be equal. On a difference the first differing line
// of each case is printed, with its number.
#include "support.h"

#include <gtest/gtest.h>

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
        auto ll = lltest::run({lltest::bin("lightlab-trace"), "--backend", "osmesa", "--output",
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
    // 17 cases in recorder.h: both programs must have run all of them.
    EXPECT_EQ(order_.size(), 17u);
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
    // freeglut draws nothing for a sphere of < 2 stacks, a cone of < 1 stack
    // and a torus of < 2 sides; the trace must be empty on both sides.
    for (const char *name : {"glutSolidSphere(1.0, 40, 1)", "glutSolidCone(1.0, 2.0, 16, 0)",
                             "glutSolidTorus(0.25, 0.75, 1, 8)"}) {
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
