rs_add_test(cli_test SOURCES cli_test.cpp originals_test.cpp pipeline_test.cpp LIBS rs_image rs_base)
target_compile_definitions(cli_test PRIVATE
  RSC_PATH="$<TARGET_FILE:rsc>" RSRUN_PATH="$<TARGET_FILE:rsrun>" RSDUMP_PATH="$<TARGET_FILE:rsdump>")
add_dependencies(cli_test rsc rsrun rsdump)

rs_add_test(startup_test SOURCES startup_test.cpp LIBS rs_base)
target_compile_definitions(startup_test PRIVATE
  RSC_PATH="$<TARGET_FILE:rsc>" RSRUN_PATH="$<TARGET_FILE:rsrun>" RSDUMP_PATH="$<TARGET_FILE:rsdump>")
add_dependencies(startup_test rsc rsrun rsdump rs_codec_oiio)
