// The single door to GL (docs/ARCHITECTURE.md): the table every exported
// gl* function calls, how backends fill it, and what the door sees pass.
#pragma once

#include <lightlab/glut.h>

#include "gl_table.h"

#include <functional>
#include <string>
#include <vector>

namespace ll {

// The single door to GL (docs/ARCHITECTURE.md): the GL layer's table
// (gl/gl_table.h), one pointer per entry of the generated list. Backends
// fill it; the exported gl* functions call it.
extern GlTable gl;

// The names of all entries, in list order ("glClearColor", ...).
const std::vector<const char *> &gl_entry_names();

// Fills every entry from `loader` ("glLightfv" -> address). An entry the
// loader can't provide becomes a function that stops the program with
// "<program>: glFoo: the <backend> backend does not provide it", so a missing
// entry is never a silent no-op.
void fill_gl_table(const std::string &backend,
                   const std::function<void *(const char *)> &loader);
// A new framebuffer's contents are undefined, and Mesa leaves them as its
// allocator gave them (gallium's OSMesa draws into a renderbuffer of its
// own, then copies it into the backend's buffer), so a program that never
// clears would get other pixels from run to run: under ASan's allocator the
// first 4096 bytes are 0xbe. The osmesa and egl backends call this right
// after fill_gl_table, before the program's first call: Mesa's own glClear
// (the table's entry, not the program's glClear) with GL's initial clear
// values, so the frame starts where the reference's starts: colour 0,
// depth 1, stencil 0.
void clear_new_framebuffer();

// Installs an already-built table (the reference backend, test recorders).
void set_gl_table(const GlTable &table);

// --explain's call labels: the backend that explains a pixel (the
// reference) installs an observer; the exported gl* draw calls and
// lightlab's GLUT and GLU then name each draw to it ("glBegin(GL_QUADS) #3",
// "glutSolidSphere(1, 40, 40)", dispatch.cpp and explain.cpp), and say
// where each frame starts. No observer: nothing is labelled.
struct CallObserver {
    std::function<void(const std::string &call)> draw;
    std::function<void()> new_frame;
};
void set_call_observer(CallObserver observer);
bool observing_calls();
void observe_draw(const std::string &call);
void observe_new_frame();

// True between a glBegin that GL accepted and its glEnd (dispatch.cpp sees
// both): the frame cannot be read back then (glReadPixels is
// GL_INVALID_OPERATION inside glBegin/glEnd, GL 2.1 §2.6.3).
bool inside_begin_end();
// Ends the program's open glBegin (a glEnd is missing), so that the frame
// can be read back.
void end_open_primitive();
// Whether the last glEnd closed a glBegin GL had accepted (gl_errors.cpp
// tells an error made between the two from a glEnd without its glBegin).
bool last_end_closed_begin();
// Whether the program called glFlush or glFinish since the last time this
// was asked (glut/main.cpp: a display callback that neither swaps nor flushes).
bool take_program_flushed();
// What the exported functions (exports/gl.cpp) note before they call the
// table: a glBegin of `mode`, a glEnd, a glFlush or glFinish.
void note_begin(GLenum mode);
void note_end();
void note_flush();

}  // namespace ll
