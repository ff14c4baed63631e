#pragma once
/// \file InteractionLod.h
/// The mesh view's level of detail while the camera moves (as ParaView does it): a large mesh is drawn as
/// a clustered copy of at most about targetCells() triangles (render/VertexClustering.h) while the user
/// pans or zooms, and at full detail again when the move stops. Only meshes of more than minCells() shown
/// cells get one; below that nothing changes. The copy is built at the first move and kept until the data
/// set it was made of changes (its object or its modification time: points, cells, the field's arrays); its
/// mapper mirrors the mesh mapper's colouring (lookup table, scalar mode and range, array, interpolation)
/// each time it is shown, and its actor the mesh actor's flat colour, without edges. MeshView decides when
/// the camera is moving and hides what else makes frames slow (the vertices); the camera is never touched,
/// so the still frame after a move is the one drawn without the copy.

#include <vtkSmartPointer.h>

#include "render/VertexClustering.h"

class vtkActor;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;

namespace harley::ui {

class InteractionLod {
 public:
  /// Meshes of more shown cells than this get a level of detail (measured on the 2-core llvmpipe machine:
  /// docs/performance.md).
  static constexpr long long kDefaultMinCells = 200'000;
  /// The clustered copy's size: at most about this many triangles.
  static constexpr long long kDefaultTargetCells = 100'000;

  /// Adds its (hidden) actor to `renderer`.
  explicit InteractionLod(vtkRenderer* renderer);
  ~InteractionLod();
  InteractionLod(const InteractionLod&) = delete;
  InteractionLod& operator=(const InteractionLod&) = delete;

  /// Draws the copy of `source` instead of `meshActor` (drawn by `meshMapper`) when `moving` and the
  /// source has more than minCells() polys, building it when it is missing or out of date; otherwise
  /// draws the mesh actor and hides the copy. Null arguments: the copy is hidden. Returns shown().
  bool update(bool moving, vtkActor* meshActor, vtkPolyDataMapper* meshMapper, vtkPolyData* source);
  /// Takes `copy`, clustered on `grid` from `source` as it is now (off the GUI thread: render/MeshScene.h),
  /// as the copy of `source`, so the next update() need not build one; counts as a build.
  void adopt(vtkPolyData* copy, const ClusterGrid& grid, vtkPolyData* source, double seconds);
  /// Whether the copy is drawn instead of the mesh now.
  bool shown() const { return shown_; }

  void setMinCells(long long cells) { minCells_ = cells; }
  long long minCells() const { return minCells_; }
  /// Takes effect at the next build (the cached copy is dropped).
  void setTargetCells(long long cells);
  long long targetCells() const { return targetCells_; }

  /// The copy last built (null before the first) and the grid it was clustered on.
  vtkPolyData* data() const;
  const ClusterGrid& grid() const { return grid_; }
  /// The copy's actor and mapper (hidden when not shown).
  vtkActor* actor() const;
  vtkPolyDataMapper* mapper() const;
  /// How many copies were built (here or adopted), and how long the last build took.
  int builds() const { return builds_; }
  double lastBuildSeconds() const { return lastBuildSeconds_; }

 private:
  void mirror(vtkActor* meshActor, vtkPolyDataMapper* meshMapper);

  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkPolyDataMapper> mapper_;
  vtkSmartPointer<vtkPolyData> data_;
  ClusterGrid grid_;
  // What the copy was made of: compared only, never dereferenced (a new object has a newer time anyway).
  const vtkPolyData* source_ = nullptr;
  unsigned long sourceTime_ = 0;
  long long minCells_ = kDefaultMinCells, targetCells_ = kDefaultTargetCells;
  bool shown_ = false;
  int builds_ = 0;
  double lastBuildSeconds_ = 0.0;
};

}  // namespace harley::ui
