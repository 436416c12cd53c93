add_library(rs_image STATIC
  codec_module.cpp
  compare.cpp
  ilbm.cpp
  image.cpp
  png.cpp
  tga.cpp
)
target_link_libraries(rs_image PUBLIC rs_base PRIVATE PNG::PNG ${CMAKE_DL_LIBS})

# Everything that touches OpenImageIO, as a module that rs_image loads with dlopen the first
# time a picture needs it: OpenImageIO's 261 libraries cost 0.3-0.5 s to load, which no process
# should pay for PNG, TGA or ILBM. It is built into lib/raystorm/ of the build tree, the same
# place relative to build/rsc and build/rsrun as in an installation (codec_module.h).
set(RS_CODEC_MODULE_DIR "${PROJECT_BINARY_DIR}/lib/raystorm")
add_library(rs_codec_oiio MODULE oiio_module.cpp)
target_include_directories(rs_codec_oiio PRIVATE ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(rs_codec_oiio PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(rs_codec_oiio PROPERTIES
  PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY "${RS_CODEC_MODULE_DIR}"
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
if(NOT RS_SANITIZE)
  # Every symbol the module needs must be resolved when it is linked, not when it is loaded.
  target_link_options(rs_codec_oiio PRIVATE -Wl,--no-undefined)
endif()
install(TARGETS rs_codec_oiio LIBRARY DESTINATION lib/raystorm)

# Binaries still in the build tree find the module there; anything that links rs_image builds it.
target_compile_definitions(rs_image PRIVATE RS_CODEC_BUILD_DIR="${RS_CODEC_MODULE_DIR}")
add_dependencies(rs_image rs_codec_oiio)
