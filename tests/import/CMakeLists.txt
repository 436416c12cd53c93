rs_add_test(import_test
  SOURCES detect_test.cpp nff_test.cpp tddd_test.cpp tddd_writer.cpp threeds_test.cpp
  LIBS rs_import)
rs_add_test(import_mutation_test SOURCES mutation_test.cpp tddd_writer.cpp LIBS rs_import SANITIZE)

# lib3ds (Debian lib3ds-dev) is the independent reader the 3DS test compares against; without it
# that test skips with a message.
find_path(LIB3DS_INCLUDE_DIR lib3ds/file.h)
find_library(LIB3DS_LIBRARY 3ds)
if(LIB3DS_INCLUDE_DIR AND LIB3DS_LIBRARY)
  target_include_directories(import_test SYSTEM PRIVATE ${LIB3DS_INCLUDE_DIR})
  target_link_libraries(import_test PRIVATE ${LIB3DS_LIBRARY})
  target_compile_definitions(import_test PRIVATE RS_HAVE_LIB3DS=1)
else()
  message(STATUS "lib3ds not found (Debian lib3ds-dev): the 3DS cross-check test will skip")
endif()
