// fuzz-player CALLS.txt [lightlab options]: a lightlab program whose display
// callback makes the calls listed in CALLS.txt (calls.h), in order, then
// swaps. lightlab-fuzz runs it on the reference and on Mesa.
#include "calls.h"

#include <cstring>
#include <fstream>

namespace {

std::vector<fuzz::Call> g_calls;
GLUquadric *g_quadric = nullptr;  // the program's one quadric, made at each display

[[noreturn]] void bad(const fuzz::Call &c, const char *why) {
    std::fprintf(stderr, "fuzz-player: %s: %s\n", fuzz::format_call(c).c_str(), why);
    std::exit(2);
}

GLenum E(const fuzz::Call &c, size_t i) {
    GLenum v = 0;
    if (i >= c.args.size() || !fuzz::enum_value(c.args[i], &v)) bad(c, "not an enum this player knows");
    return v;
}

float F(const fuzz::Call &c, size_t i) {
    if (i >= c.args.size()) bad(c, "missing a number");
    char *end = nullptr;
    const double v = std::strtod(c.args[i].c_str(), &end);
    if (*end) bad(c, "not a number");
    return static_cast<float>(v);  // as C converts a double literal passed to a float parameter
}

int I(const fuzz::Call &c, size_t i) { return static_cast<int>(F(c, i)); }
// A bit mask as written (GL_ALL_ATTRIB_BITS is 4294967295: past an int).
GLbitfield bits(const fuzz::Call &c, size_t i) {
    return i < c.args.size() ? static_cast<GLbitfield>(std::strtoul(c.args[i].c_str(), nullptr, 0)) : 0;
}

void vec(const fuzz::Call &c, size_t from, GLfloat out[4]) {
    for (size_t k = 0; k < 4; k++) out[k] = from + k < c.args.size() ? F(c, from + k) : 0.0f;
}

// The table of calls.h, queried as the C repro's print_state() queries it.
void print_state() {
    for (const fuzz::StateQuery &q : fuzz::state_queries()) {
        GLfloat f[16];
        GLint n[16];
        for (int i = 0; i < 16; i++) f[i] = -7, n[i] = -7;
        GLenum a = 0, b = 0;
        if (!fuzz::enum_value(q.a, &a) || (q.b && !fuzz::enum_value(q.b, &b))) {
            std::fprintf(stderr, "fuzz-player: %s: an enum missing from calls.h\n", fuzz::state_label(q).c_str());
            std::exit(2);
        }
        const std::string call = q.call;
        if (call == "glIsEnabled") f[0] = static_cast<GLfloat>(glIsEnabled(a));
        else if (call == "glGetIntegerv") {
            glGetIntegerv(a, n);
            for (int i = 0; i < q.n; i++) f[i] = static_cast<GLfloat>(n[i]);
        } else if (call == "glGetFloatv") glGetFloatv(a, f);
        else if (call == "glGetLightfv") glGetLightfv(a, b, f);
        else glGetMaterialfv(a, b, f);
        fuzz::print_state_line(fuzz::state_label(q).c_str(), f, q.n);
    }
}

void play(const fuzz::Call &c) {
    const std::string &n = c.name;
    GLfloat v[4];
    if (n == "glClearColor") glClearColor(F(c, 0), F(c, 1), F(c, 2), F(c, 3));
    else if (n == "glClear") glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    else if (n == "glEnable") glEnable(E(c, 0));
    else if (n == "glDisable") glDisable(E(c, 0));
    else if (n == "glShadeModel") glShadeModel(E(c, 0));
    else if (n == "glMatrixMode") glMatrixMode(E(c, 0));
    else if (n == "glLoadIdentity") glLoadIdentity();
    else if (n == "glPushMatrix") glPushMatrix();
    else if (n == "glPopMatrix") glPopMatrix();
    else if (n == "glOrtho") glOrtho(F(c, 0), F(c, 1), F(c, 2), F(c, 3), F(c, 4), F(c, 5));
    else if (n == "glFrustum") glFrustum(F(c, 0), F(c, 1), F(c, 2), F(c, 3), F(c, 4), F(c, 5));
    else if (n == "gluPerspective") gluPerspective(F(c, 0), F(c, 1), F(c, 2), F(c, 3));
    else if (n == "gluLookAt") gluLookAt(F(c, 0), F(c, 1), F(c, 2), F(c, 3), F(c, 4), F(c, 5), F(c, 6), F(c, 7), F(c, 8));
    else if (n == "glTranslatef") glTranslatef(F(c, 0), F(c, 1), F(c, 2));
    else if (n == "glRotatef") glRotatef(F(c, 0), F(c, 1), F(c, 2), F(c, 3));
    else if (n == "glScalef") glScalef(F(c, 0), F(c, 1), F(c, 2));
    else if (n == "glLightfv") { vec(c, 2, v); glLightfv(E(c, 0), E(c, 1), v); }
    else if (n == "glLightf") glLightf(E(c, 0), E(c, 1), F(c, 2));
    else if (n == "glLightModelfv") { vec(c, 1, v); glLightModelfv(E(c, 0), v); }
    else if (n == "glLightModeli") glLightModeli(E(c, 0), I(c, 1));
    else if (n == "glMaterialfv") { vec(c, 2, v); glMaterialfv(E(c, 0), E(c, 1), v); }
    else if (n == "glMaterialf") glMaterialf(E(c, 0), E(c, 1), F(c, 2));
    else if (n == "glColorMaterial") glColorMaterial(E(c, 0), E(c, 1));
    else if (n == "glBlendFunc") glBlendFunc(E(c, 0), E(c, 1));
    else if (n == "glCullFace") glCullFace(E(c, 0));
    else if (n == "glFrontFace") glFrontFace(E(c, 0));
    else if (n == "glDepthFunc") glDepthFunc(E(c, 0));
    else if (n == "glBegin") glBegin(E(c, 0));
    else if (n == "glEnd") glEnd();
    else if (n == "glVertex3f") glVertex3f(F(c, 0), F(c, 1), F(c, 2));
    else if (n == "glNormal3f") glNormal3f(F(c, 0), F(c, 1), F(c, 2));
    else if (n == "glColor4f") glColor4f(F(c, 0), F(c, 1), F(c, 2), F(c, 3));
    else if (n == "glutSolidSphere") glutSolidSphere(F(c, 0), I(c, 1), I(c, 2));
    else if (n == "glutSolidCube") glutSolidCube(F(c, 0));
    else if (n == "glutSolidCone") glutSolidCone(F(c, 0), F(c, 1), I(c, 2), I(c, 3));
    else if (n == "glutSolidTorus") glutSolidTorus(F(c, 0), F(c, 1), I(c, 2), I(c, 3));
    else if (n == "glViewport") glViewport(I(c, 0), I(c, 1), I(c, 2), I(c, 3));
    else if (n == "glRectf") glRectf(F(c, 0), F(c, 1), F(c, 2), F(c, 3));
    else if (n == "gluQuadricDrawStyle") gluQuadricDrawStyle(g_quadric, E(c, 0));
    else if (n == "gluQuadricNormals") gluQuadricNormals(g_quadric, E(c, 0));
    else if (n == "gluQuadricOrientation") gluQuadricOrientation(g_quadric, E(c, 0));
    else if (n == "gluQuadricTexture") gluQuadricTexture(g_quadric, static_cast<GLboolean>(I(c, 0)));
    else if (n == "gluSphere") gluSphere(g_quadric, F(c, 0), I(c, 1), I(c, 2));
    else if (n == "gluCylinder") gluCylinder(g_quadric, F(c, 0), F(c, 1), F(c, 2), I(c, 3), I(c, 4));
    else if (n == "gluDisk") gluDisk(g_quadric, F(c, 0), F(c, 1), I(c, 2), I(c, 3));
    else if (n == "gluPartialDisk") gluPartialDisk(g_quadric, F(c, 0), F(c, 1), I(c, 2), I(c, 3), F(c, 4), F(c, 5));
    else if (n == "glPushAttrib") glPushAttrib(bits(c, 0));
    else if (n == "glPopAttrib") glPopAttrib();
    else if (n == "glScissor") glScissor(I(c, 0), I(c, 1), I(c, 2), I(c, 3));
    else if (n == "glAlphaFunc") glAlphaFunc(E(c, 0), F(c, 1));
    else if (n == "glPolygonMode") glPolygonMode(E(c, 0), E(c, 1));
    else if (n == "glPolygonOffset") glPolygonOffset(F(c, 0), F(c, 1));
    else if (n == "glClipPlane") {
        const GLdouble eq[4] = {F(c, 1), F(c, 2), F(c, 3), F(c, 4)};
        glClipPlane(E(c, 0), eq);
    }
    else if (n == "glFogf") glFogf(E(c, 0), F(c, 1));
    else if (n == "glFogi") glFogi(E(c, 0), static_cast<GLint>(E(c, 1)));
    else if (n == "glFogfv") { vec(c, 1, v); glFogfv(E(c, 0), v); }
    else if (n == "glLineWidth") glLineWidth(F(c, 0));
    else if (n == "glPointSize") glPointSize(F(c, 0));
    else if (n == "glGetError") std::printf("glGetError = 0x%04X\n", glGetError());
    else if (n == "state") print_state();
    else if (n == "repeat") {  // repeat N CALL ARGS...
        const int times = I(c, 0);
        if (c.args.size() < 2) bad(c, "repeat N CALL: missing the call");
        const fuzz::Call inner{c.args[1], {c.args.begin() + 2, c.args.end()}};
        for (int k = 0; k < times; k++) play(inner);
    }
    else bad(c, "not a call this player knows");
}

void display(void) {
    if (g_quadric) gluDeleteQuadric(g_quadric);
    g_quadric = gluNewQuadric();
    for (const fuzz::Call &c : g_calls) play(c);
    glutSwapBuffers();
}

}  // namespace

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    if (argc != 2) {
        std::fprintf(stderr, "usage: fuzz-player CALLS.txt [--backend ...] [--output ...]\n");
        return 2;
    }
    std::ifstream in(argv[1]);
    if (!in) {
        std::fprintf(stderr, "fuzz-player: %s: cannot read it\n", argv[1]);
        return 2;
    }
    for (std::string line; std::getline(in, line);)
        if (!line.empty() && line[0] != '#') g_calls.push_back(fuzz::parse_call(line));
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(128, 128);
    glutCreateWindow("fuzz");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
