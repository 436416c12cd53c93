add_library(rs_script STATIC
  command.cpp
  plain.cpp
  readargs.cpp
)
target_link_libraries(rs_script PUBLIC rs_base)
target_link_libraries(rs_script PUBLIC glm::glm)
