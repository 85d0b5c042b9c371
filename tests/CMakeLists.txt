# The test suite. Everything that needs an X display (glfw, freeglut) runs
# under its own xvfb-run, so `ctest` works on a headless machine as it is.
find_package(GTest REQUIRED)
find_program(XVFB_RUN xvfb-run)
if(NOT XVFB_RUN)
  message(FATAL_ERROR "lightlab's tests need xvfb-run for the glfw and freeglut cases: install xvfb and xauth")
endif()
# A screen larger than the 900x900 windows; 24-bit like a desktop. Each test
# gets its own display number: `xvfb-run -a` run in parallel (ctest -j) can
# pick the same free number twice and fail to start.
set(LIGHTLAB_NEXT_DISPLAY 140)
macro(lightlab_xvfb out)
  set(${out} ${XVFB_RUN} -n ${LIGHTLAB_NEXT_DISPLAY} -s "-screen 0 1280x1024x24 -nolisten tcp")
  math(EXPR LIGHTLAB_NEXT_DISPLAY "${LIGHTLAB_NEXT_DISPLAY} + 1")
endmacro()

foreach(b egl glfw)
  if(NOT b IN_LIST LIGHTLAB_BACKENDS)
    message(FATAL_ERROR "lightlab's tests compare every backend: the ${b} backend is missing (see the messages above)")
  endif()
endforeach()
# The headless Mesa backends: osmesa and egl, or egl alone where Mesa has no
# OSMesa (Mesa 25.1 removed it). Every test of osmesa then runs on egl
# instead, softpipe included (GALLIUM_DRIVER picks it under EGL as under
# OSMesa), and the report says which backends this machine has.
set(LIGHTLAB_MESA_BACKENDS "")
foreach(b osmesa egl)
  if(b IN_LIST LIGHTLAB_BACKENDS)
    list(APPEND LIGHTLAB_MESA_BACKENDS ${b})
  endif()
endforeach()
list(GET LIGHTLAB_MESA_BACKENDS 0 LIGHTLAB_HEADLESS)
if(osmesa IN_LIST LIGHTLAB_BACKENDS)
  set(LIGHTLAB_MESA_CONFIGS osmesa-llvmpipe osmesa-softpipe egl-llvmpipe)
else()
  set(LIGHTLAB_MESA_CONFIGS egl-llvmpipe egl-softpipe)
  message(STATUS "lightlab: tests: no osmesa backend on this machine: its tests run on egl (llvmpipe and softpipe)")
endif()

pkg_check_modules(FREEGLUT glut)
find_library(LIBGL GL)
find_library(LIBGLU GLU)
if(NOT FREEGLUT_FOUND OR NOT LIBGL OR NOT LIBGLU)
  message(FATAL_ERROR "lightlab's tests compare against freeglut: install freeglut3-dev and libglu1-mesa-dev")
endif()

add_library(lltest_support STATIC support.cpp)
target_link_libraries(lltest_support PUBLIC GTest::gtest lightlab_runtime lightlab_internals)
target_compile_definitions(lltest_support PUBLIC
  LIGHTLAB_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  LIGHTLAB_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-output)

# --- solids: freeglut's own calls against lightlab's -------------------------
add_executable(freeglut-trace trace/freeglut_trace.c trace/recorder.c)
target_link_libraries(freeglut-trace PRIVATE ${FREEGLUT_LINK_LIBRARIES} ${LIBGL})
add_executable(lightlab-trace trace/lightlab_trace.cpp trace/recorder.c)
target_link_libraries(lightlab-trace PRIVATE lightlab_runtime lightlab_internals)
add_executable(freeglut-stroke-trace trace/freeglut_stroke_trace.c)
target_link_libraries(freeglut-stroke-trace PRIVATE ${FREEGLUT_LINK_LIBRARIES} ${LIBGL})
add_executable(lightlab-stroke-trace trace/lightlab_stroke_trace.cpp)
target_link_libraries(lightlab-stroke-trace PRIVATE lightlab_runtime lightlab_internals)
# GLU: gluErrorString's table, built with libGLU and with lightlab.
add_executable(glu-errors-libglu glu/errors.c)
target_link_libraries(glu-errors-libglu PRIVATE ${LIBGLU} ${LIBGL})
add_executable(glu-math-libglu glu/math.c)
target_link_libraries(glu-math-libglu PRIVATE ${LIBGLU} ${LIBGL} m)
add_executable(glu-math glu/math.c)
target_compile_definitions(glu-math PRIVATE LIGHTLAB)
target_link_libraries(glu-math PRIVATE lightlab_runtime m)
add_executable(glu-errors glu/errors.c)
target_compile_definitions(glu-errors PRIVATE LIGHTLAB)
target_link_libraries(glu-errors PRIVATE lightlab_runtime)
# GLU: the quadrics' calls, libGLU's against lightlab's.
add_executable(glu-trace glu/glu_trace.c glu/glu_recorder.c)
target_link_libraries(glu-trace PRIVATE ${LIBGLU})
add_executable(lightlab-glu-trace glu/lightlab_glu_trace.cpp glu/glu_recorder.c)
target_link_libraries(lightlab-glu-trace PRIVATE lightlab_runtime lightlab_internals)
add_executable(test_geometry test_geometry.cpp)
target_link_libraries(test_geometry PRIVATE lltest_support GTest::gtest_main)
add_dependencies(test_geometry freeglut-trace lightlab-trace freeglut-stroke-trace lightlab-stroke-trace glu-errors-libglu glu-errors glu-trace lightlab-glu-trace
                 glu-math-libglu glu-math)
lightlab_xvfb(XVFB)
add_test(NAME geometry.freeglut COMMAND ${XVFB} $<TARGET_FILE:test_geometry>)
set_tests_properties(geometry.freeglut PROPERTIES LABELS unit)

# --- bad input ----------------------------------------------------------------
add_executable(test_cli test_cli.cpp)
target_link_libraries(test_cli PRIVATE lltest_support GTest::gtest_main)
target_compile_definitions(test_cli PRIVATE LIGHTLAB_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_test(NAME cli COMMAND $<TARGET_FILE:test_cli>)
set_tests_properties(cli PROPERTIES LABELS cli)

# --- image files: no OpenImageIO on the PNG path, every format, same bytes -----
add_executable(test_images test_images.cpp)
target_link_libraries(test_images PRIVATE lltest_support GTest::gtest_main)
add_dependencies(test_images spotlight animated lightlab-diff)
add_test(NAME images COMMAND $<TARGET_FILE:test_images>)
# COST: ctest -j starts the longest tests first (a fresh clone has no
# timings of its own yet); these two take most of the suite's time.
set_tests_properties(images PROPERTIES LABELS cli COST 25)

# --- every registered demo: backends, probes, freeglut ------------------------
add_executable(test_demos test_demos.cpp)
target_link_libraries(test_demos PRIVATE lltest_support)
target_compile_definitions(test_demos PRIVATE LIGHTLAB_HAVE_FREEGLUT)
get_property(demo_names GLOBAL PROPERTY LIGHTLAB_DEMO_NAMES)
get_property(demo_sources GLOBAL PROPERTY LIGHTLAB_DEMO_SOURCES)
foreach(name src IN ZIP_LISTS demo_names demo_sources)
  # The slide program as a student builds it: freeglut, libGLU, libGL.
  add_executable(freeglut-${name} ${src} freeglut/capture.c)
  target_include_directories(freeglut-${name} BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/freeglut)
  target_link_libraries(freeglut-${name} PRIVATE ${FREEGLUT_LINK_LIBRARIES} ${LIBGLU} ${LIBGL} m)
  add_dependencies(test_demos ${name} freeglut-${name})
  lightlab_xvfb(XVFB)
  add_test(NAME demo.${name} COMMAND ${XVFB} $<TARGET_FILE:test_demos> ${name})
  set_tests_properties(demo.${name} PROPERTIES LABELS demo)
endforeach()

# --- textbook programs: course code that includes <GL/glut.h>, unchanged ----
# Each is built twice from the same file: against lightlab (its compat
# <GL/glut.h>) and against freeglut, libGLU and libGL, whose first frame
# intercept.c saves. test_demos --textbook compares freeglut's pixels with
# every backend's; the conformance loop below compares Mesa with the reference.
set(LIGHTLAB_TEXTBOOK_PROGRAMS robot-arm list-quadrics text-lab teapots tea-set polyhedra menu-lab clip-plane stroke-text)
foreach(p ${LIGHTLAB_TEXTBOOK_PROGRAMS})
  add_executable(${p} textbook/${p}.c)
  target_link_libraries(${p} PRIVATE lightlab::runtime m)
  add_executable(freeglut-${p} textbook/${p}.c freeglut/capture.c freeglut/intercept.c)
  target_link_libraries(freeglut-${p} PRIVATE ${FREEGLUT_LINK_LIBRARIES} ${LIBGLU} ${LIBGL} m ${CMAKE_DL_LIBS})
  add_dependencies(test_demos ${p} freeglut-${p})
  lightlab_xvfb(XVFB)
  add_test(NAME textbook.${p} COMMAND ${XVFB} $<TARGET_FILE:test_demos> --textbook ${p})
  set_tests_properties(textbook.${p} PROPERTIES LABELS demo)
endforeach()

# --- a student's own project: add_subdirectory(lightlab) + lightlab_add_demo --
find_program(OIIOTOOL oiiotool REQUIRED)
add_test(NAME student.add_subdirectory
         COMMAND ${CMAKE_COMMAND} -DLIGHTLAB_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_BINARY_DIR}/test-output/student -DOIIOTOOL=${OIIOTOOL} -DHEADLESS=${LIGHTLAB_HEADLESS}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/student/run.cmake)
set_tests_properties(student.add_subdirectory PROPERTIES LABELS cli COST 30)
# --- the same program against an installed lightlab (cmake --install): gcc
# with pkg-config, and find_package(lightlab) -----------------------------------
add_executable(red-cone-intree student/red-cone.c)
target_link_libraries(red-cone-intree PRIVATE lightlab::runtime m)
add_executable(unchanged-intree install/unchanged.c)
target_link_libraries(unchanged-intree PRIVATE lightlab::runtime m)
add_test(NAME student.installed
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DSRC=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_BINARY_DIR}/test-output/installed -DCC=${CMAKE_C_COMPILER} -DHEADLESS=${LIGHTLAB_HEADLESS}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run.cmake)
set_tests_properties(student.installed PROPERTIES LABELS cli COST 20)

# --- the figures: the same bytes from two runs into two folders, and the
# README's picture is what the programs render today ------------------------
add_test(NAME docs.gallery COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gallery.sh ${CMAKE_BINARY_DIR})
set_tests_properties(docs.gallery PROPERTIES LABELS demo)
add_test(NAME docs.contact-sheet
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/figures.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(docs.contact-sheet PROPERTIES LABELS demo)

# --- conformance programs: what the demos don't reach -------------------------
# lightlab_add_conformance(NAME [OUTPUT same|quirk] [CHECK KIND] [NO_PIXELS])
# registers tests/conformance/NAME.c in one line, as a demo is registered:
# the program, and (below, with the demos') its image on every Mesa
# configuration against the reference's, also under --shading phong.
# OUTPUT compares what it prints on each Mesa backend with the reference's,
# line for line (same-output), or so that --reference spec differs just on
# the lines marked with a quirk (quirk-output). CHECK adds a check of that
# kind of test_conformance on each Mesa backend (quirks-spec), or once
# (gl-errors: its .expected and .reports files on every backend).
# NO_PIXELS: a program that only prints.
set(LIGHTLAB_CONFORMANCE_PROGRAMS "")
set(LIGHTLAB_CONFORMANCE_NO_PIXELS "")
function(lightlab_add_conformance name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "NO_PIXELS" "OUTPUT;CHECK" "")
  add_executable(${name} conformance/${name}.c)
  target_link_libraries(${name} PRIVATE lightlab::runtime m)
  set(LIGHTLAB_CONFORMANCE_PROGRAMS ${LIGHTLAB_CONFORMANCE_PROGRAMS} ${name} PARENT_SCOPE)
  if(arg_NO_PIXELS)
    set(LIGHTLAB_CONFORMANCE_NO_PIXELS ${LIGHTLAB_CONFORMANCE_NO_PIXELS} ${name} PARENT_SCOPE)
  endif()
  set(per_backend "")
  if(arg_OUTPUT)
    list(APPEND per_backend ${arg_OUTPUT}-output)
  endif()
  if(arg_CHECK STREQUAL "gl-errors")
    add_test(NAME conformance.${name} COMMAND $<TARGET_FILE:test_conformance> gl-errors ${name})
    set_tests_properties(conformance.${name} PROPERTIES LABELS conformance)
  elseif(arg_CHECK)
    list(APPEND per_backend ${arg_CHECK})
  endif()
  foreach(check ${per_backend})
    foreach(backend ${LIGHTLAB_MESA_BACKENDS})
      # The test's name as the report and ci/matrix know it.
      if(check STREQUAL "quirks-spec")
        set(test conformance.quirks-spec.${backend}-llvmpipe)
      else()
        set(test conformance.${name}-output.${backend}-llvmpipe)
      endif()
      add_test(NAME ${test} COMMAND $<TARGET_FILE:test_conformance> ${check} ${name} ${backend}-llvmpipe)
      set_tests_properties(${test} PROPERTIES LABELS conformance)
    endforeach()
  endforeach()
endfunction()
lightlab_add_conformance(perspective-clip)
lightlab_add_conformance(local-viewer)
lightlab_add_conformance(two-sided)
lightlab_add_conformance(normalize-scale)
lightlab_add_conformance(lines-points)
lightlab_add_conformance(alpha-blend)
lightlab_add_conformance(colored-lights)
lightlab_add_conformance(spot-cutoffs)
lightlab_add_conformance(color-material)
lightlab_add_conformance(separate-specular)
lightlab_add_conformance(gl-errors NO_PIXELS CHECK gl-errors)
lightlab_add_conformance(material-order)
lightlab_add_conformance(normal-after-arrays)
lightlab_add_conformance(quad-split)
lightlab_add_conformance(unlit-constant)
lightlab_add_conformance(quirks CHECK quirks-spec)
lightlab_add_conformance(two-sided-color-material)
lightlab_add_conformance(state-queries OUTPUT quirk)
# vertex-forms prints the current colour and normal after each form: Mesa's
# lines, every bit.
lightlab_add_conformance(vertex-forms OUTPUT same)
lightlab_add_conformance(quadrics)
lightlab_add_conformance(integer-arrays)
lightlab_add_conformance(display-lists)
lightlab_add_conformance(scissor-alpha)
lightlab_add_conformance(push-attrib)
lightlab_add_conformance(polygon-modes)
lightlab_add_conformance(bitmap-text)
lightlab_add_conformance(stencil)
lightlab_add_conformance(wide-points)
lightlab_add_conformance(wide-lines)
lightlab_add_conformance(polygon-offset)
lightlab_add_conformance(fog)
lightlab_add_conformance(polygon-offset-modes)
# polygon-offset-depths prints a hash of the depths each case leaves: Mesa's
# lines, and --reference spec's other than Mesa's on the quirks' lines.
lightlab_add_conformance(polygon-offset-depths OUTPUT quirk)
lightlab_add_conformance(phong-lists)
lightlab_add_conformance(ambient-emission)
lightlab_add_conformance(eight-lights)

# --- --set against the same change made in the source -------------------------
# tests/set/cases.txt: each case's changed program is built from its
# program's source (make-case.cmake), set-<case>: a demo, a textbook
# program or a conformance program.
# lightlab_source_cases(FILE PREFIX OUT_TARGETS): for each case of FILE
# (name | program | --set | from | to), the program's source with the
# change made, built as PREFIX-<case>.
function(lightlab_source_cases file prefix out_targets)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(READ ${file} cases)
  string(REPLACE ";" "<semicolon>" cases "${cases}")
  string(REGEX MATCHALL "[^\n]+" cases "${cases}")
  get_property(names GLOBAL PROPERTY LIGHTLAB_DEMO_NAMES)
  get_property(sources GLOBAL PROPERTY LIGHTLAB_DEMO_SOURCES)
  set(targets "")
  foreach(line IN LISTS cases)
    if(line MATCHES "^#")
      continue()
    endif()
    if(NOT line MATCHES "^([a-z0-9-]+) \\| ([a-z0-9-]+) \\| ")
      message(FATAL_ERROR "${file}: not 'name | program | --set | from | to': ${line}")
    endif()
    set(case ${CMAKE_MATCH_1})
    set(program ${CMAKE_MATCH_2})
    list(FIND names ${program} at)
    if(at GREATER_EQUAL 0)
      list(GET sources ${at} source)
    elseif(program IN_LIST LIGHTLAB_TEXTBOOK_PROGRAMS)
      set(source ${CMAKE_CURRENT_SOURCE_DIR}/textbook/${program}.c)
    elseif(program IN_LIST LIGHTLAB_CONFORMANCE_PROGRAMS)
      set(source ${CMAKE_CURRENT_SOURCE_DIR}/conformance/${program}.c)
    else()
      message(FATAL_ERROR "${file}: case ${case}: ${program} is neither a registered demo nor a "
                          "textbook or conformance program")
    endif()
    set(out ${CMAKE_CURRENT_BINARY_DIR}/${prefix}/${case}.c)
    add_custom_command(OUTPUT ${out}
      COMMAND ${CMAKE_COMMAND} -DCASES=${file} -DNAME=${case} -DSOURCE=${source} -DOUT=${out}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/set/make-case.cmake
      DEPENDS ${file} ${CMAKE_CURRENT_SOURCE_DIR}/set/make-case.cmake ${source}
      COMMENT "The ${case} case of ${file}: its program's source, changed")
    add_executable(${prefix}-${case} ${out})
    target_link_libraries(${prefix}-${case} PRIVATE lightlab::runtime m)
    list(APPEND targets ${prefix}-${case})
  endforeach()
  set(${out_targets} ${targets} PARENT_SCOPE)
endfunction()
set(LIGHTLAB_SET_CASES_FILE ${CMAKE_CURRENT_SOURCE_DIR}/set/cases.txt)
lightlab_source_cases(${LIGHTLAB_SET_CASES_FILE} set LIGHTLAB_SET_TARGETS)
get_property(set_demo_names GLOBAL PROPERTY LIGHTLAB_DEMO_NAMES)
add_executable(test_set test_set.cpp)
target_link_libraries(test_set PRIVATE lltest_support GTest::gtest_main)
target_compile_definitions(test_set PRIVATE LIGHTLAB_SET_CASES="${LIGHTLAB_SET_CASES_FILE}")
add_dependencies(test_set ${LIGHTLAB_SET_TARGETS} ${set_demo_names} ${LIGHTLAB_TEXTBOOK_PROGRAMS}
                 ${LIGHTLAB_CONFORMANCE_PROGRAMS})
add_test(NAME cli.set COMMAND $<TARGET_FILE:test_set>)
set_tests_properties(cli.set PROPERTIES LABELS cli COST 15)

# --- --shading phong: the highlight on each backend, and GL's own where Phong does not apply ---
add_executable(test_shading test_shading.cpp)
target_link_libraries(test_shading PRIVATE lltest_support GTest::gtest_main)
add_dependencies(test_shading materials flat-smooth lines-points unlit-constant)
add_test(NAME cli.shading COMMAND $<TARGET_FILE:test_shading>)
set_tests_properties(cli.shading PROPERTIES LABELS cli)

# --- lightlab-sweep: cells against builds of the changed source --------------
lightlab_source_cases(${CMAKE_CURRENT_SOURCE_DIR}/sweep/cases.txt sweep LIGHTLAB_SWEEP_TARGETS)
add_executable(test_sweep test_sweep.cpp)
target_link_libraries(test_sweep PRIVATE lltest_support GTest::gtest_main)
add_dependencies(test_sweep ${LIGHTLAB_SWEEP_TARGETS} lightlab-sweep materials)
add_test(NAME cli.sweep COMMAND $<TARGET_FILE:test_sweep>)
set_tests_properties(cli.sweep PROPERTIES LABELS cli)

# --- lightlab-figures with lists of its own: mistakes, diagrams, profiles ----
add_executable(test_figures test_figures.cpp)
target_link_libraries(test_figures PRIVATE lltest_support GTest::gtest_main)
add_dependencies(test_figures lightlab-figures materials spotlight mach-bands)
add_test(NAME cli.figures COMMAND $<TARGET_FILE:test_figures>)
set_tests_properties(cli.figures PROPERTIES LABELS cli)



# --- --explain: the numbers of every demo's explanations add up ----------------
add_executable(test_explain test_explain.cpp)
target_link_libraries(test_explain PRIVATE lltest_support)
foreach(name ${demo_names})
  add_dependencies(test_explain ${name})
  add_test(NAME explain.${name} COMMAND $<TARGET_FILE:test_explain> ${name})
  set_tests_properties(explain.${name} PROPERTIES LABELS demo)
endforeach()
# combined-terms (a figure's program) lights in object coordinates: a
# distant light under a rotated modelview, where the exact column's viewer
# direction is the modelview's third row, not (0, 0, 1).
add_dependencies(test_explain combined-terms)
add_test(NAME explain.combined-terms COMMAND $<TARGET_FILE:test_explain> combined-terms)
set_tests_properties(explain.combined-terms PROPERTIES LABELS demo)
# The same checks on fewer pixels, labelled cli so that ci/test-sanitize runs
# --explain's code under AddressSanitizer and UndefinedBehaviorSanitizer.
add_test(NAME cli.explain COMMAND $<TARGET_FILE:test_explain> transparency 2)
set_tests_properties(cli.explain PROPERTIES LABELS cli)

# --- conformance: every program on Mesa against the reference ----------------
add_executable(test_conformance test_conformance.cpp conformance_checks.cpp)
target_link_libraries(test_conformance PRIVATE lltest_support)
target_compile_definitions(test_conformance PRIVATE LIGHTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_conformance ${LIGHTLAB_CONFORMANCE_PROGRAMS} ${LIGHTLAB_TEXTBOOK_PROGRAMS})
get_property(figure_programs GLOBAL PROPERTY LIGHTLAB_FIGURE_PROGRAM_NAMES)
add_dependencies(test_conformance ${figure_programs})
foreach(p ${demo_names} ${LIGHTLAB_CONFORMANCE_PROGRAMS} ${LIGHTLAB_TEXTBOOK_PROGRAMS} ${figure_programs})
  if(p IN_LIST LIGHTLAB_CONFORMANCE_NO_PIXELS)
    continue()
  endif()
  foreach(config IN LISTS LIGHTLAB_MESA_CONFIGS)
    add_test(NAME conformance.${p}.${config} COMMAND $<TARGET_FILE:test_conformance> pixels ${p} ${config})
    set_tests_properties(conformance.${p}.${config} PROPERTIES LABELS conformance)
  endforeach()
endforeach()
# --shading phong: Mesa's per-pixel shading (lightlab's GLSL program) against
# the reference's, every program on llvmpipe through osmesa and egl; on
# softpipe the demos and the programs whose lighting terms the shader has
# beyond them (bounds and reasons: conformance_expected.h's kPhongExpected).
set(LIGHTLAB_PHONG_SOFTPIPE_PROGRAMS ${demo_names} ${figure_programs} local-viewer two-sided normalize-scale
    spot-cutoffs colored-lights color-material separate-specular fog clip-plane list-quadrics teapots phong-lists)
foreach(p ${demo_names} ${LIGHTLAB_CONFORMANCE_PROGRAMS} ${LIGHTLAB_TEXTBOOK_PROGRAMS} ${figure_programs})
  if(p IN_LIST LIGHTLAB_CONFORMANCE_NO_PIXELS)
    continue()
  endif()
  set(configs "")
  foreach(b ${LIGHTLAB_MESA_BACKENDS})
    list(APPEND configs ${b}-llvmpipe)
  endforeach()
  if(p IN_LIST LIGHTLAB_PHONG_SOFTPIPE_PROGRAMS)
    list(APPEND configs ${LIGHTLAB_HEADLESS}-softpipe)
  endif()
  foreach(config IN LISTS configs)
    add_test(NAME conformance.phong.${p}.${config} COMMAND $<TARGET_FILE:test_conformance> phong-pixels ${p} ${config})
    set_tests_properties(conformance.phong.${p}.${config} PROPERTIES LABELS conformance)
  endforeach()
endforeach()
add_test(NAME docs.readme-quirks COMMAND $<TARGET_FILE:test_conformance> readme-quirks)
# The house's sizes: no source file over 600 lines but data, no function
# over 80 (house_sizes.cpp says how it reads a function).
add_executable(house_sizes house_sizes.cpp)
file(GLOB_RECURSE LIGHTLAB_SOURCES CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
     ${PROJECT_SOURCE_DIR}/gl/*.cpp ${PROJECT_SOURCE_DIR}/gl/*.h
     ${PROJECT_SOURCE_DIR}/reference/*.cpp ${PROJECT_SOURCE_DIR}/reference/*.h
     ${PROJECT_SOURCE_DIR}/common/*.cpp ${PROJECT_SOURCE_DIR}/common/*.h ${PROJECT_SOURCE_DIR}/common/*.c
     ${PROJECT_SOURCE_DIR}/demos/*.c ${PROJECT_SOURCE_DIR}/bench/*.c ${PROJECT_SOURCE_DIR}/bench/*.cpp
     ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.h ${PROJECT_SOURCE_DIR}/tests/*.c
     ${PROJECT_SOURCE_DIR}/tests/*.inc)
add_test(NAME docs.sizes COMMAND house_sizes ${PROJECT_SOURCE_DIR} ${LIGHTLAB_SOURCES})
set_tests_properties(docs.sizes PROPERTIES LABELS unit)
# The README's counts (demos, figures, plots, diagrams, conformance programs).
add_test(NAME docs.readme-counts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme-counts.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.readme-counts PROPERTIES LABELS unit)
# docs/ARCHITECTURE.md's layer rules, read from the code.
add_test(NAME docs.architecture COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/architecture.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.architecture PROPERTIES LABELS demo)
set_tests_properties(docs.readme-quirks PROPERTIES LABELS unit)

# --- the reference's stages, in process ---------------------------------------
# --- the reference as a library: a program on lightlab_reference alone (no
# runtime, Mesa, GLUT or OpenImageIO) draws the whole build's pixels.
add_executable(reference-alone reference-alone/reference-alone.cpp)
target_link_libraries(reference-alone PRIVATE lightlab_reference)
target_compile_options(reference-alone PRIVATE -ffp-contract=off)
add_executable(lit-sphere reference-alone/lit-sphere.c)
target_link_libraries(lit-sphere PRIVATE lightlab::runtime)
target_compile_options(lit-sphere PRIVATE -ffp-contract=off)
add_test(NAME unit.reference-alone
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reference-alone/check.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                 ${CMAKE_BINARY_DIR}/test-output/reference-alone)
set_tests_properties(unit.reference-alone PROPERTIES LABELS unit)
add_dependencies(reference-alone lit-sphere lightlab-diff)

add_executable(test_reference test_reference.cpp)
target_link_libraries(test_reference PRIVATE lightlab_runtime GTest::gtest_main)
add_test(NAME unit.reference COMMAND $<TARGET_FILE:test_reference>)
set_tests_properties(unit.reference PROPERTIES LABELS unit)

# --- a GL call lightlab lacks is a build error that names it -----------------
# A GL 1.x call the reference lacks builds, runs on Mesa, refuses by name on
# the reference (test_cli's CliReference).
add_executable(uses-glTexImage2D missing/uses-glTexImage2D.c)
target_link_libraries(uses-glTexImage2D PRIVATE lightlab::runtime)
add_executable(uses-line-stipple missing/uses-line-stipple.c)
target_link_libraries(uses-line-stipple PRIVATE lightlab::runtime)
add_dependencies(test_cli uses-glTexImage2D uses-line-stipple text-lab)
add_executable(uses-glGenBuffers EXCLUDE_FROM_ALL missing/uses-glGenBuffers.c)
target_link_libraries(uses-glGenBuffers PRIVATE lightlab::runtime)
add_test(NAME cli.missing-gl-call
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DTARGET=uses-glGenBuffers -DSYMBOL=glGenBuffers
                 "-DSENTENCE=not in lightlab's GL, which is fixed-function GL 1.0 to 1.3"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/missing/check.cmake)
set_tests_properties(cli.missing-gl-call PROPERTIES LABELS cli)
add_executable(uses-glutCheckLoop EXCLUDE_FROM_ALL missing/uses-glutCheckLoop.c)
target_link_libraries(uses-glutCheckLoop PRIVATE lightlab::runtime)
add_test(NAME cli.missing-glut-call
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DTARGET=uses-glutCheckLoop -DSYMBOL=glutCheckLoop
                 "-DSENTENCE=not a freeglut 3.4 call, and lightlab's GLUT is freeglut 3.4's"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/missing/check.cmake)
set_tests_properties(cli.missing-glut-call PROPERTIES LABELS cli)

# --- hostile programs: what a program may do to the runtime -------------------
set(LIGHTLAB_HOSTILE_PROGRAMS exit-in-display exit-after-swap missing-glend clock-colour animated freeglut-events menu-calls never-swaps ta-warnings)
foreach(p ${LIGHTLAB_HOSTILE_PROGRAMS})
  add_executable(${p} hostile/${p}.c)
  target_link_libraries(${p} PRIVATE lightlab::runtime m)
endforeach()
# freeglut's callbacks and window calls in a real window, driven by xdotool.
if("glfw" IN_LIST LIGHTLAB_BACKENDS)
  find_program(XDOTOOL xdotool)
  if(NOT XDOTOOL)
    message(FATAL_ERROR "lightlab's tests drive a window with xdotool: install xdotool (ci/setup does)")
  endif()
  lightlab_xvfb(XVFB_WINDOW)
  add_test(NAME window.freeglut-events
           COMMAND ${XVFB_WINDOW} ${CMAKE_CURRENT_SOURCE_DIR}/window-events.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                   ${CMAKE_BINARY_DIR}/test-output/window-events)
  set_tests_properties(window.freeglut-events PROPERTIES LABELS demo)
  # GLUT's menus: they open in windows of their own, so xshot reads the screen.
  find_package(X11 REQUIRED)
  add_executable(xshot window/xshot.c)
  target_link_libraries(xshot PRIVATE X11::X11 PNG::PNG)
  lightlab_xvfb(XVFB_MENUS)  # a display of its own: it runs beside window.freeglut-events
  add_test(NAME window.menus
           COMMAND ${XVFB_MENUS} ${CMAKE_CURRENT_SOURCE_DIR}/window-menus.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                   ${CMAKE_BINARY_DIR}/test-output/window-menus)
  set_tests_properties(window.menus PROPERTIES LABELS demo)
  # The parameter panel (F1): keys sent, the window read back, compared with
  # the headless render of the --set line it prints.
  lightlab_xvfb(XVFB_PANEL)
  add_test(NAME window.panel
           COMMAND ${XVFB_PANEL} ${CMAKE_CURRENT_SOURCE_DIR}/window-panel.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                   ${CMAKE_BINARY_DIR}/test-output/window-panel)
  set_tests_properties(window.panel PROPERTIES LABELS demo)
  # --shading phong in a window: the GLSL program through GLFW's loader, the
  # reference's pixels (as on osmesa and egl).
  lightlab_xvfb(XVFB_PHONG)
  add_test(NAME window.phong COMMAND ${XVFB_PHONG} $<TARGET_FILE:test_conformance> phong-pixels materials glfw-llvmpipe)
  set_tests_properties(window.phong PROPERTIES LABELS demo)
  lightlab_xvfb(XVFB_WARNINGS)
  add_test(NAME window.warnings
           COMMAND ${XVFB_WARNINGS} ${CMAKE_CURRENT_SOURCE_DIR}/window-warnings.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                   ${CMAKE_BINARY_DIR}/test-output/window-warnings)
  set_tests_properties(window.warnings PROPERTIES LABELS demo)
endif()
add_executable(test_robust test_robust.cpp)
target_link_libraries(test_robust PRIVATE lltest_support PNG::PNG GTest::gtest_main)
add_dependencies(test_robust ${LIGHTLAB_HOSTILE_PROGRAMS} spotlight lightlab-diff)
add_test(NAME robust COMMAND $<TARGET_FILE:test_robust>)
set_tests_properties(robust PROPERTIES LABELS cli COST 20)

# --- absurd input: NaN, huge coordinates, out-of-range calls -----------------
# The first group prints a pixel summary (count, box, hash) per case; it must
# be the same on Mesa and on the reference. The second group (draw-arrays,
# read-pixels, solids) runs where Mesa itself crashes or reads outside the
# program's arrays: the reference alone must survive it, sanitizers included.
set(LIGHTLAB_ABSURD_SAME nan huge far-lines viewport errors inside nan-position nan-depth)
set(LIGHTLAB_ABSURD_SURVIVE draw-arrays read-pixels solids)
set(LIGHTLAB_ABSURD_SURVIVE_TARGETS "")
foreach(p ${LIGHTLAB_ABSURD_SAME} ${LIGHTLAB_ABSURD_SURVIVE})
  list(APPEND LIGHTLAB_ABSURD_SURVIVE_TARGETS absurd-${p})
  add_executable(absurd-${p} absurd/absurd-${p}.c)
  target_link_libraries(absurd-${p} PRIVATE lightlab::runtime m)
  add_dependencies(test_conformance absurd-${p})
endforeach()
foreach(p ${LIGHTLAB_ABSURD_SAME})
  if(osmesa IN_LIST LIGHTLAB_BACKENDS)
    add_test(NAME conformance.absurd-${p}.osmesa-llvmpipe
             COMMAND $<TARGET_FILE:test_conformance> same-output absurd-${p} osmesa-llvmpipe)
    set_tests_properties(conformance.absurd-${p}.osmesa-llvmpipe PROPERTIES LABELS conformance)
  elseif(p STREQUAL "huge" OR p STREQUAL "far-lines")
    # Without OSMesa nothing can check these two: CTest lists them as
    # skipped, with the reason, rather than as passed.
    add_test(NAME conformance.absurd-${p}.osmesa-llvmpipe
             COMMAND ${CMAKE_COMMAND} -E echo "not run: absurd-${p} compares the reference with OSMesa, which flushes denormals as the reference does; this Mesa has no OSMesa, and llvmpipe through EGL keeps them")
    set_tests_properties(conformance.absurd-${p}.osmesa-llvmpipe PROPERTIES LABELS conformance
                         SKIP_REGULAR_EXPRESSION "not run: ")
  endif()
  # Through EGL, llvmpipe keeps denormals where OSMesa flushes them: a clip
  # parameter of 1.5/1.6e38 survives and the huge triangles draw (measured,
  # Mesa 22.3). The reference follows OSMesa; those two are osmesa-only.
  if(NOT p STREQUAL "huge" AND NOT p STREQUAL "far-lines")
    add_test(NAME conformance.absurd-${p}.egl-llvmpipe
             COMMAND $<TARGET_FILE:test_conformance> same-output absurd-${p} egl-llvmpipe)
    set_tests_properties(conformance.absurd-${p}.egl-llvmpipe PROPERTIES LABELS conformance)
  endif()
endforeach()
add_dependencies(test_robust ${LIGHTLAB_ABSURD_SURVIVE_TARGETS})

# --- differential fuzzing: random programs, the reference against Mesa -------
add_executable(fuzz-player fuzz/player.cpp)
target_link_libraries(fuzz-player PRIVATE lightlab_runtime)
add_executable(lightlab-fuzz fuzz/fuzz.cpp fuzz/generate.cpp)
target_link_libraries(lightlab-fuzz PRIVATE lightlab_runtime lightlab_internals)
target_compile_definitions(lightlab-fuzz PRIVATE LIGHTLAB_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(lightlab-fuzz fuzz-player)

# --- the conformance report: made from this run's results, opened in headless
# Chromium (every image loads, no console error), after every conformance test
find_program(CHROMIUM chromium)
if(NOT CHROMIUM)
  message(FATAL_ERROR "lightlab's tests open the conformance report in headless Chromium: install chromium")
endif()
get_property(_tests DIRECTORY PROPERTY TESTS)
set(_conformance_tests "")
foreach(t ${_tests})
  if(t MATCHES "^conformance\\.")
    list(APPEND _conformance_tests ${t})
  endif()
endforeach()
add_test(NAME docs.report COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(docs.report PROPERTIES LABELS demo DEPENDS "${_conformance_tests}")

# --- differential fuzzing in every test run: 300 seeds of pixels (about 17 s
# on one core) and 300 with invalid calls, where the glGetError answers and
# state dumps must be Mesa's too (about 15 s). ci/fuzz N runs more; the first
# 10000 give 11 known differing seeds, all the Mesa bug that
# tests/conformance/two-sided-color-material.c keeps (none among these 300).
add_test(NAME fuzz.seeds-1-300
         COMMAND $<TARGET_FILE:lightlab-fuzz> --seeds 1-300 --out ${CMAKE_BINARY_DIR}/test-output/fuzz)
set_tests_properties(fuzz.seeds-1-300 PROPERTIES LABELS fuzz COST 40)
add_test(NAME fuzz.errors-1-300
         COMMAND $<TARGET_FILE:lightlab-fuzz> --errors --seeds 1-300 --out ${CMAKE_BINARY_DIR}/test-output/fuzz-errors)
set_tests_properties(fuzz.errors-1-300 PROPERTIES LABELS fuzz COST 40)
# The same random programs under --shading phong (Mesa's GLSL program against
# light_vertex per fragment): seeds 1-100 must all give the reference's
# pixels (about 15 s). Of seeds 1-300, 3 differ, all known: 182 and 205 draw
# one face filled and the other as lines or points (the lines shaded per
# fragment on Mesa: 41 and 4 pixels), 199 one pixel by 1 LSB (a sum within
# an ulp of a half-integer).
add_test(NAME fuzz.phong-seeds-1-100
         COMMAND $<TARGET_FILE:lightlab-fuzz> --shading phong --seeds 1-100 --out ${CMAKE_BINARY_DIR}/test-output/fuzz-phong)
set_tests_properties(fuzz.phong-seeds-1-100 PROPERTIES LABELS fuzz COST 15)
# The fuzzer can fail: against --reference spec (no Mesa quirks) seeds 1-20
# must differ somewhere (measured: 2 of them, seeds 1 and 12, shrunk to 3 and
# 2 calls: a glMaterial before glEnable(GL_COLOR_MATERIAL), a glLightf of a
# vector parameter). A fuzzer that compared nothing would pass the tests above.
add_test(NAME fuzz.errors-spec-differs
         COMMAND $<TARGET_FILE:lightlab-fuzz> --errors --reference spec --seeds 1-20
                 --out ${CMAKE_BINARY_DIR}/test-output/fuzz-errors-spec)
set_tests_properties(fuzz.errors-spec-differs PROPERTIES LABELS fuzz PASS_REGULAR_EXPRESSION "\n[1-9][0-9]* passed, [1-9][0-9]* failed")
