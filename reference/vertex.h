#pragma once

#include "context.h"

namespace ll::ref {

// glColor: the current colour; with GL_COLOR_MATERIAL the material
// properties glColorMaterial names become it too (§2.14.3).
void set_current_color(Context &ctx, const Vec4 &color);
// §2.14.3: glEnable(GL_COLOR_MATERIAL) and glColorMaterial apply the
// current colour at once.
void track_color_material(Context &ctx);

// glVertex: the vertex goes through the vertex stage into the batch.
void submit_vertex(Context &ctx, const Vec4 &position);
// §2.8 ArrayElement(i): the enabled arrays' element i.
void array_element(Context &ctx, GLint index);
// The bytes of one component of an array of `type` (§2.8, Table 2.4).
int array_type_size(GLenum type);
// glDrawElements' indices (GL_UNSIGNED_BYTE, _SHORT or _INT), as GLint;
// an index past INT_MAX keeps its bits (vertex fetch wraps it as Mesa does).
std::vector<GLint> element_indices(GLsizei count, GLenum type, const GLvoid *indices);
// glDrawArrays / glDrawElements: these indices as one primitive batch.
void draw_indices(Context &ctx, GLenum mode, const std::vector<GLint> &indices);
// Whether a draw's fragments take the current colour as it is, not
// interpolated: lighting off and no colour given per vertex.
bool unlit_constant_color(const Context &ctx, bool color_per_vertex);
// Mesa's FLUSH_VERTICES: draws what glBegin/glEnd left waiting (a GL_QUADS
// batch) and starts a new vertex format (no colour in it).
void flush_vertices(Context &ctx);
// The end of one of Mesa's draw calls (a flush of its vertex buffer, an
// array draw, a vertex format change inside glBegin/glEnd): what the draw
// module keeps for one call (Context::draw_offset) starts again.
void end_draw_call(Context &ctx);
// A glColor (kFormatColor) or glNormal (kFormatNormal) between glBegin and
// glEnd: the attribute joins Mesa's vertex format, which splits the draw.
constexpr unsigned kFormatColor = 1, kFormatNormal = 2, kFormatTexCoord = 4;
void attribute_in_begin_end(Context &ctx, unsigned attribute);
// Draws the waiting GL_QUADS batch, keeping the vertex format.
void draw_quad_batch(Context &ctx);

}  // namespace ll::ref
