add_executable(rsc main.cpp)
target_link_libraries(rsc PRIVATE rs_compiler CLI11::CLI11)
install(TARGETS rsc RUNTIME DESTINATION bin)
