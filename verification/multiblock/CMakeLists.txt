# Many blocks in one run (issue 13): the ramp as one block, six blocks (rotated and flipped) and split
# pieces must agree; the cylinder O-grid and the sphere with polar axes preserve a free stream; the
# cylinder's surface pressure is symmetric and its entropy error converges at second order.
add_executable(verify_multiblock multiblock_ramp.cpp)
target_link_libraries(verify_multiblock PRIVATE freeflight::case freeflight::coupling GTest::gtest
                                                GTest::gtest_main)
target_compile_definitions(verify_multiblock PRIVATE FREEFLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME verification.multiblock.ramp COMMAND verify_multiblock --gtest_filter=MultiblockRamp.*)
set_tests_properties(verification.multiblock.ramp PROPERTIES LABELS verification)

add_executable(verify_curved cylinder_sphere.cpp)
target_link_libraries(verify_curved PRIVATE freeflight::coupling GTest::gtest GTest::gtest_main)
add_test(NAME verification.multiblock.freestream COMMAND verify_curved --gtest_filter=CurvedFreeStream.*)
add_test(NAME verification.multiblock.cylinder COMMAND verify_curved --gtest_filter=CylinderFlow.Surface*)
add_test(NAME verification.multiblock.cylinder_order COMMAND verify_curved --gtest_filter=CylinderFlow.Entropy*)
set_tests_properties(verification.multiblock.freestream verification.multiblock.cylinder PROPERTIES
                     LABELS verification)
set_tests_properties(verification.multiblock.cylinder_order PROPERTIES LABELS "verification;slow" TIMEOUT 1800)
