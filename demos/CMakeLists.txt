# One line per slide program: builds bin/<name>, and registers it for the
# tests (every backend, freeglut) and the figures.
lightlab_add_demo(light-position light-position.c)
lightlab_add_demo(light-colors light-colors.c)
lightlab_add_demo(attenuation attenuation.c)
lightlab_add_demo(spotlight spotlight.c)
lightlab_add_demo(global-ambient global-ambient.c)
lightlab_add_demo(emission emission.c)
lightlab_add_demo(materials materials.c)
lightlab_add_demo(transparency transparency.c)
lightlab_add_demo(flat-smooth flat-smooth.c)

# The lecture's other figures (lightlab-figures; the file says its format).
lightlab_figure_list(figures.txt)

# Programs drawn for the lecture's figures where no slide program fits
# (demos/figures.txt): built like the demos and checked against the
# reference like them (tests/CMakeLists.txt), but no slide's own program.
foreach(p spot-floor facets mesh-shading mach-bands combined-terms)
  add_executable(${p} figure-programs/${p}.c)
  target_link_libraries(${p} PRIVATE lightlab::runtime)
  set_property(GLOBAL APPEND PROPERTY LIGHTLAB_FIGURE_PROGRAM_NAMES ${p})
endforeach()
