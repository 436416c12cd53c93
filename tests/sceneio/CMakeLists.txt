rs_add_test(sceneio_test SOURCES scene_file_test.cpp vocabulary_test.cpp LIBS rs_test_support rs_dump
            SANITIZE)
