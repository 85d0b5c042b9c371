# The runtime every lightlab program links: GLUT, GLU, the GL dispatch table,
# options, images and the backends.
add_library(lightlab_runtime STATIC
  dispatch.cpp
  options.cpp
  glut.cpp
  glu.cpp
  geometry.cpp
  image.cpp
  png.cpp
  compare.cpp
  backends/registry.cpp
  backends/reference.cpp
  # The reference GL, one stage a file (reference/context.h lists them).
  ../reference/api.cpp
  ../reference/quirks.cpp
  ../reference/matrix.cpp
  ../reference/vertex.cpp
  ../reference/transform.cpp
  ../reference/lighting.cpp
  ../reference/primitive.cpp
  ../reference/clip.cpp
  ../reference/raster.cpp
  ../reference/raster_dispatch.cpp
  ../reference/fragment.cpp
  ../reference/framebuffer.cpp
  ../reference/float_ops.cpp)
add_library(lightlab::runtime ALIAS lightlab_runtime)
target_include_directories(lightlab_runtime
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The rasterizer's fused build (used only on CPUs with FMA, checked at run time).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86")
  target_sources(lightlab_runtime PRIVATE ../reference/raster_fma.cpp)
  set_source_files_properties(../reference/raster_fma.cpp PROPERTIES COMPILE_OPTIONS "-mfma")
else()
  # Elsewhere one build; fmaf is the CPU's own instruction on AArch64.
  target_sources(lightlab_runtime PRIVATE ../reference/raster_fma.cpp)
endif()
# Bit-exact arithmetic: no fused multiply-add, no fast-math (geometry.cpp and
# glu.cpp must round like freeglut and libGLU). -fno-math-errno (as Mesa is
# built) lets sqrt and lrint be single instructions; it changes no result.
target_compile_options(lightlab_runtime PRIVATE -ffp-contract=off -fno-math-errno -Wall)
target_link_libraries(lightlab_runtime PUBLIC PNG::PNG m ${CMAKE_DL_LIBS})
# Demos are C and link with the C driver when the project that adds them has
# no C++ enabled in its own scope (a student's project(... C)): name the C++
# runtime the static library needs.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_link_libraries(lightlab_runtime INTERFACE stdc++)
endif()

if(osmesa IN_LIST LIGHTLAB_BACKENDS)
  target_sources(lightlab_runtime PRIVATE backends/osmesa.cpp)
  target_compile_definitions(lightlab_runtime PRIVATE LIGHTLAB_HAVE_OSMESA)
  target_include_directories(lightlab_runtime PRIVATE ${OSMESA_INCLUDE_DIRS})
endif()
if(egl IN_LIST LIGHTLAB_BACKENDS)
  target_sources(lightlab_runtime PRIVATE backends/egl.cpp)
  target_compile_definitions(lightlab_runtime PRIVATE LIGHTLAB_HAVE_EGL)
  target_include_directories(lightlab_runtime PRIVATE ${EGL_INCLUDE_DIRS})
endif()
if(glfw IN_LIST LIGHTLAB_BACKENDS)
  target_sources(lightlab_runtime PRIVATE backends/glfw.cpp)
  target_compile_definitions(lightlab_runtime PRIVATE LIGHTLAB_HAVE_GLFW)
  target_link_libraries(lightlab_runtime PRIVATE glfw)
endif()

# liblightlab-oiio.so: OpenImageIO behind a dlopen, for every format but PNG
# and for comparisons. Programs never link it: linking OpenImageIO costs
# ~0.45 s per process. It lands beside the programs (bin/), where the
# runtime looks first; its build path is the runtime's fallback.
add_library(lightlab-oiio MODULE oiio_plugin.cpp)
set_target_properties(lightlab-oiio PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
if(CMAKE_RUNTIME_OUTPUT_DIRECTORY)
  set_target_properties(lightlab-oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
else()
  set_target_properties(lightlab-oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()
target_link_libraries(lightlab-oiio PRIVATE PkgConfig::OIIO)
target_compile_options(lightlab-oiio PRIVATE -Wall)
set_source_files_properties(image.cpp PROPERTIES COMPILE_DEFINITIONS
  "LIGHTLAB_OIIO_PLUGIN_PATH=\"$<TARGET_FILE:lightlab-oiio>\"")
# Every program of this build can find the plugin once it is built.
add_dependencies(lightlab_runtime lightlab-oiio)

# lightlab-diff: compare two images (OpenImageIO's ImageBufAlgo::compare).
add_executable(lightlab-diff diff.cpp)
target_link_libraries(lightlab-diff PRIVATE lightlab_runtime)
target_include_directories(lightlab-diff PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
