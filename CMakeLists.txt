cmake_minimum_required(VERSION 3.22)
project(c3d VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(C3D_BUILD_TESTS "Build the GoogleTest suite" ON)
option(C3D_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# ccache, when present, lets several build trees share compiled objects.
find_program(C3D_CCACHE ccache)
if(C3D_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${C3D_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(c3d_add_library)

# Modules depend one way: sim, grader, ar_runtime and classroom use core;
# grader, ar_runtime and classroom may use sim's renderer; classroom the grader.
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(grader)
add_subdirectory(ar_runtime)
add_subdirectory(classroom)
if(C3D_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
