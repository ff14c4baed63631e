#pragma once
/// \file IncrementalUpdate.h
/// Keeps a mesh's render data set (meshToPolyData's layout: point k is mesh vertex k, one triangle per cell
/// in slot order) in step with an edit by writing only what the edit changed (EditChanges): the added,
/// moved and renumbered points, the cells of the changed triangle slots, and the cells of the slots at the
/// end of the array, which insertions add and removals compact. The result equals a rebuild by
/// meshToPolyData (tests/ui/EditStudioTest checks it).

#include <vtkSmartPointer.h>

#include <cstdint>
#include <vector>

#include "edit/EditResult.h"
#include "mesh/Mesh.h"

class vtkPolyData;

namespace harley::vtkio {

class IncrementalMeshData {
 public:
  /// Starts following `data`, which meshToPolyData made of `mesh`.
  void reset(const Mesh& mesh);
  /// Brings `data` (in step with the mesh before the change) to `mesh` after it. Returns false, changing
  /// nothing, when it cannot be done by parts (a whole-domain change, a slot that stopped or started being a
  /// cell below the end of the array): then rebuild and reset().
  bool apply(vtkPolyData* data, const Mesh& mesh, const EditChanges& changes);

 private:
  // Index of each slot's cell in the data set, -1 for a slot that is no cell.
  std::vector<std::int64_t> cellOfSlot_;
  std::int64_t cells_ = 0;
};

}  // namespace harley::vtkio
