// lightlab runtime internals: the dispatch table, errors, options and the
// backend interface. C++17; nothing here is visible to a demo.
#pragma once

#include <lightlab/glut.h>

#include "gl_table.h"
#include "image.h"

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ll {

// ---------------------------------------------------------------- errors
// Every failure the user can cause is one sentence: "<program>: <what>: <why>".
// The runtime throws Error; the C entry points catch it, print it and exit
// with its code (2: the command line is wrong, 1: the machine can't do it).
enum ExitCode { kRuntimeFailure = 1, kUsageError = 2 };

struct Error : std::runtime_error {
    int code;
    Error(int exit_code, const std::string &message)
        : std::runtime_error(message), code(exit_code) {}
};

// The program's name as the user typed it, without directories.
const std::string &program_name();
// glutSetOption(GLUT_STROKE_FONT_DRAW_JOIN_DOTS): the stroke fonts draw each
// strip's points again as GL_POINTS (glut_stroke.cpp).
bool stroke_join_dots();
void set_program_name(const char *argv0);

// Prints "<program>: <message>" on stderr and exits with `code`.
[[noreturn]] void die(int code, const std::string &message);

// Every exit lightlab itself decides (die, the end of an offscreen run, a
// closed window) goes through here: stdout is flushed, and exiting_by_lightlab()
// turns true, so that the atexit handler can tell it from a program's own
// exit() (glut.cpp).
[[noreturn]] void leave(int status);
bool exiting_by_lightlab();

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
// was asked (glut.cpp: a display callback that neither swaps nor flushes).
bool take_program_flushed();
// "<program>: warning: <what>" on stderr, unless --quiet.
void warning(const std::string &what);
// The teaching assistant's warnings (gl_warnings.cpp): what the program's
// calls do to the state they watch, and each draw (`gives_normals`: a GLUT
// or GLU solid, which gives every vertex a normal).
void ta_enable(GLenum cap, bool on);
void ta_normal_given();
void ta_matrix_mode(GLenum mode);
void ta_load();  // glLoadIdentity or glLoadMatrix
void ta_scale(double x, double y, double z);
void ta_push_matrix();
void ta_pop_matrix();
void ta_push_attrib(GLbitfield mask);
void ta_pop_attrib();
void ta_new_list(GLenum mode);
void ta_end_list();
void ta_call_list();
void ta_draw(bool gives_normals);

// GL errors by name, as they happen (gl_errors.cpp). One argument of a GL
// call, as the exported function saw it.
struct GlArg {
    enum Kind { Integer, Float, Pointer } kind;
    long long i;
    double f;
};
// After a call that left `error`: keep it for the program's next glGetError,
// and the first time this function gives this error, one line on stderr.
void gl_error_after(const char *function, const char *params_text, GLenum error, const std::vector<GlArg> &args);
// --explain (explain.cpp): the program's glBegin calls counted in the frame;
// each frame's records start again; the explanation of the last frame,
// on the reference (from its records) or on a Mesa backend (from a second
// run on the reference, with Mesa's pixel compared).
struct Options;
int explain_begin_count();
void explain_frame_start();
void explain_report_reference(const Options &o, const Image &frame);
void explain_report_mesa(const Options &o, const char *backend, const Image &frame);
// The call as a student writes it: "glMaterialf(GL_FRONT, GL_SHININESS, 200.0)".
std::string call_text(const char *function, const char *params_text, const std::vector<GlArg> &args);
// --explain: the draw call the vertices that follow come from (the
// reference keeps it with each vertex); `args` as %g numbers.
void explain_draw(const std::string &function, const std::vector<double> &args = {});
// The same for GL work lightlab's GLUT did for `call` ("glutSolidSphere").
void gl_error_from(const char *call);
// What the program's glGetError returns: the error kept, else the backend's.
GLenum take_gl_error();
// gl_enum_name(): GL's name for an enum (gl/gl_table.h).

// process.cpp: runs the program at `path` with argv (argv[0] its name, as
// it will say it) and waits; its exit status, or -1 when it could not start
// or died of a signal. `stdout_to`: a file its standard output goes to
// instead of ours (stderr stays ours, for its error sentences).
int run_and_wait(const std::string &path, const std::vector<std::string> &argv,
                 const std::string &stdout_to = "");
// The path of program `name` in the directory of the running program.
std::string beside_this_program(const std::string &name);
// Writes `text` to `path` whole (a temporary name, then renamed); `what`
// starts the sentence when it cannot.
void write_text_file(const std::string &path, const std::string &text, const std::string &what);
// `s` as a JSON string, quoted, with '"', '\\' and control characters escaped.
std::string json_quoted(const std::string &s);

// Runs `body`; an Error or any other exception becomes die(). Every extern "C"
// entry point wraps its work in this, so no exception crosses into C code.
void guarded(const std::function<void()> &body);

// GLUT's preconditions (glut.cpp): throw Error "<function>: called before
// glutInit" / "... before glutCreateWindow", as freeglut stops there.
void require_init(const char *function);
void require_window(const char *function);

// ---------------------------------------------------------------- menus
// GLUT's pop-up menus, kept by glut_menu.cpp; a window backend opens them.
struct MenuEntry {
    std::string label;
    int value;    // what the menu's callback gets
    int submenu;  // > 0: the menu it opens; 0: an entry; -1: its menu was destroyed
};
struct MenuView {
    std::vector<MenuEntry> entries;
    void *font;  // a GLUT_BITMAP_* font
};
// The menu attached to GLUT `button` (GLUT_LEFT_BUTTON...), or 0.
int menu_attached(int button);
// Menu `id` as it is now, or nullptr when there is no such menu.
const MenuView *menu_view(int id);
// A menu opened (true) or all closed, at window position (x, y): runs
// glutMenuStatusFunc and glutMenuStateFunc.
void menu_in_use(bool in_use, int x, int y);
// The user chose an entry of menu `id`: its callback runs with `value`,
// with `id` the current menu.
void menu_choose(int id, int value);

// ---------------------------------------------------------------- the parameter panel
// A window's panel of the program's GL parameters (parameter_panel.cpp):
// F1 toggles it; while it is open the window backend gives it the keys
// below and no key to the program.
enum class PanelKey { Toggle, Up, Down, Left, Right, Reset, Print, Close };
bool panel_open();
void panel_key(PanelKey key);
// Drawn over the frame just before it is shown, in state of its own.
void panel_draw(int width, int height);

// How far a GLUT bitmap font reaches below its baseline, in pixels.
int bitmap_font_descent(void *font);

// ---------------------------------------------------------------- GL table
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

// --shading phong on a backend with GLSL (phong_glsl.cpp). fill_gl_table
// also loads, from the same loader, the GL 2.0 shader entries into a table
// of phong_glsl.cpp's own: programs never see them. start_phong_shading
// builds the GLSL program and puts wrappers in front of the draw calls and
// the state calls it depends on; it throws Error (a sentence with the
// compiler's info log) when the backend has no GLSL or the program does not
// build. phong_shading_language() is GL_SHADING_LANGUAGE_VERSION, for --info.
void load_shader_entries(const std::string &backend, const std::function<void *(const char *)> &loader);
void start_phong_shading(const std::string &backend);
std::string phong_shading_language();

// ---------------------------------------------------------------- options
struct Options {
    std::string backend;      // "" = choose: glfw with a display, else osmesa, else egl
    int width = 0, height = 0;  // 0 = the program's glutInitWindowSize
    std::string aspect = "stretch";  // --aspect stretch|pad (pad: render square, pad to --size)
    std::string output;       // "" = <program>.png offscreen, none in a window
    bool info = false;
    bool quiet = false;       // --quiet: no warnings (GL errors are still reported)
    // --compare BACKEND: render here and on BACKEND, compare the two images.
    std::string compare_backend;
    std::string diff_path;     // --diff FILE: the error image of --compare
    int fail_lsb = 0;          // --fail LSB
    double fail_percent = 0;   // --fail-percent P
    int frames = 1;            // --frames N: offscreen, N frames of virtual time
    double fps = 30;           // --fps F: the virtual frame rate of --frames
    bool time = false;         // --time: display every frame and print the median frame time
    std::string reference = "mesa";  // --reference mesa|mesa-X.Y|spec: which Mesa's quirks the reference copies
    std::vector<std::string> sets;  // --set NAME=VALUE, in order (parameters.h)
    int explain_x = -1, explain_y = -1;  // --explain X,Y (image coordinates, top row 0)
    std::string explain_json;            // --explain-json FILE
    std::string shading = "gouraud";     // --shading gouraud|phong (phong: phong_glsl.cpp on Mesa)
    std::vector<std::string> program_args;  // argv[0] and the program's own arguments
};

// The arguments that run this program again as it runs now (the same
// program arguments, --reference, --set, --shading, --frames and --fps),
// on `backend` at width x height into `output`: --compare's second run and
// --explain's run on the reference (options.cpp).
std::vector<std::string> rerun_arguments(const Options &o, const std::string &backend, const std::string &output,
                                         int width, int height);

// Takes lightlab's options out of argv (as glutInit takes -display). Throws
// Error(kUsageError) for anything malformed; prints usage and exits 0 on --help.
Options parse_options(int *argcp, char **argv);
std::string usage_text();

// The number `text` given to option `opt`, which must lie in [lo, hi];
// throws Error(kUsageError) with a sentence otherwise.
double parse_number(const std::string &opt, const std::string &text, double lo, double hi);
// The same for a whole number.
int parse_whole_number(const std::string &opt, const std::string &text, int lo, int hi);
// Two whole numbers joined by `sep`: "900x900" (sizes), "450,609" (pixels);
// digits only (no sign, space or suffix), at most `digits` each.
bool parse_pair(const std::string &s, char sep, size_t digits, int *a, int *b);

// --output with a frame number ("frame-%03d.png"): every frame to its own
// file. frame_file() puts frame k's number in; a path without one is itself.
bool has_frame_number(const std::string &path);
std::string frame_file(const std::string &path, int k);

// Checks that `path` can be written as an image: a known extension and a
// directory that exists and is writable. Throws Error otherwise, its
// sentence starting with "<option> <path>".
void check_output_path(const std::string &path, const std::string &option = "--output");

// ---------------------------------------------------------------- backends
struct WindowRequest {
    int width = 300, height = 300;   // GLUT's default window size
    int x = -1, y = -1;              // -1: let the window system choose
    unsigned int mode = GLUT_RGB | GLUT_SINGLE;
    std::string title;
    // lightlab's options, for what a backend reads of them (the reference:
    // --shading, --explain); null outside a program's glutCreateWindow.
    const Options *options = nullptr;
};

// What a windowed backend calls back into GLUT with.
struct Callbacks {
    void (*display)(void) = nullptr;
    void (*reshape)(int, int) = nullptr;
    void (*keyboard)(unsigned char, int, int) = nullptr;
    void (*special)(int, int, int) = nullptr;
    void (*mouse)(int, int, int, int) = nullptr;
    void (*motion)(int, int) = nullptr;
    void (*idle)(void) = nullptr;
    void (*keyboard_up)(unsigned char, int, int) = nullptr;
    void (*special_up)(int, int, int) = nullptr;
    void (*passive_motion)(int, int) = nullptr;
    void (*entry)(int) = nullptr;
    void (*visibility)(int) = nullptr;
    void (*close)(void) = nullptr;
    void (*mouse_wheel)(int, int, int, int) = nullptr;
    bool ignore_key_repeat = false;  // glutIgnoreKeyRepeat
};

// What the program asked of its window (freeglut's window calls); a
// windowed backend carries it out at the next pass of its loop.
struct WindowChange {
    std::string title;
    bool set_title = false;
    int width = 0, height = 0;  // > 0: glutReshapeWindow
    bool move = false;
    int x = 0, y = 0;           // glutPositionWindow
    int fullscreen = -1;        // 1 enter, 0 leave, -1 no change
    int show = -1;              // 0 show, 1 hide, 2 iconify
    int cursor = -1;            // GLUT_CURSOR_*
    bool warp = false;
    int warp_x = 0, warp_y = 0;
};

class Backend {
public:
    virtual ~Backend() = default;
    virtual const char *name() const = 0;
    virtual bool offscreen() const = 0;
    // Creates the context and framebuffer, makes it current and fills `gl`.
    // Throws Error when the machine can't (a missing library or display) or
    // when the size is beyond what the backend allows (kUsageError).
    virtual void create(const WindowRequest &request) = 0;
    // The framebuffer's size now (a window can be resized).
    virtual void size(int *width, int *height) const = 0;
    // Where the context came from, for --info ("libOSMesa.so.8", ...).
    virtual std::string describe() const = 0;
    virtual void swap_buffers() {}
    // Windowed backends: run GLUT's loop until the window closes, Esc, or
    // `leave` becomes true. `tick(displayed)` runs after every pass of the
    // loop (displayed: a frame was drawn in it); it returns true to stop.
    virtual void run_loop(Callbacks &, bool &redisplay, bool &leave,
                          const std::function<bool(bool displayed)> &tick) {
        (void)redisplay; (void)leave; (void)tick;
    }
    // Keyboard modifiers during the current callback (GLUT_ACTIVE_*).
    virtual int modifiers() const { return 0; }
    // Windowed backends: carry out the program's window calls (title,
    // size, position, full screen, show/hide, cursor), and say whether the
    // window is full screen now.
    virtual void change_window(WindowChange &change) { change = WindowChange(); }
    virtual bool fullscreen() const { return false; }
    // One pass of run_loop (glutMainLoopEvent); false once the window closed.
    virtual bool run_once(Callbacks &, bool &redisplay, bool &leave) { (void)redisplay; (void)leave; return true; }
};

// Throws Error(kUsageError) when the request is larger than `backend`
// allows: "--size WxH: larger than the egl backend allows (at most MxN)".
void check_size(const char *backend, const WindowRequest &r, int max_width, int max_height);

// Each returns nullptr when this build has no such backend.
std::unique_ptr<Backend> make_osmesa_backend();
std::unique_ptr<Backend> make_egl_backend();
std::unique_ptr<Backend> make_glfw_backend();
std::unique_ptr<Backend> make_reference_backend();  // always built
// What the reference copies for --reference MODE (mesa, mesa-X.Y or spec),
// set in the reference before its context is made (backends/reference.cpp):
// `mesa` and `spec` look up the Mesa on this machine (LIGHTLAB_MESA_VERSION,
// else GL_VERSION of a 1x1 egl or osmesa context, which then sets
// LIGHTLAB_MESA_VERSION for the programs this one starts); a release the
// quirk table has not measured gets the newest measured one's, said once
// on stderr. Returns "mesa-25.0" or "spec (Mesa 25.0's rasterization)", for --info.
std::string resolve_reference_target(const std::string &mode, bool quiet);
// "mesa-25.0", the quirk set the reference copies for the Mesa whose
// GL_VERSION this is (and whether the table measured that release).
std::string quirk_set_for(const std::string &gl_version, bool *measured);

// The backends this build has, in the default order of preference.
std::vector<std::string> built_backends();
// The headless Mesa backend a tool renders with by default: osmesa where
// this build has it, else egl (Mesa 25.1 removed OSMesa).
std::string default_mesa_backend();
// True when glfw is built and a display answers (used for the default).
bool display_reachable();

// Mesa's backends (osmesa, egl on Mesa) call this before Mesa sees the
// environment: GALLIUM_DRIVER must be unset, llvmpipe or softpipe. Any other
// value crashes OSMesaCreateContextExt (Mesa 22.3) or fails EGL with a
// misleading hint, so it is refused here: Error(kUsageError).
void check_gallium_driver();

}  // namespace ll
