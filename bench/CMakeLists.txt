# Benchmarks, built only on request. rs_bench_child: what the drivers share (child processes,
# POV-Ray's timings).
add_library(rs_bench_child STATIC child.cpp)
target_include_directories(rs_bench_child PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The octree benchmark (tools/bench, -DRS_BENCH=ON): our octree against Embree 3 on the same
# rays and the same triangles, brute force as a sanity check, and POV-Ray on the same mesh
# scene. Embree is a benchmark-only dependency.
if(RS_BENCH)
  find_package(embree 3 CONFIG REQUIRED)
  add_executable(rsbench rsbench.cpp scenes.cpp embree_tracer.cpp)
  target_include_directories(rsbench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(rsbench PRIVATE rs_bench_child rs_compiler rs_render rs_sceneio rs_import embree TBB::tbb)
  target_compile_definitions(rsbench PRIVATE RS_RSRUN_PATH="$<TARGET_FILE:rsrun>"
                                             RS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  add_dependencies(rsbench rsrun)
endif()

# Speed against accuracy (tools/accuracy, -DRS_ACCURACY=ON): rsrun's and POV-Ray's sampling
# settings, error against render time, charted with gnuplot.
if(RS_ACCURACY)
  add_executable(rsaccuracy accuracy/rsaccuracy.cpp accuracy/pov_scene.cpp)
  target_link_libraries(rsaccuracy PRIVATE rs_bench_child rs_compiler rs_render rs_sceneio rs_image CLI11::CLI11)
endif()

# RayStorm's own scenes against POV-Ray (tools/bench --scenes, -DRS_BENCH_SCENES=ON): rsc once,
# then rsrun and povray in turn as whole processes, CPU and wall time. Needs no Embree.
if(RS_BENCH_SCENES)
  add_executable(rsscenes rsscenes.cpp)
  target_link_libraries(rsscenes PRIVATE rs_bench_child rs_sceneio rs_image)
  target_compile_definitions(rsscenes PRIVATE RS_RSC_PATH="$<TARGET_FILE:rsc>"
                                              RS_RSRUN_PATH="$<TARGET_FILE:rsrun>"
                                              RS_BENCH_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
  add_dependencies(rsscenes rsc rsrun)
endif()
