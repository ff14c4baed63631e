#include "CommandLine.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <stdexcept>

#include "LayerOptions.h"
#include "PartitionCase.h"
#include "SizeOptions.h"
#include "pipeline/FarFieldText.h"

namespace harley::cli {

namespace {

bool is(const std::string& arg, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (arg == n) return true;
  return false;
}

using ValueOf = std::function<std::string(const char*)>;

// The files: -i, -o (-og), -ig, -is, -os.
bool parseFileOption(const std::string& arg, const ValueOf& value, CommandLine& cl) {
  if (is(arg, {"-i", "-I"})) {
    cl.inputPoints = value("an input point file name");
    cl.inputFiles.push_back(cl.inputPoints);
  } else if (is(arg, {"-o", "-O", "-og", "-OG"})) {
    const std::string path = value("an output grid file name");
    if (cl.outputGiven)
      cl.moreOutputs.push_back(path);
    else
      cl.outputGrid = path;
    cl.outputGiven = true;
  } else if (is(arg, {"-ig", "-IG"})) {
    cl.inputGrid = value("an input grid file name");
  } else if (is(arg, {"-is", "-IS"})) {
    cl.inputSolution = value("an input solution file name");
  } else if (is(arg, {"-os", "-OS"})) {
    const std::string path = value("an output solution file name");
    if (cl.outputSolutionGiven)
      cl.moreSolutionOutputs.push_back(path);
    else
      cl.outputSolution = path;
    cl.outputSolutionGiven = true;
  } else {
    return false;
  }
  return true;
}

// Which cases run and how: -minmax, -p, -a, -r, --order, --threads.
bool parseCaseOption(const std::string& arg, const ValueOf& value, CommandLine& cl) {
  if (is(arg, {"-minmax", "-MINMAX"})) {
    cl.minmax = true;
  } else if (is(arg, {"-p", "-P", "-partition", "-PARTITION"})) {
    cl.partition = true;
  } else if (is(arg, {"-a", "-A", "-adapt", "-ADAPT"})) {
    cl.adapt = true;
  } else if (is(arg, {"-r", "-R", "-refine", "-REFINE"})) {
    const std::string v = value("a refinement measure number 1..10");
    int ival = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), ival);
    if (ec != std::errc() || end != v.data() + v.size() || ival < 1 || ival > 10)
      throw UsageError("option " + arg + " takes a refinement measure number 1..10, not \"" + v + "\"");
    cl.refineMeasure = ival;
  } else if (arg == "--order" || arg.starts_with("--order=")) {
    const std::string v = arg == "--order" ? value("spatial or file") : arg.substr(8);
    if (v == "spatial")
      cl.order = InsertionOrder::Spatial;
    else if (v == "file")
      cl.order = InsertionOrder::File;
    else
      throw UsageError("--order takes spatial or file, not \"" + v + "\"");
  } else if (arg == "--threads") {
    const std::string v = value("a thread count");
    unsigned n = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
    if (ec != std::errc() || end != v.data() + v.size() || n < 1 || n > 1024)
      throw UsageError("--threads takes a thread count 1..1024, not \"" + v + "\"");
    cl.threads = n;
  } else {
    return false;
  }
  return true;
}

// Cases 2 and 3's non-negative answers: --max-ar, --max-cells, --min-angle, --smooth, --smooth-iters.
bool parseLimitOption(const std::string& arg, const ValueOf& value, CommandLine& cl) {
  if (arg == "--max-ar" || arg == "--max-cells" || arg == "--min-angle" || arg == "--smooth" ||
      arg == "--smooth-iters") {
    const std::string v = value("a number");
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end != '\0' || !std::isfinite(x) || x < 0)
      throw UsageError("option " + arg + " takes a non-negative number, not \"" + v + "\"");
    if (arg == "--max-ar") {
      if (x != 0 && x < 1) throw UsageError("--max-ar below 1 is impossible (1 is the equilateral triangle)");
      cl.maxAspectRatio = x;
    } else if (arg == "--max-cells") {
      if (x != std::floor(x) || x > 4e9) throw UsageError("--max-cells takes a whole number of cells");
      cl.maxCells = static_cast<std::size_t>(x);
    } else if (arg == "--min-angle") {
      if (x >= 60) throw UsageError("--min-angle must be below 60 degrees");
      cl.minAngle = x;
    } else if (arg == "--smooth") {
      if (x > 1) throw UsageError("--smooth takes a coefficient in [0,1]");
      cl.smoothing = x;
    } else {
      if (x != std::floor(x) || x > 1e6) throw UsageError("--smooth-iters takes a whole number");
      cl.smoothingIterations = static_cast<int>(x);
    }
  } else {
    return false;
  }
  return true;
}

// Case 4's: --power, --max-error, --gamma, --solution-format.
bool parseAdaptationOption(const std::string& arg, const ValueOf& value, CommandLine& cl) {
  if (arg == "--power" || arg == "--max-error" || arg == "--gamma") {
    const std::string v = value("a number");
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end != '\0' || !std::isfinite(x))
      throw UsageError("option " + arg + " takes a number, not \"" + v + "\"");
    if (arg == "--power") {
      if (x < 0 || x > 1) throw UsageError("--power takes a number in [0,1], not \"" + v + "\"");
      cl.power = x;
    } else if (arg == "--max-error") {
      if (x < 0) throw UsageError("--max-error takes a number >= 0, not \"" + v + "\"");
      cl.maxError = x;
    } else {
      if (!(x > 1)) throw UsageError("--gamma takes a number above 1, not \"" + v + "\"");
      cl.gamma = x;
    }
  } else if (arg == "--solution-format") {
    const std::string v = value("input, ascii, real8-le, real8-be, real4-le or real4-be");
    SolutionEncoding e;
    if (v == "input") {
      cl.solutionEncoding.reset();
    } else if (v == "ascii") {
      e.kind = SolutionEncoding::Kind::Ascii;
      cl.solutionEncoding = e;
    } else if (v == "real8-le" || v == "real8-be" || v == "real4-le" || v == "real4-be") {
      e.realBytes = v[4] == '8' ? 8 : 4;
      e.bigEndian = v.ends_with("be");
      cl.solutionEncoding = e;
    } else {
      throw UsageError(
          "--solution-format takes input, ascii, real8-le, real8-be, real4-le or real4-be, not \"" + v +
          "\"");
    }
  } else {
    return false;
  }
  return true;
}

// How boundary points are placed: --straight-boundary, --corner-angle, --curve-boundary.
bool parseBoundaryOption(const std::string& arg, const ValueOf& value, CommandLine& cl) {
  if (arg == "--straight-boundary") {
    cl.straightBoundary = true;
  } else if (arg == "--corner-angle") {
    const std::string v = value("an angle in degrees");
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end != '\0' || !(x >= 0 && x <= 180))
      throw UsageError("--corner-angle takes an angle from 0 to 180 degrees, not \"" + v + "\"");
    cl.cornerAngle = x;
  } else if (arg == "--curve-boundary") {
    const std::string v = value("CURVE:MODE (for example 2:straight)");
    const std::size_t colon = v.find(':');
    std::size_t curve = 0;
    const char* last = v.data() + (colon == std::string::npos ? v.size() : colon);
    const auto [end, ec] = std::from_chars(v.data(), last, curve);
    const std::string mode = colon == std::string::npos ? "" : v.substr(colon + 1);
    if (colon == std::string::npos || ec != std::errc() || end != last || curve == 0)
      throw UsageError("--curve-boundary takes CURVE:MODE with a curve number from 1, not \"" + v + "\"");
    if (mode == "auto")
      cl.curveBoundary.push_back({curve, CurveBoundary::Auto});
    else if (mode == "straight")
      cl.curveBoundary.push_back({curve, CurveBoundary::Straight});
    else if (mode == "smooth")
      cl.curveBoundary.push_back({curve, CurveBoundary::Smooth});
    else
      throw UsageError("--curve-boundary: the mode is auto, straight or smooth, not \"" + mode + "\"");
  } else {
    return false;
  }
  return true;
}

// --far-field circle:R:N or rect:XMIN,YMIN,XMAX,YMAX:N (lengths in chords, N points), by the parser the
// studio shares.
pipeline::FarField parseFarField(const std::string& v) {
  try {
    return pipeline::parseFarField(v, "--far-field");
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

// Boundary markers and solver formats: --marker, --msh-version.
bool parseMarkerOption(const std::string& arg, const ValueOf& value, CommandLine& cl) {
  if (arg == "--marker") {
    const std::string v = value("K:NAME[:KIND] (for example 2:wall:wall)");
    const std::size_t colon = v.find(':');
    std::size_t curve = 0;
    const char* last = v.data() + (colon == std::string::npos ? v.size() : colon);
    const auto [end, ec] = std::from_chars(v.data(), last, curve);
    if (colon == std::string::npos || ec != std::errc() || end != last || curve == 0)
      throw UsageError("--marker takes K:NAME[:KIND] with a curve number K from 1, not \"" + v + "\"");
    cl.markerFlags.push_back(v);
  } else if (arg == "--msh-version") {
    const std::string v = value("4.1 or 2.2");
    if (v == "4.1")
      cl.mshVersion = MshVersion::V41;
    else if (v == "2.2")
      cl.mshVersion = MshVersion::V22;
    else
      throw UsageError("--msh-version takes 4.1 or 2.2, not \"" + v + "\"");
  } else {
    return false;
  }
  return true;
}

}  // namespace

std::vector<std::string> outputPaths(const CommandLine& cl) {
  std::vector<std::string> paths{cl.outputGrid};
  paths.insert(paths.end(), cl.moreOutputs.begin(), cl.moreOutputs.end());
  return paths;
}

CommandLine parseCommandLine(const std::vector<std::string>& args) {
  CommandLine cl;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& arg = args[k];
    const ValueOf value = [&](const char* what) -> std::string {
      if (k + 1 >= args.size() || args[k + 1].empty())
        throw UsageError("option " + arg + " needs " + what + " after it");
      return args[++k];
    };
    if (parseFileOption(arg, value, cl) || parseCaseOption(arg, value, cl) ||
        parseLimitOption(arg, value, cl) || parseAdaptationOption(arg, value, cl) ||
        parseBoundaryOption(arg, value, cl) || parseMarkerOption(arg, value, cl) ||
        parsePartitionOption(arg, value, cl) || parseSizeOption(arg, value, cl) ||
        parseLayerOption(arg, value, cl)) {
      // parsed (a Case 5 option by PartitionCase.cpp, a size-field one by SizeOptions.cpp, a boundary
      // layer's by LayerOptions.cpp)
    } else if (arg == "--far-field") {
      cl.farField = parseFarField(value("circle:R:N or rect:XMIN,YMIN,XMAX,YMAX:N"));
    } else if (is(arg, {"-h", "-help", "--help", "-H"})) {
      cl.help = true;
    } else if (arg == "--version") {
      cl.version = true;
    } else {
      throw UsageError("unknown option \"" + arg + "\" (harley --help lists the options)");
    }
  }
  return cl;
}

std::string usageText() {
  return std::string(
             "harley usage:\n"
             "    -i [-I] input point file name                  <default:none>\n"
             "        (FILE.poly: a Triangle .poly file; FILE.su2, FILE.msh: a mesh, read as -ig reads a "
             "grid)\n"
             "    -o [-O, -og] outfile grid file                 <default:grid.dat>\n"
             "    -ig [-IG] input grid file (-a or -p active)    <default:none>\n"
             "    -is [-IS] input solution file (-a active)      <default:none>\n"
             "    -os [-OS] output solution file (-a active)     <default:soln.new>\n"
             "    -minmax [-MINMAX]                              <default:maxmin>\n"
             "    -p [-partition]                                <default:false>\n"
             "    -a [-adapt] (-ig -is required)                 <default:false>\n"
             "    -r ival [-refine ival]                         <default:ival=6>\n"
             "        ival = 1 -> Velocity Sobolev measure\n"
             "        ival = 2 -> Velocity Divided Difference\n"
             "        ival = 3 -> Pressure Sobolev measure\n"
             "        ival = 4 -> Pressure Divided Difference\n"
             "        ival = 5 -> Density Sobolev measure\n"
             "        ival = 6 -> Density Divided Difference\n"
             "        ival = 7 -> Entropy Sobolev measure\n"
             "        ival = 8 -> Entropy Divided Difference\n"
             "        ival = 9 -> Stag Enthalpy Sobolev measure\n"
             "        ival =10 -> Stag Enthalpy Divided Difference\n"
             "  options of this version:\n"
             "    --order spatial|file   insertion order: Hilbert-sorted rounds (fast) or the file's order\n"
             "                           (as the original HARLEY)                 <default:spatial>\n"
             "    --threads N            threads for reading, sorting, triangulating and writing a point\n"
             "                           cloud (1: all in order, as before; HARLEY_THREADS=N says the same)\n"
             "                                                                    <default:the cores>\n"
             "    --max-ar AR            refinement target aspect ratio (0: by cell count only)\n"
             "    --max-cells N          refinement stops before the cells would exceed N\n"
             "    --min-angle DEG        refine until every cell's smallest angle is at least DEG\n"
             "    --straight-boundary    keep new boundary points on every curve's straight segments\n"
             "    --corner-angle DEG     a curve point where the boundary turns by more than DEG degrees\n"
             "                           is a corner; new boundary points follow the curve's spline only\n"
             "                           along smooth runs, and stay on the segments at and between\n"
             "                           corners                                  <default:30>\n"
             "    --curve-boundary K:M   curve K's new boundary points: M = auto (as above), straight (the\n"
             "                           polygon is kept) or smooth (spline through every point)\n"
             "    --power P              Case 4: the divided difference's length exponent, in [0,1]\n"
             "    --max-error E          Case 4: refine while a cell's measure exceeds E (0: by cells only)\n"
             "    --gamma G              Case 4: ratio of specific heats of the gas  <default:1.4>\n"
             "    --solution-format F    Case 4: -os as input (as -is was), ascii, real8-le, real8-be,\n"
             "                           real4-le or real4-be                      <default:input>\n"
             "    --partition-dim D      Case 5 (-p): 2^D parts, D = 0..12 (the dimension of coloring)\n"
             "    --partition-type T     Case 5: 1 coordinate, 2 cuthill-mckee, 3 spectral or 4 metis\n"
             "    --balance B            Case 5: balance the parts' cells or edges  <default:cells>\n"
             "    --refine-cut           Case 5: refine each bisection's cut (types 1 to 3)\n"
             "    --cm-split S           Case 5: Cuthill-McKee splits at the median or at the level-set\n"
             "                           boundary nearest it (median, level-set)    <default:median>\n"
             "    --coordinate-axis A    Case 5: coordinate bisection alternates x and y, or splits across\n"
             "                           the longer side (alternate, longer)        <default:alternate>\n"
             "    --metis-scheme S       Case 5: METIS recursive bisection or k-way <default:recursive>\n"
             "    --spectral S           Case 5: the spectral type's Fiedler vectors, multilevel "
             "(coarsened,\n"
             "                           refined level by level; prints its Rayleigh quotient) or exact\n"
             "                           (shift-invert, the manual's values)      <default:multilevel>\n"
             "    --imbalance T          Case 5: every part within (1 + T) of the average load, for cut\n"
             "                           refinement and METIS                       <default:0.03>\n"
             "    --message-cost A,B     Case 5: a message costs A + B * its shared vertices "
             "<default:1,0.01>\n"
             "                           (-p after Cases 1 to 4, or on a grid read with -ig; the part file\n"
             "                           OUT.part.P and the schedule OUT.comm.P go beside -o OUT; -o X.pvtu\n"
             "                           writes one piece X_p.vtu per part)\n"
             "    --graph FILE.graph     Case 5 on a METIS/Chaco graph (with -p, types 2 to 4): the parts\n"
             "                           go to OUT.part.P (-o OUT; FILE.graph.part.P without -o), one\n"
             "                           0-based part a line, as gpmetis writes them\n"
             "    -i FILE.dat            an airfoil element (Selig, Lednicer or two surfaces); once per\n"
             "                           element (-i slat.dat -i main.dat -i flap.dat), one curve each,\n"
             "                           named airfoil, or element_1, element_2, ...; needs --far-field\n"
             "    --far-field circle:R:N a circle of N points, radius R chords, round the first element's\n"
             "                           bounding-box centre (a chord: the box's width in x), or\n"
             "    --far-field rect:XMIN,YMIN,XMAX,YMAX:N  a rectangle in chords from that centre, N points\n"
             "                           a side; the last curve, named farfield\n"
             "    -is FILE.csv|.vtu|.vtk Case 4: SU2's restart_flow.csv (columns by name), or a VTK file's\n"
             "                           point data (Density, Momentum, Energy as SU2 writes them, or rho,\n"
             "                           U, p as foamToVTK does, with --gamma), matched to the grid's "
             "points\n"
             "                           by coordinates\n"
             "    -os FILE.csv|.vtu      Case 4: the adapted solution as SU2's restart_flow.csv, or as a\n"
             "                           .vtu's point data in the form -is gave (rho, U, p from foamToVTK;\n"
             "                           else Density, Momentum, Energy); any other name a HARLEY solution\n"
             "                           file; -os may be given several times\n"
             "    --marker K:NAME[:KIND] names curve K (from 1, the input's order) for the solver formats;\n"
             "                           KIND wall, farfield, inlet, outlet, symmetry or a word of your own\n"
             "                           (repeatable; a file INPUT.markers beside the input, lines K NAME "
             "[KIND],\n"
             "                           is read first; a grid with named curves is written with G.markers)\n"
             "    --msh-version V        -o X.msh writes Gmsh MSH 4.1 or 2.2        <default:4.1>\n") +
         sizeUsageText() + layerUsageText() +
         "    --smooth C             smoothing coefficient in [0,1]\n"
         "    --smooth-iters N       number of smoothing iterations\n"
         "                           (these answer the manual's questions; without them harley asks\n"
         "                           on standard input, where / or an empty line takes the default)\n"
         "    -h, --help             this text\n"
         "    --version              the program's version\n"
         "  -o chooses the format by the name: .su2 SU2; .msh Gmsh; .mesh Medit (+ .sol with a solution);\n"
         "  .node Triangle (.node, .ele and .poly); .cgns CGNS (markers as BAR_2 sections and boundary\n"
         "  conditions); a name ending in constant/polyMesh an OpenFOAM polyMesh (one cell thick; the\n"
         "  folders are made); .vtu a VTK unstructured grid; any other a HARLEY grid.\n"
         "  -o may be given several times: every file is written from the same mesh.\n"
         "  The .vtu, .pvtu, .vtk and .cgns formats are modules harley loads when a run uses them, from\n"
         "  lib/harley beside its bin folder (HARLEY_FORMAT_MODULE_DIR=DIR: from DIR, for tests).\n"
         "  Exit status: 0 done; 1 a bad input file, an output not written, or a request no input can\n"
         "  meet (the reason is printed); 2 a malformed command line.\n";
}

}  // namespace harley::cli
