# The engine: plain C++20 plus Eigen. Nothing else may be linked here (see docs/dev/architecture.md).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Mesh partitioning (core/partition, issue 8) also uses Spectra 1.0 (header-only) and METIS 5.1.
find_package(Spectra 1.0 REQUIRED)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
# Size fields given as expressions of x and y (core/size/SizeExpression, issue 19): Debian's muParser.
find_path(MUPARSER_INCLUDE_DIR muParser.h REQUIRED)
find_library(MUPARSER_LIBRARY muparser REQUIRED)

add_library(harley_core STATIC
  util/Parallel.cpp
  util/Prefault.cpp
  geometry/Predicates.cpp
  geometry/AnglePredicates.cpp
  geometry/CurveSpline.cpp
  geometry/CurveCorners.cpp
  mesh/Mesh.cpp
  mesh/MeshValidity.cpp
  mesh/GridConversion.cpp
  mesh/GridNumbering.cpp
  mesh/MeshGridFile.cpp
  mesh/Connectivity.cpp
  mesh/VertexRemoval.cpp
  domain/DomainTriangulation.cpp
  domain/CurveIndex.cpp
  domain/DomainFromGrid.cpp
  quality/CellQuality.cpp
  refine/Smoothing.cpp
  refine/Refinement.cpp
  refine/ShapeMeasures.cpp
  refine/SizeMeasure.cpp
  refine/SizeSmoothing.cpp
  layers/FirstHeight.cpp
  layers/SegmentCrossings.cpp
  layers/LayerPlanning.cpp
  layers/LayerMesh.cpp
  layers/LayerMeasure.cpp
  layers/LayerStatistics.cpp
  size/SegmentDistance.cpp
  size/SizeSpec.cpp
  size/SizeExpression.cpp
  size/GradedSizeField.cpp
  size/BuildSizeField.cpp
  size/CurveSpacing.cpp
  size/SizeSpecText.cpp
  size/EdgeSizeRatios.cpp
  size/ResampleInput.cpp
  solution/FlowState.cpp
  solution/SolutionCheck.cpp
  solution/InputSolution.cpp
  solution/SolutionField.cpp
  solution/SolutionMeasures.cpp
  solution/Adaptation.cpp
  triangulate/SpatialSort.cpp
  triangulate/Inserter.cpp
  triangulate/Locate.cpp
  triangulate/PointCloud.cpp
  triangulate/ParallelDelaunay.cpp
  io/Lexer.cpp
  io/AtomicFile.cpp
  io/NumberFormat.cpp
  io/PointFile.cpp
  io/ParallelFileRead.cpp
  io/PointPairsParallel.cpp
  io/GridFile.cpp
  io/SolutionFile.cpp
  io/Markers.cpp
  io/FoamMesh.cpp
  io/AirfoilFile.cpp
  io/PointSolution.cpp
  io/RestartCsv.cpp
  io/MarkerFile.cpp
  io/TextLines.cpp
  io/SolverMeshText.cpp
  io/Su2File.cpp
  io/GmshFile.cpp
  io/MeditFile.cpp
  io/TriangleFile.cpp
  io/MetisGraphFile.cpp
  domain/CurveValidation.cpp
  partition/DualGraph.cpp
  partition/Bisection.cpp
  partition/CuthillMcKee.cpp
  partition/Spectral.cpp
  partition/CutRefinement.cpp
  partition/FmRefinement.cpp
  partition/InitialBisection.cpp
  partition/GraphCoarsening.cpp
  partition/MultilevelFiedler.cpp
  partition/MetisPartition.cpp
  partition/Partition.cpp
  partition/CommunicationGraph.cpp
  partition/CutCommunication.cpp
  edit/Region.cpp
  edit/EditStep.cpp
  edit/DomainEditor.cpp
  edit/DomainShape.cpp
  edit/RegionMeasure.cpp
  edit/EditHistory.cpp
  pipeline/Triangulate.cpp
  pipeline/BoundaryLayers.cpp
  pipeline/LayerReport.cpp
  pipeline/Refine.cpp
  pipeline/Smooth.cpp
  pipeline/Partition.cpp
  pipeline/AdaptCycle.cpp
  pipeline/GridOutput.cpp
  pipeline/SolverMeshOutput.cpp
  pipeline/SolverMeshInput.cpp
  pipeline/SolverFormats.cpp
  pipeline/FormatRegistry.cpp
  pipeline/MeshFormats.cpp
  pipeline/SolutionFormats.cpp
  pipeline/FoamFormat.cpp
  pipeline/FarFieldText.cpp
  pipeline/AirfoilInput.cpp
)
target_include_directories(harley_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The parallel steps (util/Parallel.h, issue 20 item 5) run on std::thread.
find_package(Threads REQUIRED)
target_link_libraries(harley_core PUBLIC Eigen3::Eigen Threads::Threads)
target_link_libraries(harley_core PRIVATE Spectra::Spectra ${METIS_LIBRARY} ${MUPARSER_LIBRARY})
target_include_directories(harley_core PRIVATE ${METIS_INCLUDE_DIR} ${MUPARSER_INCLUDE_DIR})
target_compile_features(harley_core PUBLIC cxx_std_20)
# Position-independent, as the format modules that link it are shared objects (app/format-modules). Without
# semantic interposition the compiler still inlines and specialises the engine's functions as it does for
# the executable (-fPIE): nothing replaces them at run time.
set_target_properties(harley_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(harley_core PRIVATE -fno-semantic-interposition)

# The CGNS writer (io/CgnsFile, issue 18) and its format (pipeline/CgnsFormat), a library of their own: libcgns
# links HDF5 and, through it, some forty shared libraries, which `harley` loads only when it writes a .cgns
# file (through the module app/format-modules builds). Debian's libcgns-dev ships no CMake package; a C
# library linked privately, as METIS is: the users see no CGNS header.
find_path(CGNS_INCLUDE_DIR cgnslib.h REQUIRED)
find_library(CGNS_LIBRARY cgns REQUIRED)
add_library(harley_cgns STATIC io/CgnsFile.cpp pipeline/CgnsFormat.cpp)
target_link_libraries(harley_cgns PUBLIC harley_core PRIVATE ${CGNS_LIBRARY})
target_include_directories(harley_cgns PRIVATE ${CGNS_INCLUDE_DIR})
set_target_properties(harley_cgns PROPERTIES POSITION_INDEPENDENT_CODE ON)
