# The octree benchmark (tools/bench): our octree against Embree 3 on the same rays and the same
# triangles, brute force as a sanity check, and POV-Ray on the same mesh scene. Built only with
# -DRS_BENCH=ON; Embree is a benchmark-only dependency.
find_package(embree 3 CONFIG REQUIRED)

add_executable(rsbench rsbench.cpp scenes.cpp embree_tracer.cpp)
target_include_directories(rsbench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rsbench PRIVATE rs_compiler rs_render rs_sceneio rs_import embree TBB::tbb)
target_compile_definitions(rsbench PRIVATE RS_RSRUN_PATH="$<TARGET_FILE:rsrun>"
                                           RS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
add_dependencies(rsbench rsrun)
