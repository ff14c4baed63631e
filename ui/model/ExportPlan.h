#pragma once
/// \file ExportPlan.h
/// An export split so its writing can run off the GUI thread: the plan is made on the GUI thread from the
/// document as it is then (its checks read the document; its `write` reads the document's DeferredCopy,
/// made when the writing starts), and its `write` runs in an EngineJob, or at once for exportNow. Each kind
/// of file the studio writes is an ExportKind.

#include <QString>
#include <functional>
#include <string>

#include "pipeline/MeshFormats.h"
#include "util/Progress.h"

namespace harley::ui {

enum class ExportKind {
  Grid,            ///< the HARLEY grid (export-grid)
  Solution,        ///< the solution in the grid's order (export-solution)
  Vtu,             ///< the mesh (and solution) as .vtu (export-vtu)
  PartFile,        ///< a partition's part file (export-part)
  Schedule,        ///< its communication schedule (export-schedule)
  PartitionedVtu,  ///< the .vtu with the parts (export-partitioned-vtu)
  Pvtu,            ///< a .pvtu with one .vtu piece per part (export-pvtu)
  ByName,          ///< the mesh in the format the file's extension selects (export; MeshFormats.h)
  // The solver formats (issue 18), each written by its registry entry whatever the name's extension:
  Su2,       ///< export-su2
  Msh41,     ///< export-msh (Gmsh MSH 4.1)
  Msh22,     ///< export-msh --msh-version 2.2
  Cgns,      ///< export-cgns
  Foam,      ///< export-foam (the polyMesh folder)
  Medit,     ///< export-medit (.mesh, and .sol with a solution)
  Triangle,  ///< export-triangle (.node, .ele and .poly)
};

/// The registry extension of a solver format's kind (".su2", "constant/polyMesh"); empty for the others.
std::string solverFormatExtension(ExportKind kind);

/// The mesh formats the studio writes: the engine's and VTK's (the same registry as `harley -o`).
const pipeline::MeshFormatRegistry& meshFormats();

struct ExportPlan {
  /// Non-empty: there is nothing to write, and why (no mesh, no solution, no partition).
  QString error;
  /// Writes the file atomically; throws OutputError (or GeometryError) with the message, and
  /// OperationCancelled when the observer (may be null) asked to stop, leaving nothing at the path.
  std::function<void(ProgressObserver*)> write;
  /// Writing it makes the document count as saved: only a file that can be opened again as this document
  /// (the HARLEY grid). A .vtu, .pvtu, solution or partition file alone cannot, so the changes stay unsaved.
  bool marksSaved = false;
};

}  // namespace harley::ui
