include(GoogleTest)

# The workplace's shared reference material (original scripts, test data) sits beside the
# clone; tests that need it read it in place and skip with a message where it is absent (fail,
# under CI=true).
set(RS_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Shared reference material")
get_filename_component(RS_SHARED_DIR "${RS_SHARED_DIR}" ABSOLUTE)

# Every test may report a missing prerequisite (tests/support/prerequisites.h): a visible skip,
# or a failure when the environment has CI=true.
add_library(rs_test_prerequisites INTERFACE)
target_include_directories(rs_test_prerequisites INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(rs_test_prerequisites INTERFACE GTest::gtest)

# The corruption and fuzz tests are built a second time with AddressSanitizer and UBSan
# (tools/check); `sanitize_tests` builds just those.
add_custom_target(sanitize_tests)

# rs_add_test(name SOURCES ... LIBS ... [SANITIZE]): one GoogleTest executable, registered with
# CTest. SANITIZE puts it in the sanitizer pass too.
function(rs_add_test name)
  cmake_parse_arguments(T "SANITIZE" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} rs_test_prerequisites GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    RS_SHARED_DIR="${RS_SHARED_DIR}"
    RS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RS_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    RS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(labels "")
  if(T_SANITIZE)
    set(labels sanitize)
    add_dependencies(sanitize_tests ${name})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS "${labels}")
endfunction()

foreach(dir support base script rexx scene sceneio octree texture image import render tools text)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
