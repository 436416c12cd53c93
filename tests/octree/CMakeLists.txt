rs_add_test(octree_test SOURCES build_test.cpp trace_test.cpp LIBS rs_test_support rs_octree)
rs_add_test(octree_file_test SOURCES file_test.cpp LIBS rs_test_support rs_octree SANITIZE)
