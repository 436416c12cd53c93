rs_add_test(image_test
  SOURCES
    compare_test.cpp
    formats_test.cpp
    ilbm_netpbm_test.cpp
    ilbm_test.cpp
    lsan_suppressions.cpp
    netpbm_oracle.cpp
    png_test.cpp
    tga_test.cpp
  LIBS rs_image ZLIB::ZLIB)
# Malformed pictures run under the sanitizers too.
rs_add_test(image_malformed_test
  SOURCES malformed_test.cpp malformed_png_tga_test.cpp netpbm_oracle.cpp lsan_suppressions.cpp
  LIBS rs_image ZLIB::ZLIB SANITIZE)
# It checks which libraries its own process maps, so it links no OpenImageIO of its own.
rs_add_test(image_codec_module_test
  SOURCES codec_module_test.cpp netpbm_oracle.cpp
  LIBS rs_image)
