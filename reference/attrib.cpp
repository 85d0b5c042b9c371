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

}  // namespace

// GL_ENABLE_BIT: every enable, whichever group it also belongs to (§6.2, the
// variables whose Attribute column says "enable"; Mesa's gl_enable_attrib).
struct EnableAttrib {
    bool alpha_test, blend, color_material, cull_face, depth_test, dither, fog, lighting;
    bool light[kMaxLights];
    bool normalize, rescale_normal, scissor_test, stencil_test;
    bool polygon_offset_fill, polygon_offset_line, polygon_offset_point;
    bool clip_plane[kMaxClipPlanes];
};

// Every group, copied whole at the push; the pop restores the groups its
// mask names.
struct SavedAttribs {
    GLbitfield mask;
    bool material_in_vertex_format;  // at the push (see PopAttrib)
    CurrentAttrib current;
    PointAttrib point;
    LineAttrib line;
    PolygonAttrib polygon;
    LightingAttrib lighting;
    DepthBufferAttrib depth_buffer;
    ViewportAttrib viewport;
    TransformAttrib transform;
    ColorBufferAttrib color_buffer;
    StencilBufferAttrib stencil_buffer;
    ScissorAttrib scissor;
    FogAttrib fog;
    HintAttrib hint;
    ListAttrib list;
    EnableAttrib enable;
};

struct SavedClientAttribs {
    GLbitfield mask;
    PixelStoreAttrib pixel_store;  // GL_CLIENT_PIXEL_STORE_BIT
    VertexArrayAttrib array;       // GL_CLIENT_VERTEX_ARRAY_BIT
};

namespace {

// One piece of state between the context and a record: into the record
// when `push`, back into the context otherwise.
template <class T> void move_state(bool push, T &ctx, T &saved) {
    if (push) saved = ctx;
    else ctx = saved;
}

// Moves the enables between the context and GL_ENABLE_BIT's record: from the
// context when `push`, back into it otherwise. One list serves both, so push
// and pop cannot disagree on what the group holds.
template <class C, class E> void transfer_enables(C &c, E &e, bool push) {
    auto move = [push](auto &ctx_field, auto &saved_field) { move_state(push, ctx_field, saved_field); };
    move(c.color_buffer.alpha_test, e.alpha_test);
    move(c.color_buffer.blend, e.blend);
    move(c.lighting.color_material, e.color_material);
    move(c.polygon.cull_face, e.cull_face);
    move(c.depth_buffer.test, e.depth_test);
    move(c.color_buffer.dither, e.dither);
    move(c.fog.enabled, e.fog);
    move(c.lighting.enabled, e.lighting);
    for (int i = 0; i < kMaxLights; i++) move(c.lighting.lights[i].enabled, e.light[i]);
    move(c.transform.normalize, e.normalize);
    move(c.transform.rescale_normal, e.rescale_normal);
    move(c.scissor.test, e.scissor_test);
    move(c.stencil_buffer.test, e.stencil_test);
    move(c.polygon.offset_fill, e.polygon_offset_fill);
    move(c.polygon.offset_line, e.polygon_offset_line);
    move(c.polygon.offset_point, e.polygon_offset_point);
    for (int i = 0; i < kMaxClipPlanes; i++) move(c.transform.clip_plane_enabled[i], e.clip_plane[i]);
}

// Moves the groups in `mask` between the context and a record, whole: from
// the context when `push`, back into it otherwise. GL_ENABLE_BIT comes last,
// so that its enables win over those of the other groups popped with it.
template <class C, class S> void transfer(C &c, S &s, GLbitfield mask, bool push) {
    auto move = [push, mask](GLbitfield bit, auto &ctx_group, auto &saved_group) {
        if (mask & bit) move_state(push, ctx_group, saved_group);
    };
    move(GL_CURRENT_BIT, c.current, s.current);
    move(GL_POINT_BIT, c.point, s.point);
    move(GL_LINE_BIT, c.line, s.line);
    move(GL_POLYGON_BIT, c.polygon, s.polygon);
    move(GL_LIGHTING_BIT, c.lighting, s.lighting);
    move(GL_DEPTH_BUFFER_BIT, c.depth_buffer, s.depth_buffer);
    move(GL_VIEWPORT_BIT, c.viewport, s.viewport);
    move(GL_TRANSFORM_BIT, c.transform, s.transform);
    move(GL_COLOR_BUFFER_BIT, c.color_buffer, s.color_buffer);
    move(GL_STENCIL_BUFFER_BIT, c.stencil_buffer, s.stencil_buffer);
    move(GL_SCISSOR_BIT, c.scissor, s.scissor);
    move(GL_FOG_BIT, c.fog, s.fog);
    move(GL_HINT_BIT, c.hint, s.hint);
    move(GL_LIST_BIT, c.list, s.list);
    if (mask & GL_ENABLE_BIT) transfer_enables(c, s.enable, push);
}

template <class C, class S> void transfer_client(C &c, S &s, GLbitfield mask, bool push) {
    auto move = [push, mask](GLbitfield bit, auto &ctx_group, auto &saved_group) {
        if (mask & bit) move_state(push, ctx_group, saved_group);
    };
    move(GL_CLIENT_PIXEL_STORE_BIT, c.pixel_store, s.pixel_store);
    move(GL_CLIENT_VERTEX_ARRAY_BIT, c.array, s.array);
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
    if ((s.mask & (GL_LIGHTING_BIT | GL_ENABLE_BIT)) && c.lighting.color_material) track_color_material(c);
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
