# flatc generates the C++ header and the binary schema (for rsdump's reflection) at build
# time; generated code is never committed.
set(schema ${CMAKE_CURRENT_SOURCE_DIR}/scene.fbs)
set(gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(
  OUTPUT ${gen}/schema/scene_generated.h ${gen}/schema/scene.bfbs
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}/schema
  COMMAND flatbuffers::flatc --cpp --scoped-enums -o ${gen}/schema ${schema}
  COMMAND flatbuffers::flatc --binary --schema --bfbs-builtins -o ${gen}/schema ${schema}
  DEPENDS ${schema}
  COMMENT "Generating scene file code from scene.fbs"
  VERBATIM)
add_custom_command(
  OUTPUT ${gen}/schema/scene_bfbs.cpp
  COMMAND ${CMAKE_COMMAND} -DINPUT=${gen}/schema/scene.bfbs -DOUTPUT=${gen}/schema/scene_bfbs.cpp
          -DSYMBOL=kSceneSchemaBinary -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFile.cmake
  DEPENDS ${gen}/schema/scene.bfbs ${PROJECT_SOURCE_DIR}/cmake/EmbedFile.cmake
  VERBATIM)
add_custom_target(rs_schema_generate DEPENDS ${gen}/schema/scene_generated.h)

add_library(rs_schema INTERFACE)
# The generated headers, and schema/encoding.h beside scene.fbs.
target_include_directories(rs_schema SYSTEM INTERFACE ${gen})
target_include_directories(rs_schema INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(rs_schema INTERFACE flatbuffers::flatbuffers)
add_dependencies(rs_schema rs_schema_generate)

# The binary schema, embedded for tools that walk a scene file by reflection.
add_library(rs_schema_reflection STATIC ${gen}/schema/scene_bfbs.cpp)
target_link_libraries(rs_schema_reflection PUBLIC rs_schema)
