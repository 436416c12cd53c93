cmake_minimum_required(VERSION 3.25)
project(RayStorm VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RS_NATIVE "Optimise for this machine's CPU (-march=native); results may differ from the portable build" OFF)
option(RS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RS_TESTS "Build the tests" ON)
option(RS_BENCH "Build the octree benchmark (needs Embree; tools/bench)" OFF)
option(RS_ACCURACY "Build the speed-against-accuracy chart driver (tools/accuracy)" OFF)
option(RS_BENCH_SCENES "Build the benchmark of our own scenes against POV-Ray (tools/bench --scenes)" OFF)

include(cmake/Dependencies.cmake)

option(RS_WERROR "Treat warnings in the project's own code as errors" ON)

# Floating-point contraction changes results between machines; keep it off so every build
# renders the same pixels. Warnings are errors in our own code (third-party and generated
# headers are included as system headers, whose warnings are not ours to fix).
add_compile_options(-Wall -Wextra -Wshadow -ffp-contract=off)
if(RS_WERROR)
  add_compile_options(-Werror)
endif()
# GCC 12 reports "literal" + std::string&& as overlapping memcpy at -O2 (GCC bug 105329), a false
# positive in libstdc++ itself.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(RS_NATIVE)
  add_compile_options(-march=native)
endif()
if(RS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # With the sanitizers GCC 12 sees an out-of-bounds read in FlatBuffers' inlined vector accessors
  # that is not there (the vector's data follows its length word); it stays a warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-error=array-bounds)
  endif()
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

set(RS_VERSION_STRING "${PROJECT_VERSION}")

add_subdirectory(schema)
add_subdirectory(lib)
add_subdirectory(rsc)
add_subdirectory(rsrun)
if(RS_BENCH OR RS_ACCURACY OR RS_BENCH_SCENES)
  add_subdirectory(bench)
endif()

if(RS_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
