cmake_minimum_required(VERSION 3.25)
# C is enabled as well as C++: VTK's CMake package (used by the studio) needs it.
project(HarleyStudio VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(HARLEY_BUILD_TESTS "Build the test suite (GoogleTest; CGAL as oracle)" ON)
option(HARLEY_BUILD_BENCH "Build the benchmarks under tests/bench (needs CGAL)" ON)
option(HARLEY_BUILD_STUDIO "Build harley-studio, the Qt6 + VTK application (and .vtu output)" ON)

add_compile_options(-Wall -Wextra -Wpedantic)

add_subdirectory(core)
if(HARLEY_BUILD_STUDIO)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(HARLEY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
