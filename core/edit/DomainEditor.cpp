#include "edit/DomainEditor.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

#include "edit/DomainShape.h"
#include "edit/RegionMeasure.h"
#include "geometry/Predicates.h"
#include "mesh/Connectivity.h"
#include "mesh/VertexRemoval.h"
#include "triangulate/Inserter.h"
#include "triangulate/Locate.h"
#include "util/Errors.h"

namespace harley {

const char* editKindName(EditKind kind) {
  switch (kind) {
    case EditKind::InsertVertex:
      return "insert vertex";
    case EditKind::DeleteVertex:
      return "delete vertex";
    case EditKind::MoveVertex:
      return "move vertex";
    case EditKind::SwapEdge:
      return "swap edge";
    case EditKind::RefineRegion:
      return "refine region";
    case EditKind::SmoothRegion:
      return "smooth region";
    case EditKind::ReplaceDomain:
      return "replace domain";
    case EditKind::SetMarkers:
      return "set markers";
  }
  return "edit";
}

const char* editRefusalName(EditRefusal refusal) {
  switch (refusal) {
    case EditRefusal::None:
      return "none";
    case EditRefusal::InvalidPoint:
      return "invalid point";
    case EditRefusal::NoSuchVertex:
      return "no such vertex";
    case EditRefusal::FixedVertex:
      return "fixed vertex";
    case EditRefusal::OutsideDomain:
      return "outside the domain";
    case EditRefusal::OnExistingVertex:
      return "on an existing vertex";
    case EditRefusal::NoSuchEdge:
      return "no such edge";
    case EditRefusal::ConstrainedEdge:
      return "boundary segment";
    case EditRefusal::NotBetweenCells:
      return "not between two cells";
    case EditRefusal::NonConvexQuadrilateral:
      return "quadrilateral not convex";
    case EditRefusal::WouldFoldCell:
      return "a cell would fold";
    case EditRefusal::WouldCrossCurve:
      return "a curve would cross";
    case EditRefusal::CurveTooShort:
      return "curve too short";
    case EditRefusal::CurveWouldBreak:
      return "curve would break";
    case EditRefusal::InvalidRegion:
      return "invalid region";
    case EditRefusal::EmptyRegion:
      return "empty region";
    case EditRefusal::InvalidOptions:
      return "invalid options";
    case EditRefusal::Cancelled:
      return "cancelled";
    case EditRefusal::NoMesh:
      return "no mesh";
    case EditRefusal::Busy:
      return "busy";
    case EditRefusal::ChangesDomain:
      return "would change the domain";
  }
  return "refused";
}

namespace {

std::string str(const Point2& p) {
  std::ostringstream s;
  s.precision(17);
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}

bool finite(const Point2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

EditResult refuse(EditResult r, EditRefusal why, std::string message) {
  r.refusal = why;
  r.message = std::move(message);
  r.step.reset();
  return r;
}

}  // namespace

// The star of a vertex: its triangles (v, ring[i], ring[i+1]) counter-clockwise.
// (triangles, ring, the triangle across each link edge and whether it is a boundary segment: RemovalStar)
struct DomainEditor::Star : RemovalStar {
  std::vector<char> spokeConstrained;  // spoke v-ring[i] is a boundary segment
  bool ghost = false;
  bool anyCell = false;
  bool anyOutside = false;
  std::size_t constrainedSpokes = 0;
};

DomainEditor::DomainEditor(Domain& domain, SwapCriterion criterion)
    : domain_(domain), criterion_(criterion), recorder_(domain, attributes_) {}

DomainEditor::Star DomainEditor::collectStar(VertexId v) const {
  const Mesh& mesh = domain_.mesh;
  Star s;
  forEachTriangleAround(mesh, v, [&](TriangleId t, int k) {
    const Triangle& T = mesh.triangle(t);
    s.triangles.push_back(t);
    s.ring.push_back(T.v[next3(k)]);
    s.outer.push_back(T.n[k]);
    s.linkConstrained.push_back(mesh.isConstrained(t, k));
    const bool spoke = mesh.isConstrained(t, prev3(k));  // v - T.v[next3(k)]
    s.spokeConstrained.push_back(spoke);
    s.constrainedSpokes += spoke;
    if (T.hasInfinite()) {
      s.ghost = true;
    } else if (mesh.isOutside(t)) {
      s.anyOutside = true;
    } else {
      s.anyCell = true;
    }
  });
  return s;
}

// The curve index of the domain as it is: kept in step by the editor's own edits (the insertion observer,
// unlink and renumber on a deletion), rebuilt when the curves were changed otherwise (undo, redo, a region
// refinement, a rollback, a studio writing them), which a comparison with the lists it was made for tells.
CurveIndex& DomainEditor::curveIndex() const {
  bool same = indexed_ && indexedCurves_.size() == domain_.curves.size();
  for (std::size_t k = 0; same && k < indexedCurves_.size(); ++k)
    same = indexedCurves_[k] == domain_.curves[k].vertices;
  if (!same) {
    curveIndex_.assign(domain_.curves, domain_.mesh.vertexCount());
    indexedCurves_ = curveVertices(domain_.curves);
    indexed_ = true;
  }
  return curveIndex_;
}

void DomainEditor::curvesKeptInStep() const { indexedCurves_ = curveVertices(domain_.curves); }

DomainEditor::CurvePlace DomainEditor::findOnCurve(VertexId v) const {
  const CurveIndex& index = curveIndex();
  const std::uint32_t k = index.curve(v);
  if (k == kNoId) return {};
  return {k, index.position(v)};
}

TriangleId DomainEditor::startTriangle() const {
  const Mesh& mesh = domain_.mesh;
  if (hint_ < mesh.triangleSlotCount()) return hint_;
  if (!domain_.curves.empty() && !domain_.curves.back().vertices.empty())
    return mesh.vertexTriangle(domain_.curves.back().vertices.front());
  return 0;
}

EditResult DomainEditor::finish(EditResult r, const std::string& message) {
  EditChanges changes;
  std::shared_ptr<EditStep> step = recorder_.finish(&changes);
  r.changes = std::move(changes);
  r.message = message;
  if (!r.changes.empty()) r.step = std::move(step);
  return r;
}

// The insertion's observer linked each vertex put on a boundary segment into the curve index; the curves'
// lists (journalled) follow, the vertex at the position the index gives it.
void DomainEditor::linkSplitsIntoCurves() {
  if (recorder_.segmentSplits().empty()) return;
  for (const EditRecorder::SegmentSplit& s : recorder_.segmentSplits()) {
    const std::uint32_t k = curveIndex_.curve(s.v);
    if (k == kNoId) throw std::logic_error("a split boundary segment belongs to no curve");
    recorder_.curveInsert(k, curveIndex_.position(s.v), s.v);
  }
  curvesKeptInStep();
}

// ---- insert ----

EditResult DomainEditor::insertVertex(const Point2& p) {
  EditResult r;
  r.kind = EditKind::InsertVertex;
  r.position = p;
  if (!finite(p)) return refuse(r, EditRefusal::InvalidPoint, "the point " + str(p) + " is not finite");
  Mesh& mesh = domain_.mesh;
  if (mesh.triangleSlotCount() == 0) return refuse(r, EditRefusal::OutsideDomain, "the mesh is empty");
  const Location where = locate(mesh, p, startTriangle());
  switch (where.kind) {
    case Location::Kind::OnVertex: {
      const VertexId x = mesh.triangle(where.triangle).v[where.index];
      r.vertex = x;
      return refuse(r, EditRefusal::OnExistingVertex, "the point " + str(p) + " is vertex " + number(x));
    }
    case Location::Kind::Outside:
      return refuse(r, EditRefusal::OutsideDomain, "the point " + str(p) + " is outside the domain");
    case Location::Kind::InTriangle:
      if (!mesh.isCell(where.triangle))
        return refuse(r, EditRefusal::OutsideDomain, "the point " + str(p) + " is outside the domain");
      break;
    case Location::Kind::OnEdge:
      if (!mesh.isConstrained(where.triangle, where.index) && !mesh.isCell(where.triangle))
        return refuse(r, EditRefusal::OutsideDomain, "the point " + str(p) + " is outside the domain");
      break;
  }
  return insertAt(std::move(r), p, where, false);
}

EditResult DomainEditor::insertAt(EditResult r, const Point2& p, const Location& where, bool reoptimiseStar) {
  Mesh& mesh = domain_.mesh;
  Inserter inserter(mesh, criterion_);
  InsertionObserverChain observers;  // the journal, and the curve index that links a split segment's vertex
  observers.add(&recorder_);
  observers.add(&curveIndex());
  recorder_.begin(EditKind::InsertVertex);
  inserter.setObserver(&observers);
  const Inserter::Result done = inserter.insertAt(p, where);
  if (reoptimiseStar) {
    // A point off the edge by rounding may leave the edges round it short of the criterion: let them swap.
    std::vector<std::pair<TriangleId, int>> star;
    forEachTriangleAround(mesh, done.vertex, [&star](TriangleId t, int) {
      for (int k = 0; k < 3; ++k) star.push_back({t, k});
    });
    inserter.optimiseEdges(std::move(star));
  }
  linkSplitsIntoCurves();
  hint_ = mesh.vertexTriangle(done.vertex);
  r.vertex = done.vertex;
  r.position = p;
  std::string message = "inserted vertex " + number(done.vertex) + " at " + str(p);
  if (!recorder_.segmentSplits().empty()) {
    r.curve = curveIndex_.curve(done.vertex);
    message += " on curve " + std::to_string(r.curve + 1);
  }
  return finish(std::move(r), message);
}

EditResult DomainEditor::insertVertexOnEdge(VertexId a, VertexId b, double t) {
  EditResult r;
  r.kind = EditKind::InsertVertex;
  Mesh& mesh = domain_.mesh;
  const std::string name = "the edge " + number(a) + "-" + number(b);
  if (a >= mesh.vertexCount() || b >= mesh.vertexCount() || a == b)
    return refuse(r, EditRefusal::NoSuchEdge,
                  "there is no edge " + std::to_string(a) + "-" + std::to_string(b));
  if (!(t > 0.0 && t < 1.0))
    return refuse(r, EditRefusal::InvalidPoint,
                  "the position on " + name + " must be strictly between 0 and 1");
  const EdgeRef e = findEdge(mesh, a, b);
  if (!e.found())
    return refuse(r, EditRefusal::NoSuchEdge,
                  "vertices " + number(a) + " and " + number(b) + " are not joined by an edge");
  const Triangle& T = mesh.triangle(e.triangle);
  const TriangleId u = T.n[e.index];
  if (!mesh.isCell(e.triangle) && !mesh.isCell(u))
    return refuse(r, EditRefusal::OutsideDomain, name + " is not an edge of a cell");
  const Triangle& U = mesh.triangle(u);
  const Point2 &pa = mesh.point(a), &pb = mesh.point(b);
  const Point2 p{pa.x + t * (pb.x - pa.x), pa.y + t * (pb.y - pa.y)};
  r.position = p;
  if (p == pa || p == pb)
    return refuse(r, EditRefusal::OnExistingVertex, "the point on " + name + " is an end of it");
  // The four triangles the split makes must be strictly counter-clockwise (the quadrilateral x, a, y, b).
  const VertexId x = T.v[e.index], y = U.v[U.neighbourIndex(e.triangle)];
  if (x == kInfiniteVertex || y == kInfiniteVertex)
    return refuse(r, EditRefusal::OutsideDomain, name + " is on the hull of the box round the domain");
  const Point2 &px = mesh.point(x), &py = mesh.point(y);
  if (!(orient2d(px, pa, p) > 0 && orient2d(px, p, pb) > 0 && orient2d(py, pb, p) > 0 &&
        orient2d(py, p, pa) > 0))
    return refuse(r, EditRefusal::WouldFoldCell,
                  "the point " + str(p) + " on " + name + " would fold a cell");
  return insertAt(std::move(r), p, {Location::Kind::OnEdge, e.triangle, e.index}, true);
}

// ---- delete ----

EditResult DomainEditor::deleteVertex(VertexId v, const DeleteOptions& options) {
  EditResult r;
  r.kind = EditKind::DeleteVertex;
  r.vertex = v;
  Mesh& mesh = domain_.mesh;
  if (v >= mesh.vertexCount())
    return refuse(r, EditRefusal::NoSuchVertex, "there is no vertex " + std::to_string(v));
  r.position = mesh.point(v);
  const Star s = collectStar(v);
  const std::string name = "vertex " + number(v);
  if (s.ghost || !s.anyCell)
    return refuse(r, EditRefusal::FixedVertex,
                  name +
                      " is not a vertex of the domain's cells (a corner of the box "
                      "round the domain)");
  const std::size_t k = s.ring.size();
  CurvePlace place;
  std::size_t ip = 0, in = 0;  // ring positions of the curve neighbours before and after v
  if (s.constrainedSpokes != 0) {
    place = findOnCurve(v);
    if (s.constrainedSpokes != 2 || !place.found())
      return refuse(r, EditRefusal::FixedVertex, name + " is on boundary segments that form no curve");
    const std::vector<VertexId>& c = domain_.curves[place.curve].vertices;
    r.curve = place.curve;
    if (c.size() <= 3)
      return refuse(r, EditRefusal::CurveTooShort,
                    name + " is one of the last three points of curve " + std::to_string(place.curve + 1));
    const VertexId prev = c[(place.position + c.size() - 1) % c.size()];
    const VertexId next = c[(place.position + 1) % c.size()];
    ip = static_cast<std::size_t>(std::find(s.ring.begin(), s.ring.end(), prev) - s.ring.begin());
    in = static_cast<std::size_t>(std::find(s.ring.begin(), s.ring.end(), next) - s.ring.begin());
    if (ip == k || in == k || !s.spokeConstrained[ip] || !s.spokeConstrained[in])
      return refuse(r, EditRefusal::FixedVertex, name + "'s curve does not follow its boundary segments");
  }

  // Plan the cavity's fill (mesh/VertexRemoval.h); nothing is changed before the plan stands.
  CavityFill fill;
  if (s.constrainedSpokes == 0) {
    if (!fillCavity(mesh, s, s.anyOutside, fill))
      throw std::logic_error("the cavity of " + name + " could not be triangulated");
  } else {
    const ChordProblem problem = fillCavityAlongChord(mesh, s, ip, in, fill);
    std::string why;
    switch (problem.kind) {
      case ChordProblem::Kind::None:
        break;
      case ChordProblem::Kind::ThroughVertex:
        why = "the segment joining its neighbours would pass through vertex " + number(problem.a);
        break;
      case ChordProblem::Kind::CrossesEdge:
        why = "the segment joining its neighbours would cross the edge " + number(problem.a) + "-" +
              number(problem.b) + " (vertices would be cut off, or a curve would cross)";
        break;
      case ChordProblem::Kind::OutsideCavity:
        why = "the segment joining its neighbours would run outside its cavity";
        break;
      case ChordProblem::Kind::NoEar:
        why = "its cavity cannot be split along the segment joining its neighbours";
        break;
    }
    if (!why.empty())
      return refuse(r, EditRefusal::CurveWouldBreak,
                    "curve point " + number(v) + " cannot be deleted: " + why);
  }
  if (fill.triangles.size() + 2 != k)
    throw std::logic_error("the cavity of " + name + " was triangulated wrongly");
  if (place.found() && !options.force) {
    // The deletion is possible; it keeps the domain only when v lies on the segment joining its neighbours.
    const Point2 &pp = mesh.point(s.ring[ip]), &pn = mesh.point(s.ring[in]);
    if (isCurveCorner(pp, mesh.point(v), pn)) {
      std::ostringstream why;
      why.precision(3);
      why << name << " is a corner of curve " << place.curve + 1 << " (the boundary turns by "
          << turningDegrees(pp, mesh.point(v), pn) << " degrees there, between vertices " << s.ring[ip]
          << " and " << s.ring[in] << "): deleting it would change the domain's shape; force the deletion "
          << "to make it anyway";
      return refuse(r, EditRefusal::ChangesDomain, why.str());
    }
  }

  recorder_.begin(EditKind::DeleteVertex);
  VertexId lastVertex = kNoId;
  VertexRemoval removal;
  try {
    for (TriangleId t : s.triangles) recorder_.saveTriangleAndNeighbours(t);
    recorder_.saveVertex(v);

    // The mesh surgery (mesh/VertexRemoval.h), the journal told of every write beyond the star.
    RemovalHooks hooks;
    hooks.beforeSlotMoves = [this](TriangleId last) { recorder_.saveTriangleAndNeighbours(last); };
    hooks.beforeVertexMoves = [this](VertexId last) { recorder_.saveVertex(last); };
    hooks.beforeCornerRenamed = [this](TriangleId t) { recorder_.saveTriangle(t); };
    removal = removeVertex(mesh, v, s, fill, hooks);
    lastVertex = removal.lastVertex;

    // The domain's part: v leaves its curve, and the last vertex's curve entry and attached values take v's
    // id.
    CurveIndex& index = curveIndex();
    if (place.found()) {
      recorder_.curveErase(place.curve, place.position);
      index.unlink(v);
    }
    if (v != lastVertex) {
      for (VertexAttribute* a : attributes_) a->copy(lastVertex, v);
      if (const std::uint32_t c = index.curve(lastVertex); c != kNoId)
        recorder_.curveRename(c, index.position(lastVertex), v);
      index.renumber(lastVertex, v);
      recorder_.noteRenumbered(lastVertex, v);
    }
    index.truncate(lastVertex);
    curvesKeptInStep();
    for (VertexAttribute* a : attributes_) a->resize(lastVertex);
    recorder_.noteRemoved(v);

    // Let the criterion decide the cavity's edges and those round it.
    Inserter inserter(mesh, criterion_);
    inserter.setObserver(&recorder_);
    std::vector<std::pair<TriangleId, int>> suspects;
    for (TriangleId t : removal.cavity)
      for (int i = 0; i < 3; ++i) suspects.push_back({t, i});
    inserter.optimiseEdges(std::move(suspects));
    hint_ = removal.cavity.empty() ? kNoId : removal.cavity.front();
  } catch (...) {
    recorder_.rollback();  // an internal error: leave the domain as it was
    throw;
  }

  std::string message = "deleted " + name;
  if (place.found()) message += " from curve " + std::to_string(place.curve + 1);
  if (v != lastVertex && !numbering_)  // the mesh's own ids shift; a grid's numbers are the user's
    message += "; vertex " + std::to_string(lastVertex) + " is now vertex " + std::to_string(v);
  return finish(std::move(r), message);
}

// ---- move ----

// The first boundary segment (not incident to `moving`) that one of the segments from a path's vertex (its
// position now; `moving` means its old position) to `target` crosses or touches; found among the triangles
// reachable from `start` whose bounding boxes meet the paths' (only on the refusal path of a move).
std::optional<std::pair<VertexId, VertexId>> DomainEditor::crossedSegment(
    VertexId moving, const std::vector<std::pair<VertexId, VertexId>>& paths, const Point2& target,
    const std::vector<TriangleId>& start) const {
  const Mesh& mesh = domain_.mesh;
  Point2 lo = target, hi = target;
  for (const auto& path : paths) {
    const Point2& p = mesh.point(path.first);
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  const auto overlaps = [&](TriangleId t) {
    const Triangle& T = mesh.triangle(t);
    if (T.hasInfinite()) return false;
    double x0 = 1e308, x1 = -1e308, y0 = 1e308, y1 = -1e308;
    for (VertexId x : T.v) {
      x0 = std::min(x0, mesh.point(x).x);
      x1 = std::max(x1, mesh.point(x).x);
      y0 = std::min(y0, mesh.point(x).y);
      y1 = std::max(y1, mesh.point(x).y);
    }
    return x0 <= hi.x && lo.x <= x1 && y0 <= hi.y && lo.y <= y1;
  };
  std::vector<TriangleId> stack(start.begin(), start.end());
  std::unordered_set<TriangleId> seen(start.begin(), start.end());
  while (!stack.empty()) {
    const TriangleId t = stack.back();
    stack.pop_back();
    const Triangle& T = mesh.triangle(t);
    for (int i = 0; i < 3; ++i) {
      const VertexId a = T.v[next3(i)], b = T.v[prev3(i)];
      if (mesh.isConstrained(t, i) && a != moving && b != moving) {
        for (const auto& path : paths) {
          const VertexId from = path.first;
          const Point2 &pf = mesh.point(from), &pa = mesh.point(a), &pb = mesh.point(b);
          bool meets;
          if (from == a || from == b) {
            // Sharing the path's start: only an overlap along the same line counts.
            const Point2& other = from == a ? pb : pa;
            meets = orient2d(pf, target, other) == 0 && closedSegmentsMeet(pf, target, other, other);
            meets = meets || (orient2d(pa, pb, target) == 0 && closedSegmentsMeet(pa, pb, target, target));
          } else {
            meets = closedSegmentsMeet(pf, target, pa, pb);
          }
          if (meets) return std::pair{a, b};
        }
      }
      const TriangleId u = T.n[i];
      if (!seen.count(u) && overlaps(u)) {
        seen.insert(u);
        stack.push_back(u);
      }
    }
  }
  return std::nullopt;
}

void DomainEditor::interpolateMove(VertexId v, std::span<const VertexId> ring, const Point2& to) {
  if (attributes_.empty()) return;
  const Mesh& mesh = domain_.mesh;
  const Point2 pv = mesh.point(v);
  const std::size_t k = ring.size();
  const auto cross = [](const Point2& o, const Point2& q, const Point2& r) {
    return (q.x - o.x) * (r.y - o.y) - (q.y - o.y) * (r.x - o.x);
  };
  for (std::size_t i = 0; i < k; ++i) {
    const VertexId a = ring[i], b = ring[(i + 1) % k];
    const Point2 &pa = mesh.point(a), &pb = mesh.point(b);
    if (orient2d(pv, pa, to) < 0 || orient2d(pa, pb, to) < 0 || orient2d(pb, pv, to) < 0) continue;
    const double area = cross(pv, pa, pb);
    double w[3] = {cross(to, pa, pb) / area, cross(pv, to, pb) / area, 0.0};
    w[2] = 1.0 - w[0] - w[1];
    const VertexId from[3] = {v, a, b};
    for (VertexAttribute* x : attributes_) x->interpolate(v, from, w);
    return;
  }
}

EditResult DomainEditor::moveVertex(VertexId v, const Point2& to, const MoveOptions& options) {
  EditResult r;
  r.kind = EditKind::MoveVertex;
  r.vertex = v;
  r.position = to;
  Mesh& mesh = domain_.mesh;
  if (v >= mesh.vertexCount())
    return refuse(r, EditRefusal::NoSuchVertex, "there is no vertex " + std::to_string(v));
  if (!finite(to)) return refuse(r, EditRefusal::InvalidPoint, "the point " + str(to) + " is not finite");
  const Star s = collectStar(v);
  const std::string name = "vertex " + number(v);
  if (s.ghost || !s.anyCell)
    return refuse(r, EditRefusal::FixedVertex,
                  name +
                      " is not a vertex of the domain's cells (a corner of the box "
                      "round the domain)");
  if (s.constrainedSpokes != 0 && s.constrainedSpokes != 2)
    return refuse(r, EditRefusal::FixedVertex, name + " is on boundary segments that form no curve");
  const std::size_t k = s.ring.size();
  const Point2 pv = mesh.point(v);
  Point2 target = to;
  std::vector<VertexId> curveEnds;  // an unforced move of a curve corner: its curve neighbours
  CurvePlace place;
  VertexId slideTo = kNoId;  // a curve point: the neighbour whose segment it slides on
  double slide = 0.0;        // and how far, as a fraction of that segment
  if (s.constrainedSpokes == 2) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < k; ++i) {
      if (!s.spokeConstrained[i]) continue;
      const Point2& pa = mesh.point(s.ring[i]);
      const double dx = pa.x - pv.x, dy = pa.y - pv.y;
      const double f = std::clamp(((to.x - pv.x) * dx + (to.y - pv.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
      const Point2 q{pv.x + f * dx, pv.y + f * dy};
      const double d = std::hypot(to.x - q.x, to.y - q.y);
      if (d < best) {
        best = d;
        target = f == 1.0 ? pa : q;
        slideTo = s.ring[i];
        slide = f;
      }
    }
    r.position = target;
    if (slide == 1.0)
      return refuse(r, EditRefusal::OnExistingVertex,
                    name + " would slide onto its curve neighbour, vertex " + number(slideTo));
    if (!options.force) {
      // A move keeps the domain only for a point on the straight segment joining its curve neighbours, to
      // a place exactly on that segment (a corner is refused below, once the move is known to be possible).
      for (std::size_t i = 0; i < k; ++i)
        if (s.spokeConstrained[i]) curveEnds.push_back(s.ring[i]);
      const Point2 &pa = mesh.point(curveEnds[0]), &pb = mesh.point(curveEnds[1]);
      place = findOnCurve(v);
      r.curve = place.curve;
      if (!isCurveCorner(pa, pv, pb)) {
        const std::optional<Point2> exact = pointOnSegmentNear(pa, pb, target);
        if (!exact)
          return refuse(r, EditRefusal::ChangesDomain,
                        "no point near " + str(target) + " lies exactly on the boundary segment " +
                            number(curveEnds[0]) + "-" + number(curveEnds[1]) +
                            (place.found() ? " of curve " + std::to_string(place.curve + 1) : "") +
                            ": moving " + name +
                            " there would move the boundary off its curve; force the move to make it "
                            "anyway");
        target = *exact;
        r.position = target;
        curveEnds.clear();  // not a corner
      }
    }
  }
  if (target == pv) {
    r.message = name + " is already there";
    return r;
  }
  // Every triangle round v must stay strictly counter-clockwise.
  for (std::size_t i = 0; i < k; ++i) {
    const VertexId a = s.ring[i], b = s.ring[(i + 1) % k];
    if (orient2d(target, mesh.point(a), mesh.point(b)) > 0) continue;
    // Which is it: a boundary segment crossed or touched (by the vertex's path, or by its new curve
    // segments), or only a cell folded?
    std::vector<std::pair<VertexId, VertexId>> paths;  // from a vertex to the target
    if (s.constrainedSpokes == 2) {
      for (std::size_t e = 0; e < k; ++e)
        if (s.spokeConstrained[e]) paths.push_back({s.ring[e], kNoId});
    } else {
      paths.push_back({v, kNoId});
    }
    if (const auto seg = crossedSegment(v, paths, target, s.triangles))
      return refuse(r, EditRefusal::WouldCrossCurve,
                    "moving " + name + " to " + str(target) + " would cross or touch the boundary segment " +
                        number(seg->first) + "-" + number(seg->second));
    return refuse(r, EditRefusal::WouldFoldCell,
                  "moving " + name + " to " + str(target) + " would fold the cell " + number(v) + ", " +
                      number(a) + ", " + number(b));
  }

  if (!curveEnds.empty()) {
    // The move is possible; moving a corner changes the domain.
    const Point2 &pa = mesh.point(curveEnds[0]), &pb = mesh.point(curveEnds[1]);
    std::ostringstream why;
    why.precision(3);
    why << name << " is a corner"
        << (place.found() ? " of curve " + std::to_string(place.curve + 1) : std::string())
        << " (the boundary turns by " << turningDegrees(pa, pv, pb) << " degrees there, between vertices "
        << number(curveEnds[0]) << " and " << number(curveEnds[1])
        << "): moving it would change the domain's shape; force the move to make it anyway";
    return refuse(r, EditRefusal::ChangesDomain, why.str());
  }

  recorder_.begin(EditKind::MoveVertex);
  recorder_.saveVertex(v);
  if (slideTo != kNoId) {
    if (!attributes_.empty()) {
      const VertexId from[2] = {v, slideTo};
      const double w[2] = {1.0 - slide, slide};
      for (VertexAttribute* a : attributes_) a->interpolate(v, from, w);
    }
  } else {
    interpolateMove(v, s.ring, target);
  }
  recorder_.movePoint(v, target);
  if (options.reoptimise) {
    Inserter inserter(mesh, criterion_);
    inserter.setObserver(&recorder_);
    std::vector<std::pair<TriangleId, int>> suspects;
    for (TriangleId t : s.triangles)
      for (int i = 0; i < 3; ++i) suspects.push_back({t, i});
    inserter.optimiseEdges(std::move(suspects));
  }
  hint_ = mesh.vertexTriangle(v);
  return finish(std::move(r), "moved " + name + " to " + str(target));
}

// ---- swap ----

EditResult DomainEditor::swapEdge(VertexId a, VertexId b) {
  EditResult r;
  r.kind = EditKind::SwapEdge;
  Mesh& mesh = domain_.mesh;
  const std::string name = "the edge " + number(a) + "-" + number(b);
  if (a >= mesh.vertexCount() || b >= mesh.vertexCount() || a == b)
    return refuse(r, EditRefusal::NoSuchEdge,
                  "there is no edge " + std::to_string(a) + "-" + std::to_string(b));
  const EdgeRef e = findEdge(mesh, a, b);
  if (!e.found())
    return refuse(r, EditRefusal::NoSuchEdge,
                  "vertices " + number(a) + " and " + number(b) + " are not joined by an edge");
  if (mesh.isConstrained(e.triangle, e.index))
    return refuse(r, EditRefusal::ConstrainedEdge, name + " is a boundary segment");
  const Triangle& T = mesh.triangle(e.triangle);
  const TriangleId u = T.n[e.index];
  if (!mesh.isCell(e.triangle) || !mesh.isCell(u))
    return refuse(r, EditRefusal::NotBetweenCells, name + " does not lie between two cells");
  const Triangle& U = mesh.triangle(u);
  const VertexId x = T.v[e.index], p = T.v[next3(e.index)], q = T.v[prev3(e.index)];
  const VertexId y = U.v[U.neighbourIndex(e.triangle)];
  if (orient2d(mesh.point(x), mesh.point(p), mesh.point(y)) <= 0 ||
      orient2d(mesh.point(x), mesh.point(y), mesh.point(q)) <= 0)
    return refuse(r, EditRefusal::NonConvexQuadrilateral,
                  name + "'s quadrilateral " + number(x) + ", " + number(p) + ", " + number(y) + ", " +
                      number(q) + " is not strictly convex");
  recorder_.begin(EditKind::SwapEdge);
  recorder_.onBeforeFlip(e.triangle, e.index);
  mesh.flip(e.triangle, e.index);
  recorder_.onFlip(e.triangle, u, p, q, x, y);
  hint_ = e.triangle;
  return finish(std::move(r), "swapped " + name + " for the edge " + number(x) + "-" + number(y));
}

// ---- regions ----

EditResult DomainEditor::refineRegion(const Region& region, const RegionRefinementOptions& options) {
  EditResult r;
  r.kind = EditKind::RefineRegion;
  if (const std::string why = region.problem(); !why.empty())
    return refuse(r, EditRefusal::InvalidRegion, why);
  Mesh& mesh = domain_.mesh;
  std::size_t cells = 0, inRegion = 0;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    ++cells;
    inRegion += region.containsCell(mesh, t);
  }
  if (inRegion == 0) return refuse(r, EditRefusal::EmptyRegion, "no cell has its centre in the region");

  const RefinementOptions& base = options.refinement;
  std::unique_ptr<RefinementMeasure> inner;
  if (base.measure == ShapeMeasure::MinAngle)
    inner = std::make_unique<MinAngleMeasure>(base.target);
  else
    inner = std::make_unique<AspectRatioMeasure>(base.target);
  try {
    inner->validate();
  } catch (const std::invalid_argument& e) {
    return refuse(r, EditRefusal::InvalidOptions, e.what());
  }
  if (!inner->hasTarget() && options.maxNewCells == 0)
    return refuse(r, EditRefusal::InvalidOptions,
                  "refining a region needs a target or a maximum of new cells");
  // Cells outside the region are refined only when the edit made them worse than the worst cell of the
  // whole mesh before it (or than the target, if that is laxer): the region's border stays as good.
  const double worstBefore = worstBadness(mesh, *inner);
  const RegionMeasure measure(*inner, region, worstBefore);
  RefinementOptions o = base;
  o.criterion = criterion_;
  o.maxCells = options.maxNewCells > 0 ? cells + options.maxNewCells : 0;
  InsertionObserverChain chain;
  chain.add(&recorder_);
  chain.add(base.insertionObserver);
  o.insertionObserver = &chain;

  const std::size_t v0 = mesh.vertexCount();
  const auto recordCurves = [&] {
    // The refiner rewrote the curves with its split points in place: record them as insertions, in
    // increasing position, which replays the same curves from the old ones.
    for (std::uint32_t k = 0; k < domain_.curves.size(); ++k) {
      const std::vector<VertexId>& c = domain_.curves[k].vertices;
      for (std::size_t p = 0; p < c.size(); ++p)
        if (c[p] >= v0) recorder_.curveInserted(k, static_cast<std::uint32_t>(p), c[p]);
    }
  };
  recorder_.begin(EditKind::RefineRegion);
  RefinementReport report;
  try {
    report = refineDomain(domain_, measure, o);
  } catch (const OperationCancelled&) {
    recordCurves();
    recorder_.rollback();
    return refuse(r, EditRefusal::Cancelled, "refinement of the region cancelled; nothing was changed");
  } catch (const std::invalid_argument& e) {
    recordCurves();
    recorder_.rollback();
    return refuse(r, EditRefusal::InvalidOptions, e.what());
  } catch (...) {
    recordCurves();
    recorder_.rollback();
    throw;
  }
  recordCurves();
  // What the edit reached, measured over the cells (not the refiner's own scan), said as it is.
  const double worstAfter = worstBadness(mesh, *inner), worstInRegion = worstBadnessIn(mesh, *inner, region);
  RegionQuality quality;
  quality.meshBefore = inner->displayValue(worstBefore);
  quality.meshAfter = inner->displayValue(worstAfter);
  quality.region = inner->displayValue(worstInRegion);
  quality.meshWorse = worstAfter > worstBefore;
  // The target is reached when every cell of the region meets it and no cell is worse than both it and the
  // mesh's worst before.
  const double threshold = inner->threshold();
  report.targetReached =
      inner->hasTarget() && worstInRegion <= threshold && worstAfter <= std::max(worstBefore, threshold);
  std::ostringstream reached;
  reached.precision(4);
  const bool angle = base.measure == ShapeMeasure::MinAngle;
  const char* what = angle ? "smallest angle " : "worst aspect ratio ";
  const char* unit = angle ? " degrees" : "";
  reached << what << quality.region << unit << " in the region; the whole mesh's " << quality.meshAfter
          << unit << (quality.meshWorse ? ", worse than " : ", ") << quality.meshBefore << unit << " before";
  if (report.stop == RefinementStop::TargetReached)
    report.stopReason = (report.targetReached ? "target reached: "
                         : inner->hasTarget() ? "stopped short of the target: "
                                              : "done: ") +
                        reached.str();
  else
    report.stopReason += ": " + reached.str();
  r.refinement = report;
  r.regionQuality = quality;
  hint_ = kNoId;
  const std::size_t added = mesh.vertexCount() - v0;
  return finish(std::move(r), "refined " + std::to_string(inRegion) + " cells of the region: " +
                                  std::to_string(added) + " vertices added, " + report.stopReason);
}

EditResult DomainEditor::smoothRegion(const Region& region, const RegionSmoothingOptions& options) {
  EditResult r;
  r.kind = EditKind::SmoothRegion;
  if (const std::string why = region.problem(); !why.empty())
    return refuse(r, EditRefusal::InvalidRegion, why);
  if (!(options.coefficient >= 0.0 && options.coefficient <= 1.0))
    return refuse(r, EditRefusal::InvalidOptions,
                  "smoothing coefficient must be in [0, 1], got " + std::to_string(options.coefficient));
  if (options.iterations < 0)
    return refuse(r, EditRefusal::InvalidOptions,
                  "smoothing iterations must not be negative, got " + std::to_string(options.iterations));
  Mesh& mesh = domain_.mesh;
  // smoothMesh's free vertices, inside the region, moved by smoothMesh's loop.
  const std::vector<VertexId> movable =
      smoothableVertices(mesh, [&](VertexId v) { return region.contains(mesh.point(v)); });
  if (movable.empty())
    return refuse(r, EditRefusal::EmptyRegion, "no vertex smoothing may move is in the region");

  SmoothingOptions sweep;
  sweep.coefficient = options.coefficient;
  sweep.iterations = options.iterations;
  sweep.observer = options.observer;
  SmoothingReport report;
  recorder_.begin(EditKind::SmoothRegion);
  try {
    report = smoothVertices(mesh, movable, sweep, "Smoothing the region",
                            [this](VertexId v, const Point2& to, std::span<const VertexId> ring) {
                              recorder_.saveVertex(v);
                              interpolateMove(v, ring, to);
                              recorder_.movePoint(v, to);  // the loop's own write then changes nothing
                            });
  } catch (const OperationCancelled&) {
    recorder_.rollback();
    return refuse(r, EditRefusal::Cancelled, "smoothing of the region cancelled; nothing was changed");
  } catch (...) {
    recorder_.rollback();
    throw;
  }
  if (options.reoptimise) {
    Inserter inserter(mesh, criterion_);
    inserter.setObserver(&recorder_);
    std::vector<std::pair<TriangleId, int>> suspects;
    for (VertexId v : movable)
      forEachTriangleAround(mesh, v, [&](TriangleId t, int) {
        for (int i = 0; i < 3; ++i) suspects.push_back({t, i});
      });
    inserter.optimiseEdges(std::move(suspects));
  }
  r.smoothing = report;
  return finish(std::move(r), "smoothed the region: " + std::to_string(movable.size()) + " free vertices, " +
                                  std::to_string(report.moved) + " moves, " + std::to_string(report.refused) +
                                  " refused");
}

// ---- whole domain, undo, redo ----

EditResult DomainEditor::replaceDomain(Domain replacement) {
  EditResult r;
  r.kind = EditKind::ReplaceDomain;
  std::vector<std::vector<std::byte>> values;
  for (const VertexAttribute* a : attributes_) {
    std::vector<std::byte> bytes(a->size() * a->bytesPerVertex());
    for (std::size_t v = 0; v < a->size(); ++v)
      a->save(static_cast<VertexId>(v), bytes.data() + v * a->bytesPerVertex());
    values.push_back(std::move(bytes));
  }
  r.changes.wholeDomain = true;
  r.changes.verticesBefore = domain_.mesh.vertexCount();
  r.changes.triangleSlotsBefore = domain_.mesh.triangleSlotCount();
  Domain before = std::move(domain_);
  domain_ = std::move(replacement);
  for (VertexAttribute* a : attributes_) a->resize(domain_.mesh.vertexCount());
  r.changes.verticesAfter = domain_.mesh.vertexCount();
  r.changes.triangleSlotsAfter = domain_.mesh.triangleSlotCount();
  r.step = EditStep::replacement(std::move(before), std::move(values));
  r.message = "replaced the domain";
  hint_ = kNoId;
  return r;
}

EditResult DomainEditor::setMarkers(std::vector<Marker> markers) {
  EditResult r;
  r.kind = EditKind::SetMarkers;
  r.changes.wholeDomain = true;
  r.changes.verticesBefore = r.changes.verticesAfter = domain_.mesh.vertexCount();
  r.changes.triangleSlotsBefore = r.changes.triangleSlotsAfter = domain_.mesh.triangleSlotCount();
  std::swap(domain_.markers, markers);
  r.step = EditStep::markerChange(std::move(markers));
  r.message = "set the markers";
  return r;
}

EditResult DomainEditor::undo(EditStep& step) {
  EditResult r;
  r.kind = step.kind();
  r.undo = true;
  r.changes = step.undo(domain_, attributes_);
  r.message = std::string("undid ") + editKindName(step.kind());
  hint_ = kNoId;
  return r;
}

EditResult DomainEditor::redo(EditStep& step) {
  EditResult r;
  r.kind = step.kind();
  r.changes = step.redo(domain_, attributes_);
  r.message = std::string("redid ") + editKindName(step.kind());
  hint_ = kNoId;
  return r;
}

// ---- picking ----

VertexId DomainEditor::nearestVertex(const Point2& p) {
  Mesh& mesh = domain_.mesh;
  if (mesh.triangleSlotCount() == 0 || !finite(p)) return kNoId;
  const Location where = locate(mesh, p, startTriangle());
  const auto d2 = [&](VertexId x) {
    const Point2& q = mesh.point(x);
    return (q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y);
  };
  VertexId best = kNoId;
  for (VertexId x : mesh.triangle(where.triangle).v)
    if (x != kInfiniteVertex && (best == kNoId || d2(x) < d2(best))) best = x;
  for (bool better = true; better;) {
    better = false;
    const VertexId from = best;
    forEachTriangleAround(mesh, from, [&](TriangleId t, int c) {
      const VertexId w = mesh.triangle(t).v[next3(c)];
      if (w != kInfiniteVertex && d2(w) < d2(best)) best = w;
    });
    better = best != from;
  }
  return best;
}

std::optional<std::pair<VertexId, VertexId>> DomainEditor::nearestEdge(const Point2& p) {
  Mesh& mesh = domain_.mesh;
  if (mesh.triangleSlotCount() == 0 || !finite(p)) return std::nullopt;
  const Location where = locate(mesh, p, startTriangle());
  std::vector<TriangleId> candidates{where.triangle};
  for (VertexId x : mesh.triangle(where.triangle).v)
    if (x != kInfiniteVertex)
      forEachTriangleAround(mesh, x, [&](TriangleId t, int) { candidates.push_back(t); });
  double best = std::numeric_limits<double>::infinity();
  std::optional<std::pair<VertexId, VertexId>> edge;
  for (TriangleId t : candidates) {
    const Triangle& T = mesh.triangle(t);
    for (int i = 0; i < 3; ++i) {
      const VertexId a = T.v[next3(i)], b = T.v[prev3(i)];
      if (a == kInfiniteVertex || b == kInfiniteVertex) continue;
      const Point2 &pa = mesh.point(a), &pb = mesh.point(b);
      const double dx = pb.x - pa.x, dy = pb.y - pa.y;
      const double f = std::clamp(((p.x - pa.x) * dx + (p.y - pa.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
      const double d = std::hypot(p.x - pa.x - f * dx, p.y - pa.y - f * dy);
      if (d < best) {
        best = d;
        edge = std::pair{std::min(a, b), std::max(a, b)};
      }
    }
  }
  return edge;
}

}  // namespace harley
