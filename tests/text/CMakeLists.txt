# The text-driven cases run the built tools, so the runner depends on them. In the sanitizer
# pass (tools/check) they run the sanitized rsc and rsdump over every error path they cover.
rs_add_test(text_test SOURCES text_test.cpp diff_test.cpp prerequisites_test.cpp
            LIBS rs_test_expected SANITIZE)
target_compile_definitions(text_test PRIVATE RSC_PATH="$<TARGET_FILE:rsc>"
                                             RSDUMP_PATH="$<TARGET_FILE:rsdump>")
add_dependencies(text_test rsc rsdump)

# CTest learns the cases when text_test is linked (gtest_discover_tests). The list of case
# files is written to a file that changes only when a case appears or goes, and relinking on it
# keeps CTest's list in step without relinking for every edit of an expectation.
file(GLOB_RECURSE rs_text_cases CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.ray ${CMAKE_CURRENT_SOURCE_DIR}/*.commands
     ${CMAKE_CURRENT_SOURCE_DIR}/*.diagnostics ${CMAKE_CURRENT_SOURCE_DIR}/*.dump
     ${CMAKE_CURRENT_SOURCE_DIR}/*.json ${PROJECT_SOURCE_DIR}/scenes/*.ray
     ${RS_SHARED_DIR}/scenes/original/arexx/*.ray ${RS_SHARED_DIR}/scenes/original/arexx/*.sce)
list(JOIN rs_text_cases "\n" rs_text_case_list)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/text_cases.txt CONTENT "${rs_text_case_list}\n")
set_property(TARGET text_test APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/text_cases.txt)
