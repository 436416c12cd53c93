add_library(rs_render STATIC
  camera.cpp
  geometry.cpp
  jobs.cpp
  renderer.cpp
  shading.cpp
)
target_include_directories(rs_render PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(rs_render PUBLIC rs_schema rs_octree rs_texture rs_image rs_base TBB::tbb glm::glm)
