add_library(rs_math INTERFACE)
target_include_directories(rs_math INTERFACE ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(rs_math INTERFACE glm::glm)
