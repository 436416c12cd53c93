rs_add_test(texture_test
  SOURCES noise_test.cpp texture_test.cpp brush_test.cpp effects_test.cpp
  LIBS rs_texture Threads::Threads)
