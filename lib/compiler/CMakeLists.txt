add_library(rs_compiler STATIC
  compiler.cpp
)
target_link_libraries(rs_compiler PUBLIC rs_scene rs_lower rs_sceneio rs_rexx rs_script rs_base)
