add_library(rs_test_support STATIC test_support.cpp)
target_include_directories(rs_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rs_test_support PUBLIC rs_compiler rs_render rs_sceneio rs_image GTest::gtest)
target_compile_definitions(rs_test_support PRIVATE RS_SHARED_DIR="${RS_SHARED_DIR}")

# Committed expected output and its diff (expected_output.h); small, so every kind of test can
# use it without linking the renderer.
add_library(rs_test_expected STATIC expected_output.cpp)
target_include_directories(rs_test_expected PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rs_test_expected PUBLIC GTest::gtest)
