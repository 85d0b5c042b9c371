# ctest cli.missing-gl-call: building a program that calls a GL function
# lightlab lacks must fail, with lightlab's sentence naming the function and
# what lightlab covers, and the linker's own line naming it too.
#   cmake -DBUILD=<build dir> -DTARGET=<target> -DSYMBOL=<name> -DSENTENCE=<regex> -P check.cmake
# (SENTENCE: what lightlab's line says after "lightlab: <name>: ").
execute_process(COMMAND ${CMAKE_COMMAND} --build "${BUILD}" --target ${TARGET}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(rc EQUAL 0)
  message(FATAL_ERROR "${TARGET} built, but it calls ${SYMBOL}, which lightlab does not have")
endif()
if(NOT all MATCHES "undefined reference to .${SYMBOL}'")
  message(FATAL_ERROR "the link did not fail on ${SYMBOL}:\n${all}")
endif()
if(NOT all MATCHES "lightlab: ${SYMBOL}: ${SENTENCE}")
  message(FATAL_ERROR "no lightlab sentence for ${SYMBOL} (lightlab-link-hint):\n${all}")
endif()
message(STATUS "${TARGET}: the link fails on ${SYMBOL}, with lightlab's sentence")
