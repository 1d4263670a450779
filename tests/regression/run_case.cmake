# One regression-tier check (tests/regression/README.md): run a case into WORK, then compare its final
# fields with the stored reference. Called by CTest:
#   cmake -DFREEFLIGHT=... -DDECK=...            (a deck: `freeflight run DECK --output WORK --force`)
#         -DVORTEX=... -DVORTEX_ARGS="..."       (or the vortex driver: `regression_vortex WORK ARGS`)
#         -DCOMPARE=... -DREFERENCE=... -DCOMPARE_ARGS="--rtol R --atol A ..." -DWORK=...
#         -DEXPECT=pass|fail -P run_case.cmake
# EXPECT=fail: the run must succeed and the comparison must report a difference (exit 1, not an error):
# the check that a physics change is caught.
file(REMOVE_RECURSE ${WORK})
if(DEFINED DECK)
  execute_process(COMMAND ${FREEFLIGHT} run ${DECK} --output ${WORK} --force RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE out)
else()
  separate_arguments(vortex_args UNIX_COMMAND "${VORTEX_ARGS}")
  execute_process(COMMAND ${VORTEX} ${WORK} ${vortex_args} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE out)
endif()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the run failed (exit ${rc}):\n${out}")
endif()
separate_arguments(compare_args UNIX_COMMAND "${COMPARE_ARGS}")
execute_process(COMMAND ${COMPARE} --run ${WORK} --reference ${REFERENCE} ${compare_args} RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE out)
message("${out}")
if(EXPECT STREQUAL "fail")
  if(NOT rc EQUAL 1)
    message(FATAL_ERROR "expected the comparison to find a difference (exit 1), got exit ${rc}")
  endif()
  message("as expected, the comparison failed: the tolerances catch this change")
elseif(NOT rc EQUAL 0)
  message(FATAL_ERROR "the run differs from the reference (exit ${rc}); if the change was meant to change "
                      "answers, regenerate: make regression-refs (tests/regression/README.md)")
endif()
