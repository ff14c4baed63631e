# The Case 4 loop with a real flow solver (examples/shock-reflection/run.sh --coarse: OpenFOAM's
# rhoCentralFoam from Debian's `openfoam`, which .ci/deps installs), label "solver". It reads foamToVTK's
# .vtu, so it needs harley built with VTK. The timeout is the issue's bound on the coarse run: it took 1.5
# to 2 minutes on 2 cores under a load of 15 (docs/performance.md). A sanitizer build's harley is many
# times slower, and the bound is not about it.
if(TARGET harley_vtk)
  add_executable(ShockReflectionLoopTest ShockReflectionLoopTest.cpp)
  target_link_libraries(ShockReflectionLoopTest PRIVATE harley_test_support GTest::gtest_main)
  target_compile_definitions(ShockReflectionLoopTest PRIVATE HARLEY_EXE="$<TARGET_FILE:harley>"
    HARLEY_FIELD_EXE="$<TARGET_FILE:harley-field>")
  add_dependencies(ShockReflectionLoopTest harley harley-field)
  if(HARLEY_SANITIZE)
    set(loop_timeout 1200)
  else()
    set(loop_timeout 300)
  endif()
  gtest_discover_tests(ShockReflectionLoopTest PROPERTIES LABELS solver TIMEOUT ${loop_timeout}
    DISCOVERY_TIMEOUT 60)
endif()
