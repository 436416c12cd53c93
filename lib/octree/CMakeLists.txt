add_library(rs_octree STATIC
  octree.cpp
)
target_include_directories(rs_octree PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(rs_octree PUBLIC glm::glm PRIVATE TBB::tbb)
