# The text-driven cases run the built tools, so the runner depends on them.
rs_add_test(text_test SOURCES text_test.cpp diff_test.cpp prerequisites_test.cpp LIBS rs_test_expected)
target_compile_definitions(text_test PRIVATE RSC_PATH="$<TARGET_FILE:rsc>"
                                             RSDUMP_PATH="$<TARGET_FILE:rsdump>")
add_dependencies(text_test rsc rsdump)
