// harley-field: writes the solution file of an exact 2-D Euler field (ExactFields.h) sampled at every point
// of a HARLEY grid, and the boundary point file of a field's standard domain, so that Case 4 (solution
// adaptive refinement) can be tried without a flow solver.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <new>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "DensityError.h"
#include "ExactFields.h"
#include "common/SolutionByExtension.h"
#include "io/GridFile.h"
#include "io/PointFile.h"
#include "io/SolutionFile.h"
#include "util/Errors.h"

namespace {

using namespace harley;
using namespace harley::fields;

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;  // unreadable grid, a point without a state, an output that cannot be written
constexpr int kExitUsage = 2;    // the command line itself is wrong

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A field parameter flag: the field it belongs to ("" = every field), how many numbers it takes.
struct ParameterFlag {
  const char* flag;
  const char* field;
  int count;
};

constexpr ParameterFlag kParameterFlags[] = {
    {"--rho", "linear", 3},
    {"--rhou", "linear", 3},
    {"--rhov", "linear", 3},
    {"--energy", "linear", 3},
    {"--width", "oblique-shock", 1},
    {"--kmin", "ringleb", 1},
    {"--kmax", "ringleb", 1},
    {"--qmin", "ringleb", 1},
    {"--mach-inner", "supersonic-vortex", 1},
    {"--r-inner", "supersonic-vortex", 1},
    {"--r-outer", "supersonic-vortex", 1},
    {"--rho-inner", "supersonic-vortex", 1},
    {"--beta", "isentropic-vortex", 1},
    {"--center", "isentropic-vortex", 2},
    {"--uinf", "isentropic-vortex", 1},
    {"--vinf", "isentropic-vortex", 1},
    {"--half-width", "linear isentropic-vortex", 1},
    {"--gamma", "", 1},
    {"--fsmach", "", 1},
};

const std::vector<std::string> kFields = {"linear", "oblique-shock", "ringleb", "supersonic-vortex",
                                          "isentropic-vortex"};

std::string usageText() {
  return "harley-field: the solution file of an exact 2-D Euler field on a HARLEY grid\n"
         "usage:\n"
         "  harley-field FIELD -ig GRID -os SOLN [field parameters] [--gamma G] [--fsmach M]\n"
         "               [--ascii | --real4] [--big-endian]\n"
         "  harley-field FIELD --domain-points FILE [--resolution N] [--fill H] [field parameters]\n"
         "  harley-field FIELD -ig GRID --l1-error SOLN [field parameters] [--gamma G]\n"
         "  harley-field --help\n"
         "\n"
         "  -ig [-IG] GRID         the grid (formats.md section 2); the field is evaluated at every point\n"
         "  -os [-OS] SOLN         the solution file written (formats.md section 3): conserved variables\n"
         "                         (rho, rho u, rho v, E) in grid order; header fsmach (the field's\n"
         "                         free-stream Mach number, 0 if it has none), alpha 0, re 0, time 0\n"
         "  --ascii                write the ASCII variant (default: binary little-endian REAL*8)\n"
         "  --real4                write REAL*4\n"
         "  --big-endian           write big-endian\n"
         "  --fsmach M             the header's free-stream Mach number instead of the field's\n"
         "  --gamma G              ratio of specific heats (default 1.4; oblique-shock and ringleb are\n"
         "                         the gamma = 1.4 solutions only)\n"
         "  --l1-error SOLN        print \"L1 density error E\": E the integral over GRID's cells of\n"
         "                         |rho - rho_exact|, rho linear in each cell through SOLN's point values\n"
         "                         (a HARLEY solution, SU2's restart_flow.csv, or a .vtu/.vtk's point\n"
         "                         data as harley -is reads them, with --gamma); writes nothing\n"
         "  --domain-points FILE   write the boundary of the field's standard domain as a point file\n"
         "                         (formats.md section 1), one closed curve, to mesh with harley -i\n"
         "  --resolution N         about N boundary segments in all, by arc length (default 200, or\n"
         "                         the perimeter / H with --fill)\n"
         "  --fill H               add interior points on a triangular lattice of spacing H (at least\n"
         "                         0.6 H from the boundary): harley -i then makes a near-uniform grid\n"
         "                         of cells of area about 0.433 H^2\n"
         "\n"
         "fields and their parameters (defaults in brackets; A,B,C means A + B x + C y):\n"
         "  linear                every conserved variable affine in x and y\n"
         "    --rho A,B,C [1,0.01,0.02]   --rhou A,B,C [0.5,0.03,-0.01]\n"
         "    --rhov A,B,C [-0.2,0.01,0.02]   --energy A,B,C [5,0.05,0.04]\n"
         "    --half-width H [10]   domain [-H,H]^2\n"
         "  oblique-shock         regular shock reflection in the channel [0,4]x[0,1] (Yee, Warming and\n"
         "                        Harten): inflow (rho,u,v,p) = (1,2.9,0,1/1.4), behind the incident shock\n"
         "                        (1.69997,2.61934,-0.50632,1.52819), behind the reflected one\n"
         "                        (2.687234,2.401504,0,2.933976); incident shock from (0,1) at 29.0002 deg,\n"
         "                        reflected from (1.80403,0) at 23.2791 deg; fsmach 2.9\n"
         "    --width W [0]        shocks smoothed by (1 + tanh(d/W))/2, d the distance to the shock\n"
         "  ringleb               Ringleb's flow (hodograph solution; isentropic, H constant)\n"
         "    --kmin K [0.7] --kmax K [1.2] --qmin Q [0.5]   domain: streamlines kmin..kmax, speed >= qmin\n"
         "  supersonic-vortex     isentropic flow between arcs r = r_i and r_o, rho_i = 1, c_i = 1\n"
         "    --mach-inner M [2.25] --r-inner R [1] --r-outer R [1.384] --rho-inner D [1]\n"
         "                        domain: the quarter annulus in the first quadrant; fsmach M_i\n"
         "  isentropic-vortex     Shu's isentropic vortex in a uniform stream (rho = p = 1 far away)\n"
         "    --beta B [5] --center X,Y [5,5] --uinf U [1] --vinf V [1] --half-width H [5]\n"
         "                        domain: the square of half-width H about the centre\n"
         "\n"
         "exit status: 0 done, 1 a file could not be read or written or a point has no state, 2 a bad\n"
         "command line; nothing is written unless everything succeeds\n";
}

std::vector<double> parseNumbers(const std::string& flag, const std::string& text, int count) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || errno == ERANGE || !std::isfinite(v))
      throw UsageError(flag + " takes " +
                       (count == 1 ? "a number" : std::to_string(count) + " numbers A,B,...") + ", not \"" +
                       text + "\"");
    values.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (static_cast<int>(values.size()) != count)
    throw UsageError(flag + " takes " + std::to_string(count) + " comma-separated numbers, not \"" + text +
                     "\"");
  return values;
}

struct CommandLine {
  std::string field;
  std::string grid, solution, domainPoints, errorOf;
  bool help = false, ascii = false, real4 = false, bigEndian = false;
  std::size_t resolution = 200;
  bool resolutionGiven = false;
  std::optional<double> fill;
  std::map<std::string, std::vector<double>> parameters;

  double number(const std::string& flag, double fallback, int index = 0) const {
    const auto it = parameters.find(flag);
    return it == parameters.end() ? fallback : it->second[static_cast<std::size_t>(index)];
  }
  bool has(const std::string& flag) const { return parameters.count(flag) != 0; }
};

bool appliesTo(const ParameterFlag& p, const std::string& field) {
  if (*p.field == '\0') return true;
  std::istringstream names(p.field);
  std::string name;
  while (names >> name)
    if (name == field) return true;
  return false;
}

CommandLine parseCommandLine(const std::vector<std::string>& args) {
  CommandLine cl;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& arg = args[k];
    const auto value = [&](const char* what) -> std::string {
      if (k + 1 >= args.size() || args[k + 1].empty())
        throw UsageError("option " + arg + " needs " + what + " after it");
      return args[++k];
    };
    if (arg == "--help" || arg == "-h") {
      cl.help = true;
    } else if (arg == "-ig" || arg == "-IG") {
      cl.grid = value("a grid file name");
    } else if (arg == "-os" || arg == "-OS") {
      cl.solution = value("a solution file name");
    } else if (arg == "--l1-error") {
      cl.errorOf = value("a solution file name");
    } else if (arg == "--domain-points") {
      cl.domainPoints = value("a point file name");
    } else if (arg == "--ascii") {
      cl.ascii = true;
    } else if (arg == "--real4") {
      cl.real4 = true;
    } else if (arg == "--big-endian") {
      cl.bigEndian = true;
    } else if (arg == "--resolution") {
      const std::string v = value("a number of boundary segments");
      const double n = parseNumbers(arg, v, 1)[0];
      if (n != std::floor(n) || n < 8 || n > 1e7)
        throw UsageError("--resolution takes a whole number of segments from 8 to 10000000, not \"" + v +
                         "\"");
      cl.resolution = static_cast<std::size_t>(n);
      cl.resolutionGiven = true;
    } else if (arg == "--fill") {
      const std::string v = value("a lattice spacing");
      const double h = parseNumbers(arg, v, 1)[0];
      if (!(h > 0)) throw UsageError("--fill takes a positive lattice spacing, not \"" + v + "\"");
      cl.fill = h;
    } else if (arg.starts_with("-")) {
      const ParameterFlag* found = nullptr;
      for (const ParameterFlag& p : kParameterFlags)
        if (arg == p.flag) found = &p;
      if (!found) throw UsageError("unknown option \"" + arg + "\" (harley-field --help lists the options)");
      cl.parameters[arg] =
          parseNumbers(arg, value(found->count == 1 ? "a number" : "comma-separated numbers"), found->count);
    } else if (cl.field.empty()) {
      cl.field = arg;
    } else {
      throw UsageError("unexpected argument \"" + arg + "\" (the field is already " + cl.field + ")");
    }
  }
  if (cl.help) return cl;
  if (cl.field.empty())
    throw UsageError(
        "no field given: name one of linear, oblique-shock, ringleb, supersonic-vortex, "
        "isentropic-vortex");
  if (std::find(kFields.begin(), kFields.end(), cl.field) == kFields.end())
    throw UsageError(
        "unknown field \"" + cl.field +
        "\": the fields are linear, oblique-shock, ringleb, supersonic-vortex, isentropic-vortex");
  for (const auto& [flag, values] : cl.parameters) {
    for (const ParameterFlag& p : kParameterFlags)
      if (flag == p.flag && !appliesTo(p, cl.field))
        throw UsageError(flag + " is not a parameter of " + cl.field + " (it belongs to " + p.field + ")");
  }
  if (!cl.errorOf.empty()) {
    if (cl.grid.empty()) throw UsageError("--l1-error needs the grid the solution is on: give -ig GRID");
    if (!cl.solution.empty() || !cl.domainPoints.empty())
      throw UsageError("--l1-error only measures: it cannot be combined with -os or --domain-points");
    return cl;
  }
  if (cl.grid.empty() != cl.solution.empty())
    throw UsageError(cl.grid.empty() ? "-os needs the grid to sample the field on: give -ig GRID"
                                     : "-ig needs a solution file to write: give -os SOLN");
  if (cl.grid.empty() && cl.domainPoints.empty())
    throw UsageError("nothing to do: give -ig GRID -os SOLN, or --domain-points FILE");
  if (cl.ascii && (cl.real4 || cl.bigEndian))
    throw UsageError("--ascii cannot be combined with --real4 or --big-endian (they are binary encodings)");
  if ((cl.ascii || cl.real4 || cl.bigEndian || cl.has("--fsmach")) && cl.solution.empty())
    throw UsageError(
        "--ascii, --real4, --big-endian and --fsmach are about the solution file: give -ig and -os");
  if ((cl.resolutionGiven || cl.fill) && cl.domainPoints.empty())
    throw UsageError("--resolution and --fill are about the domain points: give --domain-points FILE");
  if (!cl.grid.empty() && !cl.domainPoints.empty() &&
      (cl.domainPoints == cl.solution || cl.domainPoints == cl.grid))
    throw UsageError("--domain-points must name another file than -ig and -os");
  if (!cl.grid.empty() && cl.grid == cl.solution)
    throw UsageError("-os must name another file than the grid -ig");
  return cl;
}

// A field ready to evaluate: its state function, its free-stream Mach number, its domain.
struct Field {
  std::function<Conserved(Point2)> state;
  double fsmach = 0.0;
  std::function<Polygon(std::size_t)> domain;
  double gamma = kDefaultGamma;
};

// Builds the field; std::invalid_argument for a parameter it cannot have.
Field makeField(const CommandLine& cl) {
  Field f;
  f.gamma = cl.number("--gamma", kDefaultGamma);
  if (!(f.gamma > 1.0))
    throw std::invalid_argument("--gamma must be above 1, not " + std::to_string(f.gamma));
  if (cl.field == "linear") {
    LinearField lf;
    const auto affine = [&](const char* flag, LinearField::Affine& a) {
      if (cl.has(flag)) a = {cl.number(flag, 0, 0), cl.number(flag, 0, 1), cl.number(flag, 0, 2)};
    };
    affine("--rho", lf.rho);
    affine("--rhou", lf.rhoU);
    affine("--rhov", lf.rhoV);
    affine("--energy", lf.E);
    lf.halfWidth = cl.number("--half-width", lf.halfWidth);
    f.state = [lf](Point2 p) { return lf.state(p); };
    f.domain = [lf](std::size_t n) { return lf.domainBoundary(n); };
  } else if (cl.field == "oblique-shock") {
    const ObliqueShockReflection shock(cl.number("--width", 0.0), f.gamma);
    f.fsmach = shock.freestreamMach();
    f.state = [shock](Point2 p) { return shock.state(p); };
    f.domain = [shock](std::size_t n) { return shock.domainBoundary(n); };
  } else if (cl.field == "ringleb") {
    RinglebFlow flow(f.gamma);
    flow.kMin = cl.number("--kmin", flow.kMin);
    flow.kMax = cl.number("--kmax", flow.kMax);
    flow.qMin = cl.number("--qmin", flow.qMin);
    f.state = [flow](Point2 p) { return flow.state(p); };
    f.domain = [flow](std::size_t n) { return flow.domainBoundary(n); };
  } else if (cl.field == "supersonic-vortex") {
    SupersonicVortex v;
    v.gamma = f.gamma;
    v.machInner = cl.number("--mach-inner", v.machInner);
    v.rInner = cl.number("--r-inner", v.rInner);
    v.rOuter = cl.number("--r-outer", v.rOuter);
    v.rhoInner = cl.number("--rho-inner", v.rhoInner);
    v.validate();
    f.fsmach = v.machInner;
    f.state = [v](Point2 p) { return v.state(p); };
    f.domain = [v](std::size_t n) { return v.domainBoundary(n); };
  } else {
    IsentropicVortex v;
    v.gamma = f.gamma;
    v.beta = cl.number("--beta", v.beta);
    v.xc = cl.number("--center", v.xc, 0);
    v.yc = cl.number("--center", v.yc, 1);
    v.uInf = cl.number("--uinf", v.uInf);
    v.vInf = cl.number("--vinf", v.vInf);
    v.halfWidth = cl.number("--half-width", v.halfWidth);
    v.validate();
    f.fsmach = v.freestreamMach();
    f.state = [v](Point2 p) { return v.state(p); };
    f.domain = [v](std::size_t n) { return v.domainBoundary(n); };
  }
  return f;
}

std::string describe(const SolutionEncoding& e) {
  if (e.kind == SolutionEncoding::Kind::Ascii) return "ASCII";
  return std::string("binary REAL*") + (e.realBytes == 4 ? "4" : "8") +
         (e.bigEndian ? " big-endian" : " little-endian");
}

std::string coordinates(Point2 p) {
  std::ostringstream s;
  s.precision(17);
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}

// --l1-error: the solution read as harley -is reads it, measured against the field.
int printDensityError(const CommandLine& cl, const Field& field) {
  double error = 0.0;
  try {
    const Grid grid = readGridFile(cl.grid);
    const Solution solution = cli::readSolutionByExtension(cl.errorOf, grid, field.gamma);
    error = l1DensityError(grid, solution.values, [&](Point2 p) { return field.state(p).rho; });
  } catch (const InputError& e) {
    std::cerr << "harley-field: " << e.what() << "\n";
    return kExitFailure;
  } catch (const std::domain_error& e) {
    std::cerr << "harley-field: " << cl.grid << ": " << e.what() << "\n";
    return kExitFailure;
  } catch (const std::invalid_argument& e) {
    std::cerr << "harley-field: " << cl.errorOf << ": " << e.what() << "\n";
    return kExitFailure;
  }
  std::cout << "L1 density error " << std::setprecision(10) << error << "\n";
  return kExitOk;
}

int run(const CommandLine& cl) {
  Field field;
  Polygon domain;
  std::vector<Point2> interior;
  try {
    field = makeField(cl);
    if (!cl.domainPoints.empty()) {
      domain = field.domain(cl.resolution);
      if (cl.fill) {
        // The boundary spaced as the lattice, unless told otherwise.
        if (!cl.resolutionGiven) {
          const double n = std::round(perimeter(domain) / *cl.fill);
          if (!(n >= 8 && n <= 1e7))
            throw std::invalid_argument("--fill " + std::to_string(*cl.fill) + " gives " + std::to_string(n) +
                                        " boundary segments; it must give 8 to 10000000");
          domain = field.domain(static_cast<std::size_t>(n));
        }
        interior = latticePoints(domain, *cl.fill);
      }
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << "harley-field: " << e.what() << "\n";
    return kExitUsage;
  }

  if (!cl.errorOf.empty()) return printDensityError(cl, field);

  // Everything is computed and checked before anything is written.
  Solution solution;
  if (!cl.grid.empty()) {
    Grid grid;
    try {
      grid = readGridFile(cl.grid);
    } catch (const InputError& e) {
      std::cerr << "harley-field: " << e.what() << "\n";
      return kExitFailure;
    }
    solution.fsmach = cl.number("--fsmach", field.fsmach);
    solution.values.reserve(grid.points.size());
    for (std::size_t i = 0; i < grid.points.size(); ++i) {
      const Point2 p = grid.points[i];
      const auto where = [&] {
        return cl.grid + ": point " + std::to_string(i + 1) + " " + coordinates(p) + ": ";
      };
      Conserved u;
      try {
        u = field.state(p);
      } catch (const std::domain_error& e) {
        std::cerr << "harley-field: " << where() << e.what() << "\n";
        return kExitFailure;
      }
      const double pr = pressure(u, field.gamma);
      if (!std::isfinite(u.rho) || !std::isfinite(u.rhoU) || !std::isfinite(u.rhoV) || !std::isfinite(u.E) ||
          !(u.rho > 0.0) || !(pr > 0.0) || !std::isfinite(pr)) {
        std::ostringstream s;
        s.precision(10);
        s << cl.field << ": density " << u.rho << " and pressure " << pr
          << " there: both must be positive and finite (choose other parameters)";
        std::cerr << "harley-field: " << where() << s.str() << "\n";
        return kExitFailure;
      }
      solution.values.push_back(u);
    }
    solution.encoding.kind = cl.ascii ? SolutionEncoding::Kind::Ascii : SolutionEncoding::Kind::Binary;
    solution.encoding.realBytes = cl.real4 ? 4 : 8;
    solution.encoding.bigEndian = cl.bigEndian;
  }

  try {
    if (!cl.grid.empty()) writeSolutionFile(cl.solution, solution, solution.encoding);
    if (!cl.domainPoints.empty()) {
      PointInput input;
      input.fileName = cl.domainPoints;
      input.curves.push_back(InputCurve{domain, {}});
      input.interior = interior;
      writePointFile(cl.domainPoints, input);
    }
  } catch (const OutputError& e) {
    std::cerr << "harley-field: " << e.what() << "\n";
    return kExitFailure;
  }
  if (!cl.grid.empty())
    std::cout << cl.field << ": " << solution.values.size() << " points of " << cl.grid << " -> "
              << cl.solution << " (" << describe(solution.encoding) << ", fsmach " << solution.fsmach
              << ")\n";
  if (!cl.domainPoints.empty())
    std::cout << cl.field << ": domain boundary of " << domain.size() << " points"
              << (cl.fill ? " and " + std::to_string(interior.size()) + " interior points" : std::string())
              << " -> " << cl.domainPoints << "\n";
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cerr << usageText();
    return kExitUsage;
  }
  try {
    const CommandLine cl = parseCommandLine(args);
    if (cl.help) {
      std::cout << usageText();
      return kExitOk;
    }
    return run(cl);
  } catch (const UsageError& e) {
    std::cerr << "harley-field: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::bad_alloc&) {
    std::cerr << "harley-field: out of memory\n";
    return kExitFailure;
  }
}
