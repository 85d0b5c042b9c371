# The README's worked example: a student's own project that uses lightlab.
cmake_minimum_required(VERSION 3.16)
project(my_lighting C)

# Where lightlab's source is (a clone, a submodule...).
set(LIGHTLAB_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." CACHE PATH "lightlab's source")
add_subdirectory(${LIGHTLAB_DIR} lightlab)

lightlab_add_demo(red-cone red-cone.c)
