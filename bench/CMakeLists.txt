# Programs ci/bench runs: measurements, never tests.
add_executable(bench-png-settings png_settings.cpp)
target_link_libraries(bench-png-settings PRIVATE lightlab_runtime)

# The floor: the spotlight figure as a bare C program, no lightlab (floor.c).
if(osmesa IN_LIST LIGHTLAB_BACKENDS)
  pkg_check_modules(OSMESA_LINK REQUIRED osmesa)
  add_executable(bench-floor floor.c)
  target_include_directories(bench-floor PRIVATE ${OSMESA_LINK_INCLUDE_DIRS})
  target_link_libraries(bench-floor PRIVATE ${OSMESA_LINK_LINK_LIBRARIES} PNG::PNG m)
endif()
