// The reference's rasterization commands (GL 2.1 §3.3-§3.5): culling, the
// front face, the polygon mode, line width and point size.
// Each command has its entry's signature (commands.h); api.cpp puts them
// into the dispatch table.
#include "commands.h"

#include "display_list.h"
#include "matrix.h"
#include "pipeline.h"
#include "quirks.h"
#include "vertex.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <string>

namespace ll::ref {

// ---------------------------------------------------------------- polygons
void APIENTRY CullFace(GLenum mode) {
    Context &c = current();
    if (!outside_begin_end_unflushed(c)) return;
    if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK) return set_error(c, GL_INVALID_ENUM);
    set_flushing(c, c.cull_face_mode, mode);
}

void APIENTRY FrontFace(GLenum mode) {
    Context &c = current();
    if (!outside_begin_end_unflushed(c)) return;
    if (mode != GL_CW && mode != GL_CCW) return set_error(c, GL_INVALID_ENUM);
    set_flushing(c, c.front_face, mode);
}

void APIENTRY PolygonMode(GLenum face, GLenum mode) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if ((face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) ||
        (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL))
        return set_error(c, GL_INVALID_ENUM);
    if (face != GL_BACK) c.polygon_mode[0] = mode;
    if (face != GL_FRONT) c.polygon_mode[1] = mode;
}

void APIENTRY LineWidth(GLfloat w) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (w <= 0) return set_error(c, GL_INVALID_VALUE);
    if (w != 1.0f) unsupported("glLineWidth(" + std::to_string(w) + ")");
    c.line_width = w;
}

void APIENTRY PointSize(GLfloat s) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (s <= 0) return set_error(c, GL_INVALID_VALUE);
    if (s != 1.0f) unsupported("glPointSize(" + std::to_string(s) + ")");
    c.point_size = s;
}

}  // namespace ll::ref
