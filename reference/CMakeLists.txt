# The reference: lightlab's CPU implementation of fixed-function GL 2.1's
# subset (implemented.h), one pipeline stage a file (context.h lists them).
# A library of its own: it includes the GL layer (gl/) and nothing of the
# runtime; its host (the runtime's reference backend, or any program) gives
# it a Config (config.h: the quirks to copy, the shading, the pixel to
# explain, where failures go) and calls its commands through a GlTable
# (api.h). tests/reference-alone builds a program on it and nothing else.
set(LIGHTLAB_REFERENCE_SOURCES
  api.cpp state.cpp attrib.cpp
  api_vertex.cpp api_transform.cpp api_lighting.cpp api_raster.cpp api_fragment.cpp
  quirks.cpp explain.cpp display_list.cpp
  matrix.cpp vertex.cpp transform.cpp lighting.cpp primitive.cpp clip.cpp
  raster.cpp raster_lines.cpp raster_dispatch.cpp fragment.cpp framebuffer.cpp float_ops.cpp
  # The rasterizer's fused build (used only on CPUs with FMA, checked at run
  # time; elsewhere one build, fmaf being the CPU's own instruction on AArch64).
  raster_fma.cpp raster_lines_fma.cpp)
add_library(lightlab_reference_objects OBJECT ${LIGHTLAB_REFERENCE_SOURCES})
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86")
  set_source_files_properties(raster_fma.cpp raster_lines_fma.cpp PROPERTIES COMPILE_OPTIONS "-mfma")
endif()
target_include_directories(lightlab_reference_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/gl ${LIGHTLAB_GL_LIST_DIR})
add_dependencies(lightlab_reference_objects lightlab_gl)
# Bit-exact arithmetic: no fused multiply-add but where llvmpipe fuses
# (float_ops.h, explicitly), no fast-math. -fno-math-errno (as Mesa is
# built) lets sqrt and lrint be single instructions; it changes no result.
target_compile_options(lightlab_reference_objects PRIVATE -ffp-contract=off -fno-math-errno -Wall)
if(LIGHTLAB_SHARED_RUNTIME)
  set_target_properties(lightlab_reference_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

# The library alone, for hosts other than the runtime (the runtime takes
# the same objects into its own library).
add_library(lightlab_reference STATIC $<TARGET_OBJECTS:lightlab_reference_objects> $<TARGET_OBJECTS:lightlab_gl>)
target_include_directories(lightlab_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/gl ${LIGHTLAB_GL_LIST_DIR})
target_link_libraries(lightlab_reference PUBLIC m)
