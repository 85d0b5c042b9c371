// §5.4 Display lists (display_list.h says what is compiled and how).
#include "display_list.h"

#include "vertex.h"


#include <algorithm>
#include <cctype>
#include <memory>

namespace ll::ref {

namespace {

// GL_MAX_LIST_NESTING: Mesa's (and GL 2.1's minimum) 64. A glCallList
// deeper than that is ignored (§5.4).
constexpr int kMaxListNesting = 64;

bool starts(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }
bool ends(std::string_view s, std::string_view p) {
    return s.size() >= p.size() && s.substr(s.size() - p.size()) == p;
}

void execute(Context &c, GLuint list) {
    const auto it = c.lists.find(list);
    if (it == c.lists.end() || c.list_nesting >= kMaxListNesting) return;  // §5.4: no error
    // Mesa draws what immediate mode left waiting first, and each run of
    // vertex data in a list (its "vertex list": glBegin/glEnd blocks, glRect,
    // glDrawArrays...) as one indexed draw of its own, which llvmpipe splits
    // as quads as its clipping path does, (a,b,d), (b,c,d), clipped or not
    // (primitive.cpp reads list_nesting); any other command ends the run.
    flush_vertices(c);
    c.list_nesting++;
    // The commands run in order as if issued now. The list cannot change
    // while it runs (glNewList and glDeleteLists are never in a list), but
    // the map may grow: hold the commands, not the iterator.
    const std::shared_ptr<const Context::ListCommands> commands = it->second;
    for (const auto &command : *commands) {
        if (!command.vertex_data && !c.quad_batch.empty()) draw_quad_batch(c);
        command.run();
    }
    if (!c.quad_batch.empty()) draw_quad_batch(c);
    c.list_nesting--;
}

bool in_begin_end(Context &c) {
    if (!c.in_begin_end) return false;
    set_error(c, GL_INVALID_OPERATION);
    return true;
}

// glCallLists' name types (Table 5.7).
bool valid_list_type(GLenum type) {
    switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_INT:
    case GL_UNSIGNED_INT: case GL_FLOAT: case GL_2_BYTES: case GL_3_BYTES: case GL_4_BYTES: return true;
    default: return false;
    }
}


}  // namespace

bool compiled_into_lists(std::string_view n) {
    // GL 2.1 §5.4, "Commands not usable in display lists": executed at once.
    if (starts(n, "Get") || starts(n, "Is") || starts(n, "Gen") || starts(n, "Delete")) return false;
    if (ends(n, "Pointer") || ends(n, "ClientState") || starts(n, "PixelStore")) return false;
    for (std::string_view m : {"Flush", "Finish", "ReadPixels", "RenderMode", "FeedbackBuffer", "SelectBuffer",
                               "PushClientAttrib", "PopClientAttrib", "InterleavedArrays", "ClientActiveTexture",
                               "AreTexturesResident", "NewList", "EndList"})
        if (n == m) return false;
    return true;
}

size_t pointer_elements(std::string_view n, GLenum pname) {
    if (starts(n, "Rect")) return 2;
    if (starts(n, "LoadMatrix") || starts(n, "MultMatrix")) return 16;
    if (starts(n, "ClipPlane")) return 4;
    if (starts(n, "Light") || starts(n, "Material") || starts(n, "Fog") || starts(n, "TexEnv")) {
        switch (pname) {
        case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: case GL_EMISSION:
        case GL_AMBIENT_AND_DIFFUSE: case GL_LIGHT_MODEL_AMBIENT: case GL_FOG_COLOR: case GL_TEXTURE_ENV_COLOR:
            return 4;
        case GL_SPOT_DIRECTION: case GL_COLOR_INDEXES: return 3;
        default: return 1;
        }
    }
    // glVertex3fv, glColor4ubv, glTexCoord2dv, glNormal3bv, glWindowPos2iv...:
    // the digit before the type letters.
    if (ends(n, "v"))
        for (size_t i = n.size(); i-- > 0;)
            if (std::isdigit(static_cast<unsigned char>(n[i]))) return static_cast<size_t>(n[i] - '0');
    return 0;
}

// glCallLists' names (pipeline.h).
std::vector<GLuint> call_lists_names(GLsizei n, GLenum type, const GLvoid *lists) {
    std::vector<GLuint> out;
    if (n <= 0 || !lists) return out;
    const auto *b = static_cast<const GLubyte *>(lists);
    for (GLsizei i = 0; i < n; i++) {
        GLuint v;
        switch (type) {
        case GL_BYTE: v = static_cast<GLuint>(static_cast<const GLbyte *>(lists)[i]); break;
        case GL_UNSIGNED_BYTE: v = b[i]; break;
        case GL_SHORT: v = static_cast<GLuint>(static_cast<const GLshort *>(lists)[i]); break;
        case GL_UNSIGNED_SHORT: v = static_cast<const GLushort *>(lists)[i]; break;
        case GL_INT: v = static_cast<GLuint>(static_cast<const GLint *>(lists)[i]); break;
        case GL_UNSIGNED_INT: v = static_cast<const GLuint *>(lists)[i]; break;
        case GL_FLOAT: v = static_cast<GLuint>(static_cast<const GLfloat *>(lists)[i]); break;
        case GL_2_BYTES: v = b[2 * i] * 256u + b[2 * i + 1]; break;
        case GL_3_BYTES: v = (b[3 * i] * 256u + b[3 * i + 1]) * 256u + b[3 * i + 2]; break;
        case GL_4_BYTES: v = ((b[4 * i] * 256u + b[4 * i + 1]) * 256u + b[4 * i + 2]) * 256u + b[4 * i + 3]; break;
        default: return {};  // GL_INVALID_ENUM: GL calls nothing
        }
        out.push_back(v);
    }
    return out;
}

namespace detail {
void unknown_length(const char *name) {
    fail(std::string("gl") + name +
         " in a display list: not implemented by the reference backend (use --backend osmesa or egl)");
}
}  // namespace detail

bool vertex_data_in_lists(std::string_view n) {
    if (n == "EndList" || n == "ColorMaterial" || n == "ColorMask") return false;
    for (std::string_view prefix : {"Begin", "End", "Vertex", "Color", "Normal", "TexCoord", "EdgeFlag", "Rect",
                                    "DrawArrays", "DrawElements", "ArrayElement"})
        if (starts(n, prefix)) return true;
    return false;
}

void compile(Context &c, std::function<void()> command, bool vertex_data) {
    c.list_commands.push_back({std::move(command), vertex_data});
}

GLuint APIENTRY GenLists(GLsizei range) {
    Context &c = current();
    if (in_begin_end(c)) return 0;
    if (range < 0) {
        set_error(c, GL_INVALID_VALUE);
        return 0;
    }
    if (range == 0) return 0;
    // The first run of `range` unused names; each becomes an empty list
    // (as in Mesa: glIsList is then true).
    GLuint first = 1;
    for (auto it = c.lists.lower_bound(first); it != c.lists.end(); ++it) {
        if (it->first - first >= static_cast<GLuint>(range)) break;
        first = it->first + 1;
    }
    for (GLsizei i = 0; i < range; i++)
        c.lists[first + i] = std::make_shared<const Context::ListCommands>();
    return first;
}

void APIENTRY NewList(GLuint list, GLenum mode) {
    Context &c = current();
    if (in_begin_end(c)) return;
    if (list == 0) return set_error(c, GL_INVALID_VALUE);
    if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return set_error(c, GL_INVALID_ENUM);
    if (c.list_index != 0) return set_error(c, GL_INVALID_OPERATION);  // no list inside a list
    flush_vertices(c);
    c.list_index = list;
    c.list_mode = mode;
    c.list_commands.clear();
}

void APIENTRY EndList() {
    Context &c = current();
    if (in_begin_end(c)) return;
    if (c.list_index == 0) return set_error(c, GL_INVALID_OPERATION);
    // The list replaces any old one of its name only now: a glCallList of
    // its own name while it was compiled ran the old one.
    c.lists[c.list_index] = std::make_shared<const Context::ListCommands>(std::move(c.list_commands));
    c.list_commands.clear();
    c.list_index = 0;
    c.list_mode = 0;
}

void APIENTRY CallList(GLuint list) { execute(current(), list); }

void APIENTRY CallLists(GLsizei n, GLenum type, const GLvoid *lists) {
    Context &c = current();
    if (n < 0) return set_error(c, GL_INVALID_VALUE);
    if (!valid_list_type(type)) return set_error(c, GL_INVALID_ENUM);
    if (!lists) return;
    for (GLuint name : call_lists_names(n, type, lists)) execute(c, c.list.base + name);  // the base at each call
}

void APIENTRY ListBase(GLuint base) {
    Context &c = current();
    if (!in_begin_end(c)) c.list.base = base;
}

void APIENTRY DeleteLists(GLuint list, GLsizei range) {
    Context &c = current();
    if (in_begin_end(c)) return;
    if (range < 0) return set_error(c, GL_INVALID_VALUE);
    for (GLsizei i = 0; i < range; i++) c.lists.erase(list + static_cast<GLuint>(i));
}

GLboolean APIENTRY IsList(GLuint list) {
    Context &c = current();
    if (in_begin_end(c)) return GL_FALSE;
    return c.lists.count(list) ? GL_TRUE : GL_FALSE;
}

// glCallLists in a list: its names are copied (with n of `type`), and the
// list base is the one in effect when the list runs.
void APIENTRY Compiled<&CallLists>::call(GLsizei n, GLenum type, const GLvoid *lists) {
    const bool only = compiled_only(current(), vertex_data, [&]() -> std::function<void()> {
        if (n < 0 || !lists || !valid_list_type(type))
            return [n, type] { CallLists(n, type, nullptr); };  // the same error (or nothing), at execution
        return [names = call_lists_names(n, type, lists)] { CallLists(static_cast<GLsizei>(names.size()), GL_UNSIGNED_INT, names.data()); };
    });
    if (!only) CallLists(n, type, lists);
}

// The arrays a compiled draw reads, copied: each enabled array's elements
// 0..last (tightly packed, its own type and size), and at execution the
// client arrays point at the copies for the draw and are restored after it.
namespace {
struct ArrayCopy {
    ClientArray array;
    std::shared_ptr<std::vector<unsigned char>> bytes;
};
ArrayCopy copy_array(const ClientArray &a, size_t first, size_t count) {
    ArrayCopy copy{a, std::make_shared<std::vector<unsigned char>>()};
    if (!a.enabled || !a.pointer) return copy;
    const size_t element = static_cast<size_t>(a.size) * static_cast<size_t>(array_type_size(a.type));
    const size_t stride = a.stride ? static_cast<size_t>(a.stride) : element;
    copy.bytes->resize(count * element);
    for (size_t i = 0; i < count; i++)
        std::memcpy(copy.bytes->data() + i * element, static_cast<const unsigned char *>(a.pointer) + (first + i) * stride,
                    element);
    copy.array.stride = 0;
    copy.array.pointer = copy.bytes->data();
    return copy;
}
struct ArraysCopy {
    ArrayCopy vertex, normal, color;
};
ArraysCopy copy_arrays(const Context &c, size_t first, size_t count) {
    return {copy_array(c.array.vertex, first, count), copy_array(c.array.normal, first, count),
            copy_array(c.array.color, first, count)};
}
// Runs `draw` with the client arrays set to the copies.
template <class Draw> void with_arrays(const ArraysCopy &copy, Draw draw) {
    Context &c = current();
    const ClientArray vertex = c.array.vertex, normal = c.array.normal, color = c.array.color;
    c.array.vertex = copy.vertex.array;
    c.array.normal = copy.normal.array;
    c.array.color = copy.color.array;
    draw();
    c.array.vertex = vertex;
    c.array.normal = normal;
    c.array.color = color;
}
}  // namespace

std::function<void()> compile_draw_arrays(Context &c, void (*draw)(GLenum, GLint, GLsizei), GLenum mode, GLint first,
                                          GLsizei count) {
    if (count < 0 || first < 0 || !c.array.vertex.enabled)  // the draw's own error, or nothing, at execution
        return [draw, mode, first, count] { draw(mode, first, count); };
    const ArraysCopy copy = copy_arrays(c, static_cast<size_t>(first), static_cast<size_t>(count));
    return [draw, mode, count, copy] { with_arrays(copy, [&] { draw(mode, 0, count); }); };
}

std::function<void()> compile_draw_elements(Context &c, void (*draw)(GLenum, GLsizei, GLenum, const GLvoid *),
                                            GLenum mode, GLsizei count, GLenum type, const GLvoid *indices) {
    const bool valid_type = type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_UNSIGNED_INT;
    if (count < 0 || !valid_type || !indices || !c.array.vertex.enabled)
        return [draw, mode, count, type] { draw(mode, count, type, nullptr); };
    // Kept as GLint with an unsigned index's bits, replayed as GL_UNSIGNED_INT.
    const std::vector<GLint> idx = element_indices(count, type, indices);
    GLuint last = 0;
    for (GLint i : idx) last = std::max(last, static_cast<GLuint>(i));
    const ArraysCopy copy = copy_arrays(c, 0, idx.empty() ? 0 : size_t(last) + 1);
    return [draw, mode, idx, copy] {
        with_arrays(copy, [&] { draw(mode, static_cast<GLsizei>(idx.size()), GL_UNSIGNED_INT, idx.data()); });
    };
}

}  // namespace ll::ref
