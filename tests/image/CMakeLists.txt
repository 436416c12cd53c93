rs_add_test(image_test
  SOURCES
    compare_test.cpp
    formats_test.cpp
    ilbm_netpbm_test.cpp
    ilbm_test.cpp
    lsan_suppressions.cpp
    malformed_test.cpp
    netpbm_oracle.cpp
  LIBS rs_image)
