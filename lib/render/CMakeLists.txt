add_library(rs_render STATIC
  camera.cpp
  geometry.cpp
  jobs.cpp
  renderer.cpp
  shading.cpp
)
target_include_directories(rs_render PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(rs_render PUBLIC rs_schema rs_octree rs_texture rs_image rs_base TBB::tbb glm::glm)
# The walk's and the leaves' loops start on 64-byte boundaries, so where they fall no longer
# depends on the size of the code before them. On the Zen 2 the same instructions ran up to
# 10 % slower or faster from one build to the next with the loops where they fell
# (docs/performance.md).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(geometry.cpp PROPERTIES COMPILE_OPTIONS "-falign-loops=64;-falign-jumps=64")
endif()

# What rsrun does (render/run.h): the render kernel with the scene file's reader and make rules.
add_library(rs_run STATIC run.cpp)
target_link_libraries(rs_run PUBLIC rs_render rs_sceneio rs_dump rs_base)
