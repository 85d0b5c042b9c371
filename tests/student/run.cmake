# ctest student.add_subdirectory: configure, build and run the worked example
# of the README in a fresh build directory, as a student would.
#   cmake -DLIGHTLAB_DIR=<src> -DWORK=<dir> -DOIIOTOOL=<oiiotool> -P run.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
# None (no flags: -O0, no debug information): what this checks (the project
# configures, builds, runs, draws a red cone and writes a TIFF through the
# plugin) depends on neither, -O0 compiles lightlab in about half Release's
# time, and leaving out -g took the test from 42 s to 37 s here.
execute_process(COMMAND ${CMAKE_COMMAND} -S "${LIGHTLAB_DIR}/tests/student" -B "${WORK}/build"
                        -DLIGHTLAB_DIR=${LIGHTLAB_DIR} -DCMAKE_BUILD_TYPE=None
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "configuring the student project failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK}/build" --target red-cone -j2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "building red-cone failed:\n${out}\n${err}")
endif()
execute_process(COMMAND "${WORK}/build/bin/red-cone" --backend ${HEADLESS} --output "${WORK}/red-cone.png"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "red-cone failed (${rc}): ${err}")
endif()
# The image is 400x400 and the cone is red: the centre pixel's red channel
# dominates (the light's diffuse is (1, 0.2, 0.2)).
execute_process(COMMAND ${OIIOTOOL} --info "${WORK}/red-cone.png"
                OUTPUT_VARIABLE info)
if(NOT info MATCHES "400 x  ?400")
  message(FATAL_ERROR "red-cone.png is not 400x400: ${info}")
endif()
execute_process(COMMAND ${OIIOTOOL} "${WORK}/red-cone.png" --crop 1x1+200+220 --printstats
                OUTPUT_VARIABLE stats)
string(REGEX MATCH "Stats Avg: ([0-9.]+) ([0-9.]+) ([0-9.]+)" m "${stats}")
if(NOT m OR CMAKE_MATCH_1 LESS_EQUAL CMAKE_MATCH_2)
  message(FATAL_ERROR "red-cone.png's centre is not red: ${stats}")
endif()
# Other formats go through the OpenImageIO plugin, built in the student's
# own tree beside the program: a TIFF is written and is 400x400 too.
execute_process(COMMAND "${WORK}/build/bin/red-cone" --backend ${HEADLESS} --output "${WORK}/red-cone.tif"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "red-cone --output red-cone.tif failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${OIIOTOOL} --info "${WORK}/red-cone.tif" OUTPUT_VARIABLE info)
if(NOT info MATCHES "400 x  ?400")
  message(FATAL_ERROR "red-cone.tif is not 400x400: ${info}")
endif()
# The project's registry is its own programs': written when CMake
# generates, after the project's lightlab_add_demo lines (it was empty when
# lightlab wrote it while add_subdirectory read lightlab).
file(READ "${WORK}/build/demos.txt" demos)
if(NOT demos STREQUAL "red-cone\n")
  message(FATAL_ERROR "the student project's demos.txt is '${demos}', not its one program red-cone")
endif()
file(READ "${WORK}/build/figure-programs.txt" registry)
if(NOT registry MATCHES "^red-cone\\|[^|]*/red-cone.c\\|${WORK}/build/bin/red-cone\n$")
  message(FATAL_ERROR "the student project's figure-programs.txt is '${registry}'")
endif()
message(STATUS "student project: built and rendered red-cone.png (centre RGB ${CMAKE_MATCH_1} ${CMAKE_MATCH_2} ${CMAKE_MATCH_3})")
