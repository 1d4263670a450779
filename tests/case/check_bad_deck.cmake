# Runs `freeflight check DECK` in the deck's folder and requires exit code 2 and, on stderr, exactly
# the message given on the deck's first line as "# expect: <message>" (prefixed by "error: ").
# Also requires that nothing was written next to the deck.
get_filename_component(dir ${DECK} DIRECTORY)
get_filename_component(name ${DECK} NAME)
get_filename_component(stem ${DECK} NAME_WE)
file(STRINGS ${DECK} first LIMIT_COUNT 1)
string(REGEX REPLACE "^# expect: " "" expected "${first}")
execute_process(COMMAND ${FREEFLIGHT} check ${name} WORKING_DIRECTORY ${dir}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(STRIP "${err}" err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "exit code ${rc}, expected 2\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT err STREQUAL "error: ${expected}")
  message(FATAL_ERROR "message differs\n  got:      ${err}\n  expected: error: ${expected}")
endif()
if(EXISTS ${dir}/${stem}-results)
  message(FATAL_ERROR "check wrote ${dir}/${stem}-results")
endif()
