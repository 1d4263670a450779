# NASA 6-DOF check cases 1-3 (NASA/TM-2015-218675, atmospheric cases; data in verification/reference/nesc):
# 30 s of flight compared every second with the published histories.
add_executable(verify_nesc nesc_check_cases.cpp)
target_link_libraries(verify_nesc PRIVATE freeflight::coupling GTest::gtest GTest::gtest_main)
target_compile_definitions(verify_nesc PRIVATE FREEFLIGHT_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/verification/reference")
foreach(case 1 2 3)
  add_test(NAME verification.nesc.case${case} COMMAND verify_nesc --gtest_filter=*Case${case}*)
  set_tests_properties(verification.nesc.case${case} PROPERTIES LABELS verification)
endforeach()
