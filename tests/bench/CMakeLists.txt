# Benchmarks: built with the tests, run by hand (see docs/performance.md); they are not CTest tests.
# CGAL is the speed and memory reference here only; it is never linked into harley_core.
#
# They are meant to be built in Release, like the product, so that both engines get the same -O3 -DNDEBUG.
if(NOT CMAKE_BUILD_TYPE STREQUAL "Release")
  message(WARNING "tests/bench: CMAKE_BUILD_TYPE is '${CMAKE_BUILD_TYPE}', not Release: timings will mean little")
endif()

# Our triangulation against CGAL's Delaunay_triangulation_2: time (best of K) and peak memory (forked child).
add_executable(harley_bench_triangulation TriangulationBench.cpp)
target_link_libraries(harley_bench_triangulation PRIVATE harley_core harley_test_support CGAL::CGAL)

# Writes a 10^6-point Case-1 input file for timing the whole `harley` command.
add_executable(harley_bench_cli_input CliInput.cpp)
target_link_libraries(harley_bench_cli_input PRIVATE harley_core harley_test_support)

# Steiner refinement (issue 4): our refineDomain against CGAL's Delaunay_mesher_2 on the unit square and the
# three-element airfoil of examples/case3.input; cells/s, minimum angles, cells for the same angle.
add_executable(harley_bench_refinement RefinementBench.cpp BenchSupport.cpp)
target_link_libraries(harley_bench_refinement PRIVATE harley_core CGAL::CGAL)
target_compile_definitions(harley_bench_refinement PRIVATE HARLEY_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

# Refinement on hard shapes (issue 10): MinMax against MaxMin refinement, and termination and cell counts
# against CGAL's Delaunay_mesher_2, on the generated shapes of tests/support/Shapes.h and the airfoil.
add_executable(harley_bench_robust_refinement RobustRefinementBench.cpp)
target_link_libraries(harley_bench_robust_refinement PRIVATE harley_core harley_test_support CGAL::CGAL)
target_compile_definitions(harley_bench_robust_refinement PRIVATE HARLEY_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

# Solution-adaptive refinement (issue 7): a 10^5-cell grid adapted to 10^6 cells by a solution measure,
# against Case 3 refinement of the same grid to the same count; cells/s and peak memory, ratios.
add_executable(harley_bench_adaptation AdaptationBench.cpp)
target_link_libraries(harley_bench_adaptation PRIVATE harley_core)

# Mesh partitioning (issue 8): every method of core/partition with and without cut refinement against METIS
# recursive bisection and k-way on the same dual graph (square and airfoil, 10^5 and 10^6 cells).
add_executable(harley_bench_partition PartitionBench.cpp BenchSupport.cpp)
target_link_libraries(harley_bench_partition PRIVATE harley_core)
target_compile_definitions(harley_bench_partition PRIVATE HARLEY_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

# Interactive editing (issue 9): 1000 random edits of a 10^6-cell domain and their undo; the journal's memory
# against the mesh's, time per edit and per undo, the undone mesh checked bit for bit against the first.
add_executable(harley_bench_edit EditBench.cpp BenchSupport.cpp)
target_link_libraries(harley_bench_edit PRIVATE harley_core)

# Editing in the studio (issue 9): the same 1000 edits of a 10^6-cell domain made through the studio's
# EditController (one QUndoCommand per edit, the mesh edited in place) and undone on the QUndoStack; the
# process's resident set and the commands' memory against the mesh's.
if(TARGET harley_ui)
  add_executable(harley_bench_studio_edit StudioEditMemoryBench.cpp BenchSupport.cpp)
  target_link_libraries(harley_bench_studio_edit PRIVATE harley_ui)
endif()

# The studio's mesh view (issue 9): opening a 10^6-cell grid to its first frame, and frame times over a
# scripted pan and zoom with edges shown and hidden. Run under xvfb-run.
if(TARGET harley_ui)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
  add_executable(harley_bench_view ViewFrameBench.cpp BenchSupport.cpp)
  target_link_libraries(harley_bench_view PRIVATE harley_ui harley_core Qt6::Test)
  vtk_module_autoinit(TARGETS harley_bench_view MODULES ${VTK_LIBRARIES})
endif()

# The studio stays responsive (issue 9): opening a 10^6-cell grid and exporting its .vtu and grid, through the
# commands (jobs, background statistics) and at once on the GUI thread; the longest GUI-thread stall of each.
if(TARGET harley_ui)
  add_executable(harley_bench_responsiveness ResponsivenessBench.cpp BenchSupport.cpp)
  target_link_libraries(harley_bench_responsiveness PRIVATE harley_ui harley_core Qt6::Test)
  vtk_module_autoinit(TARGETS harley_bench_responsiveness MODULES ${VTK_LIBRARIES})
endif()

# The level-of-detail copy (issue 16): our vertex clustering against VTK's vtkBinnedDecimation on 10^6-cell
# meshes: times, output sizes, holes and overlaps in a raster of the copy, a point field's error.
if(TARGET harley_ui)
  find_package(VTK 9.1 REQUIRED COMPONENTS FiltersCore)
  add_executable(harley_bench_lod LodBench.cpp BenchSupport.cpp)
  target_link_libraries(harley_bench_lod PRIVATE harley_ui harley_core harley_test_support VTK::FiltersCore)
endif()

# Refinement to a size field (issue 19): 10^6 cells with a threshold attractor on the NLR 7301 and with a
# uniform size; the field's build and the refinement timed apart, the share of edges within [0.7, 1.4] h.
add_executable(harley_bench_size_field SizeFieldBench.cpp)
target_link_libraries(harley_bench_size_field PRIVATE harley_core harley_test_support)
# --gmsh runs Gmsh 4.8's side (gmsh_size_field.py, Debian's python3-gmsh) in the same run.
target_compile_definitions(harley_bench_size_field PRIVATE HARLEY_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# Boundary layers (issue 19): NACA 0012 at Re 6e6, y+ 1, 30 layers at 1.15 as 400 segments, against Gmsh
# 4.8's BoundaryLayer field (gmsh_boundary_layer.py, Debian's python3-gmsh) on two splines and on the
# segments, in the same run: cells, time, the layer's largest angle.
add_executable(harley_bench_boundary_layer BoundaryLayerBench.cpp)
target_link_libraries(harley_bench_boundary_layer PRIVATE harley_core)
target_compile_definitions(harley_bench_boundary_layer PRIVATE HARLEY_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# Graph partitioning records (issue 20): spectral + FM and METIS on the Walshaw archive's graphs
# (tests/data/walshaw), at 2 parts against the archive's best cuts, at 8 to 64 against METIS k-way.
add_executable(harley_bench_walshaw WalshawBench.cpp)
target_link_libraries(harley_bench_walshaw PRIVATE harley_core)
target_compile_definitions(harley_bench_walshaw PRIVATE HARLEY_WALSHAW_DIR="${PROJECT_SOURCE_DIR}/tests/data/walshaw")

# Partition quality on held-out shapes (issue 20, item 3): a coastline, a spiky polygon, rings of holes and a
# glyph refined to 20,000 cells, into 8 and 16 parts: the refined methods and METIS against METIS rb.
add_executable(harley_bench_heldout_partition HeldOutPartitionBench.cpp BenchSupport.cpp)
target_link_libraries(harley_bench_heldout_partition PRIVATE harley_core harley_test_support)

# The whole harley run on a point cloud with 1 and 2 threads against CGAL on one core (issue 20 item 5):
# wall and CPU time and peak memory of child processes, at 10^6 or 10^7 points.
add_executable(harley_bench_cloud_pipeline CloudPipelineBench.cpp)
target_link_libraries(harley_bench_cloud_pipeline PRIVATE harley_core harley_test_support CGAL::CGAL)
target_compile_definitions(harley_bench_cloud_pipeline PRIVATE HARLEY_PROGRAM="$<TARGET_FILE:harley>"
                           HARLEY_CLI_INPUT_PROGRAM="$<TARGET_FILE:harley_bench_cli_input>")
add_dependencies(harley_bench_cloud_pipeline harley harley_bench_cli_input)

# The writers' number formatting (issue 20 item 5): io/NumberFormat against std::to_chars, ns per number
# and the ratio, the bytes compared; --exhaustive-int checks every 32-bit integer too.
add_executable(harley_bench_number_format NumberFormatBench.cpp)
target_link_libraries(harley_bench_number_format PRIVATE harley_core)
