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

option(HARLEY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (-O1 -g; .ci/sanitize)" OFF)
option(HARLEY_FUZZ "Build the libFuzzer targets under tests/fuzz (needs clang; .ci/fuzz)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)

if(HARLEY_SANITIZE)
  # Any report is fatal (no recovery), so a test that triggers one fails.
  set(HARLEY_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${HARLEY_SANITIZE_FLAGS} -O1 -g)
  add_link_options(${HARLEY_SANITIZE_FLAGS})
endif()
if(HARLEY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HARLEY_FUZZ needs clang (libFuzzer): configure with CC=clang-14 CXX=clang++-14")
  endif()
  # Everything is instrumented for coverage and checked by ASan + UBSan; each fuzz target adds
  # -fsanitize=fuzzer at link time (tests/fuzz/CMakeLists.txt).
  set(HARLEY_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                        -fno-omit-frame-pointer)
  add_compile_options(${HARLEY_FUZZ_FLAGS} -O1 -g)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
add_subdirectory(core)
if(HARLEY_BUILD_STUDIO)
  add_subdirectory(ui)
  add_subdirectory(resources)
endif()
add_subdirectory(app)

if(HARLEY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HARLEY_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# cmake --install and cpack -G DEB (.ci/package).
include(cmake/Packaging.cmake)
