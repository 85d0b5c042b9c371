# The GL layer, below both the runtime (common/) and the reference
# (reference/): the one list of GL entry points, generated from the Khronos
# registry at build time (GL 1.0 to 1.3 and GL 1.4's glWindowPos*), the
# dispatch table it declares (gl_table.h) and GL's names for enums
# (enum_names.cpp). The reference implements the list, the runtime's
# backends fill the table, and nothing here knows of either.
find_file(LIGHTLAB_GL_XML gl.xml PATHS /usr/share/khronos-api /usr/local/share/khronos-api
          DOC "the Khronos GL registry (Debian: khronos-api)")
if(NOT LIGHTLAB_GL_XML)
  message(FATAL_ERROR "lightlab: gl.xml, the Khronos GL registry, not found: install the package khronos-api "
                      "(ci/setup does), or pass -DLIGHTLAB_GL_XML=/path/to/gl.xml")
endif()
add_executable(gen-gl-entry-points gen_gl_entry_points.cpp)
set_target_properties(gen-gl-entry-points PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_custom_command(
  OUTPUT ${LIGHTLAB_GL_LIST_DIR}/gl_entry_points.h ${LIGHTLAB_GL_LIST_DIR}/gl_enum_names.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LIGHTLAB_GL_LIST_DIR}
  COMMAND gen-gl-entry-points ${LIGHTLAB_GL_XML} ${LIGHTLAB_GL_LIST_DIR}/gl_entry_points.h
          ${LIGHTLAB_GL_LIST_DIR}/gl_enum_names.h
  DEPENDS gen-gl-entry-points ${LIGHTLAB_GL_XML}
  COMMENT "Generating the GL entry points from ${LIGHTLAB_GL_XML}")

# Its objects go into the reference library and the runtime alike.
add_library(lightlab_gl OBJECT enum_names.cpp
  ${LIGHTLAB_GL_LIST_DIR}/gl_entry_points.h ${LIGHTLAB_GL_LIST_DIR}/gl_enum_names.h)
target_include_directories(lightlab_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${LIGHTLAB_GL_LIST_DIR})
target_compile_options(lightlab_gl PRIVATE -Wall)
if(LIGHTLAB_SHARED_RUNTIME)
  set_target_properties(lightlab_gl PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
