add_library(rs_sceneio STATIC
  geometry_check.cpp
  geometry_writer.cpp
  octree_stats.cpp
  reader.cpp
  writer.cpp
)
target_link_libraries(rs_sceneio PUBLIC rs_schema rs_scene rs_lower rs_octree rs_base)

add_library(rs_dump STATIC dump.cpp pipeline.cpp)
target_link_libraries(rs_dump PUBLIC rs_schema_reflection rs_base)
