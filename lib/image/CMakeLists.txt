add_library(rs_image STATIC
  compare.cpp
  ilbm.cpp
  image.cpp
  oiio_codec.cpp
)
target_link_libraries(rs_image PUBLIC rs_base PRIVATE OpenImageIO::OpenImageIO)
