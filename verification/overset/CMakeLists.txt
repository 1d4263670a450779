# Overset assembly verification (issue 9): decks of this folder run through deck::load_case and
# coupling::run_flow (verify_overset.cpp). CI (label verification): the free stream, the coarse ramp
# patch, cylinder and vortex; make verify (label slow): the finer ones and the vortex's order.
add_executable(verify_overset verify_overset.cpp overset_cases.cpp)
target_link_libraries(verify_overset PRIVATE ramp_shock_measure freeflight::case freeflight::coupling GTest::gtest
                                             GTest::gtest_main)
target_include_directories(verify_overset PRIVATE ${PROJECT_SOURCE_DIR}/verification/vortex)
target_compile_definitions(verify_overset PRIVATE FREEFLIGHT_OVERSET_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                                                  FREEFLIGHT_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/verification/reference")

function(overset_test name filter label)
  add_test(NAME verification.overset.${name} COMMAND verify_overset --gtest_filter=${filter})
  set_tests_properties(verification.overset.${name} PROPERTIES LABELS ${label} ENVIRONMENT OMP_NUM_THREADS=1)
endfunction()

overset_test(harness OversetHarness.* verification)
overset_test(freestream_fixed OversetFreeStream.FixedCubeTurned30Degrees verification)
overset_test(freestream_moving OversetFreeStream.TranslatingRotatingInnerBox verification)
overset_test(ramp OversetRamp.PatchAcrossTheShockCi verification)
overset_test(cylinder OversetCylinder.SurfacePressureAgainstTheOGridAloneCi verification)
overset_test(cylinder_pair OversetCylinder.PinnedTranslatingPairCi verification)
overset_test(restart OversetCylinder.TranslatingRestartIsBitForBit verification)
overset_test(vortex_single OversetVortex.SingleGridReference verification)
overset_test(vortex OversetVortex.CoarseBackgroundFinerMovingBoxCi verification)
overset_test(ramp_fine OversetRamp.PatchAcrossTheShockFine slow)
overset_test(cylinder_fine OversetCylinder.SurfacePressureAgainstTheOGridAloneFine slow)
overset_test(cylinder_pair_fine OversetCylinder.PinnedTranslatingPairFine slow)
overset_test(vortex_order OversetVortex.OrderOnThreeLevels slow)
set_tests_properties(verification.overset.ramp_fine verification.overset.cylinder_fine
                     verification.overset.cylinder_pair_fine verification.overset.vortex_order PROPERTIES TIMEOUT 7200)
