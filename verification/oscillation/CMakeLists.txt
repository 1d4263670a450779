# Forced pitch oscillation of a flat plate at Mach 2 (issue 8): C_m_alpha and C_m_q + C_m_alpha_dot from
# the in-phase and out-of-phase moment against linearised supersonic theory. The example deck runs in CI,
# a grid twice as fine and half the frequency in make verify.
add_executable(verify_oscillation verify_oscillation.cpp)
target_link_libraries(verify_oscillation PRIVATE freeflight::case freeflight::coupling GTest::gtest
                                                 GTest::gtest_main)
target_compile_definitions(verify_oscillation PRIVATE FREEFLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME verification.oscillation.theory COMMAND verify_oscillation
                                                      --gtest_filter=HarmonicFit.*:FlatPlatePitch.LinearTheory*)
add_test(NAME verification.oscillation.example COMMAND verify_oscillation --gtest_filter=FlatPlatePitch.ExampleDeck)
add_test(NAME verification.oscillation.fine COMMAND verify_oscillation
                                                    --gtest_filter=FlatPlatePitch.FinerGrid:FlatPlatePitch.LowerFrequency)
set_tests_properties(verification.oscillation.theory verification.oscillation.example PROPERTIES LABELS verification)
set_tests_properties(verification.oscillation.fine PROPERTIES LABELS "verification;slow" TIMEOUT 1800)
