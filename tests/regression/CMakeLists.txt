# The regression tier (README.md in this folder): a few real runs compared with stored reference fields
# within tolerances, label "regression" (run by make test). References: make regression-refs.
add_library(regression_fields STATIC solution_file.cpp field_compare.cpp)
target_link_libraries(regression_fields PUBLIC freeflight::core)
target_include_directories(regression_fields PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(regression_compare regression_compare.cpp)
target_link_libraries(regression_compare PRIVATE regression_fields freeflight::grid freeflight::io)

add_executable(regression_vortex regression_vortex.cpp ${PROJECT_SOURCE_DIR}/verification/vortex/isentropic_vortex.cpp)
target_include_directories(regression_vortex PRIVATE ${PROJECT_SOURCE_DIR}/verification/vortex)
target_link_libraries(regression_vortex PRIVATE freeflight::flow freeflight::grid freeflight::io)

set(regression_reference ${CMAKE_CURRENT_SOURCE_DIR}/reference)
set(regression_work ${CMAKE_CURRENT_BINARY_DIR}/work)

# regression_case(NAME CASE REF [DECK deck | VORTEX "args"] EXPECT pass|fail COMPARE "--rtol ...")
function(regression_case name)
  cmake_parse_arguments(ARG "" "REF;DECK;VORTEX;EXPECT;COMPARE" "" ${ARGN})
  if(ARG_DECK)
    set(run -DFREEFLIGHT=$<TARGET_FILE:freeflight> -DDECK=${CMAKE_CURRENT_SOURCE_DIR}/cases/${ARG_DECK})
  else()
    set(run -DVORTEX=$<TARGET_FILE:regression_vortex> "-DVORTEX_ARGS=${ARG_VORTEX}")
  endif()
  add_test(NAME regression.${name}
           COMMAND ${CMAKE_COMMAND} ${run} -DCOMPARE=$<TARGET_FILE:regression_compare>
                   -DREFERENCE=${regression_reference}/${ARG_REF} "-DCOMPARE_ARGS=${ARG_COMPARE}"
                   -DWORK=${regression_work}/${name} -DEXPECT=${ARG_EXPECT} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
  # One thread: the references are the one-thread lexicographic path's answers.
  set_tests_properties(regression.${name} PROPERTIES LABELS regression TIMEOUT 120 ENVIRONMENT "OMP_NUM_THREADS=1")
endfunction()

# The cases (cases/*.toml, the vortex driver) and their tolerances (case_tolerances.hpp, shared with the
# perturbation tests). Each case's reference is checked three ways: the case itself must pass; run with
# the red-black smoother (another iteration to the same answer) it must pass too; run with the minmod
# limiter (another discretisation) it must fail. The free stream is exact: no limiter changes it, so the
# perturbation tests show that it fails at 1e-10.
foreach(case ramp cylinder overset)
  regression_case(${case} REF ${case} DECK ${case}.toml EXPECT pass COMPARE "--case ${case}")
  regression_case(${case}_red_black REF ${case} DECK ${case}_red_black.toml EXPECT pass COMPARE "--case ${case}")
  regression_case(${case}_minmod REF ${case} DECK ${case}_minmod.toml EXPECT fail COMPARE "--case ${case}")
endforeach()
regression_case(freestream REF freestream DECK freestream.toml EXPECT pass COMPARE "--case freestream")
regression_case(vortex REF vortex VORTEX "" EXPECT pass COMPARE "--case vortex")
regression_case(vortex_red_black REF vortex VORTEX "--smoother red_black" EXPECT pass COMPARE "--case vortex")
regression_case(vortex_minmod REF vortex VORTEX "--limiter minmod" EXPECT fail COMPARE "--case vortex")

# The comparison itself: the reader, the tolerance rule, the worst point, and each stored reference
# perturbed by round-off (passes) and by a physics-sized bump (fails).
add_executable(test_regression test_field_compare.cpp)
target_link_libraries(test_regression PRIVATE regression_fields freeflight::io GTest::gtest GTest::gtest_main)
target_compile_definitions(test_regression PRIVATE REGRESSION_REFERENCE_DIR="${regression_reference}")
gtest_discover_tests(test_regression TEST_PREFIX regression. PROPERTIES LABELS regression DISCOVERY_TIMEOUT 60)
