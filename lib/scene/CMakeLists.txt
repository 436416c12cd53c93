add_library(rs_scene STATIC
  builder.cpp
)
target_link_libraries(rs_scene PUBLIC rs_script rs_base glm::glm)
