add_library(rs_scene STATIC
  builder.cpp
  search.cpp
)
target_link_libraries(rs_scene PUBLIC rs_script rs_texture rs_image rs_import rs_base glm::glm)
