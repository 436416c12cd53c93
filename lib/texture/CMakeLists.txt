add_library(rs_texture STATIC
  brush.cpp
  noise.cpp
  texture.cpp
)
target_link_libraries(rs_texture PUBLIC rs_math rs_base)
