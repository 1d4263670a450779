# Assertions the command-line test scripts share (included by cli_behaviour.cmake, cli_results_folder.cmake
# and run_safety.cmake; each sets WORK, the scratch folder the commands run in).

# Runs ARGN in WORK and fails unless it exits `expected_rc`; with FAIL_ON_INTERNAL_ERROR set, also when it
# reports an internal error. Leaves its output in last_out and last_err.
function(expect_run expected_rc)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL expected_rc)
    message(FATAL_ERROR "`${ARGN}` exited ${rc}, expected ${expected_rc}\nstdout: ${out}\nstderr: ${err}")
  endif()
  if(FAIL_ON_INTERNAL_ERROR AND "${err}" MATCHES "internal error")
    message(FATAL_ERROR "`${ARGN}` reported an internal error:\n${err}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
  set(last_err "${err}" PARENT_SCOPE)
endfunction()

function(expect_contains text pattern)
  string(FIND "${text}" "${pattern}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected to find \"${pattern}\" in:\n${text}")
  endif()
endfunction()

function(expect_exists path)
  if(NOT EXISTS ${WORK}/${path})
    message(FATAL_ERROR "${path} is gone: ${ARGN}")
  endif()
endfunction()

function(expect_missing path)
  if(EXISTS ${WORK}/${path})
    message(FATAL_ERROR "${path} was written: ${ARGN}")
  endif()
endfunction()
