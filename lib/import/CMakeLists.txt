add_library(rs_import STATIC
  import.cpp
  mesh_builder.cpp
  nff.cpp
  tddd.cpp
  threeds.cpp
  triangulate.cpp
)
target_link_libraries(rs_import PUBLIC rs_base rs_math rs_schema glm::glm)
