#pragma once
/// \file MeshFormats.h
/// The mesh file formats a run can write, in one registry that `harley -o` and the studio's exports both
/// choose from: a name, the extensions that select it, whether the file opens again as the document, and
/// its writer. The engine registers the HARLEY grid (coreMeshFormats); the VTK layer adds the .vtu
/// (vtk/VtkFormats.h); the solver formats register the same way. A name with no registered extension is a
/// HARLEY grid, as the manual's `-o` takes any name.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "io/GmshFile.h"
#include "io/Grid.h"
#include "io/Markers.h"
#include "io/Solution.h"
#include "mesh/GridNumbering.h"
#include "mesh/Mesh.h"
#include "pipeline/FormatRegistry.h"
#include "util/Progress.h"

namespace harley::pipeline {

/// A flow solution a format may carry beside the cells.
struct SolutionData {
  std::span<const Conserved> values;  ///< U per mesh vertex id
  double gamma = 1.4;
  std::span<const double> cellMeasure;  ///< the refinement measure per triangle slot (may be empty)
  std::string measureName;
};

/// What a mesh file is written from: the mesh and its grid (gridOf), and what else there is.
struct MeshOutput {
  const Mesh* mesh = nullptr;
  const Grid* grid = nullptr;
  /// The grid's numbering alone (gridNumberingOf), for a format that writes from it
  /// (MeshFormat::writesFromNumbering) where there is no grid.
  const GridNumbering* numbering = nullptr;
  const SolutionData* solution = nullptr;  ///< null: no solution
  ProgressObserver* observer = nullptr;    ///< progress and Cancel, for a writer that reports them
  /// One marker per grid curve (GridOutcome::markers); empty or short: the defaults `curve_K`.
  std::span<const Marker> markers;
  /// The mesh vertex of each grid point (GridOutcome::meshVertexOfGridPoint); empty: found by coordinates.
  std::span<const VertexId> meshVertexOfGridPoint;
  /// The .msh version (`--msh-version`).
  MshVersion mshVersion = MshVersion::V41;
};

class MeshFormat {
 public:
  virtual ~MeshFormat() = default;
  /// "HARLEY grid", "VTK unstructured grid".
  virtual std::string name() const = 0;
  /// With the dot: ".grid", ".vtu" (or a name's end without one: "constant/polyMesh"), matched whatever
  /// the case. The first is the one a dialog suggests.
  virtual std::vector<std::string> extensions() const = 0;
  /// True when the file can be opened again as the same document (its curves and numbering kept): writing
  /// it saves the studio's document. A view format (.vtu) cannot.
  virtual bool opensAsDocument() const = 0;
  /// True when the writer reads MeshOutput::grid (the grid numbering); false when the mesh is enough.
  virtual bool needsGrid() const = 0;
  /// True when the writer can do with MeshOutput::numbering and the mesh in place of the grid (the HARLEY
  /// grid, written straight from the mesh): a run whose every output says so never builds the grid.
  virtual bool writesFromNumbering() const { return false; }
  /// Writes atomically (nothing is left at `path` on failure); throws OutputError naming the path.
  virtual void write(const std::string& path, const MeshOutput& output) const = 0;
};

/// The mesh formats (FormatRegistry.h: the order added, the fallback, the extension lookup whatever the
/// case, `byExtension`, `withExtension`, `formats`), with the writer's choice for a path.
class MeshFormatRegistry : public FormatRegistry<MeshFormat> {
 public:
  /// The format for `path`: by extension, else the fallback. Throws OutputError when there is neither.
  const MeshFormat& forPath(const std::string& path) const;
};

/// The engine's own formats: the HARLEY grid (.grid, .dat), also the fallback, which writes the marker
/// sidecar `FILE.markers` beside the grid when the markers are not all default (io/MarkerFile.h); and the
/// solver formats (SolverFormats.h): SU2 (.su2), Gmsh (.msh), Medit (.mesh) and Triangle (.node).
MeshFormatRegistry coreMeshFormats();

}  // namespace harley::pipeline
