#pragma once
/// \file DomainEditor.h
/// Interactive editing of a domain (mesh + boundary curves), one small reversible step at a time: insert a
/// vertex, delete one, move one, swap an edge, refine or smooth the cells of a region. Every edit either
/// refuses (typed reason and message; the domain and the attached vertex data unchanged, bit for bit) or
/// leaves Mesh::isValid() true and the curves a valid set of closed edge chains, and returns its journal
/// (EditStep) for undo and redo. Plain C++: a studio wraps each step in its own undo command.
///
/// What each edit keeps of the swap criterion (the editor's MaxMin or MinMax):
///  - insert, delete, refine a region, move and smooth with `reoptimise`: MaxMin meshes stay constrained
///    Delaunay, MinMax meshes stay locally MinMax-optimal (every free edge);
///  - move and smooth without `reoptimise`: only edges whose quadrilateral has a moved vertex may break it;
///  - swap: the user overrides the criterion on one edge; only the swapped edge and the four edges round its
///    quadrilateral may break it.
/// See docs/dev/architecture.md, "Editing", for the rules and the vertex-numbering decision.

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "domain/CurveIndex.h"
#include "domain/DomainTriangulation.h"
#include "edit/EditResult.h"
#include "edit/EditStep.h"
#include "edit/Region.h"
#include "edit/VertexAttribute.h"
#include "mesh/VertexRemoval.h"
#include "refine/Refinement.h"
#include "triangulate/Inserter.h"
#include "triangulate/SwapCriterion.h"
#include "util/Progress.h"

namespace harley {

struct MoveOptions {
  /// After the move, let the criterion swap the edges round the vertex (their quadrilaterals are the only
  /// ones the move changed, so the whole mesh keeps the criterion). Off: the connectivity stays as it is
  /// (a live drag preview, say).
  bool reoptimise = true;
  /// Make the move even when it changes the domain's shape (a corner moved, a curve point moved off its
  /// straight segment); otherwise such a move is refused with EditRefusal::ChangesDomain.
  bool force = false;
};

struct DeleteOptions {
  /// Delete a curve point even when that changes the domain's shape (a corner, a point off the segment
  /// joining its curve neighbours); otherwise refused with EditRefusal::ChangesDomain.
  bool force = false;
};

struct RegionRefinementOptions {
  /// The refiner's options: the shape measure and target, curve handling, progress, an insertion observer.
  /// The criterion is the editor's and maxCells is set from maxNewCells.
  RefinementOptions refinement;
  /// Stop before this many cells were added (0 = no limit: then a target is required).
  std::size_t maxNewCells = 0;
};

struct RegionSmoothingOptions {
  double coefficient = 0.5;  ///< in [0, 1], as smoothMesh's
  int iterations = 1;        ///< sweeps, >= 0
  /// After smoothing, let the criterion swap the edges round every moved vertex (smoothMesh does not).
  bool reoptimise = false;
  ProgressObserver* observer = nullptr;  ///< polled after every sweep; a cancel rolls the smoothing back
};

class DomainEditor {
 public:
  /// Edits `domain` in place; it must outlive the editor. `criterion` is the swap criterion edits restore.
  explicit DomainEditor(Domain& domain, SwapCriterion criterion = SwapCriterion::MaxMin);
  DomainEditor(const DomainEditor&) = delete;
  DomainEditor& operator=(const DomainEditor&) = delete;

  Domain& domain() { return domain_; }
  const Domain& domain() const { return domain_; }
  SwapCriterion criterion() const { return criterion_; }
  void setCriterion(SwapCriterion criterion) { criterion_ = criterion; }
  /// How the messages number vertices: the mesh's own ids unless a numbering is given (the studio gives
  /// the exported grid's, as its Properties panel shows). Asked when a message is made, on the domain as
  /// it is then: a deleted vertex is numbered before it goes, an inserted one after it came.
  using VertexNumbering = std::function<std::size_t(VertexId)>;
  void setVertexNumbering(VertexNumbering numbering) { numbering_ = std::move(numbering); }

  /// Per-vertex data to keep in step with the mesh (its size must be the mesh's vertex count at every edit).
  /// Steps made with a set of attributes must be undone and redone with the same set, in the same order.
  void attach(VertexAttribute& attribute) { attributes_.push_back(&attribute); }
  void detachAll() { attributes_.clear(); }
  const std::vector<VertexAttribute*>& attributes() const { return attributes_; }

  /// Inserts a vertex at p: inside a cell, or on an edge (on a boundary segment it becomes a curve point,
  /// linked into its curve between the segment's ends), then restores the criterion. Refused outside the
  /// domain and on an existing vertex.
  EditResult insertVertex(const Point2& p);
  /// Inserts a vertex on the edge a-b, at a + t (b - a) for t in (0, 1) (rounded; the edge is split as the
  /// refiner splits a segment, whether the rounded point lies exactly on it or not), then restores the
  /// criterion round it. On a boundary segment it becomes a curve point. For a studio that snaps a click to
  /// an edge: a point given to insertVertex a rounding error inside a hole is outside the domain. Refused
  /// when a-b is no edge of a cell, t is not inside (0, 1), the point is an end, or a triangle would fold.
  EditResult insertVertexOnEdge(VertexId a, VertexId b, double t);
  /// Deletes vertex v and re-triangulates its cavity (ear clipping, then the criterion on every edge of the
  /// cavity and round it). A curve point only when its curve keeps at least three points and its two
  /// neighbours can be joined by a segment inside the cavity (so no vertex is cut off and no curve crosses);
  /// the segment becomes the boundary. A curve point that is not exactly on the segment joining its curve
  /// neighbours (a corner: orient2d, DomainShape.h) is refused with EditRefusal::ChangesDomain unless
  /// `options.force`. Vertex ids are compacted: the last vertex takes v's id.
  EditResult deleteVertex(VertexId v, const DeleteOptions& options = {});
  /// Moves vertex v to `to`; a curve point slides along its curve instead: to the nearest point of its two
  /// segments (the polyline previous - v - next), which keeps the curve's shape where v is a collinear
  /// point and cuts the corner at v otherwise. Unless `options.force`, a move that changes the domain's
  /// shape is refused with EditRefusal::ChangesDomain: a corner's, and a collinear point's to a place not
  /// exactly on the segment joining its neighbours (the slid point is moved to an exact one nearby when
  /// there is one). Refused when a cell (or an outside triangle) would fold or flatten, naming a curve when
  /// a boundary segment would be crossed or touched.
  EditResult moveVertex(VertexId v, const Point2& to, const MoveOptions& options = {});
  /// Swaps (flips) the edge a-b. Refused for boundary segments, edges not between two cells, and edges
  /// whose quadrilateral is not strictly convex. The criterion is not restored (that would swap it back).
  EditResult swapEdge(VertexId a, VertexId b);
  /// Refines the cells whose centroid is in the region by refineDomain, and with them every cell outside it
  /// that is worse than the worst cell of the whole mesh before the edit, or than the target if that is
  /// laxer (RegionMeasure.h): so the cells the edit makes at the region's border are no worse than the mesh
  /// was, and cells it did not touch are left. Circumcentres may fall outside the region, and boundary
  /// segments split as in Case 3. The result's regionQuality gives the worst cell before and after, over
  /// the mesh and in the region, and the report's stop reason says them ("target reached" only when the
  /// region meets the target and no cell is worse than both it and the mesh before). Refused for an empty or
  /// invalid region or an impossible target; a cancel rolls it back.
  EditResult refineRegion(const Region& region, const RegionRefinementOptions& options);
  /// Laplacian smoothing (smoothMesh's rule: Gauss-Seidel sweeps in vertex order, a move that would fold a
  /// cell is not made) of the vertices inside the region that smoothMesh would move (not on a curve, not a
  /// box corner, no outside triangle round them).
  EditResult smoothRegion(const Region& region, const RegionSmoothingOptions& options);
  /// A whole-domain operation as one step: the domain becomes `replacement`; the step keeps the old domain
  /// (moved, not copied) and the attached attributes' old values, which are resized to the new vertex
  /// count (the caller sets the new values before any undo).
  EditResult replaceDomain(Domain replacement);
  /// The domain's markers become `markers` (one per curve), as one step that keeps only the old markers.
  EditResult setMarkers(std::vector<Marker> markers);

  /// Undoes or redoes a step of this domain (in stack order: see EditStep).
  EditResult undo(EditStep& step);
  EditResult redo(EditStep& step);

  /// Picking for commands that name a point: the vertex nearest to p (greedy descent from the cell that
  /// holds p: exact for a Delaunay mesh, a close one otherwise), and the edge nearest to p among those of
  /// the triangles round the cell that holds p. kNoId / nullopt for an empty mesh.
  VertexId nearestVertex(const Point2& p);
  std::optional<std::pair<VertexId, VertexId>> nearestEdge(const Point2& p);

 private:
  struct Star;
  Star collectStar(VertexId v) const;
  struct CurvePlace {
    std::uint32_t curve = kNoId;
    std::uint32_t position = 0;
    bool found() const { return curve != kNoId; }
  };
  CurvePlace findOnCurve(VertexId v) const;
  CurveIndex& curveIndex() const;
  void curvesKeptInStep() const;
  TriangleId startTriangle() const;
  void linkSplitsIntoCurves();
  EditResult insertAt(EditResult r, const Point2& p, const Location& where, bool reoptimiseStar);
  std::optional<std::pair<VertexId, VertexId>> crossedSegment(
      VertexId moving, const std::vector<std::pair<VertexId, VertexId>>& paths, const Point2& target,
      const std::vector<TriangleId>& start) const;
  void interpolateMove(VertexId v, std::span<const VertexId> ring, const Point2& to);
  EditResult finish(EditResult r, const std::string& message);

  Domain& domain_;
  SwapCriterion criterion_;
  VertexNumbering numbering_;
  /// A vertex's number in messages (numbering_, else its id).
  std::string number(VertexId v) const { return std::to_string(numbering_ ? numbering_(v) : std::size_t(v)); }
  std::vector<VertexAttribute*> attributes_;
  EditRecorder recorder_;
  TriangleId hint_ = kNoId;
  // Which curve and where each vertex is (see curveIndex()), and the curve lists it was made for.
  mutable CurveIndex curveIndex_{CurveIndex::Storage::Sparse};  // entries for curve vertices only
  mutable std::vector<std::vector<VertexId>> indexedCurves_;
  mutable bool indexed_ = false;
};

}  // namespace harley
