rs_add_test(script_test SOURCES readargs_test.cpp LIBS rs_script SANITIZE)
