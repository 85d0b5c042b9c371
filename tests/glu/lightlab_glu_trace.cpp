// lightlab-glu-trace: what lightlab's GLU quadrics send to GL, as
// glu_recorder.c prints it, for the cases glu-trace runs with libGLU. It
// makes a real context (osmesa or egl) as a program would, then points the
// quadrics' GL calls at the recorder.
#include <lightlab/glut.h>

#include "../../common/dispatch/dispatch.h"
#include "glu_recorder.h"
#include "quadric_cases.h"

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitWindowSize(16, 16);
    glutCreateWindow("lightlab-glu-trace");
    ll::GlTable t = ll::gl;
    t.Begin = grec_Begin;
    t.End = grec_End;
    t.Vertex2f = grec_Vertex2f;
    t.Vertex3f = grec_Vertex3f;
    t.Normal3f = grec_Normal3f;
    t.TexCoord2f = grec_TexCoord2f;
    t.Translatef = grec_Translatef;
    t.Scalef = grec_Scalef;
    ll::set_gl_table(t);
    LL_RUN_GLU_CASES();
    return 0;
}
