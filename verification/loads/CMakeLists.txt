# Surface loads against exact answers (issue 8): the ramp's and the wedge's wall force against the exact
# oblique shock, d'Alembert's zero drag on the cylinder. CI: two grids each; make verify: three.
add_executable(verify_loads verify_loads.cpp)
target_link_libraries(verify_loads PRIVATE ramp_shock_measure freeflight::coupling GTest::gtest GTest::gtest_main)
add_test(NAME verification.loads.ramp COMMAND verify_loads --gtest_filter=RampLoads.*:WedgeLoads.*)
add_test(NAME verification.loads.cylinder COMMAND verify_loads --gtest_filter=DAlembert.*)
add_test(NAME verification.loads.ramp_fine COMMAND verify_loads --gtest_filter=RampLoadsFine.*:WedgeLoadsFine.*)
add_test(NAME verification.loads.cylinder_fine COMMAND verify_loads --gtest_filter=DAlembertFine.*)
set_tests_properties(verification.loads.ramp verification.loads.cylinder PROPERTIES LABELS verification)
set_tests_properties(verification.loads.ramp_fine verification.loads.cylinder_fine PROPERTIES LABELS slow
                     TIMEOUT 3600)
set_tests_properties(verification.loads.ramp verification.loads.cylinder verification.loads.ramp_fine
                     verification.loads.cylinder_fine PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
