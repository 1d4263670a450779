# Pinned vs translating (issue 8): the same body on the same pose history in both modes of frame C must
# give the same loads to round-off.
add_executable(verify_frames verify_frames.cpp)
target_link_libraries(verify_frames PRIVATE freeflight::case freeflight::coupling GTest::gtest GTest::gtest_main)
target_compile_definitions(verify_frames PRIVATE FREEFLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME verification.frames.pinned_translating COMMAND verify_frames)
set_tests_properties(verification.frames.pinned_translating PROPERTIES LABELS verification)
