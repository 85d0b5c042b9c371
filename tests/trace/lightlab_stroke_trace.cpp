// lightlab-stroke-trace: what lightlab's stroke fonts send to GL, printed
// as freeglut-stroke-trace prints freeglut's: a real context, then the
// stroke fonts' GL calls pointed at the printers.
#include <lightlab/glut.h>

#include "../../common/dispatch/dispatch.h"

extern "C" {
#include "stroke_cases.h"
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitWindowSize(64, 64);
    glutCreateWindow("lightlab-stroke-trace");
    ll::GlTable t = ll::gl;
    t.Begin = rec_stroke_Begin;
    t.End = rec_stroke_End;
    t.Vertex2f = rec_stroke_Vertex2f;
    t.Translatef = rec_stroke_Translatef;
    ll::set_gl_table(t);
    stroke_cases();
    return 0;
}
