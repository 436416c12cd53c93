add_library(rs_base STATIC
  diagnostics.cpp
  error_codes.cpp
  files.cpp
  numbers.cpp
  progress.cpp
  source.cpp
)
target_include_directories(rs_base PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_compile_definitions(rs_base PUBLIC RS_VERSION_STRING="${RS_VERSION_STRING}")
