/*
 * The one list of GL entry points lightlab programs may call.
 *
 * This file is the truth of "which GL calls exist" (DESIGN.md, rule 2):
 *   - dispatch.cpp expands it into the dispatch table (struct GlTable) and
 *     into the exported gl* functions a demo links against;
 *   - every backend fills the table from its own loader
 *     (OSMesaGetProcAddress, eglGetProcAddress, glfwGetProcAddress);
 *   - the reference backend implements each entry.
 *
 * A program that calls a GL function missing from this list fails to link
 * ("undefined reference to `glTexImage2D'"): lightlab programs never link
 * libGL, so nothing can silently resolve elsewhere.
 *
 * LL_GL(return type, name without the gl prefix, (parameters), (arguments))
 * No include guard: it is meant to be included several times.
 */

/* Framebuffer clears (GL 2.1 §4.2.3) */
LL_GL(void, ClearColor, (GLclampf r, GLclampf g, GLclampf b, GLclampf a), (r, g, b, a))
LL_GL(void, Clear, (GLbitfield mask), (mask))
LL_GL(void, ClearDepth, (GLclampd depth), (depth))

/* Capabilities (§2.14.1, §4.1) */
LL_GL(void, Enable, (GLenum cap), (cap))
LL_GL(void, Disable, (GLenum cap), (cap))
LL_GL(GLboolean, IsEnabled, (GLenum cap), (cap))

/* Matrices (§2.11.2) */
LL_GL(void, MatrixMode, (GLenum mode), (mode))
LL_GL(void, LoadIdentity, (void), ())
LL_GL(void, LoadMatrixf, (const GLfloat *m), (m))
LL_GL(void, LoadMatrixd, (const GLdouble *m), (m))
LL_GL(void, MultMatrixf, (const GLfloat *m), (m))
LL_GL(void, MultMatrixd, (const GLdouble *m), (m))
LL_GL(void, PushMatrix, (void), ())
LL_GL(void, PopMatrix, (void), ())
LL_GL(void, Translatef, (GLfloat x, GLfloat y, GLfloat z), (x, y, z))
LL_GL(void, Translated, (GLdouble x, GLdouble y, GLdouble z), (x, y, z))
LL_GL(void, Rotatef, (GLfloat angle, GLfloat x, GLfloat y, GLfloat z), (angle, x, y, z))
LL_GL(void, Rotated, (GLdouble angle, GLdouble x, GLdouble y, GLdouble z), (angle, x, y, z))
LL_GL(void, Scalef, (GLfloat x, GLfloat y, GLfloat z), (x, y, z))
LL_GL(void, Scaled, (GLdouble x, GLdouble y, GLdouble z), (x, y, z))
LL_GL(void, Ortho, (GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f), (l, r, b, t, n, f))
LL_GL(void, Frustum, (GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f), (l, r, b, t, n, f))

/* Viewport and depth range (§2.11.1) */
LL_GL(void, Viewport, (GLint x, GLint y, GLsizei w, GLsizei h), (x, y, w, h))
LL_GL(void, DepthRange, (GLclampd n, GLclampd f), (n, f))

/* Lighting (§2.14) */
LL_GL(void, Lightf, (GLenum light, GLenum pname, GLfloat param), (light, pname, param))
LL_GL(void, Lightfv, (GLenum light, GLenum pname, const GLfloat *params), (light, pname, params))
LL_GL(void, Lighti, (GLenum light, GLenum pname, GLint param), (light, pname, param))
LL_GL(void, Lightiv, (GLenum light, GLenum pname, const GLint *params), (light, pname, params))
LL_GL(void, LightModelf, (GLenum pname, GLfloat param), (pname, param))
LL_GL(void, LightModelfv, (GLenum pname, const GLfloat *params), (pname, params))
LL_GL(void, LightModeli, (GLenum pname, GLint param), (pname, param))
LL_GL(void, LightModeliv, (GLenum pname, const GLint *params), (pname, params))
LL_GL(void, Materialf, (GLenum face, GLenum pname, GLfloat param), (face, pname, param))
LL_GL(void, Materialfv, (GLenum face, GLenum pname, const GLfloat *params), (face, pname, params))
LL_GL(void, Materiali, (GLenum face, GLenum pname, GLint param), (face, pname, param))
LL_GL(void, Materialiv, (GLenum face, GLenum pname, const GLint *params), (face, pname, params))
LL_GL(void, ColorMaterial, (GLenum face, GLenum mode), (face, mode))
LL_GL(void, ShadeModel, (GLenum mode), (mode))

/* Current vertex attributes and immediate mode (§2.6, §2.7) */
LL_GL(void, Normal3f, (GLfloat x, GLfloat y, GLfloat z), (x, y, z))
LL_GL(void, Normal3fv, (const GLfloat *v), (v))
LL_GL(void, Normal3d, (GLdouble x, GLdouble y, GLdouble z), (x, y, z))
LL_GL(void, Color3f, (GLfloat r, GLfloat g, GLfloat b), (r, g, b))
LL_GL(void, Color3fv, (const GLfloat *v), (v))
LL_GL(void, Color3ub, (GLubyte r, GLubyte g, GLubyte b), (r, g, b))
LL_GL(void, Color4f, (GLfloat r, GLfloat g, GLfloat b, GLfloat a), (r, g, b, a))
LL_GL(void, Color4fv, (const GLfloat *v), (v))
LL_GL(void, Vertex2f, (GLfloat x, GLfloat y), (x, y))
LL_GL(void, Vertex3f, (GLfloat x, GLfloat y, GLfloat z), (x, y, z))
LL_GL(void, Vertex3fv, (const GLfloat *v), (v))
LL_GL(void, Vertex3d, (GLdouble x, GLdouble y, GLdouble z), (x, y, z))
LL_GL(void, Begin, (GLenum mode), (mode))
LL_GL(void, End, (void), ())

/* Vertex arrays (§2.8) */
LL_GL(void, VertexPointer, (GLint size, GLenum type, GLsizei stride, const GLvoid *ptr), (size, type, stride, ptr))
LL_GL(void, NormalPointer, (GLenum type, GLsizei stride, const GLvoid *ptr), (type, stride, ptr))
LL_GL(void, ColorPointer, (GLint size, GLenum type, GLsizei stride, const GLvoid *ptr), (size, type, stride, ptr))
LL_GL(void, EnableClientState, (GLenum array), (array))
LL_GL(void, DisableClientState, (GLenum array), (array))
LL_GL(void, DrawArrays, (GLenum mode, GLint first, GLsizei count), (mode, first, count))
LL_GL(void, DrawElements, (GLenum mode, GLsizei count, GLenum type, const GLvoid *indices), (mode, count, type, indices))

/* Per-fragment operations (§4.1) and framebuffer masks (§4.2.2) */
LL_GL(void, BlendFunc, (GLenum sfactor, GLenum dfactor), (sfactor, dfactor))
LL_GL(void, DepthFunc, (GLenum func), (func))
LL_GL(void, DepthMask, (GLboolean flag), (flag))
LL_GL(void, ColorMask, (GLboolean r, GLboolean g, GLboolean b, GLboolean a), (r, g, b, a))

/* Polygons, lines, points (§3.4-§3.5) */
LL_GL(void, CullFace, (GLenum mode), (mode))
LL_GL(void, FrontFace, (GLenum mode), (mode))
LL_GL(void, PolygonMode, (GLenum face, GLenum mode), (face, mode))
LL_GL(void, LineWidth, (GLfloat width), (width))
LL_GL(void, PointSize, (GLfloat size), (size))

/* Flush, read back, queries (§5.5, §4.3, §6) */
LL_GL(void, Flush, (void), ())
LL_GL(void, Finish, (void), ())
LL_GL(void, ReadBuffer, (GLenum mode), (mode))
LL_GL(void, ReadPixels, (GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, GLvoid *pixels), (x, y, w, h, format, type, pixels))
LL_GL(void, PixelStorei, (GLenum pname, GLint param), (pname, param))
LL_GL(GLenum, GetError, (void), ())
LL_GL(void, GetFloatv, (GLenum pname, GLfloat *params), (pname, params))
LL_GL(void, GetIntegerv, (GLenum pname, GLint *params), (pname, params))
LL_GL(void, GetDoublev, (GLenum pname, GLdouble *params), (pname, params))
LL_GL(void, GetBooleanv, (GLenum pname, GLboolean *params), (pname, params))
LL_GL(const GLubyte *, GetString, (GLenum name), (name))
LL_GL(void, GetLightfv, (GLenum light, GLenum pname, GLfloat *params), (light, pname, params))
LL_GL(void, GetMaterialfv, (GLenum face, GLenum pname, GLfloat *params), (face, pname, params))
LL_GL(void, Hint, (GLenum target, GLenum mode), (target, mode))
