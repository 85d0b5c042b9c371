// The reference GL: all of its state, named as the GL 2.1 specification
// names it. One Context is one GL context; every stage takes it explicitly.
//
// The commands, by GL 2.1 chapter (commands.h declares them; api.cpp puts
// them into the dispatch table): api_vertex.cpp (§2.6-§2.8, §2.10),
// api_transform.cpp (§2.11), api_lighting.cpp (§2.14), api_raster.cpp
// (§3), api_fragment.cpp (§4.1-§4.2), display_list.cpp (§5.4), and
//   state.cpp        enables, queries, errors, pixel storage  (§2.5, §6, §4.3)
// The stages, one file each, in pipeline order:
//   matrix.cpp       matrix stacks                            (§2.11.2)
//   vertex.cpp       current attributes, glBegin/glEnd, arrays (§2.6-§2.8)
//   transform.cpp    eye coordinates, normals, clip coordinates (§2.11)
//   lighting.cpp     the lighting equation                    (§2.14.1)
//   primitive.cpp    assembly, flat shading, culling, polygon mode (§2.6.1, §2.14.7, §3.5.1)
//   clip.cpp         clipping against the view volume         (§2.12)
//   raster.cpp       viewport, rasterization of points, lines, triangles (§2.11.1, §3.3-§3.5)
//   fragment.cpp     depth test, blending, masks              (§4.1-§4.2)
//   framebuffer.cpp  colour and depth buffers, clear, ReadPixels (§4.2.3, §4.3.2)
#pragma once

#include "config.h"

#include <GL/gl.h>

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <cstdint>
#include <vector>

namespace ll::ref {

using Vec4 = std::array<float, 4>;
using Mat4 = std::array<float, 16>;  // column-major, as GL stores it

constexpr int kMaxLights = 8;
constexpr int kMaxClipPlanes = 8;  // GL_MAX_CLIP_PLANES (Mesa's llvmpipe)
constexpr int kModelviewStackDepth = 32;   // GL_MAX_MODELVIEW_STACK_DEPTH (Mesa)
constexpr int kProjectionStackDepth = 32;  // GL_MAX_PROJECTION_STACK_DEPTH (Mesa)
constexpr int kTextureStackDepth = 10;     // GL_MAX_TEXTURE_STACK_DEPTH (Mesa)

// §2.14.1, Table 2.10: a light source's parameters. position and
// spot_direction are stored in eye coordinates, transformed when set.
struct Light {
    bool enabled = false;
    Vec4 ambient{0, 0, 0, 1};      // a_cli
    Vec4 diffuse{0, 0, 0, 1};      // d_cli (LIGHT0: 1,1,1,1)
    Vec4 specular{0, 0, 0, 1};     // s_cli (LIGHT0: 1,1,1,1)
    Vec4 position{0, 0, 1, 0};     // P_pli, eye coordinates
    Vec4 spot_direction{0, 0, -1, 0};  // s_dli, eye coordinates (w unused)
    float spot_exponent = 0;       // s_rli
    float spot_cutoff = 180;       // c_rli
    float constant_attenuation = 1;   // k_0i
    float linear_attenuation = 0;     // k_1i
    float quadratic_attenuation = 0;  // k_2i
};

// §2.14.1, Table 2.10: one face's material.
struct Material {
    Vec4 ambient{0.2f, 0.2f, 0.2f, 1};  // a_cm
    Vec4 diffuse{0.8f, 0.8f, 0.8f, 1};  // d_cm
    Vec4 specular{0, 0, 0, 1};          // s_cm
    Vec4 emission{0, 0, 0, 1};          // e_cm
    float shininess = 0;                // s_rm
};

struct MatrixStack {
    std::vector<Mat4> stack;  // back() is the current matrix
    int max_depth;
};

struct ClientArray {
    bool enabled = false;
    GLint size = 4;
    GLenum type = GL_FLOAT;
    GLsizei stride = 0;
    const void *pointer = nullptr;
};

// A vertex as the vertex stage leaves it (§2.11-§2.14): everything later
// stages need, kept so that a pixel can be traced back to its vertices.
struct ProcessedVertex {
    Vec4 clip;          // clip coordinates
    Vec4 eye;           // eye coordinates
    Vec4 front, back;   // primary colours (lit or current), clamped
    Vec4 front_secondary{0, 0, 0, 0}, back_secondary{0, 0, 0, 0};  // separate specular
    float fog_coord = 0;  // §3.10: |z_e|
    bool from_clipping = false;  // made by clip.cpp (its window position is computed without FMA)
    int record = -1;  // --explain: its index in explain_vertices() (explain.h)
    // --shading phong: the vertex and its normal as lighting used them
    // (lighting space: eye coordinates, or object ones where Mesa lights there).
    float lit_position[3] = {0, 0, 0}, lit_normal[3] = {0, 0, 1};
    // ... and its colour as given (unclamped), which GL_COLOR_MATERIAL's
    // tracked properties take at each fragment (a GLSL program's gl_Color).
    Vec4 lit_color{1, 1, 1, 1};
};

// Values derived from the state when a vertex needs them, recomputed after
// any state change (Mesa computes the same ones on the CPU before drawing).
struct LightSetup {
    int index;
    bool positional, spot, attenuated;
    float position[4];      // lighting space; xyz·(1/w) when positional
    float direction[3];     // directional: normalize(position)
    float half[3];          // directional, infinite viewer: normalize(direction + eye z)
    float spot_direction[3];  // normalized twice, as Mesa does
    float cos_cutoff;
};
struct Derived {
    bool valid = false;
    Mat4 mvp;                 // P·MV
    Mat4 inverse;             // Mesa's inverse of MV (matrix.h mesa_inverse)
    bool eye_space = true;    // lighting in eye or in object coordinates
    float normal_scale = 1;   // GL_RESCALE_NORMAL's factor
    float eye_z[3] = {0, 0, 1};  // the viewer direction in lighting space
    bool shininess_zero = false;
    std::vector<LightSetup> lights;
    // The enabled user clip planes (§2.12) in clip coordinates, in plane
    // order: each eye-space plane times Mesa's inverse of P.
    std::vector<Vec4> user_planes;
};

struct Context {
    // ---- framebuffer (§4): RGBA8, 24-bit depth, rows from the top down (row r is GL's y = height − 1 − r)
    int width = 0, height = 0;
    bool has_depth = true;
    std::vector<uint8_t> color;   // 4 bytes a pixel
    std::vector<uint32_t> depth;  // 24-bit values
    bool has_stencil = false;     // GLUT_STENCIL: 8 bits, as Mesa gives
    std::vector<uint8_t> stencil;

    Derived derived;  // invalidated by every state change

    // ---- errors (§2.5): the first error since the last glGetError
    GLenum error = GL_NO_ERROR;

    // ---- transformation state (§2.11)
    GLenum matrix_mode = GL_MODELVIEW;
    MatrixStack modelview{{}, kModelviewStackDepth};
    MatrixStack projection{{}, kProjectionStackDepth};
    MatrixStack texture{{}, kTextureStackDepth};
    GLint viewport[4] = {0, 0, 0, 0};
    double depth_range[2] = {0.0, 1.0};
    bool normalize = false;        // GL_NORMALIZE
    bool rescale_normal = false;   // GL_RESCALE_NORMAL
    // §2.12: the user clip planes, in eye coordinates (glClipPlane
    // transforms them by the inverse of the modelview matrix then).
    bool clip_plane_enabled[kMaxClipPlanes] = {};
    Vec4 clip_plane[kMaxClipPlanes] = {};

    // ---- current values (§2.7)
    Vec4 current_color{1, 1, 1, 1};
    float current_normal[3] = {0, 0, 1};
    // The current texture coordinates (§2.7): kept and read back; the
    // reference does not texture (glEnable(GL_TEXTURE_2D) stops it), so they
    // change no pixel.
    Vec4 current_texcoord{0, 0, 0, 1};

    // ---- lighting (§2.14)
    bool lighting = false;
    Light lights[kMaxLights];
    Material material[2];  // [0] front, [1] back
    // glMaterial made outside glBegin/glEnd since the last draw, applied
    // again at the next draw (Mesa's order: see Materialfv in api_lighting.cpp).
    struct PendingMaterial {
        int face;      // 0 front, 1 back
        GLenum pname;  // one property: GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS
        Vec4 value;
    };
    std::vector<PendingMaterial> pending_material;
    // Whether a glMaterial has put the material into Mesa's vertex format
    // since the last glPopAttrib of GL_LIGHTING_BIT (attrib.cpp).
    bool material_in_vertex_format = false;
    // A glColor outside glBegin/glEnd while GL_COLOR_MATERIAL was on, since
    // the last draw: Mesa applies it to the material after the pending
    // glMaterial values, at the draw.
    bool color_since_draw = false;
    Vec4 light_model_ambient{0.2f, 0.2f, 0.2f, 1};  // a_cs
    bool light_model_local_viewer = false;          // v_bs
    bool light_model_two_side = false;              // t_bs
    GLenum light_model_color_control = GL_SINGLE_COLOR;  // c_es
    bool color_material = false;
    GLenum color_material_face = GL_FRONT_AND_BACK;
    GLenum color_material_mode = GL_AMBIENT_AND_DIFFUSE;
    GLenum shade_model = GL_SMOOTH;

    // ---- primitives and rasterization (§2.6, §3)
    // What Mesa's vbo carries with each glBegin/glEnd vertex besides its
    // position (kFormatColor | kFormatNormal, vertex.h): a glColor or
    // glNormal between glBegin and glEnd puts it in the vertex format, and
    // the next flush (flush_vertices) takes it out again (vbo_exec_api.c).
    unsigned vertex_format = 0;
    // A GL_LINE_LOOP split by a vertex format change (vertex.cpp): whether
    // the vertices buffered are still the loop's beginning; when not, the
    // first of them is the loop's first vertex, kept for the closing segment.
    bool loop_section_begin = true;
    // Set for each draw: the fragment colour is the current colour itself,
    // not interpolated (see unlit_constant_color in vertex.cpp).
    bool draw_color_constant = false;
    // Consecutive glBegin(GL_QUADS)/glEnd not yet drawn, as Mesa's vbo
    // keeps them for one draw (flush_vertices draws them).
    std::vector<ProcessedVertex> quad_batch;
    bool quad_batch_color_constant = false;
    bool in_begin_end = false;
    GLenum begin_mode = GL_POINTS;
    std::vector<ProcessedVertex> begin_vertices;
    bool cull_face = false;
    GLenum cull_face_mode = GL_BACK;
    GLenum front_face = GL_CCW;
    GLenum polygon_mode[2] = {GL_FILL, GL_FILL};  // front, back
    // §3.5.5: polygon offset for polygons drawn filled, as lines, as points
    bool polygon_offset_fill = false, polygon_offset_line = false, polygon_offset_point = false;
    float polygon_offset_factor = 0, polygon_offset_units = 0;
    // Whether Mesa's draw module offsets the triangles of its draw call now
    // (primitive.cpp draw_triangle): decided at the call's first triangle
    // when a face is unfilled, Undecided until then and for a filled draw,
    // which llvmpipe offsets itself (raster_triangle). A call is what Mesa
    // draws at once: every glBegin/glEnd since its last flush (end_draw_call).
    enum class DrawOffset { Undecided, On, Off } draw_offset = DrawOffset::Undecided;
    float line_width = 1, point_size = 1;

    // ---- vertex arrays (§2.8)
    ClientArray vertex_array, normal_array, color_array;
    // The texture coordinate array (freeglut's teapot sets one): kept and
    // read back; the reference does not texture, and after a draw the
    // current texture coordinates are left as they were (§2.8 leaves them
    // undefined), so it changes no pixel.
    ClientArray texcoord_array;

    // ---- per-fragment operations (§4.1) and masks (§4.2.2)
    bool depth_test = false;
    GLenum depth_func = GL_LESS;
    bool depth_writemask = true;
    bool blend = false;
    GLenum blend_src = GL_ONE, blend_dst = GL_ZERO;
    bool color_writemask[4] = {true, true, true, true};
    bool dither = true;  // enabled by default; no effect on 8-bit buffers here
    bool scissor_test = false;   // §4.1.2
    GLint scissor[4] = {0, 0, 0, 0};  // x, y, width, height: the window's size at first
    bool alpha_test = false;     // §4.1.4
    GLenum alpha_func = GL_ALWAYS;
    float alpha_ref = 0;         // clamped to [0, 1]
    // §4.1.5 the stencil test, one state for both faces (glStencilFunc,
    // glStencilOp, glStencilMask; GL 2.0's separate faces are not GL 1.x)
    bool stencil_test = false;
    GLenum stencil_func = GL_ALWAYS;
    GLint stencil_ref = 0;
    GLuint stencil_value_mask = ~0u, stencil_writemask = ~0u;
    GLenum stencil_fail = GL_KEEP, stencil_zfail = GL_KEEP, stencil_zpass = GL_KEEP;
    GLint clear_stencil = 0;

    // ---- fog (§3.10): applied to each fragment from its eye distance
    bool fog = false;
    GLenum fog_mode = GL_EXP;
    float fog_density = 1, fog_start = 0, fog_end = 1;
    Vec4 fog_color{0, 0, 0, 0};  // clamped to [0, 1] when set

    // ---- clear values (§4.2.3)
    Vec4 clear_color{0, 0, 0, 0};
    double clear_depth = 1.0;

    // ---- the current raster position (§2.13): window coordinates (y up,
    // as GL counts), validity, the colour glBitmap draws with
    Vec4 raster_pos{0, 0, 0, 1};
    bool raster_valid = true;
    Vec4 raster_color{1, 1, 1, 1};
    float raster_distance = 0;  // GL_CURRENT_RASTER_DISTANCE: |z_e|, 0 after glWindowPos
    // Quirk bitmap-cache (api_raster.cpp): the bitmaps Mesa has not drawn
    // yet, one bit a pixel of a 512x32 window at (x, y) (GL's window
    // coordinates), all of one colour and depth.
    struct BitmapCache {
        bool empty = true;
        long long x = 0, y = 0;
        float z = 0;
        Vec4 color{0, 0, 0, 0};
        std::vector<uint8_t> bits;
    } bitmap_cache;
    // The per-fragment state Mesa last handed to llvmpipe (at each glBitmap
    // and each draw): the one the cached bitmaps are drawn with.
    struct FragmentState {
        bool depth_test = false, depth_writemask = true, blend = false, scissor_test = false, alpha_test = false;
        GLenum depth_func = GL_LESS, blend_src = GL_ONE, blend_dst = GL_ZERO, alpha_func = GL_ALWAYS;
        float alpha_ref = 0;
        bool color_writemask[4] = {true, true, true, true};
        GLint scissor[4] = {0, 0, 0, 0};
        bool stencil_test = false;
        GLenum stencil_func = GL_ALWAYS, stencil_fail = GL_KEEP, stencil_zfail = GL_KEEP, stencil_zpass = GL_KEEP;
        GLint stencil_ref = 0;
        GLuint stencil_value_mask = ~0u, stencil_writemask = ~0u;
        bool fog = false;
        GLenum fog_mode = GL_EXP;
        float fog_density = 1, fog_start = 0, fog_end = 1;
        Vec4 fog_color{0, 0, 0, 0};
    } validated;

    // ---- pixel transfer (§4.3.2); the unpack state glBitmap reads (§3.7)
    GLint pack_alignment = 4, unpack_alignment = 4;
    bool unpack_lsb_first = false, unpack_swap_bytes = false;
    GLint unpack_row_length = 0, unpack_skip_rows = 0, unpack_skip_pixels = 0;
    GLenum read_buffer = GL_BACK;
    // GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT,
    // GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT: kept and read back (llvmpipe's
    // pixels do not depend on them)
    GLenum hints[5] = {GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE};

    // ---- display lists (§5.4): each a sequence of compiled commands
    struct ListCommand {
        std::function<void()> run;
        bool vertex_data;  // glBegin, glVertex, glColor, glRect, glDrawArrays...: in Mesa's vertex list
    };
    using ListCommands = std::vector<ListCommand>;
    std::map<GLuint, std::shared_ptr<const ListCommands>> lists;
    GLuint list_index = 0;       // GL_LIST_INDEX: the list being compiled, 0 none
    GLenum list_mode = 0;        // GL_LIST_MODE: GL_COMPILE or GL_COMPILE_AND_EXECUTE
    ListCommands list_commands;  // what glNewList has compiled so far
    GLuint list_base = 0;        // GL_LIST_BASE (glCallLists)
    int list_nesting = 0;        // glCallList depth now

    // ---- attribute stacks (§6.1.14): what glPushAttrib and
    // glPushClientAttrib saved (attrib.cpp), the top last
    std::vector<std::shared_ptr<const struct SavedAttribs>> attrib_stack;
    std::vector<std::shared_ptr<const struct SavedClientAttribs>> client_attrib_stack;

    // ---- the host's settings (config.h), and what they make the context keep
    Config config;
    std::shared_ptr<struct ExplainRecords> explain;  // --explain's records (explain.h), when config asks
    std::vector<bool> quirks_applied;                // by QuirkId: a copied departure made a difference
    // The user clip planes of the draw in progress (pipeline.h UserClipPlanes), or null.
    const std::vector<Vec4> *drawing_user_planes = nullptr;

    Context(int w, int h, bool depth_buffer, bool stencil_buffer = false, Config config = {});
    // A context destroyed while current is current no more (a host that
    // makes contexts on its stack, as the tests do, leaves no dangling one).
    ~Context();
    Context(const Context &) = default;
    Context &operator=(const Context &) = default;
};

// The context the gl* entry points act on (GL's "current context"; null
// before the host makes one current).
extern Context *g_current_context;
inline Context &current() { return *g_current_context; }
inline Context *current_or_null() { return g_current_context; }
void make_current(Context *ctx);

// §2.5: records the first error; later ones are dropped until glGetError.
void set_error(Context &ctx, GLenum error);

}  // namespace ll::ref
