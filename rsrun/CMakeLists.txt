add_executable(rsrun rsrun.cpp)
target_link_libraries(rsrun PRIVATE rs_run CLI11::CLI11)

add_executable(rsdump rsdump.cpp)
target_link_libraries(rsdump PRIVATE rs_sceneio rs_dump CLI11::CLI11)
install(TARGETS rsrun rsdump RUNTIME DESTINATION bin)
