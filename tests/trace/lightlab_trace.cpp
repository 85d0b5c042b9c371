// lightlab-trace: what lightlab's solids send to GL, as recorder.c prints it.
// It makes a real (osmesa or egl) context so that the public glutSolid*
// functions run as in a demo, then points the solids' GL calls at the
// recorder and leaves every other entry failing loudly.
#include <lightlab/glut.h>

#include "../../common/dispatch/dispatch.h"
#include "recorder.h"

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(64, 64);
    glutCreateWindow("lightlab-trace");
    ll::GlTable t = ll::gl;
    t.EnableClientState = rec_EnableClientState;
    t.DisableClientState = rec_DisableClientState;
    t.VertexPointer = rec_VertexPointer;
    t.NormalPointer = rec_NormalPointer;
    t.ColorPointer = rec_ColorPointer;
    t.TexCoordPointer = rec_TexCoordPointer;
    t.DrawArrays = rec_DrawArrays;
    t.DrawElements = rec_DrawElements;
    t.Begin = rec_Begin;
    t.PushMatrix = [] { rec_Other("PushMatrix"); };
    t.Scalef = [](GLfloat, GLfloat, GLfloat) { rec_Other("Scalef"); };
    t.Color4f = [](GLfloat, GLfloat, GLfloat, GLfloat) { rec_Other("Color4f"); };
    ll::set_gl_table(t);
#define RUN(call) rec_begin_case(#call); call; rec_end_case();
    LL_TRACE_CASES(RUN)
    return 0;
}
