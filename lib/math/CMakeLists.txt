add_library(rs_math STATIC keyframes.cpp)
target_include_directories(rs_math PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(rs_math PUBLIC glm::glm)
