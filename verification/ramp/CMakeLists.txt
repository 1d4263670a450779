# Supersonic compression ramp (issue 3, thesis §3.2): the shock in three frames, and the OpenFOAM peer.
add_library(ramp_shock_measure STATIC shock_measure.cpp)
target_link_libraries(ramp_shock_measure PUBLIC freeflight::flow)
target_include_directories(ramp_shock_measure PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(verify_ramp verify_ramp.cpp)
target_link_libraries(verify_ramp PRIVATE ramp_shock_measure freeflight::case freeflight::coupling GTest::gtest
                                          GTest::gtest_main)
target_compile_definitions(verify_ramp PRIVATE FREEFLIGHT_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/verification/reference"
                                               FREEFLIGHT_RAMP_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# CI: the exact values and the three frames on a 99 x 25 x 2 grid. make verify: the 199 x 50 x 11 grid
# and the OpenFOAM peer's 199 x 50 x 1 grid.
add_test(NAME verification.ramp.exact COMMAND verify_ramp --gtest_filter=RampExact.*)
add_test(NAME verification.ramp.ci COMMAND verify_ramp --gtest_filter=RampCi.*)
add_test(NAME verification.ramp.full COMMAND verify_ramp --gtest_filter=RampFull.*)
add_test(NAME verification.ramp.peer COMMAND verify_ramp --gtest_filter=RampPeer.*)
set_tests_properties(verification.ramp.exact verification.ramp.ci PROPERTIES LABELS verification)
set_tests_properties(verification.ramp.full verification.ramp.peer PROPERTIES LABELS slow)
set_tests_properties(verification.ramp.full PROPERTIES TIMEOUT 7200)
# One thread: the OpenMP loops run over k-planes (2, 11 and 1 of them here) while the sweeps are serial,
# so a second thread buys little and, on a shared 2-core machine, costs (the CI case took 62 s with 2
# threads against 28 s with 1); the peer comparison is serial against serial.
set_tests_properties(verification.ramp.exact verification.ramp.ci verification.ramp.full verification.ramp.peer
                     PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
