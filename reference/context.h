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
//   raster.cpp       viewport, rasterization of triangles     (§2.11.1, §3.5)
//   raster_lines.cpp rasterization of points and lines       (§3.3-§3.4)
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

// ---- the state glPushAttrib and glPushClientAttrib save, one struct a
// group (GL 2.1 §6.1.14; the Attribute column of §6.2's state tables says
// which group a variable is in), as Mesa's gl_context keeps it (mtypes.h:
// ctx->Current, ctx->Light, ctx->Polygon, ...). Only the groups, and the
// variables, the reference has. An enable is kept in its group; GL_ENABLE_BIT
// saves the enables of every group (attrib.cpp EnableAttrib).

// GL_CURRENT_BIT: §6.2, table "Current Values and Associated Data" (§2.7,
// §2.13; Mesa's gl_current_attrib).
struct CurrentAttrib {
    Vec4 color{1, 1, 1, 1};           // GL_CURRENT_COLOR
    float normal[3] = {0, 0, 1};      // GL_CURRENT_NORMAL
    // GL_CURRENT_TEXTURE_COORDS: kept and read back; the reference does not
    // texture (glEnable(GL_TEXTURE_2D) stops it), so they change no pixel.
    Vec4 texcoord{0, 0, 0, 1};
    // The current raster position (§2.13): window coordinates (y up, as GL
    // counts), validity, the colour glBitmap draws with.
    Vec4 raster_pos{0, 0, 0, 1};      // GL_CURRENT_RASTER_POSITION
    bool raster_valid = true;         // GL_CURRENT_RASTER_POSITION_VALID
    Vec4 raster_color{1, 1, 1, 1};    // GL_CURRENT_RASTER_COLOR
    float raster_distance = 0;        // GL_CURRENT_RASTER_DISTANCE: |z_e|, 0 after glWindowPos
};

// GL_TRANSFORM_BIT: §6.2, table "Transformation state" (§2.11, §2.12; Mesa's
// gl_transform_attrib). The matrix stacks are in no group.
struct TransformAttrib {
    GLenum matrix_mode = GL_MODELVIEW;  // GL_MATRIX_MODE
    bool normalize = false;             // GL_NORMALIZE (enable)
    bool rescale_normal = false;        // GL_RESCALE_NORMAL (enable)
    // §2.12: the user clip planes, in eye coordinates (glClipPlane
    // transforms them by the inverse of the modelview matrix then).
    bool clip_plane_enabled[kMaxClipPlanes] = {};  // GL_CLIP_PLANEi (enable)
    Vec4 clip_plane[kMaxClipPlanes] = {};          // GL_CLIP_PLANEi
};

// GL_VIEWPORT_BIT: §6.2, table "Transformation state" (§2.11.1; Mesa's
// gl_viewport_attrib).
struct ViewportAttrib {
    GLint rect[4] = {0, 0, 0, 0};       // GL_VIEWPORT: x, y, width, height (the window's size at first)
    double depth_range[2] = {0.0, 1.0};  // GL_DEPTH_RANGE: n, f
};

// GL_LIGHTING_BIT: §6.2, tables "Lighting" and "Coloring" (GL_SHADE_MODEL)
// (§2.14; Mesa's gl_light_attrib).
struct LightingAttrib {
    bool enabled = false;        // GL_LIGHTING (enable)
    Light lights[kMaxLights];    // GL_LIGHTi: every parameter, and the enable
    Material material[2];        // [0] front, [1] back
    Vec4 light_model_ambient{0.2f, 0.2f, 0.2f, 1};       // a_cs
    bool light_model_local_viewer = false;               // v_bs
    bool light_model_two_side = false;                   // t_bs
    GLenum light_model_color_control = GL_SINGLE_COLOR;  // c_es
    bool color_material = false;                         // GL_COLOR_MATERIAL (enable)
    GLenum color_material_face = GL_FRONT_AND_BACK;
    GLenum color_material_mode = GL_AMBIENT_AND_DIFFUSE;  // GL_COLOR_MATERIAL_PARAMETER
    GLenum shade_model = GL_SMOOTH;
};

// GL_POINT_BIT: §6.2, table "Rasterization" (§3.3; Mesa's gl_point_attrib).
struct PointAttrib {
    float size = 1;  // GL_POINT_SIZE
};

// GL_LINE_BIT: §6.2, table "Rasterization" (§3.4; Mesa's gl_line_attrib).
struct LineAttrib {
    float width = 1;  // GL_LINE_WIDTH
};

// GL_POLYGON_BIT: §6.2, table "Rasterization" (§3.5; Mesa's gl_polygon_attrib).
struct PolygonAttrib {
    bool cull_face = false;            // GL_CULL_FACE (enable)
    GLenum cull_face_mode = GL_BACK;
    GLenum front_face = GL_CCW;
    GLenum mode[2] = {GL_FILL, GL_FILL};  // GL_POLYGON_MODE: front, back
    // §3.5.5: polygon offset for polygons drawn filled, as lines, as points
    bool offset_fill = false, offset_line = false, offset_point = false;  // GL_POLYGON_OFFSET_FILL, ... (enables)
    float offset_factor = 0, offset_units = 0;  // GL_POLYGON_OFFSET_FACTOR, GL_POLYGON_OFFSET_UNITS
};

// GL_COLOR_BUFFER_BIT: §6.2, tables "Pixel Operations" (§4.1.4, §4.1.8,
// §4.1.9) and "Framebuffer Control" (§4.2.2, §4.2.3) (Mesa's
// gl_colorbuffer_attrib).
struct ColorBufferAttrib {
    bool alpha_test = false;         // GL_ALPHA_TEST (enable)
    GLenum alpha_func = GL_ALWAYS;   // GL_ALPHA_TEST_FUNC
    float alpha_ref = 0;             // GL_ALPHA_TEST_REF, clamped to [0, 1]
    bool blend = false;              // GL_BLEND (enable)
    GLenum blend_src = GL_ONE, blend_dst = GL_ZERO;
    bool dither = true;              // GL_DITHER (enable): on by default; no effect on 8-bit buffers here
    bool writemask[4] = {true, true, true, true};  // GL_COLOR_WRITEMASK
    Vec4 clear_value{0, 0, 0, 0};    // GL_COLOR_CLEAR_VALUE
};

// GL_DEPTH_BUFFER_BIT: §6.2, tables "Pixel Operations" (§4.1.6) and
// "Framebuffer Control" (§4.2.2, §4.2.3) (Mesa's gl_depthbuffer_attrib).
struct DepthBufferAttrib {
    bool test = false;         // GL_DEPTH_TEST (enable)
    GLenum func = GL_LESS;     // GL_DEPTH_FUNC
    bool writemask = true;     // GL_DEPTH_WRITEMASK
    double clear_value = 1.0;  // GL_DEPTH_CLEAR_VALUE
};

// GL_STENCIL_BUFFER_BIT: §6.2, tables "Pixel Operations" (§4.1.5) and
// "Framebuffer Control" (§4.2.2, §4.2.3) (Mesa's gl_stencil_attrib). One
// state for both faces (glStencilFunc, glStencilOp, glStencilMask; GL 2.0's
// separate faces are not GL 1.x).
struct StencilBufferAttrib {
    bool test = false;          // GL_STENCIL_TEST (enable)
    GLenum func = GL_ALWAYS;    // GL_STENCIL_FUNC
    GLint ref = 0;              // GL_STENCIL_REF
    GLuint value_mask = ~0u;    // GL_STENCIL_VALUE_MASK
    GLenum fail = GL_KEEP;      // GL_STENCIL_FAIL
    GLenum zfail = GL_KEEP;     // GL_STENCIL_PASS_DEPTH_FAIL
    GLenum zpass = GL_KEEP;     // GL_STENCIL_PASS_DEPTH_PASS
    GLuint writemask = ~0u;     // GL_STENCIL_WRITEMASK
    GLint clear_value = 0;      // GL_STENCIL_CLEAR_VALUE
};

// GL_SCISSOR_BIT: §6.2, table "Pixel Operations" (§4.1.2; Mesa's gl_scissor_attrib).
struct ScissorAttrib {
    bool test = false;             // GL_SCISSOR_TEST (enable)
    GLint box[4] = {0, 0, 0, 0};   // GL_SCISSOR_BOX: x, y, width, height (the window's size at first)
};

// GL_FOG_BIT: §6.2, table "Coloring" (§3.10; Mesa's gl_fog_attrib): applied
// to each fragment from its eye distance.
struct FogAttrib {
    bool enabled = false;    // GL_FOG (enable)
    GLenum mode = GL_EXP;    // GL_FOG_MODE
    float density = 1, start = 0, end = 1;  // GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END
    Vec4 color{0, 0, 0, 0};  // GL_FOG_COLOR, clamped to [0, 1] when set
};

// GL_HINT_BIT: §6.2, table "Hints" (§5.6; Mesa's gl_hint_attrib): kept and
// read back (llvmpipe's pixels do not depend on them).
struct HintAttrib {
    GLenum perspective_correction = GL_DONT_CARE;  // GL_PERSPECTIVE_CORRECTION_HINT
    GLenum point_smooth = GL_DONT_CARE;            // GL_POINT_SMOOTH_HINT
    GLenum line_smooth = GL_DONT_CARE;             // GL_LINE_SMOOTH_HINT
    GLenum polygon_smooth = GL_DONT_CARE;          // GL_POLYGON_SMOOTH_HINT
    GLenum fog = GL_DONT_CARE;                     // GL_FOG_HINT
};

// GL_LIST_BIT: §6.2, table "Miscellaneous" (§5.4; Mesa's gl_list_attrib).
struct ListAttrib {
    GLuint base = 0;  // GL_LIST_BASE (glCallLists)
};

// GL_CLIENT_PIXEL_STORE_BIT: §6.2, table "Pixels" (§4.3.2; the unpack
// state glBitmap reads, §3.7; Mesa's gl_pixelstore_attrib).
struct PixelStoreAttrib {
    GLint pack_alignment = 4, unpack_alignment = 4;
    bool unpack_lsb_first = false, unpack_swap_bytes = false;
    GLint unpack_row_length = 0, unpack_skip_rows = 0, unpack_skip_pixels = 0;
};

// GL_CLIENT_VERTEX_ARRAY_BIT: §6.2, table "Vertex Array Data" (§2.8; Mesa's
// gl_array_attrib).
struct VertexArrayAttrib {
    ClientArray vertex, normal, color;  // GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY
    // GL_TEXTURE_COORD_ARRAY (freeglut's teapot sets one): kept and read
    // back; the reference does not texture, and after a draw the current
    // texture coordinates are left as they were (§2.8 leaves them
    // undefined), so it changes no pixel.
    ClientArray texcoord;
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

    // ---- the attribute groups (above), in the order of §6.1.14's table
    CurrentAttrib current;
    TransformAttrib transform;
    ViewportAttrib viewport;
    LightingAttrib lighting;
    PointAttrib point;
    LineAttrib line;
    PolygonAttrib polygon;
    ColorBufferAttrib color_buffer;
    DepthBufferAttrib depth_buffer;
    StencilBufferAttrib stencil_buffer;
    ScissorAttrib scissor;
    FogAttrib fog;
    HintAttrib hint;
    ListAttrib list;
    PixelStoreAttrib pixel_store;  // client state
    VertexArrayAttrib array;       // client state

    // ---- the matrix stacks (§2.11.2)
    MatrixStack modelview{{}, kModelviewStackDepth};
    MatrixStack projection{{}, kProjectionStackDepth};
    MatrixStack texture{{}, kTextureStackDepth};

    // ---- lighting (§2.14) beyond GL_LIGHTING_BIT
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
    // Whether Mesa's draw module offsets the triangles of its draw call now
    // (primitive.cpp draw_triangle): decided at the call's first triangle
    // when a face is unfilled, Undecided until then and for a filled draw,
    // which llvmpipe offsets itself (raster_triangle). A call is what Mesa
    // draws at once: every glBegin/glEnd since its last flush (end_draw_call).
    enum class DrawOffset { Undecided, On, Off } draw_offset = DrawOffset::Undecided;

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
    // The per-fragment groups as Mesa last handed them to llvmpipe (at each
    // glBitmap and each draw): the ones the cached bitmaps are drawn with.
    struct Validated {
        ColorBufferAttrib color_buffer;
        DepthBufferAttrib depth_buffer;
        StencilBufferAttrib stencil_buffer;
        ScissorAttrib scissor;
        FogAttrib fog;
    } validated;

    // ---- pixel transfer (§4.3.2) beyond GL_CLIENT_PIXEL_STORE_BIT
    GLenum read_buffer = GL_BACK;  // GL_READ_BUFFER (GL_PIXEL_MODE_BIT, which the reference does not save)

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

    Context(int w, int h, bool with_depth, bool with_stencil = false, Config config = {});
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
