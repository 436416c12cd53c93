rs_add_test(scene_test SOURCES actor_test.cpp builder_test.cpp include_test.cpp
            loadobj_test.cpp textures_test.cpp LIBS rs_compiler rs_test_support)
