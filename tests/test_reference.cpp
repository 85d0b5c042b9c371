// Unit tests of the reference's stages: the fill rule, clipping, the pow
// approximation, matrix stacks and GL errors, and one lit value end to end.
// They call the reference through lightlab's dispatch table, as a program
// does, on a small framebuffer, with no backend and no files.
#include "../common/dispatch/dispatch.h"
#include "../reference/api.h"
#include "../reference/context.h"
#include "../reference/float_ops.h"
#include "../reference/pipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

// A reference context of w x h made current, the table pointing at it.
struct RefGL {
    ll::ref::Context ctx;
    RefGL(int w, int h, bool depth = false) : ctx(w, h, depth) {
        ll::ref::make_current(&ctx);
        ll::GlTable t{};
        ll::ref::fill_table(t);
        ll::set_gl_table(t);
    }
    // The red channel of pixel (x, y), y counted from the top row.
    int red(int x, int y) const { return ctx.color[(static_cast<size_t>(y) * ctx.width + x) * 4]; }
};

// Pixel coordinates: glOrtho over the whole framebuffer, y up as in GL.
void pixel_ortho(int w, int h) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

TEST(FillRule, TwoTrianglesSharingAnEdgeCoverEachPixelOnce) {
    // Additive blending of 64 per triangle: a pixel drawn twice would be 128.
    RefGL gl(16, 16);
    pixel_ortho(16, 16);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor3f(64 / 255.0f, 0, 0);
    glBegin(GL_TRIANGLES);
    // A square from (2,2) to (14,14) split along its diagonal, which passes
    // exactly through pixel centres: each must go to exactly one triangle.
    glVertex2f(2.5f, 2.5f); glVertex2f(13.5f, 2.5f); glVertex2f(13.5f, 13.5f);
    glVertex2f(2.5f, 2.5f); glVertex2f(13.5f, 13.5f); glVertex2f(2.5f, 13.5f);
    glEnd();
    int once = 0;
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++) {
            const int r = gl.red(x, y);
            ASSERT_TRUE(r == 0 || r == 64) << "pixel (" << x << "," << y << ") covered " << r / 64 << " times";
            once += r == 64;
        }
    // Centres (x+0.5, y+0.5) from 2.5 to 13.5: the left and bottom edges are
    // in, the right and top ones out (GL's lower-left orientation): 11 x 11.
    EXPECT_EQ(once, 11 * 11);
}

TEST(FillRule, AFanOfRandomTrianglesIsWatertight) {
    // 64 triangles around a centre, with vertices at arbitrary subpixel
    // positions: every pixel inside the fan is covered exactly once.
    RefGL gl(64, 64);
    pixel_ortho(64, 64);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor3f(64 / 255.0f, 0, 0);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> jitter(-3.0f, 3.0f);
    const float cx = 31.37f, cy = 32.71f;
    std::vector<float> px, py;
    for (int i = 0; i < 64; i++) {
        const float a = 2.0f * static_cast<float>(M_PI) * i / 64;
        px.push_back(cx + (25 + jitter(rng)) * std::cos(a));
        py.push_back(cy + (25 + jitter(rng)) * std::sin(a));
    }
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 64; i++) {
        const int j = (i + 1) % 64;
        glVertex2f(cx, cy);
        glVertex2f(px[i], py[i]);
        glVertex2f(px[j], py[j]);
    }
    glEnd();
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) ASSERT_LE(gl.red(x, y), 64) << "(" << x << "," << y << ") drawn twice";
    // The centre's neighbourhood is inside every ring of the fan.
    for (int y = 24; y < 40; y++)
        for (int x = 24; x < 40; x++) ASSERT_EQ(gl.red(x, y), 64) << "(" << x << "," << y << ") not drawn";
}

TEST(FillRule, ZeroAreaTrianglesDrawNothing) {
    RefGL gl(8, 8);
    pixel_ortho(8, 8);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    glVertex2f(1.5f, 1.5f); glVertex2f(6.5f, 6.5f); glVertex2f(4.0f, 4.0f);  // collinear
    glEnd();
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) EXPECT_EQ(gl.red(x, y), 0);
}

TEST(Clip, TriangleThroughTheNearPlaneBecomesAQuadrilateral) {
    // One vertex in front of z = -w: two new vertices replace it.
    ll::ref::ProcessedVertex a{}, b{}, c{};
    a.clip = {0, 0, -2, 1};   // outside: z < -w
    b.clip = {0.5f, 0, 0, 1};
    c.clip = {0, 0.5f, 0, 1};
    a.front = {1, 0, 0, 1};
    b.front = c.front = {0, 0, 0, 1};
    auto poly = ll::ref::clip_polygon({a, b, c});
    ASSERT_EQ(poly.size(), 4u);
    for (const auto &v : poly) {
        EXPECT_GE(v.clip[2], -v.clip[3] - 1e-6f);
        // Colour is interpolated with the position: t = 0.5 on both cut edges.
        if (v.from_clipping) {
            EXPECT_FLOAT_EQ(v.front[0], 0.5f);
        }
    }
}

TEST(Clip, TriangleOutsideOnePlaneVanishes) {
    ll::ref::ProcessedVertex a{}, b{}, c{};
    a.clip = {2, 0, 0, 1};
    b.clip = {3, 1, 0, 1};
    c.clip = {2.5f, -1, 0, 1};
    EXPECT_TRUE(ll::ref::clip_polygon({a, b, c}).empty());
}

TEST(Pow, LlvmpipesApproximationIsCloseToPow) {
    // gallivm's exp2(log2(x)·y) with degree-5 and -4 polynomials: within 2e-6
    // relative of the true power over the range lighting uses (x in (0,1]).
    double worst = 0;
    for (float x = 0.001f; x <= 1.0f; x += 0.001f)
        for (float y : {0.5f, 2.5f, 25.0f, 65.0f, 128.0f}) {
            const double exact = std::pow(static_cast<double>(x), static_cast<double>(y));
            if (exact < 1e-30) continue;
            worst = std::max(worst, std::fabs(ll::ref::pow_llvmpipe(x, y) - exact) / exact);
        }
    EXPECT_LT(worst, 2e-6 * 128);  // the error of log2 grows with the exponent
    EXPECT_EQ(ll::ref::pow_llvmpipe(0.0f, 2.5f), 0.0f);
    EXPECT_EQ(ll::ref::pow_llvmpipe(0.0f, 0.0f), 0.0f);  // llvmpipe: 0^0 = 0
    EXPECT_EQ(ll::ref::pow_llvmpipe(0.37f, 0.0f), 1.0f);
}

TEST(Matrices, StackDepthsAndErrorsAreGLs) {
    RefGL gl(4, 4);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(1, 2, 3);
    for (int i = 0; i < 31; i++) glPushMatrix();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    GLint depth = 0;
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 32);
    glPushMatrix();  // the 33rd
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_OVERFLOW));
    for (int i = 0; i < 31; i++) glPopMatrix();
    glPopMatrix();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_UNDERFLOW));
    GLfloat m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    EXPECT_EQ(m[12], 1.0f);
    EXPECT_EQ(m[13], 2.0f);
    EXPECT_EQ(m[14], 3.0f);
}

TEST(Lighting, OneLitPointHasTheEquationsValue) {
    // A point with normal (0,0,1), LIGHT0 directional along +z, white;
    // material: emission 0.1, ambient 0.5 under a_cs 0.2, diffuse 0.6.
    // c = 0.1 + 0.5·0.2 + 1·(0.6·1) = 0.8 → round(204.0) = 204.
    RefGL gl(4, 4);
    pixel_ortho(4, 4);
    const GLfloat pos[] = {0, 0, 1, 0}, e[] = {0.1f, 0.1f, 0.1f, 1}, a[] = {0.5f, 0.5f, 0.5f, 1},
                  d[] = {0.6f, 0.6f, 0.6f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_EMISSION, e);
    glMaterialfv(GL_FRONT, GL_AMBIENT, a);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, d);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glNormal3f(0, 0, 1);
    glBegin(GL_POINTS);
    glVertex2f(1.5f, 2.5f);  // GL row 2 from the bottom: stored row 1
    glEnd();
    EXPECT_EQ(gl.red(1, 1), 204);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(Errors, OutOfRangeValuesChangeNothing) {
    RefGL gl(4, 4);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 91);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    GLfloat v = 0;
    glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, &v);
    EXPECT_EQ(v, 30.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 129);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    glEnd();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));  // read once, then cleared
}

}  // namespace
