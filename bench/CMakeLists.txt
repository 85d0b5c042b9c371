# Programs ci/bench runs: measurements, never tests.
add_executable(bench-png-settings png_settings.cpp)
target_link_libraries(bench-png-settings PRIVATE lightlab_runtime)
