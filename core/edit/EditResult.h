#pragma once
/// \file EditResult.h
/// What an interactive edit of a domain tells its caller (core/edit): done or refused with a typed reason
/// and a message for the user, and what changed (vertices added, removed, renumbered, moved; triangle slots
/// touched), so a view can update only the changed cells and a studio's undo command can wrap the edit
/// without reading any text.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/Point.h"
#include "mesh/Mesh.h"
#include "refine/Refinement.h"
#include "refine/Smoothing.h"

namespace harley {

class EditStep;

enum class EditKind {
  InsertVertex,
  DeleteVertex,
  MoveVertex,
  SwapEdge,
  RefineRegion,
  SmoothRegion,
  ReplaceDomain,  ///< a whole-domain operation kept as a snapshot (EditStep::replacement)
  SetMarkers,     ///< the curves' markers changed, nothing else (EditStep::markerChange)
};

/// "insert vertex", "delete vertex", ...
const char* editKindName(EditKind kind);

/// Why an edit was refused. A refused edit leaves the domain (mesh arrays, curves, attached vertex data) bit
/// for bit as it was.
enum class EditRefusal {
  None,                    ///< not refused
  InvalidPoint,            ///< a coordinate is not finite
  NoSuchVertex,            ///< the vertex id is not in the mesh
  FixedVertex,             ///< a corner of the box round the domain, or a vertex of no cell
  OutsideDomain,           ///< the point lies outside the domain (beyond the outer curve, in a hole)
  OnExistingVertex,        ///< the point (or the slid position) is an existing vertex
  NoSuchEdge,              ///< the two vertices are not joined by an edge
  ConstrainedEdge,         ///< a boundary segment never swaps
  NotBetweenCells,         ///< the edge does not separate two cells of the domain
  NonConvexQuadrilateral,  ///< the edge's quadrilateral is not strictly convex
  WouldFoldCell,           ///< a cell would be inverted or flattened
  WouldCrossCurve,         ///< a boundary curve would cross or touch itself or another one
  CurveTooShort,           ///< a curve keeps at least three points
  CurveWouldBreak,  ///< without the point its neighbours could not be joined inside the domain's cavity
  InvalidRegion,    ///< a box with min above max, a lasso of fewer than 3 points, a non-finite coordinate
  EmptyRegion,      ///< no cell (refinement) or no movable vertex (smoothing) inside the region
  InvalidOptions,   ///< a target, coefficient or count out of range (the message says which)
  Cancelled,        ///< the progress observer asked to stop; the partial work was rolled back
  NoMesh,           ///< a studio has no mesh to edit
  Busy,             ///< a studio runs an engine job on the mesh: edits wait until it ends
  /// The edit would change the domain's shape (deleting or moving a curve corner, moving a curve point off
  /// its straight segment). The one refusal a forced edit overrides (DeleteOptions, MoveOptions::force).
  ChangesDomain,
};

/// "invalid point", "no such vertex", ...
const char* editRefusalName(EditRefusal refusal);

/// Vertex `from` (an id before the change) has id `to` after it.
struct VertexRenumbering {
  VertexId from = kNoId;
  VertexId to = kNoId;
};

/// What a change (an edit, its undo or its redo) did to the mesh.
///
/// Vertex removal compacts (docs/dev/architecture.md, "Editing"): the last vertex takes the removed one's
/// id, so ids stay dense and one renumbering at most comes with each removal; triangle slots are compacted
/// the same way (the last slots fill the freed ones).
struct EditChanges {
  std::size_t verticesBefore = 0, verticesAfter = 0;
  std::size_t triangleSlotsBefore = 0, triangleSlotsAfter = 0;
  std::vector<VertexId> verticesAdded;    ///< ids after the change
  std::vector<VertexId> verticesRemoved;  ///< ids before the change
  std::vector<VertexRenumbering> verticesRenumbered;
  std::vector<VertexId> verticesMoved;  ///< ids after the change, whose coordinates changed
  /// Slots (ids after the change) whose triangle changed in any way: new ones, rewired ones, and those with
  /// a moved corner. Slots at and above triangleSlotsAfter no longer exist.
  std::vector<TriangleId> trianglesChanged;
  std::size_t flips = 0;  ///< edge flips the mechanism made
  /// A whole-domain replacement (EditStep::replacement): everything may have changed; the lists are empty.
  /// A marker change (EditStep::markerChange) sets it too: the mesh is the same, but what is drawn and
  /// written from the markers is not, so readers rebuild as for a replacement.
  bool wholeDomain = false;

  bool empty() const {
    return !wholeDomain && verticesAdded.empty() && verticesRemoved.empty() && verticesRenumbered.empty() &&
           verticesMoved.empty() && trianglesChanged.empty() && verticesBefore == verticesAfter &&
           triangleSlotsBefore == triangleSlotsAfter;
  }
};

/// The typed result of one edit (or of undoing or redoing one).
/// A region refinement's quality, by the region's measure (its display values: degrees for the minimum
/// angle, the aspect ratio itself), measured over the cells apart from the refiner.
struct RegionQuality {
  double meshBefore = 0.0;  ///< the worst cell of the whole mesh before the edit
  double meshAfter = 0.0;   ///< and after it
  double region = 0.0;      ///< the worst cell whose centroid is in the region, after the edit
  bool meshWorse = false;   ///< the whole mesh's worst cell is worse than before
};

struct EditResult {
  EditKind kind = EditKind::InsertVertex;
  EditRefusal refusal = EditRefusal::None;
  /// For the user: why it was refused, or what was done ("inserted vertex 1234 on curve 2").
  std::string message;
  EditChanges changes;
  /// The vertex the edit is about: inserted (id after), deleted (id before), moved (id after); else kNoId.
  VertexId vertex = kNoId;
  /// Where that vertex is after the edit (a boundary vertex's slid position), for insert and move.
  Point2 position;
  /// The curve the vertex was added to or removed from (0-based), or kNoId.
  std::uint32_t curve = kNoId;
  /// The journal of the edit: undo and redo it (EditHistory, or a studio's undo command). Null when refused,
  /// and when the edit succeeded without changing anything (moving a vertex where it is, a smoothing whose
  /// every move was refused): then there is nothing to push on an undo stack.
  std::shared_ptr<EditStep> step;
  /// Refinement of a region: the refiner's report. Smoothing of a region: the smoother's.
  std::optional<RefinementReport> refinement;
  std::optional<SmoothingReport> smoothing;
  std::optional<RegionQuality> regionQuality;  ///< refinement of a region
  bool undo = false;  ///< this result is of an undo (redo: false, with kind the step's)

  bool ok() const { return refusal == EditRefusal::None; }
};

}  // namespace harley
