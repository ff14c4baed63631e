#pragma once
/// \file MeshScene.h
/// What the mesh view draws of a document's mesh, as VTK data of its own (the layout of render/RenderData.h):
/// the points and the shown cells with the field's array, the field, the contour lines, the curves, the
/// bounds and mean edge, the incremental update's index, and the level of detail's copy. Building it is a
/// function of a DocumentView and a SceneRequest alone, so MeshView builds it on the GUI thread for a small
/// mesh and on a worker for a large one (issue 17: a 10^6-cell result blocked the GUI thread for a second),
/// and installs it on the GUI thread either way; nothing built here is shared with the picture shown.
///
/// The build reads the document in its first part (readScene: points, cells, field, curves) and only its
/// own data in the second (finishScene: contour lines, the level of detail's copy), so a worker need hold
/// the live document (SceneGate) only for the first.

#include <vtkSmartPointer.h>

#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <vector>

#include "model/Document.h"
#include "model/Fields.h"
#include "quality/CellQuality.h"
#include "render/DisplayOptions.h"
#include "render/RenderData.h"
#include "render/VertexClustering.h"
#include "vtk/IncrementalUpdate.h"

class vtkPolyData;
class vtkPoints;
class vtkCellArray;

namespace harley::ui {

/// What the picture depends on besides the document.
struct SceneRequest {
  ColourBy colourBy;
  std::optional<CellThreshold> threshold;
  bool contours = false;
  int contourLevels = 10;
  /// The level of detail's copy is made when more cells than this are shown (InteractionLod's settings).
  long long lodMinCells = 0, lodTargetCells = 0;
};

/// The contour lines of a per-vertex field over a mesh's points and cells, solid and dashed (below the
/// field's dashBelow), with the levels drawn.
struct SceneContours {
  std::vector<double> solidLevels, dashedLevels;
  vtkSmartPointer<vtkPolyData> solid, dashed;  ///< null when that set of levels is empty
  long long solidSegments = 0, dashedSegments = 0;
};

struct MeshScene {
  /// Points (every mesh vertex), the shown cells in slot order and the field's one array; null without a
  /// mesh.
  vtkSmartPointer<vtkPolyData> mesh;
  std::vector<TriangleId> cellSlots;  ///< VTK cell k is triangle slot cellSlots[k]
  /// Every cell shown in slot order (no threshold): the incremental update can follow edits from here.
  bool incrementalValid = false;
  vtkio::IncrementalMeshData incremental;
  ModelBounds bounds;
  double meanEdge = 0.0;
  /// The mesh's own curves' points (empty for a point cloud's mesh).
  std::vector<std::vector<Point2>> curves;
  std::optional<MeshField> field;
  /// The per-vertex field the contour lines are drawn of (readScene; finishScene draws them).
  std::optional<MeshField> contourField;
  SceneContours contours;
  /// The level of detail's copy (null when the mesh shows too few cells), the grid it was clustered on and
  /// the build's time.
  vtkSmartPointer<vtkPolyData> lod;
  ClusterGrid lodGrid;
  double lodSeconds = 0.0;
};

/// The mean edge length of a mesh's cells, from their mean area (an equilateral triangle's edge is 1.52
/// sqrt(area)).
double meanEdgeOf(const Mesh& mesh);

/// The shown cells' triangle slots under `threshold` (all cells without one), in slot order.
std::vector<TriangleId> slotsShown(const Mesh& mesh, const std::optional<CellThreshold>& threshold);

/// Puts `field` on `data` as its one array (per cell: the values of the `shown` slots in order; per point:
/// per vertex); without a field the data set keeps no array.
void attachField(vtkPolyData* data, const std::optional<MeshField>& field,
                 const std::vector<TriangleId>& shown);

/// The contour lines of `scalar` over `points` and `triangles` (request.contourLevels levels); `size` (model
/// units) sets the dashes' length.
SceneContours contourScene(vtkPoints* points, vtkCellArray* triangles, const MeshField& scalar, int levels,
                           double size);

/// Reads what the scene needs of the document: points, cells, field, bounds, mean edge, curves, the
/// incremental index and the contour field. Returns false, leaving `scene` partial, as soon as `stopped()`
/// says so (polled between steps). Needs a mesh (view.mesh).
bool readScene(const DocumentView& view, const SceneRequest& request, MeshScene& scene,
               const std::function<bool()>& stopped);
/// Builds from the scene's own data what reads no document: the contour lines and the level of detail's
/// copy. Returns false when `stopped()` said so.
bool finishScene(MeshScene& scene, const SceneRequest& request, const std::function<bool()>& stopped);

/// Hands the live document from a worker's readScene to the GUI thread: the worker enters before reading
/// and leaves when it has read, the GUI thread calls abandon() before the document changes (which waits for
/// a reading worker to stop at its next step). States: not started, reading, left, abandoned.
class SceneGate {
 public:
  /// The worker may read (false: abandoned before it started).
  bool enter();
  /// The worker has stopped reading.
  void leave();
  /// Whether abandon() was called (the worker polls it while reading).
  bool abandoned() const;
  /// Before the document changes: a worker that has not started will not, and one reading stops (this
  /// waits for it). Returns true when the build will not deliver (it had not left the document yet).
  bool abandon();
  /// The build's result is no longer wanted (a newer request): it stops at its next step; no wait.
  void cancel();

 private:
  enum class State { NotStarted, Reading, Left, Abandoned };
  mutable std::mutex mutex_;
  std::condition_variable left_;
  State state_ = State::NotStarted;
  bool abandonRequested_ = false;
};

}  // namespace harley::ui
