# The runtime every lightlab program links: GLUT, GLU, the GL dispatch table,
# options, images and the backends.

set(LIGHTLAB_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)

# GLUT's bitmap fonts, derived at build time from the X11 fonts GLUT's were
# made from (glut/gen_bitmap_fonts.cpp says how, and how close that comes).
find_path(LIGHTLAB_X11_FONTS misc/8x13-ISO8859-1.pcf.gz PATHS /usr/share/fonts/X11
          DOC "the X11 fonts (Debian: xfonts-base, xfonts-75dpi)")
if(NOT LIGHTLAB_X11_FONTS OR NOT EXISTS ${LIGHTLAB_X11_FONTS}/75dpi/helvR12-ISO8859-1.pcf.gz)
  message(FATAL_ERROR "lightlab: the X11 fonts GLUT's bitmap fonts come from were not found: install the "
                      "packages xfonts-base and xfonts-75dpi (ci/setup does), or pass "
                      "-DLIGHTLAB_X11_FONTS=/path/to/fonts/X11")
endif()
find_package(ZLIB REQUIRED)
add_executable(gen-bitmap-fonts glut/gen_bitmap_fonts.cpp)
target_link_libraries(gen-bitmap-fonts PRIVATE ZLIB::ZLIB)
set_target_properties(gen-bitmap-fonts PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_custom_command(
  OUTPUT ${LIGHTLAB_GENERATED_DIR}/bitmap_fonts.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LIGHTLAB_GENERATED_DIR}
  COMMAND gen-bitmap-fonts ${LIGHTLAB_X11_FONTS} ${LIGHTLAB_GENERATED_DIR}/bitmap_fonts.h
  DEPENDS gen-bitmap-fonts
  COMMENT "Generating GLUT's bitmap fonts from ${LIGHTLAB_X11_FONTS}")

# GLUT's stroke fonts, from the X11 PEX fonts kept in common/glut/fonts/
# (glut/gen_stroke_fonts.cpp says how, and what differs from freeglut's).
add_executable(gen-stroke-fonts glut/gen_stroke_fonts.cpp)
set_target_properties(gen-stroke-fonts PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_custom_command(
  OUTPUT ${LIGHTLAB_GENERATED_DIR}/stroke_fonts.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LIGHTLAB_GENERATED_DIR}
  COMMAND gen-stroke-fonts ${CMAKE_CURRENT_SOURCE_DIR}/glut/fonts/Roman.src ${CMAKE_CURRENT_SOURCE_DIR}/glut/fonts/Roman_M.src
          ${LIGHTLAB_GENERATED_DIR}/stroke_fonts.h
  DEPENDS gen-stroke-fonts ${CMAKE_CURRENT_SOURCE_DIR}/glut/fonts/Roman.src ${CMAKE_CURRENT_SOURCE_DIR}/glut/fonts/Roman_M.src
  COMMENT "Generating GLUT's stroke fonts from the PEX Roman fonts")

if(LIGHTLAB_SHARED_RUNTIME)
  set(LIGHTLAB_RUNTIME_KIND SHARED)
else()
  set(LIGHTLAB_RUNTIME_KIND STATIC)
endif()
add_library(lightlab_runtime ${LIGHTLAB_RUNTIME_KIND}
  # base/: errors as sentences, the command line, other processes, JSON
  base/errors.cpp
  base/options.cpp
  base/process.cpp
  # dispatch/: the table every gl* function calls, GL errors, the warnings
  dispatch/dispatch.cpp
  dispatch/gl_errors.cpp
  dispatch/gl_warnings.cpp
  # glut/: GLUT by API area (as freeglut's fg_*.c) and its solids
  glut/state.cpp
  glut/init.cpp
  glut/window.cpp
  glut/callbacks.cpp
  glut/main.cpp
  glut/solids.cpp
  glut/devices.cpp
  glut/menu.cpp
  ${LIGHTLAB_GENERATED_DIR}/bitmap_fonts.h
  glut/font.cpp
  ${LIGHTLAB_GENERATED_DIR}/stroke_fonts.h
  glut/stroke.cpp
  glut/geometry.cpp
  glut/polyhedra.cpp
  glut/teaset.cpp
  # glu/: matrices, projection, error strings, quadrics
  glu/glu.cpp
  glu/quadric.cpp
  glu/sphere.cpp
  glu/cylinder.cpp
  glu/disk.cpp
  # exports/: the gl* functions a program links against, over the table
  exports/gl.cpp
  # image/: PNG (the hot path), OpenImageIO through a plugin, comparison
  image/image.cpp
  image/png.cpp
  image/compare.cpp
  # teach/: --explain, the parameter table (--set) and panel, --shading phong on GLSL
  teach/explain.cpp
  teach/explain_build.cpp
  teach/explain_print.cpp
  teach/parameters.cpp
  teach/overrides.cpp
  teach/panel.cpp
  teach/phong_glsl.cpp
  teach/phong_shaders.cpp
  teach/phong_state.cpp
  # backends/: the registry and the reference (osmesa, egl, glfw below, where built)
  backends/registry.cpp
  backends/reference.cpp
  # The GL layer and the reference GL (gl/, reference/: libraries of their own).
  $<TARGET_OBJECTS:lightlab_gl>
  $<TARGET_OBJECTS:lightlab_reference_objects>)
add_library(lightlab::runtime ALIAS lightlab_runtime)
target_include_directories(lightlab_runtime
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  # <GL/glut.h>, <GL/freeglut.h>, <GL/glu.h>: lightlab's, for unchanged programs
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include/lightlab/compat>
  # dispatch/dispatch.h's table is the GL layer's; tests include it.
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/gl> $<BUILD_INTERFACE:${LIGHTLAB_GL_LIST_DIR}>
  # Inside: the layers by folder ("dispatch/dispatch.h", "reference/api.h").
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR} ${LIGHTLAB_GENERATED_DIR})
add_dependencies(lightlab_runtime lightlab_gl lightlab_reference_objects)
# The runtime's own headers, for its tools and tests (never for a program):
# the layers name each other from common/ ("base/options.h") and the
# reference from the top ("reference/float_ops.h").
add_library(lightlab_internals INTERFACE)
target_include_directories(lightlab_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
# Bit-exact arithmetic: no fused multiply-add, no fast-math (glut/geometry.cpp and
# glu/glu.cpp must round like freeglut and libGLU). -fno-math-errno (as Mesa is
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
  target_sources(lightlab_runtime PRIVATE backends/glfw.cpp backends/glfw_menu.cpp)
  target_compile_definitions(lightlab_runtime PRIVATE LIGHTLAB_HAVE_GLFW)
  target_link_libraries(lightlab_runtime PRIVATE glfw)
endif()

# liblightlab-oiio.so: OpenImageIO behind a dlopen, for every format but PNG
# and for comparisons. Programs never link it: linking OpenImageIO costs
# ~0.45 s per process. It lands beside the programs (bin/), where the
# runtime looks first; its build path is the runtime's fallback.
add_library(lightlab-oiio MODULE image/oiio_plugin.cpp)
set_target_properties(lightlab-oiio PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
if(CMAKE_RUNTIME_OUTPUT_DIRECTORY)
  set_target_properties(lightlab-oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
else()
  set_target_properties(lightlab-oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()
target_link_libraries(lightlab-oiio PRIVATE PkgConfig::OIIO)
target_compile_options(lightlab-oiio PRIVATE -Wall)
include(GNUInstallDirs)
set(LIGHTLAB_INSTALLED_PLUGIN "${CMAKE_INSTALL_FULL_LIBDIR}/lightlab/liblightlab-oiio.so")
set_source_files_properties(image/image.cpp PROPERTIES COMPILE_DEFINITIONS
  "LIGHTLAB_OIIO_PLUGIN_PATH=\"$<TARGET_FILE:lightlab-oiio>\";LIGHTLAB_OIIO_INSTALLED_PATH=\"${LIGHTLAB_INSTALLED_PLUGIN}\"")
# Every program of this build can find the plugin once it is built.
add_dependencies(lightlab_runtime lightlab-oiio)

# A link error names what lightlab covers: GNU ld (binutils 2.36+) runs
# lightlab-link-hint for each undefined symbol, before its own message.
include(CheckCSourceCompiles)
set(LIGHTLAB_LINK_HINT ${CMAKE_CURRENT_SOURCE_DIR}/lightlab-link-hint)
set(CMAKE_REQUIRED_LINK_OPTIONS "-Wl,--error-handling-script=${LIGHTLAB_LINK_HINT}")
check_c_source_compiles("int main(void) { return 0; }" LIGHTLAB_LD_HAS_ERROR_SCRIPT)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(LIGHTLAB_LD_HAS_ERROR_SCRIPT)
  target_link_options(lightlab_runtime INTERFACE
    $<BUILD_INTERFACE:-Wl,--error-handling-script=${LIGHTLAB_LINK_HINT}>
    $<INSTALL_INTERFACE:-Wl,--error-handling-script=${CMAKE_INSTALL_FULL_LIBDIR}/lightlab/lightlab-link-hint>)
endif()

# lightlab-sweep: a parameter sweep of any program, one labelled grid (cairo).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_executable(lightlab-sweep tools/sweep.cpp tools/tool_args.cpp tools/slide_text.cpp)
target_link_libraries(lightlab-sweep PRIVATE lightlab_runtime lightlab_internals PkgConfig::CAIRO)

# lightlab-figures: every figure of the lecture, with a manifest and a gallery.
add_executable(lightlab-figures tools/figures.cpp tools/tool_args.cpp tools/plots.cpp tools/diagrams.cpp
  tools/diagrams_vectors.cpp tools/diagrams_lights.cpp tools/diagrams_blend.cpp tools/diagrams_shading.cpp
  tools/drawing.cpp tools/slide_text.cpp)
target_link_libraries(lightlab-figures PRIVATE lightlab_runtime lightlab_internals PkgConfig::CAIRO)
# Its default --programs: the registry of the build it is part of (the
# installed one takes --programs BUILD/figure-programs.txt).
target_compile_definitions(lightlab-figures PRIVATE
  LIGHTLAB_FIGURE_PROGRAMS="${CMAKE_BINARY_DIR}/figure-programs.txt")

# lightlab-diff: compare two images (OpenImageIO's ImageBufAlgo::compare).
add_executable(lightlab-diff tools/diff.cpp)
target_link_libraries(lightlab-diff PRIVATE lightlab_runtime lightlab_internals)

# --- the prebuilt runtime: `cmake --install build --prefix P` puts lightlab
# where a program can link it without building lightlab again:
#   gcc hw.c $(pkg-config --cflags --libs lightlab) -o hw
#   find_package(lightlab) + lightlab_add_demo(hw hw.c) in a CMake project
set_target_properties(lightlab_runtime PROPERTIES OUTPUT_NAME lightlab EXPORT_NAME runtime)
target_include_directories(lightlab_runtime PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/lightlab/compat>)
install(TARGETS lightlab_runtime EXPORT lightlabTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS lightlab-oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/lightlab)
install(PROGRAMS lightlab-link-hint DESTINATION ${CMAKE_INSTALL_LIBDIR}/lightlab)
install(TARGETS lightlab-diff lightlab-sweep lightlab-figures RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/cmake/lightlab-registry.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lightlab)
install(FILES include/lightlab/glut.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lightlab)
install(DIRECTORY include/lightlab/compat/GL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lightlab/compat)
install(EXPORT lightlabTargets NAMESPACE lightlab:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lightlab)
set(LIGHTLAB_PC_LIBS "-llightlab")
if(glfw IN_LIST LIGHTLAB_BACKENDS)
  string(APPEND LIGHTLAB_PC_LIBS " -lglfw")
endif()
string(APPEND LIGHTLAB_PC_LIBS " -lpng -lm -ldl -lstdc++")
if(LIGHTLAB_LD_HAS_ERROR_SCRIPT)
  string(APPEND LIGHTLAB_PC_LIBS " -Wl,--error-handling-script=\${libdir}/lightlab/lightlab-link-hint")
endif()
file(RELATIVE_PATH LIGHTLAB_PC_TO_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
configure_file(lightlab.pc.in ${CMAKE_CURRENT_BINARY_DIR}/lightlab.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lightlab.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(glfw IN_LIST LIGHTLAB_BACKENDS)
  set(LIGHTLAB_HAS_GLFW_BACKEND TRUE)
else()
  set(LIGHTLAB_HAS_GLFW_BACKEND FALSE)
endif()
configure_file(lightlabConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/lightlabConfig.cmake @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lightlabConfig.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lightlab)
