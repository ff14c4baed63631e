# One test executable per *Test.cpp file in this directory, labelled "cli". They run the real `harley`
# program, whose path they get at compile time.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  harley_add_test(${name} cli ${source})
  target_compile_definitions(${name} PRIVATE HARLEY_EXE="$<TARGET_FILE:harley>")
  add_dependencies(${name} harley)
endforeach()
# HarleyFieldTest checks the exact fields themselves (harley_fields) and runs `harley-field` (and `harley`,
# to mesh a field's domain).
if(TARGET HarleyFieldTest)
  target_link_libraries(HarleyFieldTest PRIVATE harley_fields)
  target_compile_definitions(HarleyFieldTest PRIVATE HARLEY_FIELD_EXE="$<TARGET_FILE:harley-field>")
  add_dependencies(HarleyFieldTest harley-field)
endif()
# HarleyFieldErrorTest runs `harley-field --l1-error` (and `harley` to mesh the channel).
if(TARGET HarleyFieldErrorTest)
  target_compile_definitions(HarleyFieldErrorTest PRIVATE HARLEY_FIELD_EXE="$<TARGET_FILE:harley-field>")
  add_dependencies(HarleyFieldErrorTest harley-field)
endif()
# With VTK, harley writes .vtu; HarleyAdaptCliTest checks the solution arrays in it.
if(TARGET harley_vtk AND TARGET HarleyAdaptCliTest)
  target_compile_definitions(HarleyAdaptCliTest PRIVATE HARLEY_CLI_HAS_VTK=1)
endif()
# HarleyPartitionCliTest reads the .vtu and .pvtu that `harley -p` writes with VTK's own readers, when VTK is
# built in.
if(TARGET HarleyPartitionCliTest AND TARGET harley_vtk)
  target_link_libraries(HarleyPartitionCliTest PRIVATE harley_vtk)
  target_compile_definitions(HarleyPartitionCliTest PRIVATE HARLEY_WITH_VTK=1)
endif()
# HarleySolverIoCliTest writes the other solvers' .vtu and .vtk with VTK's own writers, when VTK is built in
# (harley reads them only then).
if(TARGET HarleySolverIoCliTest AND TARGET harley_vtk)
  target_link_libraries(HarleySolverIoCliTest PRIVATE harley_vtk)
  target_compile_definitions(HarleySolverIoCliTest PRIVATE HARLEY_WITH_VTK=1)
endif()
# HarleySolutionOutputCliTest reads the .vtu that -os writes with the project's VTK reader, when VTK is
# built in.
if(TARGET HarleySolutionOutputCliTest AND TARGET harley_vtk)
  target_link_libraries(HarleySolutionOutputCliTest PRIVATE harley_vtk)
  target_compile_definitions(HarleySolutionOutputCliTest PRIVATE HARLEY_WITH_VTK=1)
endif()
# The solver formats read by the real programs: Gmsh 4.8 (python3-gmsh) and meshio (python3-meshio), with
# the Debian python that has them (.ci/deps installs both; the test fails without them).
add_test(NAME SolverFormats.ReadByGmshAndMeshio
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/solver_formats_programs.py $<TARGET_FILE:harley>
          ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_BINARY_DIR}/solver_formats_programs)
set_tests_properties(SolverFormats.ReadByGmshAndMeshio PROPERTIES LABELS cli TIMEOUT 600)
# LargeBlockPoolTest checks the pool under harley's operator new (app/common/LargeBlockPool.h) itself.
if(TARGET LargeBlockPoolTest)
  target_sources(LargeBlockPoolTest PRIVATE ${PROJECT_SOURCE_DIR}/app/common/LargeBlockPool.cpp)
  target_include_directories(LargeBlockPoolTest PRIVATE ${PROJECT_SOURCE_DIR}/app)
endif()
# HarleyFormatModulesCliTest reads harley's .vtu back with VTK's reader (and its .cgns with libcgns, which
# every test links); without VTK there is no VTK module, and only the CGNS module is tested.
if(TARGET HarleyFormatModulesCliTest AND TARGET harley_vtk)
  target_link_libraries(HarleyFormatModulesCliTest PRIVATE harley_vtk)
  target_compile_definitions(HarleyFormatModulesCliTest PRIVATE HARLEY_WITH_VTK=1)
endif()
