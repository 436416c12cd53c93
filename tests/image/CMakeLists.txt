rs_add_test(image_test
  SOURCES
    compare_test.cpp
    formats_test.cpp
    ilbm_netpbm_test.cpp
    ilbm_test.cpp
    lsan_suppressions.cpp
    netpbm_oracle.cpp
  LIBS rs_image)
# Malformed pictures run under the sanitizers too.
rs_add_test(image_malformed_test
  SOURCES malformed_test.cpp netpbm_oracle.cpp lsan_suppressions.cpp
  LIBS rs_image SANITIZE)
