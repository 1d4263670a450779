# Order of accuracy: the isentropic vortex convected across a translating, rotating periodic box (BDF2).
add_executable(verify_vortex vortex_order.cpp isentropic_vortex.cpp)
target_link_libraries(verify_vortex PRIVATE freeflight::flow freeflight::grid GTest::gtest GTest::gtest_main)
add_test(NAME verification.vortex.order COMMAND verify_vortex --gtest_filter=VortexOrder.RoeThreeGrids)
set_tests_properties(verification.vortex.order PROPERTIES LABELS verification)
add_test(NAME verification.vortex.order_fine COMMAND verify_vortex --gtest_filter=VortexOrder.RoeFinerGrids)
add_test(NAME verification.vortex.order_steger_warming
         COMMAND verify_vortex --gtest_filter=VortexOrder.StegerWarmingThreeGrids)
set_tests_properties(verification.vortex.order_fine verification.vortex.order_steger_warming
                     PROPERTIES LABELS slow)

