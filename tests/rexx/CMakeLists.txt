# The REXX oracle is Regina REXX (Debian: regina-rexx, libregina3-dev). It has no CMake
# package; without it the live oracle tests skip with a message (fail under CI=true), and the
# corpus is checked against Regina's output committed beside each program.
find_path(REGINA_INCLUDE_DIR rexxsaa.h)
find_library(REGINA_LIBRARY regina)

add_library(rs_rexx_harness STATIC harness.cpp)
target_link_libraries(rs_rexx_harness PUBLIC rs_rexx)

add_executable(rexx_ours rexx_ours.cpp)
target_link_libraries(rexx_ours PRIVATE rs_rexx_harness)

set(RS_REXX_ORACLE "")
if(REGINA_INCLUDE_DIR AND REGINA_LIBRARY)
  add_executable(rexx_oracle oracle_host.cpp)
  target_include_directories(rexx_oracle PRIVATE ${REGINA_INCLUDE_DIR})
  target_link_libraries(rexx_oracle PRIVATE rs_script ${REGINA_LIBRARY})
  set(RS_REXX_ORACLE "$<TARGET_FILE:rexx_oracle>")
else()
  message(STATUS "Regina REXX not found: the REXX oracle tests will be skipped")
endif()

rs_add_test(rexx_tests
  SOURCES number_test.cpp interpreter_test.cpp oracle_test.cpp
  LIBS rs_rexx_harness rs_test_expected)
target_compile_definitions(rexx_tests PRIVATE RS_REXX_ORACLE="${RS_REXX_ORACLE}")
if(TARGET rexx_oracle)
  add_dependencies(rexx_tests rexx_oracle)
endif()
