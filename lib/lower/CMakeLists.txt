add_library(rs_lower STATIC lower.cpp)
target_include_directories(rs_lower PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(rs_lower PUBLIC rs_scene rs_octree rs_texture glm::glm)
