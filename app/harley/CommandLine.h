#pragma once
// The manual's command line (section 1.2), upper- and lower-case forms, plus the few options of our own.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/GmshFile.h"
#include "io/Solution.h"
#include "partition/Partition.h"
#include "pipeline/AirfoilInput.h"
#include "refine/Refinement.h"
#include "size/SizeSpec.h"
#include "triangulate/Triangulation.h"

namespace harley::cli {

/// A command line the program cannot act on; the message names the offending argument.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CommandLine {
  std::string inputPoints;  ///< -i (the last one given)
  /// Every -i in order: several only for airfoil elements (FILE.dat), one curve each.
  std::vector<std::string> inputFiles;
  std::optional<pipeline::FarField> farField;  ///< --far-field circle:R:N | rect:XMIN,YMIN,XMAX,YMAX:N
  std::string outputGrid = "grid.dat";         ///< -o / -og (the manual's default): the first -o
  std::vector<std::string> moreOutputs;        ///< the second and later -o: the same mesh, other files
  bool outputGiven = false;
  std::string inputGrid;      ///< -ig
  bool meshInput = false;     ///< -i named an .su2 or .msh mesh, moved to inputGrid (CaseRunner)
  std::string inputSolution;  ///< -is
  std::string outputSolution = "soln.new";       ///< -os (the first)
  std::vector<std::string> moreSolutionOutputs;  ///< the second and later -os: the same solution, other forms
  bool outputSolutionGiven = false;
  bool minmax = false;                             ///< -minmax
  bool partition = false;                          ///< -p
  bool adapt = false;                              ///< -a
  std::optional<int> refineMeasure;                ///< -r ival (1..10; the manual's default is 6)
  InsertionOrder order = InsertionOrder::Spatial;  ///< --order spatial|file
  unsigned threads = 0;  ///< --threads N (0: HARLEY_THREADS, else the machine's cores; util/Parallel.h)
  // Answers to the manual's questions given as flags, so scripts never wait (Cases 2 and 3).
  std::optional<double> maxAspectRatio;  ///< --max-ar
  std::optional<std::size_t> maxCells;   ///< --max-cells
  std::optional<double> minAngle;        ///< --min-angle DEG (refine by minimum angle instead)
  bool straightBoundary = false;         ///< --straight-boundary
  std::optional<double> cornerAngle;     ///< --corner-angle DEG
  /// --curve-boundary K:MODE, in the order given: curve K (1-based) and how its new points are placed.
  std::vector<std::pair<std::size_t, CurveBoundary>> curveBoundary;
  // Case 4's answers and options.
  std::optional<double> power;     ///< --power P in [0,1] (the divided difference's length exponent)
  std::optional<double> maxError;  ///< --max-error E (0: by cell count only)
  double gamma = 1.4;              ///< --gamma G, the gas's ratio of specific heats
  /// --solution-format: how -os is written (default: as the input solution was).
  std::optional<SolutionEncoding> solutionEncoding;
  std::optional<double> smoothing;         ///< --smooth C in [0,1]
  std::optional<int> smoothingIterations;  ///< --smooth-iters N
  // Case 5's answers and options (-p; parsed by parsePartitionOption, PartitionCase.h).
  std::optional<int> partitionDimension;                 ///< --partition-dim D (0..12)
  std::optional<PartitionMethod> partitionType;          ///< --partition-type 1..4 or a name
  std::optional<PartitionBalance> balance;               ///< --balance cells|edges
  bool refineCut = false;                                ///< --refine-cut
  std::optional<CuthillMcKeeSplit> cuthillMcKeeSplit;    ///< --cm-split median|level-set
  std::optional<CoordinateAxis> coordinateAxis;          ///< --coordinate-axis alternate|longer
  std::optional<MetisScheme> metisScheme;                ///< --metis-scheme recursive|kway
  std::optional<SpectralSolver> spectralSolver;          ///< --spectral multilevel|exact
  std::optional<double> imbalance;                       ///< --imbalance T (the load tolerance, 0.03)
  std::optional<std::pair<double, double>> messageCost;  ///< --message-cost ALPHA,BETA
  std::string inputGraph;  ///< --graph FILE.graph: a METIS/Chaco graph partitioned instead of a mesh
  // Boundary markers and solver formats (issue 18).
  std::vector<std::string>
      markerFlags;  ///< --marker K:NAME[:KIND], as given (checked when the curves are known)
  MshVersion mshVersion = MshVersion::V41;  ///< --msh-version 4.1|2.2
  std::string sizeFieldFile;                ///< --size-field FILE (read by the run: SizeOptions.h)
  SizeSpec size;  ///< --size-max, --size-min, --attractor, --size-box, --size-expr, --grading (SizeOptions.h)
  // Boundary layers (issue 19; parsed and turned into a request by LayerOptions.cpp).
  std::vector<std::size_t> layerWalls;  ///< --layers K[,K...], numbered from 1
  bool layersGiven = false;
  std::optional<double> firstHeight, yplus, reynolds, refLength, growth, layerThickness;
  std::optional<double> maxLayers, fan;  ///< --max-layers N, --fan N (whole numbers, checked by the run)
  bool help = false;
  bool version = false;
};

/// Parses argv[1..]. Throws UsageError for an unknown flag, a flag missing its value, or a bad value.
CommandLine parseCommandLine(const std::vector<std::string>& args);

/// Every -o, the first one first.
std::vector<std::string> outputPaths(const CommandLine& cl);

/// The usage block, laid out as the manual's.
std::string usageText();

}  // namespace harley::cli
