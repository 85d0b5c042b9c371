# The registry of a project's lightlab programs, for lightlab-figures,
# ci/render-figures and ci/bench: every lightlab_add_demo program and the
# figure list lightlab_figure_list names. Written when CMake generates the
# build (file(GENERATE)), not when this file is read, so that the programs a
# project adds after add_subdirectory(lightlab), or after
# find_package(lightlab), are in it:
#   ${CMAKE_BINARY_DIR}/figure-programs.txt  "name|source|executable" a
#                                            program, "list|path" the list
#   ${CMAKE_BINARY_DIR}/demos.txt            the programs' names, one a line
# lightlab's own CMakeLists.txt includes this file, and so does the installed
# package (lightlabConfig.cmake).
if(NOT TARGET lightlab-registry)
  add_custom_target(lightlab-registry)
  file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/figure-programs.txt
       CONTENT "$<JOIN:$<GENEX_EVAL:$<TARGET_PROPERTY:lightlab-registry,LIGHTLAB_REGISTRY>>,\n>\n")
  file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/demos.txt
       CONTENT "$<JOIN:$<TARGET_PROPERTY:lightlab-registry,LIGHTLAB_NAMES>,\n>\n")
endif()

# lightlab_add_demo(<name> <source.c>): builds bin/<name> and registers it
# (a figure of its own; in lightlab's tree also its tests).
function(lightlab_add_demo name source)
  get_filename_component(src "${source}" ABSOLUTE)
  add_executable(${name} "${src}")
  target_link_libraries(${name} PRIVATE lightlab::runtime)
  if(NOT CMAKE_RUNTIME_OUTPUT_DIRECTORY)  # a project of one's own: bin/ like lightlab's
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  endif()
  set_property(TARGET lightlab-registry APPEND PROPERTY LIGHTLAB_REGISTRY "${name}|${src}|$<TARGET_FILE:${name}>")
  set_property(TARGET lightlab-registry APPEND PROPERTY LIGHTLAB_NAMES "${name}")
  set_property(GLOBAL APPEND PROPERTY LIGHTLAB_DEMO_NAMES ${name})
  set_property(GLOBAL APPEND PROPERTY LIGHTLAB_DEMO_SOURCES "${src}")
endfunction()

# lightlab_figure_list(<file>): the project's figure list (demos/figures.txt's
# format), lightlab-figures' default --list. One a project; the last wins.
function(lightlab_figure_list file)
  get_filename_component(path "${file}" ABSOLUTE)
  get_property(entries TARGET lightlab-registry PROPERTY LIGHTLAB_REGISTRY)
  list(FILTER entries EXCLUDE REGEX "^list\\|")
  list(APPEND entries "list|${path}")
  set_property(TARGET lightlab-registry PROPERTY LIGHTLAB_REGISTRY "${entries}")
endfunction()
