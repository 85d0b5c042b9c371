#pragma once

#include "context.h"

namespace ll::ref {

// glVertex: the vertex goes through the vertex stage into the batch.
void submit_vertex(Context &ctx, const Vec4 &position);
// §2.8 ArrayElement(i): the enabled arrays' element i.
void array_element(Context &ctx, GLint index);
// glDrawArrays / glDrawElements: these indices as one primitive batch.
void draw_indices(Context &ctx, GLenum mode, const std::vector<GLint> &indices);

}  // namespace ll::ref
