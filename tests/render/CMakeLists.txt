rs_add_test(render_test SOURCES analytic_test.cpp golden_test.cpp motion_test.cpp sampling_test.cpp spd_test.cpp
            shortcuts_test.cpp lens_test.cpp adaptive_test.cpp stability_test.cpp
            texture_render_test.cpp
            LIBS rs_test_support)
