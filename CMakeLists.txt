cmake_minimum_required(VERSION 3.16)
project(lightlab VERSION 0.1 LANGUAGES C CXX)

# lightlab: the lecture's OpenGL lighting programs on one GLUT runtime, with
# backends osmesa (Mesa offscreen), egl (EGL surfaceless/device) and glfw (a
# window). A backend whose package is missing is left out with a message.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_C_STANDARD 99)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
if(NOT CMAKE_RUNTIME_OUTPUT_DIRECTORY)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()

# Warnings: -Wall -Wextra on every file lightlab compiles (GCC 12 to 16 and
# clang); LIGHTLAB_WERROR makes them errors, as ci/build does, so a new
# compiler's first warning is a red build rather than a surprise.
option(LIGHTLAB_WERROR "Make compiler warnings errors" OFF)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra)
  # The C files are GLUT programs (the slides', textbooks', tests'): a
  # callback has GLUT's signature, keyboard(key, x, y), whether it reads
  # the mouse position or not.
  add_compile_options($<$<COMPILE_LANGUAGE:C>:-Wno-unused-parameter>)
  if(LIGHTLAB_WERROR)
    add_compile_options(-Werror)
  endif()
endif()

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(LIGHTLAB_TOP_LEVEL ON)
else()
  set(LIGHTLAB_TOP_LEVEL OFF)
endif()
option(LIGHTLAB_DEMOS "Build the lecture's demos" ${LIGHTLAB_TOP_LEVEL})
option(LIGHTLAB_TESTS "Build the test suite" ${LIGHTLAB_TOP_LEVEL})
# Programs link the runtime statically (nothing of lightlab for the dynamic
# loader to do at each of the suite's thousands of starts).
# ON makes it liblightlab.so instead: ci/test-sanitize's build, where every
# program carrying its own sanitized copy of the runtime took 20 MB each,
# 2.8 GB in all, and ran a CI machine's disk full.
option(LIGHTLAB_SHARED_RUNTIME "Build the runtime as a shared library" OFF)

find_package(PkgConfig REQUIRED)
# OpenImageIO through pkg-config: Debian 12's CMake package config names
# /usr/include/opencv4, which only exists once libopencv-dev is installed.
# Only the plugin liblightlab-oiio.so links it (common/image/image.h says why).
pkg_check_modules(OIIO QUIET IMPORTED_TARGET OpenImageIO)
if(NOT OIIO_FOUND)
  message(FATAL_ERROR "lightlab needs OpenImageIO for formats other than PNG and for comparisons: install libopenimageio-dev")
endif()
# PNG, the default format, is written by the runtime itself through libpng.
find_package(PNG REQUIRED)

# --- backends: each needs only its headers at build time; the libraries of
# osmesa and egl are opened at run time, so a binary runs where they are absent.
include(CheckIncludeFile)
set(LIGHTLAB_BACKENDS "")

pkg_check_modules(OSMESA QUIET osmesa)
check_include_file(GL/osmesa.h LIGHTLAB_HAS_OSMESA_H)
if(OSMESA_FOUND AND LIGHTLAB_HAS_OSMESA_H)
  list(APPEND LIGHTLAB_BACKENDS osmesa)
else()
  message(STATUS "lightlab: osmesa backend OFF (install libosmesa6-dev; Mesa 25.1+ has no OSMesa: egl replaces it)")
endif()

pkg_check_modules(EGL QUIET egl)
check_include_file(EGL/egl.h LIGHTLAB_HAS_EGL_H)
if(EGL_FOUND AND LIGHTLAB_HAS_EGL_H)
  list(APPEND LIGHTLAB_BACKENDS egl)
else()
  message(STATUS "lightlab: egl backend OFF (install libegl-dev)")
endif()

find_package(glfw3 3.3 CONFIG QUIET)
if(glfw3_FOUND)
  list(APPEND LIGHTLAB_BACKENDS glfw)
else()
  message(STATUS "lightlab: glfw backend OFF (install libglfw3-dev)")
endif()

if(NOT LIGHTLAB_BACKENDS)
  message(FATAL_ERROR "lightlab: no backend can be built: install libosmesa6-dev, libegl-dev or libglfw3-dev")
endif()
message(STATUS "lightlab: backends: ${LIGHTLAB_BACKENDS}")

# The layers, lowest first: the GL list and table (gl/), the reference GL
# (reference/), the runtime every program links (common/).
set(LIGHTLAB_GL_LIST_DIR ${CMAKE_CURRENT_BINARY_DIR}/gl/generated)
add_subdirectory(gl)
add_subdirectory(reference)
add_subdirectory(common)

# lightlab_add_demo(<name> <source.c>): one line registers a program for the
# build (bin/<name>), the tests (every backend, freeglut) and the figures;
# lightlab_figure_list(<file>) names the figure list (cmake/lightlab-registry.cmake).
define_property(GLOBAL PROPERTY LIGHTLAB_DEMO_NAMES BRIEF_DOCS "demos" FULL_DOCS "registered demos")
define_property(GLOBAL PROPERTY LIGHTLAB_DEMO_SOURCES BRIEF_DOCS "sources" FULL_DOCS "their sources")
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/lightlab-registry.cmake)

if(LIGHTLAB_DEMOS)
  add_subdirectory(demos)
endif()

string(REPLACE ";" " " _backends "${LIGHTLAB_BACKENDS}")
file(WRITE ${CMAKE_BINARY_DIR}/backends.txt "${_backends}\n")

if(LIGHTLAB_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Benchmarks' helpers (ci/bench runs them; nothing here is a test).
if(LIGHTLAB_TESTS)
  add_subdirectory(bench)
endif()
