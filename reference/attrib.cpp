// glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib (GL 2.1
// §6.1.14, Tables 6.2-6.45 say which state each group holds), for the state
// the reference has. A group whose state the reference does not have
// (accumulation, textures, evaluators, pixel modes) saves nothing:
// none of it can differ from GL's initial values, since the commands that
// would change it stop the program.
//
// As in Mesa, the buffered vertices are drawn first. A glPushAttrib applies
// the pending current values (the glMaterial Mesa's vbo keeps back), a
// glPopAttrib does not: a glMaterial made after the push can still be
// pending at the pop and take effect after it (see PopAttrib for when), and
// popping GL_LIGHTING_BIT or
// GL_ENABLE_BIT with GL_COLOR_MATERIAL on makes the material follow the
// current colour again, as glEnable(GL_COLOR_MATERIAL) does.
#include "commands.h"

#include "vertex.h"

#include <memory>

namespace ll::ref {

namespace {

constexpr size_t kAttribStackDepth = 16;  // GL_MAX_ATTRIB_STACK_DEPTH (Mesa)
constexpr size_t kClientAttribStackDepth = 16;  // GL_MAX_CLIENT_ATTRIB_STACK_DEPTH (Mesa)

// Everything a group can hold, copied whole at the push; the pop restores
// the groups its mask names.
}  // namespace

struct SavedAttribs {
    GLbitfield mask;
    bool material_in_vertex_format;  // at the push (see PopAttrib)
    // GL_CURRENT_BIT
    Vec4 current_color, current_texcoord;
    float current_normal[3];
    Vec4 raster_pos, raster_color;
    bool raster_valid;
    float raster_distance;
    // GL_POINT_BIT, GL_LINE_BIT
    float point_size, line_width;
    // GL_POLYGON_BIT
    bool cull_face, polygon_offset_fill, polygon_offset_line, polygon_offset_point;
    GLenum cull_face_mode, front_face, polygon_mode[2];
    float polygon_offset_factor, polygon_offset_units;
    // GL_LIGHTING_BIT
    bool lighting, color_material, light_model_local_viewer, light_model_two_side;
    Light lights[kMaxLights];
    Material material[2];
    Vec4 light_model_ambient;
    GLenum light_model_color_control, color_material_face, color_material_mode, shade_model;
    // GL_DEPTH_BUFFER_BIT
    bool depth_test, depth_writemask;
    GLenum depth_func;
    double clear_depth;
    // GL_VIEWPORT_BIT
    GLint viewport[4];
    double depth_range[2];
    // GL_TRANSFORM_BIT
    GLenum matrix_mode;
    bool normalize, rescale_normal;
    bool clip_plane_enabled[kMaxClipPlanes];
    Vec4 clip_plane[kMaxClipPlanes];
    // GL_COLOR_BUFFER_BIT
    bool alpha_test, blend, dither, color_writemask[4];
    GLenum alpha_func, blend_src, blend_dst;
    float alpha_ref;
    Vec4 clear_color;
    // GL_STENCIL_BUFFER_BIT
    bool stencil_test;
    GLenum stencil_func, stencil_fail, stencil_zfail, stencil_zpass;
    GLint stencil_ref, clear_stencil;
    GLuint stencil_value_mask, stencil_writemask;
    // GL_SCISSOR_BIT
    bool scissor_test;
    GLint scissor[4];
    // GL_FOG_BIT
    bool fog;
    GLenum fog_mode;
    float fog_density, fog_start, fog_end;
    Vec4 fog_color;
    // GL_HINT_BIT
    GLenum hints[5];
    // GL_LIST_BIT
    GLuint list_base;
};

struct SavedClientAttribs {
    GLbitfield mask;
    GLint pack_alignment, unpack_alignment;                             // GL_CLIENT_PIXEL_STORE_BIT
    bool unpack_lsb_first, unpack_swap_bytes;
    GLint unpack_row_length, unpack_skip_rows, unpack_skip_pixels;
    ClientArray vertex_array, normal_array, color_array, texcoord_array;  // GL_CLIENT_VERTEX_ARRAY_BIT
};

namespace {

template <class A, class B> void copy(A &to, const B &from) { to = from; }
template <class T, size_t N> void copy(T (&to)[N], const T (&from)[N]) {
    for (size_t i = 0; i < N; i++) to[i] = from[i];
}

// Moves the state of the groups in `mask` between the context and a record:
// from the context when `push`, back into it otherwise. One list of fields
// serves both, so push and pop cannot disagree on what a group holds.
template <class C, class S> void transfer(C &c, S &s, GLbitfield mask, bool push) {
    auto move = [push](auto &ctx_field, auto &saved_field) {
        if (push) copy(saved_field, ctx_field);
        else copy(ctx_field, saved_field);
    };
    if (mask & GL_CURRENT_BIT) {
        move(c.current_color, s.current_color);
        move(c.current_normal, s.current_normal);
        move(c.current_texcoord, s.current_texcoord);
        move(c.raster_pos, s.raster_pos);
        move(c.raster_color, s.raster_color);
        move(c.raster_valid, s.raster_valid);
        move(c.raster_distance, s.raster_distance);
    }
    if (mask & GL_POINT_BIT) move(c.point_size, s.point_size);
    if (mask & GL_LINE_BIT) move(c.line_width, s.line_width);
    if (mask & GL_POLYGON_BIT) {
        move(c.cull_face, s.cull_face);
        move(c.cull_face_mode, s.cull_face_mode);
        move(c.front_face, s.front_face);
        move(c.polygon_mode, s.polygon_mode);
        move(c.polygon_offset_fill, s.polygon_offset_fill);
        move(c.polygon_offset_line, s.polygon_offset_line);
        move(c.polygon_offset_point, s.polygon_offset_point);
        move(c.polygon_offset_factor, s.polygon_offset_factor);
        move(c.polygon_offset_units, s.polygon_offset_units);
    }
    if (mask & GL_LIGHTING_BIT) {
        move(c.lighting, s.lighting);
        move(c.lights, s.lights);  // every parameter and the enable
        move(c.material, s.material);
        move(c.light_model_ambient, s.light_model_ambient);
        move(c.light_model_local_viewer, s.light_model_local_viewer);
        move(c.light_model_two_side, s.light_model_two_side);
        move(c.light_model_color_control, s.light_model_color_control);
        move(c.color_material, s.color_material);
        move(c.color_material_face, s.color_material_face);
        move(c.color_material_mode, s.color_material_mode);
        move(c.shade_model, s.shade_model);
    }
    if (mask & GL_DEPTH_BUFFER_BIT) {
        move(c.depth_test, s.depth_test);
        move(c.depth_func, s.depth_func);
        move(c.depth_writemask, s.depth_writemask);
        move(c.clear_depth, s.clear_depth);
    }
    if (mask & GL_VIEWPORT_BIT) {
        move(c.viewport, s.viewport);
        move(c.depth_range, s.depth_range);
    }
    if (mask & GL_TRANSFORM_BIT) {
        move(c.matrix_mode, s.matrix_mode);
        move(c.normalize, s.normalize);
        move(c.rescale_normal, s.rescale_normal);
        move(c.clip_plane_enabled, s.clip_plane_enabled);
        move(c.clip_plane, s.clip_plane);
    }
    if (mask & GL_COLOR_BUFFER_BIT) {
        move(c.alpha_test, s.alpha_test);
        move(c.alpha_func, s.alpha_func);
        move(c.alpha_ref, s.alpha_ref);
        move(c.blend, s.blend);
        move(c.blend_src, s.blend_src);
        move(c.blend_dst, s.blend_dst);
        move(c.dither, s.dither);
        move(c.color_writemask, s.color_writemask);
        move(c.clear_color, s.clear_color);
    }
    if (mask & GL_STENCIL_BUFFER_BIT) {
        move(c.stencil_test, s.stencil_test);
        move(c.stencil_func, s.stencil_func);
        move(c.stencil_ref, s.stencil_ref);
        move(c.stencil_value_mask, s.stencil_value_mask);
        move(c.stencil_fail, s.stencil_fail);
        move(c.stencil_zfail, s.stencil_zfail);
        move(c.stencil_zpass, s.stencil_zpass);
        move(c.stencil_writemask, s.stencil_writemask);
        move(c.clear_stencil, s.clear_stencil);
    }
    if (mask & GL_SCISSOR_BIT) {
        move(c.scissor_test, s.scissor_test);
        move(c.scissor, s.scissor);
    }
    if (mask & GL_FOG_BIT) {
        move(c.fog, s.fog);
        move(c.fog_mode, s.fog_mode);
        move(c.fog_density, s.fog_density);
        move(c.fog_start, s.fog_start);
        move(c.fog_end, s.fog_end);
        move(c.fog_color, s.fog_color);
    }
    if (mask & GL_HINT_BIT) move(c.hints, s.hints);
    if (mask & GL_LIST_BIT) move(c.list_base, s.list_base);
    // GL_ENABLE_BIT: every enable, whichever group it also belongs to.
    if (mask & GL_ENABLE_BIT) {
        move(c.alpha_test, s.alpha_test);
        move(c.blend, s.blend);
        move(c.color_material, s.color_material);
        move(c.cull_face, s.cull_face);
        move(c.depth_test, s.depth_test);
        move(c.dither, s.dither);
        move(c.fog, s.fog);
        move(c.lighting, s.lighting);
        for (int i = 0; i < kMaxLights; i++) move(c.lights[i].enabled, s.lights[i].enabled);
        move(c.normalize, s.normalize);
        move(c.rescale_normal, s.rescale_normal);
        move(c.scissor_test, s.scissor_test);
        move(c.stencil_test, s.stencil_test);
        move(c.polygon_offset_fill, s.polygon_offset_fill);
        move(c.polygon_offset_line, s.polygon_offset_line);
        move(c.polygon_offset_point, s.polygon_offset_point);
        move(c.clip_plane_enabled, s.clip_plane_enabled);
    }
}

template <class C, class S> void transfer_client(C &c, S &s, GLbitfield mask, bool push) {
    auto move = [push](auto &ctx_field, auto &saved_field) {
        if (push) saved_field = ctx_field;
        else ctx_field = saved_field;
    };
    if (mask & GL_CLIENT_PIXEL_STORE_BIT) {
        move(c.pack_alignment, s.pack_alignment);
        move(c.unpack_alignment, s.unpack_alignment);
        move(c.unpack_lsb_first, s.unpack_lsb_first);
        move(c.unpack_swap_bytes, s.unpack_swap_bytes);
        move(c.unpack_row_length, s.unpack_row_length);
        move(c.unpack_skip_rows, s.unpack_skip_rows);
        move(c.unpack_skip_pixels, s.unpack_skip_pixels);
    }
    if (mask & GL_CLIENT_VERTEX_ARRAY_BIT) {
        move(c.vertex_array, s.vertex_array);
        move(c.normal_array, s.normal_array);
        move(c.color_array, s.color_array);
        move(c.texcoord_array, s.texcoord_array);
    }
}

}  // namespace

void APIENTRY PushAttrib(GLbitfield mask) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (c.attrib_stack.size() >= kAttribStackDepth) return set_error(c, GL_STACK_OVERFLOW);
    flush_current(c);
    auto s = std::make_shared<SavedAttribs>();
    s->mask = mask;
    s->material_in_vertex_format = c.material_in_vertex_format;
    transfer(c, *s, mask, true);
    c.attrib_stack.push_back(s);
}

void APIENTRY PopAttrib() {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (c.attrib_stack.empty()) return set_error(c, GL_STACK_UNDERFLOW);
    SavedAttribs s = *c.attrib_stack.back();
    c.attrib_stack.pop_back();
    transfer(c, s, s.mask, false);
    // A glMaterial pending at the pop (made after the push) survives it only
    // when no glMaterial had come before the push since the last such pop;
    // else the popped material wins (measured, Mesa 22.3: ten sequences of
    // glMaterial, draws, pushes and pops; lightlab-fuzz --errors seed 738).
    if (s.mask & GL_LIGHTING_BIT) {
        if (s.material_in_vertex_format) c.pending_material.clear();
        c.material_in_vertex_format = false;
    }
    if ((s.mask & (GL_LIGHTING_BIT | GL_ENABLE_BIT)) && c.color_material) track_color_material(c);
}

void APIENTRY PushClientAttrib(GLbitfield mask) {
    Context &c = current();
    if (c.client_attrib_stack.size() >= kClientAttribStackDepth) return set_error(c, GL_STACK_OVERFLOW);
    auto s = std::make_shared<SavedClientAttribs>();
    s->mask = mask;
    transfer_client(c, *s, mask, true);
    c.client_attrib_stack.push_back(s);
}

void APIENTRY PopClientAttrib() {
    Context &c = current();
    if (c.client_attrib_stack.empty()) return set_error(c, GL_STACK_UNDERFLOW);
    SavedClientAttribs s = *c.client_attrib_stack.back();
    c.client_attrib_stack.pop_back();
    transfer_client(c, s, s.mask, false);
}

}  // namespace ll::ref
