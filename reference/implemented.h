/*
 * The GL entry points the reference backend implements, by name.
 *
 * Every entry of the dispatch table comes from one generated list
 * (gl_entry_points.h, made at build time from the Khronos registry: GL 1.0
 * to 1.3, gl/gen_gl_entry_points.cpp). The reference implements the
 * entries below, each in api.cpp with its entry's signature; fill_table()
 * puts them into the table, and every other entry refuses by name: the
 * program stops with "glFoo: not implemented by the reference backend (use
 * --backend osmesa or egl)", never a silent no-op. The groups follow the
 * sections of GL 2.1 the functions belong to.
 *
 * LL_REF(name without the gl prefix). No include guard: it is meant to be
 * included where LL_REF is defined.
 */

/* Framebuffer clears (GL 2.1 §4.2.3) */
LL_REF(ClearColor)
LL_REF(Clear)
LL_REF(ClearDepth)

/* Capabilities (§2.14.1, §4.1) */
LL_REF(Enable)
LL_REF(Disable)
LL_REF(IsEnabled)

/* Matrices (§2.11.2) */
LL_REF(MatrixMode)
LL_REF(LoadIdentity)
LL_REF(LoadMatrixf)
LL_REF(LoadMatrixd)
LL_REF(MultMatrixf)
LL_REF(MultMatrixd)
LL_REF(PushMatrix)
LL_REF(PopMatrix)
LL_REF(Translatef)
LL_REF(Translated)
LL_REF(Rotatef)
LL_REF(Rotated)
LL_REF(Scalef)
LL_REF(Scaled)
LL_REF(Ortho)
LL_REF(Frustum)

/* User clip planes (§2.12) */
LL_REF(ClipPlane)
LL_REF(GetClipPlane)

/* Viewport and depth range (§2.11.1) */
LL_REF(Viewport)
LL_REF(DepthRange)

/* Lighting (§2.14) */
LL_REF(Lightf)
LL_REF(Lightfv)
LL_REF(Lighti)
LL_REF(Lightiv)
LL_REF(LightModelf)
LL_REF(LightModelfv)
LL_REF(LightModeli)
LL_REF(LightModeliv)
LL_REF(Materialf)
LL_REF(Materialfv)
LL_REF(Materiali)
LL_REF(Materialiv)
LL_REF(ColorMaterial)
LL_REF(ShadeModel)

/* Current vertex attributes and immediate mode (§2.6, §2.7) */
LL_REF(Normal3f)

/* The other forms of glVertex, glNormal, glColor (§2.7) and glRect (§2.10) */
LL_REF(Vertex2s) LL_REF(Vertex2sv) LL_REF(Vertex2i) LL_REF(Vertex2iv) LL_REF(Vertex2f) LL_REF(Vertex2fv)
LL_REF(Vertex2d) LL_REF(Vertex2dv) LL_REF(Vertex3s) LL_REF(Vertex3sv) LL_REF(Vertex3i) LL_REF(Vertex3iv)
LL_REF(Vertex3f) LL_REF(Vertex3fv) LL_REF(Vertex3d) LL_REF(Vertex3dv) LL_REF(Vertex4s) LL_REF(Vertex4sv)
LL_REF(Vertex4i) LL_REF(Vertex4iv) LL_REF(Vertex4f) LL_REF(Vertex4fv) LL_REF(Vertex4d) LL_REF(Vertex4dv)
LL_REF(Normal3b) LL_REF(Normal3bv) LL_REF(Normal3s) LL_REF(Normal3sv) LL_REF(Normal3i) LL_REF(Normal3iv)
LL_REF(Normal3fv) LL_REF(Normal3d) LL_REF(Normal3dv) LL_REF(Color3b) LL_REF(Color3bv)
LL_REF(Color3ub) LL_REF(Color3ubv) LL_REF(Color3s) LL_REF(Color3sv) LL_REF(Color3us) LL_REF(Color3usv)
LL_REF(Color3i) LL_REF(Color3iv) LL_REF(Color3ui) LL_REF(Color3uiv) LL_REF(Color3f) LL_REF(Color3fv)
LL_REF(Color3d) LL_REF(Color3dv) LL_REF(Color4b) LL_REF(Color4bv) LL_REF(Color4ub) LL_REF(Color4ubv)
LL_REF(Color4s) LL_REF(Color4sv) LL_REF(Color4us) LL_REF(Color4usv) LL_REF(Color4i) LL_REF(Color4iv)
LL_REF(Color4ui) LL_REF(Color4uiv) LL_REF(Color4f) LL_REF(Color4fv) LL_REF(Color4d) LL_REF(Color4dv)
LL_REF(Rects) LL_REF(Rectsv) LL_REF(Recti) LL_REF(Rectiv) LL_REF(Rectf) LL_REF(Rectfv)
LL_REF(Rectd) LL_REF(Rectdv)

/* Texture coordinates (§2.7): kept, read back; no texturing */
LL_REF(TexCoord1s) LL_REF(TexCoord1sv) LL_REF(TexCoord1i) LL_REF(TexCoord1iv) LL_REF(TexCoord1f) LL_REF(TexCoord1fv) LL_REF(TexCoord1d) LL_REF(TexCoord1dv)
LL_REF(TexCoord2s) LL_REF(TexCoord2sv) LL_REF(TexCoord2i) LL_REF(TexCoord2iv) LL_REF(TexCoord2f) LL_REF(TexCoord2fv) LL_REF(TexCoord2d) LL_REF(TexCoord2dv)
LL_REF(TexCoord3s) LL_REF(TexCoord3sv) LL_REF(TexCoord3i) LL_REF(TexCoord3iv) LL_REF(TexCoord3f) LL_REF(TexCoord3fv) LL_REF(TexCoord3d) LL_REF(TexCoord3dv)
LL_REF(TexCoord4s) LL_REF(TexCoord4sv) LL_REF(TexCoord4i) LL_REF(TexCoord4iv) LL_REF(TexCoord4f) LL_REF(TexCoord4fv) LL_REF(TexCoord4d) LL_REF(TexCoord4dv)
LL_REF(Begin)
LL_REF(End)

/* Vertex arrays (§2.8) */
LL_REF(VertexPointer)
LL_REF(NormalPointer)
LL_REF(ColorPointer)
LL_REF(TexCoordPointer)
LL_REF(EnableClientState)
LL_REF(DisableClientState)
LL_REF(DrawArrays)
LL_REF(DrawElements)

/* Attribute stacks (§6.1.14): attrib.cpp */
LL_REF(PushAttrib)
LL_REF(PopAttrib)
LL_REF(PushClientAttrib)
LL_REF(PopClientAttrib)

/* Display lists (§5.4): display_list.cpp */
LL_REF(GenLists)
LL_REF(NewList)
LL_REF(EndList)
LL_REF(CallList)
LL_REF(CallLists)
LL_REF(ListBase)
LL_REF(DeleteLists)
LL_REF(IsList)

/* Per-fragment operations (§4.1) and framebuffer masks (§4.2.2) */
LL_REF(BlendFunc)
LL_REF(DepthFunc)
LL_REF(DepthMask)
LL_REF(ColorMask)
LL_REF(Scissor)
LL_REF(AlphaFunc)
LL_REF(StencilFunc)
LL_REF(StencilOp)
LL_REF(StencilMask)
LL_REF(ClearStencil)

/* The raster position (§2.13, GL 1.4's glWindowPos) and bitmaps (§3.7): api_raster.cpp */
LL_REF(RasterPos2s) LL_REF(RasterPos2sv) LL_REF(RasterPos2i) LL_REF(RasterPos2iv) LL_REF(RasterPos2f) LL_REF(RasterPos2fv)
LL_REF(RasterPos2d) LL_REF(RasterPos2dv) LL_REF(RasterPos3s) LL_REF(RasterPos3sv) LL_REF(RasterPos3i) LL_REF(RasterPos3iv)
LL_REF(RasterPos3f) LL_REF(RasterPos3fv) LL_REF(RasterPos3d) LL_REF(RasterPos3dv) LL_REF(RasterPos4s) LL_REF(RasterPos4sv)
LL_REF(RasterPos4i) LL_REF(RasterPos4iv) LL_REF(RasterPos4f) LL_REF(RasterPos4fv) LL_REF(RasterPos4d) LL_REF(RasterPos4dv)
LL_REF(WindowPos2s) LL_REF(WindowPos2sv) LL_REF(WindowPos2i) LL_REF(WindowPos2iv) LL_REF(WindowPos2f) LL_REF(WindowPos2fv)
LL_REF(WindowPos2d) LL_REF(WindowPos2dv) LL_REF(WindowPos3s) LL_REF(WindowPos3sv) LL_REF(WindowPos3i) LL_REF(WindowPos3iv)
LL_REF(WindowPos3f) LL_REF(WindowPos3fv) LL_REF(WindowPos3d) LL_REF(WindowPos3dv)
LL_REF(Bitmap)

/* Polygons, lines, points (§3.4-§3.5) */
LL_REF(CullFace)
LL_REF(FrontFace)
LL_REF(PolygonMode)
LL_REF(PolygonOffset)
LL_REF(Fogf)
LL_REF(Fogfv)
LL_REF(Fogi)
LL_REF(Fogiv)
LL_REF(LineWidth)
LL_REF(PointSize)

/* Flush, read back, queries (§5.5, §4.3, §6) */
LL_REF(Flush)
LL_REF(Finish)
LL_REF(ReadBuffer)
LL_REF(ReadPixels)
LL_REF(PixelStorei)
LL_REF(GetError)
LL_REF(GetFloatv)
LL_REF(GetIntegerv)
LL_REF(GetDoublev)
LL_REF(GetBooleanv)
LL_REF(GetString)
LL_REF(GetLightfv)
LL_REF(GetMaterialfv)
LL_REF(Hint)
