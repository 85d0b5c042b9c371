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
// glDrawArrays / glDrawElements: these indices as one primitive batch.
void draw_indices(Context &ctx, GLenum mode, const std::vector<GLint> &indices);

}  // namespace ll::ref
