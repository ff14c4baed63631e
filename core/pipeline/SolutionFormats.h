#pragma once
/// \file SolutionFormats.h
/// The flow-solution file formats, in one registry that `harley -is`/`-os`, `harley-field --l1-error` and
/// the studio's open-solution all choose from by the file's extension, as pipeline/MeshFormats.h does for
/// meshes: a HARLEY solution file (formats.md section 3, the fallback for a name no extension selects), or
/// another solver's values at its own points (SU2's restart_flow.csv; a .vtu or .vtk), matched to the
/// grid's points by coordinates (io/PointSolution.h). The engine registers the HARLEY file and the .csv
/// (coreSolutionFormats), with the VTK files refused for want of VTK; the VTK layer's formats take their
/// extensions over (vtk/VtkSolutionFormats.h).

#include <memory>
#include <string>
#include <vector>

#include "geometry/Point.h"
#include "io/Grid.h"
#include "io/PointSolution.h"
#include "io/Solution.h"
#include "pipeline/FormatRegistry.h"
#include "util/Progress.h"

namespace harley::pipeline {

/// A solution read for a grid: one value per grid point, in the grid's order, and the form the file gave
/// the state in (a HARLEY file and a .csv are conservative).
struct SolutionInput {
  Solution solution;
  PointForm form = PointForm::Conservative;
};

/// What a solution file is written from.
struct SolutionOutput {
  const Grid* grid = nullptr;
  const Solution* solution = nullptr;        ///< one value per grid point
  SolutionEncoding encoding;                 ///< a HARLEY file's
  PointForm form = PointForm::Conservative;  ///< a point-data file's (.vtu)
  double gamma = 1.4;
};

class SolutionFormat {
 public:
  virtual ~SolutionFormat() = default;
  /// "HARLEY solution", "SU2 restart CSV".
  virtual std::string name() const = 0;
  /// With the dot (".csv"), matched whatever the case: the names the reader takes.
  virtual std::vector<std::string> extensions() const = 0;
  /// The names the writer takes (a legacy .vtk is read, never written): by default the reader's.
  virtual std::vector<std::string> writtenExtensions() const { return extensions(); }
  /// True when the file holds another solver's points, matched to the grid's by coordinates (read() needs
  /// the grid's points); false when its values are in the grid's order.
  virtual bool atItsOwnPoints() const = 0;
  /// Reads `path` for a grid with `gridPoints` (used when atItsOwnPoints()); `gamma` turns a primitive
  /// state into conserved variables. Throws InputError naming the file (and line or grid point).
  virtual SolutionInput read(const std::string& path, const std::vector<Point2>& gridPoints, double gamma,
                             ProgressObserver* observer) const = 0;
  /// Writes atomically; throws OutputError naming the path.
  virtual void write(const std::string& path, const SolutionOutput& output) const = 0;
};

/// The solution formats (FormatRegistry.h: the order added, the fallback, the extension lookup whatever
/// the case, `formats`), with the reader's and the writer's choice for a path.
class SolutionFormatRegistry : public FormatRegistry<SolutionFormat> {
 public:
  /// The format that reads `path`: by its extension (case-insensitive), else the fallback.
  const SolutionFormat& forReading(const std::string& path) const;
  /// The format that writes `path`: by its written extensions, else the fallback.
  const SolutionFormat& forWriting(const std::string& path) const;
};

/// The engine's formats: the HARLEY solution file (the fallback), SU2's restart_flow.csv, and .vtu/.vtk
/// refused with the reason ("needs a build with VTK") until the VTK layer's format takes them over.
SolutionFormatRegistry coreSolutionFormats();

}  // namespace harley::pipeline
