# ctest student.installed: lightlab installed (cmake --install) and used as a
# prebuilt library, the two ways a student builds without lightlab's source:
# gcc with pkg-config, and a CMake project with find_package(lightlab). Both
# build the README's red-cone example and unchanged.c (a freeglut program
# that includes <GL/glut.h> and <GL/glu.h>, unedited), which must draw what
# the in-tree builds of them draw (the same pixels, osmesa); and the
# <GL/glut.h> the compiler takes must be the installed lightlab's. The
# find_package project names a figure list of its own, which the installed
# lightlab-figures renders.
#   cmake -DBUILD=<lightlab build> -DSRC=<lightlab source> -DWORK=<dir> -DCC=<cc> -P run.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${WORK}/prefix"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "cmake --install failed:\n${out}\n${err}")
endif()
foreach(f include/lightlab/glut.h lib/liblightlab.a lib/lightlab/liblightlab-oiio.so lib/pkgconfig/lightlab.pc
          lib/cmake/lightlab/lightlabConfig.cmake lib/cmake/lightlab/lightlab-registry.cmake bin/lightlab-diff
          bin/lightlab-figures bin/lightlab-sweep)
  if(NOT EXISTS "${WORK}/prefix/${f}")
    message(FATAL_ERROR "cmake --install did not install ${f}")
  endif()
endforeach()

# 1: gcc red-cone.c $(pkg-config --cflags --libs lightlab)
set(ENV{PKG_CONFIG_PATH} "${WORK}/prefix/lib/pkgconfig")
execute_process(COMMAND pkg-config --cflags --libs lightlab RESULT_VARIABLE rc OUTPUT_VARIABLE flags
                ERROR_VARIABLE err OUTPUT_STRIP_TRAILING_WHITESPACE)
if(rc)
  message(FATAL_ERROR "pkg-config --cflags --libs lightlab failed: ${err}")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
foreach(prog red-cone:student/red-cone.c unchanged:install/unchanged.c)
  string(REPLACE ":" ";" prog "${prog}")
  list(GET prog 0 name)
  list(GET prog 1 source)
  execute_process(COMMAND ${CC} "${SRC}/tests/${source}" ${flags} -o "${WORK}/${name}-gcc"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc)
    message(FATAL_ERROR "cc ${source} $(pkg-config --cflags --libs lightlab) failed:\n${out}\n${err}")
  endif()
endforeach()
# A call lightlab lacks: the link fails with the installed lightlab's sentence.
execute_process(COMMAND ${CC} "${SRC}/tests/missing/uses-glGenBuffers.c" ${flags} -o "${WORK}/missing"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "lightlab: glGenBuffers: not in lightlab's GL")
  message(FATAL_ERROR "linking a glGenBuffers program against the installed lightlab (${rc}):\n${out}\n${err}")
endif()
# The headers an unchanged program gets are the installed lightlab's, not
# freeglut's or libGLU's (which may be on this machine too).
execute_process(COMMAND ${CC} -E -H "${SRC}/tests/install/unchanged.c" ${flags}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE headers)
foreach(h GL/glut.h GL/glu.h)
  string(REGEX MATCH "\\. [^\n]*/${h}" first "${headers}")
  if(NOT first MATCHES "${WORK}/prefix/[^ ]*include/lightlab/compat/${h}")
    message(FATAL_ERROR "unchanged.c's <${h}> is not the installed lightlab's: ${first}")
  endif()
endforeach()

# 2: find_package(lightlab) + lightlab_add_demo
file(WRITE "${WORK}/project/CMakeLists.txt"
"cmake_minimum_required(VERSION 3.16)\nproject(my_lighting C)\nfind_package(lightlab REQUIRED)\n"
"lightlab_add_demo(red-cone \"${SRC}/tests/student/red-cone.c\")\n"
"lightlab_add_demo(unchanged \"${SRC}/tests/install/unchanged.c\")\n"
"lightlab_figure_list(\"${SRC}/tests/install/figures.txt\")\n")
execute_process(COMMAND ${CMAKE_COMMAND} -S "${WORK}/project" -B "${WORK}/project/build"
                        -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "configuring a find_package(lightlab) project failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK}/project/build"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "building the find_package(lightlab) project failed:\n${out}\n${err}")
endif()

# Each draws the in-tree program's pixels; the installed lightlab-diff says so.
foreach(name red-cone unchanged)
  execute_process(COMMAND "${BUILD}/bin/${name}-intree" --backend ${HEADLESS} --output "${WORK}/intree.png"
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(rc)
    message(FATAL_ERROR "the in-tree ${name} failed: ${err}")
  endif()
  foreach(p "${WORK}/${name}-gcc" "${WORK}/project/build/bin/${name}")
    execute_process(COMMAND "${p}" --backend ${HEADLESS} --output "${WORK}/out.png" RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(rc)
      message(FATAL_ERROR "${p} failed (${rc}): ${err}")
    endif()
    execute_process(COMMAND "${WORK}/prefix/bin/lightlab-diff" "${WORK}/intree.png" "${WORK}/out.png"
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(rc)
      message(FATAL_ERROR "${p}'s image is not the in-tree program's:\n${out}\n${err}")
    endif()
  endforeach()
endforeach()
# 3: the project's figures, with the installed lightlab-figures and the
# project's own registry (its programs and its list), and ci/render-figures
# on the project's build.
file(READ "${WORK}/project/build/figure-programs.txt" registry)
foreach(want "red-cone|${SRC}/tests/student/red-cone.c|${WORK}/project/build/bin/red-cone"
             "list|${SRC}/tests/install/figures.txt")
  string(FIND "${registry}" "${want}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the project's figure-programs.txt lacks '${want}':\n${registry}")
  endif()
endforeach()
execute_process(COMMAND "${WORK}/prefix/bin/lightlab-figures" --programs "${WORK}/project/build/figure-programs.txt"
                        --out "${WORK}/figures"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "the installed lightlab-figures on the project failed (${rc}):\n${out}\n${err}")
endif()
foreach(f red-cone.png unchanged.png red-cone-lights.png red-cone-vectors.png red-cone-vectors.svg
          red-cone-vectors.pdf snell.png snell.pdf manifest.json index.html)
  if(NOT EXISTS "${WORK}/figures/${f}")
    message(FATAL_ERROR "the installed lightlab-figures did not write ${f}:\n${out}")
  endif()
endforeach()
file(READ "${WORK}/figures/manifest.json" manifest)
string(REGEX MATCHALL "\"file\": " files "${manifest}")
list(LENGTH files n)
if(NOT n EQUAL 5)
  message(FATAL_ERROR "the project's manifest lists ${n} figures, not its 2 programs and 3 list figures")
endif()
execute_process(COMMAND "${SRC}/ci/render-figures" "${WORK}/project/build" "${WORK}/render-figures"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc OR NOT EXISTS "${WORK}/render-figures/contact-sheet.png")
  message(FATAL_ERROR "ci/render-figures on the project's build failed (${rc}):\n${out}\n${err}")
endif()
message(STATUS "installed lightlab: gcc + pkg-config and find_package(lightlab) build red-cone and the "
               "unchanged freeglut program, with the in-tree pixels; the installed lightlab-figures "
               "renders the project's figures and ci/render-figures its programs")
