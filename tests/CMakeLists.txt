find_package(GTest REQUIRED)
include(GoogleTest)

# Exact rational arithmetic (GMP) is the oracle for the predicates; CGAL is the independent oracle for the
# triangulation and the speed reference in tests/bench. Neither is ever linked into the product.
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
find_package(CGAL REQUIRED)

# Shared test helpers: point generators, the shared data locator, oracles.
add_library(harley_test_support STATIC support/TestData.cpp support/Generators.cpp support/MeshChecks.cpp
  support/Shapes.cpp support/RunProgram.cpp)
target_include_directories(harley_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(harley_test_support PUBLIC harley_core harley_cgns GTest::gtest ${GMPXX_LIBRARY} ${GMP_LIBRARY})
target_compile_definitions(harley_test_support PUBLIC
  HARLEY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HARLEY_BINARY_DIR="${PROJECT_BINARY_DIR}")

function(harley_add_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE harley_test_support GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(cli)
add_subdirectory(solver)
if(HARLEY_BUILD_STUDIO)
  add_subdirectory(ui)
endif()
# The fuzz targets' seed corpus and regression inputs, replayed (label fuzz). With HARLEY_FUZZ the
# top-level CMakeLists.txt adds the directory itself, for the libFuzzer executables.
if(NOT HARLEY_FUZZ)
  add_subdirectory(fuzz)
endif()
if(HARLEY_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# The engine's floors: every include in core/ goes downward (docs/dev/architecture.md, "Layers").
add_test(NAME Layers.CoreIncludesGoDownward
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers/check-layers.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(Layers.CoreIncludesGoDownward PROPERTIES LABELS core)
