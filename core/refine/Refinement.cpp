#include "refine/Refinement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "domain/CurveIndex.h"
#include "geometry/CurveCorners.h"
#include "geometry/CurveSpline.h"
#include "geometry/Predicates.h"
#include "mesh/Connectivity.h"
#include "quality/CellQuality.h"
#include "refine/BadCellQueue.h"
#include "triangulate/Inserter.h"
#include "triangulate/Locate.h"
#include "util/Errors.h"

namespace harley {

const char* curveBoundaryName(CurveBoundary mode) {
  switch (mode) {
    case CurveBoundary::Auto:
      return "auto";
    case CurveBoundary::Straight:
      return "straight";
    case CurveBoundary::Smooth:
      return "smooth";
  }
  return "auto";
}

namespace {

constexpr double kSharpCorner = 60.0;  // degrees: corners below this get concentric-shell splits
// Without a cell limit, refinement toward a target no mesh can meet everywhere (an aspect ratio near 1, an
// angle far beyond Ruppert's bound) would only stop at the limits of double precision, after exhausting
// memory; so it stops here and says why.
constexpr std::size_t kImplicitCellLimit = 10'000'000;

// A spline piece is split on the spline only while the sub-piece spans at least this much of the piece's
// parameter; below it the split point goes on the chord. So each input segment gets at most about 2^7
// spline points: after them the boundary is a fixed polygon, which refinement with concentric shells and
// the sharp-corner rule finishes on, whatever the curve's shape (a spline through a jagged run could
// otherwise keep making new small angles for ever). At that depth the spline is within rounding of its
// chords on any curve smooth enough to be splined.
constexpr double kSmallestSplineSpan = 1.0 / 128.0;

// What refinement knows of a vertex on a boundary curve besides its curve and neighbours (the CurveIndex).
struct BoundaryVertex {
  std::uint32_t piece = 0;     // the spline piece (input segment) it lies on
  double t = 0.0;              // its parameter on that piece; 0 for the input vertices
  double cornerAngle = 180.0;  // the domain's angle there now, in degrees
  bool input = false;
  bool onSpline = false;  // an input vertex, or a split point put on the spline (not on a chord)
};

// Refinement's bookkeeping, kept by the insertion mechanism's observer: the curve index (domain/CurveIndex.h)
// links a vertex put on a boundary segment into its curve between the segment's ends before the mesh is
// split for it, and every new vertex gets its spline entry (on a curve: the piece and parameter of the
// vertex before it, until the refiner sets the parameter it chose); every flip's two triangles are noted, so
// that the refiner can queue cells that MinMax's backward propagation changed away from the new vertex
// (MaxMin flips only round it). The refiner reads and writes entries by vertex id only, never through a
// reference held across an insertion (the arrays grow then).
class RefinementBookkeeping final : public InsertionObserver {
 public:
  CurveIndex index;
  std::vector<BoundaryVertex> vertices;
  std::vector<TriangleId> flipped;  // since the refiner last took them

  void onInsertInTriangle(VertexId v, TriangleId t, const std::array<VertexId, 3>& corners) override {
    index.onInsertInTriangle(v, t, corners);
    grow(v);
  }
  void onInsertOnEdge(VertexId v, TriangleId t, int i, VertexId a, VertexId b, bool constrained) override {
    index.onInsertOnEdge(v, t, i, a, b, constrained);
    grow(v);
    if (!index.at(v).onCurve()) return;
    const BoundaryVertex before = vertices[index.at(v).previous];
    vertices[v].piece = before.piece;
    vertices[v].t = before.t;
  }
  void onFlip(TriangleId t, TriangleId u, VertexId, VertexId, VertexId, VertexId) override {
    flipped.push_back(t);
    flipped.push_back(u);
  }

 private:
  void grow(VertexId v) {
    if (vertices.size() <= v) vertices.resize(std::size_t(v) + 1);
  }
};

Point2 circumcentre(const Point2& a, const Point2& b, const Point2& c) {
  const double bx = b.x - a.x, by = b.y - a.y, cx = c.x - a.x, cy = c.y - a.y;
  const double d = 2.0 * (bx * cy - by * cx);
  const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  return {a.x + (cy * b2 - by * c2) / d, a.y + (bx * c2 - cx * b2) / d};
}

double distance(const Point2& p, const Point2& q) { return std::hypot(q.x - p.x, q.y - p.y); }

class Refiner {
 public:
  Refiner(Domain& domain, const RefinementMeasure& measure, const RefinementOptions& options)
      : domain_(domain),
        mesh_(domain.mesh),
        measure_(measure),
        options_(options),
        inserter_(domain.mesh, options.criterion),
        heap_(measure.queueResolution()) {
    observers_.add(&curves_);  // first: the others may read the curves' links of the new vertex
    observers_.add(options.insertionObserver);
    inserter_.setObserver(&observers_);
  }

  RefinementReport run();

 private:
  double badness(TriangleId t) const { return measure_.badness(mesh_, t); }
  double worstValue(double bad) const { return measure_.displayValue(bad); }

  using Entry = BadCellQueue::Entry;

  void setUpCurves();
  // Only bad cells enter the queue: a good cell is never refined, and the loop ends when the queue is empty.
  void push(TriangleId t) {
    if (!mesh_.isCell(t)) return;
    const double b = badness(t);
    if (b > threshold_) heap_.push({priority(t, b), t, mesh_.triangle(t).v});
  }
  // Settled cells (RefinementMeasure::settledBadness) are refined in generations. A cell's generation is
  // its newest corner's; the Steiner point put into a settled cell, and the boundary split it causes, start
  // the next one; an older generation always comes first, and cells worse than settled before any settled
  // one. So a cell count beyond the settled quality splits every cell in turn, and the mesh keeps its
  // grading. Worst first would refine one spot ever deeper, since a settled cell's children have much the
  // same shape (RefinementRegressionTest, "CrowdingOneSpot").
  double priority(TriangleId t, double b) const {
    if (b > settled_) return b;
    return std::ldexp(settled_, -1 - static_cast<int>(generation(t)));
  }
  std::uint16_t generation(TriangleId t) const {
    std::uint16_t g = 0;
    for (VertexId v : mesh_.triangle(t).v)
      if (v < generation_.size()) g = std::max(g, generation_[v]);
    return g;
  }
  void setGeneration(VertexId v, std::uint16_t g) {
    if (g == 0) return;
    if (generation_.size() <= v) generation_.resize(std::max<std::size_t>(v + 1, 2 * generation_.size()), 0);
    generation_[v] = g;
  }
  void pushStar(VertexId v);
  // Queues the cells round v and those the insertion's flips made elsewhere.
  void pushChanged(VertexId v) {
    pushStar(v);
    for (TriangleId t : curves_.flipped)
      if (mesh_.triangle(t).indexOf(v) < 0) push(t);  // those round v are queued already
    curves_.flipped.clear();
  }
  bool stale(const Entry& e) const {
    return !mesh_.isCell(e.triangle) || mesh_.triangle(e.triangle).v != e.v;
  }
  bool hopeless(TriangleId t) const;
  bool acrossSharpCorner(VertexId p, VertexId q) const;
  Point2 steinerPoint(TriangleId t) const;

  struct WalkResult {
    Location location;           // where the point is, if reached
    TriangleId blocked = kNoId;  // else: the triangle and edge of the segment in the way
    int blockedEdge = -1;
  };
  WalkResult walk(TriangleId from, const Point2& target);
  bool encroachedSegment(const Location& where, const Point2& p, TriangleId& t, int& i) const;
  bool blockerEncroached(TriangleId cell, const Point2& p, TriangleId segT, int segI) const;
  bool splitSegment(TriangleId t, int i);
  void report(bool final, double finalWorst = 0.0);
  void loop(ProgressTicker& ticker);
  void writeCurves();  // the domain's curves, with the new points, in order
  // One pass over the cells: the worst badness and how many cells are worse than the target.
  struct CellScan {
    double worst = -std::numeric_limits<double>::infinity();
    std::size_t bad = 0;
  };
  CellScan scanCells() const;
  void leave(const Entry& e) {  // a bad cell refinement gives up on (unchanged since it was queued)
    ++report_.cellsLeftBad;
    worstLeft_ = std::max(worstLeft_, badness(e.triangle));
  }

  Domain& domain_;
  Mesh& mesh_;
  const RefinementMeasure& measure_;
  const RefinementOptions& options_;
  Inserter inserter_;
  InsertionObserverChain observers_;
  std::vector<CurveSpline> splines_;
  std::vector<std::vector<bool>> splinePiece_;  // per curve and piece: split on the spline (else the chord)
  RefinementBookkeeping curves_;
  BadCellQueue heap_;
  mutable std::vector<TriangleId> stack_, seen_;  // scratch for encroachedSegment, kept to spare allocations
  double threshold_ = 0.0;
  double worstLeft_ = -std::numeric_limits<double>::infinity();
  double floorLength_ = 0.0;
  double settled_ = -std::numeric_limits<double>::infinity();  // the measure's settledBadness()
  std::vector<std::uint16_t> generation_;  // per vertex (0 beyond its end): see priority()
  std::uint16_t newGeneration_ = 0;        // of the vertices the current refinement step inserts
  std::size_t passEvery_ = 100;
  std::size_t cells_ = 0;
  RefinementReport report_;
};

void Refiner::setUpCurves() {
  curves_.index.assign(domain_.curves, mesh_.vertexCount());
  std::vector<BoundaryVertex>& boundary = curves_.vertices;
  boundary.assign(mesh_.vertexCount(), {});
  for (std::uint32_t k = 0; k < domain_.curves.size(); ++k) {
    const std::vector<VertexId>& c = domain_.curves[k].vertices;
    const std::size_t n = c.size();
    std::vector<Point2> points;
    for (VertexId v : c) points.push_back(mesh_.point(v));
    splines_.emplace_back(points);

    // Which pieces take spline points: none on a straight curve, all on a smooth one, and on an automatic
    // one those whose two ends are both smooth points of the curve.
    CurveBoundary mode = k < options_.curveBoundary.size() ? options_.curveBoundary[k] : CurveBoundary::Auto;
    if (options_.straightBoundary) mode = CurveBoundary::Straight;
    std::vector<bool> spline(n, mode == CurveBoundary::Smooth);
    if (mode == CurveBoundary::Auto) {
      const std::vector<bool> corner = findCorners(points, options_.cornerAngle);
      for (std::size_t p = 0; p < n; ++p) spline[p] = !corner[p] && !corner[(p + 1) % n];
    }
    splinePiece_.push_back(std::move(spline));

    for (std::uint32_t p = 0; p < n; ++p) {
      BoundaryVertex& b = boundary[c[p]];
      b.piece = p;
      b.t = 0.0;
      b.input = true;
      b.onSpline = true;
      b.cornerAngle = domainAngle(points[(p + n - 1) % n], points[p], points[(p + 1) % n]);
    }
  }
}

void Refiner::pushStar(VertexId v) {
  forEachTriangleAround(mesh_, v, [this](TriangleId t, int) { push(t); });
}

// True when p and q are split points on the two segments that meet at a sharp input corner, equally far
// from it: the edge p-q then cuts across that corner, and a cell with it as its shortest side has an angle no
// Steiner point can open (inserting one only splits the two segments again, nearer the corner, for ever).
// Shewchuk's rule for small input angles, which Triangle also applies.
bool Refiner::acrossSharpCorner(VertexId p, VertexId q) const {
  const BoundaryVertex &bp = curves_.vertices[p], &bq = curves_.vertices[q];
  const std::uint32_t curve = curves_.index.curve(p);
  if (curve == kNoId || curve != curves_.index.curve(q) || bp.input || bq.input || bp.piece == bq.piece)
    return false;
  const std::vector<VertexId>& c =
      domain_.curves[curve].vertices;  // the input curve: written back at the end
  const std::size_t n = c.size();
  const auto sharpApex = [&](std::uint32_t before, std::uint32_t after) {
    if ((before + 1) % n != after) return false;  // the pieces must meet, at the input vertex `after`
    const VertexId apex = c[after];
    if (!(curves_.vertices[apex].cornerAngle < kSharpCorner)) return false;
    // On concentric shells round the apex, as the shell splits put them: then p-q is a rung across the
    // corner. A skinny cell with a shortest edge that is not a rung can still be improved.
    const double dp = distance(mesh_.point(p), mesh_.point(apex)),
                 dq = distance(mesh_.point(q), mesh_.point(apex));
    return dp < 1.001 * dq && dq < 1.001 * dp;
  };
  return sharpApex(bp.piece, bq.piece) || sharpApex(bq.piece, bp.piece);
}

// Cells refinement must leave alone: those whose smallest angle sits in a boundary corner (of the input, or
// made by spline points) sharper than the target, or faces one across it (no Steiner point can open such an
// angle), and those too small to split in double precision.
bool Refiner::hopeless(TriangleId t) const {
  const Triangle& T = mesh_.triangle(t);
  double shortest = std::numeric_limits<double>::infinity();  // squared
  int apex = 0;
  for (int k = 0; k < 3; ++k) {
    const Point2 &p = mesh_.point(T.v[next3(k)]), &q = mesh_.point(T.v[prev3(k)]);
    const double len = (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y);
    if (len < shortest) {
      shortest = len;
      apex = k;  // the smallest angle is opposite the shortest side
    }
  }
  if (shortest < floorLength_ * floorLength_) return true;
  // A smaller cell has a smaller solution measure, and one too big for its size gets smaller.
  if (!measure_.badOnlyByShape(mesh_, t)) return false;
  if (curves_.index.at(T.v[apex]).onCurve() && curves_.vertices[T.v[apex]].cornerAngle < kSharpCorner)
    return true;
  return acrossSharpCorner(T.v[next3(apex)], T.v[prev3(apex)]);
}

// The circumcentre, or for minimum-angle refinement the off-centre (Üngör) when it is nearer: the point on
// the shortest edge's bisector that makes a triangle with that edge just meeting the target, which puts
// fewer points in the mesh for the same guarantee.
Point2 Refiner::steinerPoint(TriangleId t) const {
  const Triangle& T = mesh_.triangle(t);
  const Point2 &a = mesh_.point(T.v[0]), &b = mesh_.point(T.v[1]), &c = mesh_.point(T.v[2]);
  const Point2 centre = circumcentre(a, b, c);
  if (!measure_.useOffCentres()) return centre;
  const Point2* ends[3][2] = {{&b, &c}, {&c, &a}, {&a, &b}};
  int k = 0;
  double shortest = std::numeric_limits<double>::infinity();
  for (int e = 0; e < 3; ++e) {
    const double len = distance(*ends[e][0], *ends[e][1]);
    if (len < shortest) {
      shortest = len;
      k = e;
    }
  }
  const Point2 mid{0.5 * (ends[k][0]->x + ends[k][1]->x), 0.5 * (ends[k][0]->y + ends[k][1]->y)};
  const double toCentre = distance(mid, centre);
  const double beta = measure_.offCentreAngle() * std::numbers::pi / 180.0;
  const double height = 0.5 * shortest / std::tan(0.5 * beta);
  if (!(toCentre > height) || toCentre == 0.0) return centre;
  const double s = height / toCentre;
  return {mid.x + s * (centre.x - mid.x), mid.y + s * (centre.y - mid.y)};
}

// Follows the straight line from the centroid of cell `from` to `target` through the cells, stopping at the
// first boundary segment in the way: so a Steiner point beyond a segment (outside the domain, or across a
// hole) is recognised and the segment split instead.
Refiner::WalkResult Refiner::walk(TriangleId from, const Point2& target) {
  const Triangle& F = mesh_.triangle(from);
  const Point2 g{(mesh_.point(F.v[0]).x + mesh_.point(F.v[1]).x + mesh_.point(F.v[2]).x) / 3.0,
                 (mesh_.point(F.v[0]).y + mesh_.point(F.v[1]).y + mesh_.point(F.v[2]).y) / 3.0};
  TriangleId t = from;
  TriangleId previous = kNoId;
  const std::size_t limit = mesh_.triangleSlotCount() + 16;
  for (std::size_t step = 0; step < limit; ++step, ++report_.walkSteps) {
    const Triangle& T = mesh_.triangle(t);
    int o[3];
    for (int k = 0; k < 3; ++k)
      o[k] = orient2d(mesh_.point(T.v[next3(k)]), mesh_.point(T.v[prev3(k)]), target);
    if (o[0] >= 0 && o[1] >= 0 && o[2] >= 0) return {classify(t, o)};
    // The edge the line leaves through: the target beyond it, its ends on either side of the line.
    int exit = -1;
    for (int k = 0; k < 3 && exit < 0; ++k) {
      if (o[k] >= 0 || T.n[k] == previous) continue;
      const int sp = orient2d(g, target, mesh_.point(T.v[next3(k)]));
      const int sq = orient2d(g, target, mesh_.point(T.v[prev3(k)]));
      if (sp <= 0 && sq >= 0) exit = k;
    }
    if (exit < 0)
      for (int k = 0; k < 3 && exit < 0; ++k)
        if (o[k] < 0 && T.n[k] != previous) exit = k;  // the line runs through a vertex: any way out
    if (exit < 0) break;
    if (mesh_.isConstrained(t, exit)) return {{}, t, exit};
    previous = t;
    t = T.n[exit];
    if (!mesh_.isCell(t)) break;
  }
  return {{}, kNoId, -1};
}

// A segment the point would encroach on (lie inside its diametral circle), among those bounding the region
// whose triangles' circumcircles contain it: the segments the new point would see.
bool Refiner::encroachedSegment(const Location& where, const Point2& p, TriangleId& segT, int& segI) const {
  std::vector<TriangleId>& stack = stack_;
  std::vector<TriangleId>& seen = seen_;
  stack.assign(1, where.triangle);
  seen.assign(1, where.triangle);
  while (!stack.empty()) {
    const TriangleId t = stack.back();
    stack.pop_back();
    const Triangle& T = mesh_.triangle(t);
    for (int i = 0; i < 3; ++i) {
      if (mesh_.isConstrained(t, i)) {
        const Point2 &a = mesh_.point(T.v[next3(i)]), &b = mesh_.point(T.v[prev3(i)]);
        if ((a.x - p.x) * (b.x - p.x) + (a.y - p.y) * (b.y - p.y) < 0.0) {
          segT = t;
          segI = i;
          return true;
        }
        continue;
      }
      const TriangleId u = T.n[i];
      if (!mesh_.isCell(u) || std::find(seen.begin(), seen.end(), u) != seen.end()) continue;
      const Triangle& U = mesh_.triangle(u);
      if (incircle(mesh_.point(U.v[0]), mesh_.point(U.v[1]), mesh_.point(U.v[2]), p) > 0) {
        seen.push_back(u);
        stack.push_back(u);
      }
    }
  }
  return false;
}

// Whether the segment opposite corner segI of segT, which the walk from `cell` to its Steiner point p ran
// into, is encroached by p or by a corner of the cell: the only case in which splitting it serves the cell.
// In a constrained Delaunay mesh a segment between a cell and its circumcentre always is (the cell's corners
// lie in the minor cap the segment cuts off the circumdisc, inside its diametral circle), so MaxMin never
// meets the other case. MinMax does: its fans of slivers along a thin channel hold many vertices in their
// circumcircles, the walk crosses them all to an unrelated segment on the far wall, and splitting that
// segment leaves the cell as it is (MinMax keeps it with the new vertex in its circumcircle), so the cell
// came back, walked again and split again, each split one more sliver for the next walk to cross: the
// slow-down of issue 10's defect 4.
bool Refiner::blockerEncroached(TriangleId cell, const Point2& p, TriangleId segT, int segI) const {
  const Triangle& S = mesh_.triangle(segT);
  const Point2 &a = mesh_.point(S.v[next3(segI)]), &b = mesh_.point(S.v[prev3(segI)]);
  const auto encroaches = [&](const Point2& q) {
    return (a.x - q.x) * (b.x - q.x) + (a.y - q.y) * (b.y - q.y) < 0.0;
  };
  const Triangle& T = mesh_.triangle(cell);
  return encroaches(p) || encroaches(mesh_.point(T.v[0])) || encroaches(mesh_.point(T.v[1])) ||
         encroaches(mesh_.point(T.v[2]));
}

// Splits the boundary segment opposite corner i of t: at its middle, or near a sharp corner at a power of
// two from it (concentric shells, so that splits there do not cascade); on the curve's spline where the
// piece is splined and the point does not fold the two triangles beside it, else on the straight segment.
bool Refiner::splitSegment(TriangleId t, int i) {
  const Triangle T = mesh_.triangle(t);
  VertexId a = T.v[next3(i)], b = T.v[prev3(i)];
  VertexId first = kNoId;
  const std::uint32_t curve = curves_.index.segmentCurve(a, b, &first);
  if (curve == kNoId) return false;
  if (first != a) std::swap(a, b);  // a precedes b along the curve
  // Copies: the bookkeeping arrays grow when the split point is inserted.
  const BoundaryVertex ba = curves_.vertices[a];
  const BoundaryVertex bb = curves_.vertices[b];
  const VertexId beforeA = curves_.index.at(a).previous, afterB = curves_.index.at(b).next;
  const Point2 pa = mesh_.point(a), pb = mesh_.point(b);
  const double length = distance(pa, pb);
  if (length < 2.0 * floorLength_) return false;

  // Fraction of the chord from a at which to split.
  double s = 0.5;
  const bool sharpA = ba.cornerAngle < kSharpCorner, sharpB = bb.cornerAngle < kSharpCorner;
  if (sharpA != sharpB) {
    const double d = std::exp2(std::round(std::log2(0.5 * length)));
    s = std::clamp(d / length, 1.0 / 3.0, 2.0 / 3.0);
    if (sharpB) s = 1.0 - s;
  }
  const Triangle U = mesh_.triangle(T.n[i]);
  // The quadrilateral x, p, y, q round the segment p-q (t = x, p, q counter-clockwise; y beyond the segment).
  const Point2 px = mesh_.point(T.v[i]), py = mesh_.point(U.v[U.neighbourIndex(t)]);
  const Point2 pp = mesh_.point(T.v[next3(i)]), pq = mesh_.point(T.v[prev3(i)]);
  const auto unfolded = [&](const Point2& m) {
    return orient2d(px, pp, m) > 0 && orient2d(px, m, pq) > 0 && orient2d(py, pq, m) > 0 &&
           orient2d(py, m, pp) > 0;
  };
  const double t0 = ba.t, t1 = bb.piece == ba.piece && !bb.input ? bb.t : 1.0;
  double tm = t0 + s * (t1 - t0);
  Point2 m{pa.x + s * (pb.x - pa.x), pa.y + s * (pb.y - pa.y)};
  bool onSpline = false;
  // Only between two points on the spline: a chord point (put there when the spline point would fold) has a
  // parameter but is not on the cubic, and a spline point next to it could land anywhere near it.
  if (splinePiece_[curve][ba.piece] && ba.onSpline && bb.onSpline && t1 - t0 >= kSmallestSplineSpan) {
    const CurveSpline& spline = splines_[curve];
    const double ts = s == 0.5 ? spline.splitParameter(ba.piece, t0, t1) : tm;
    const Point2 ms = spline.pointOn(ba.piece, ts);
    if (unfolded(ms)) {
      m = ms;
      tm = ts;
      onSpline = true;
    }
  }
  if (!onSpline && !unfolded(m)) return false;

  const Inserter::Result r = inserter_.insertAt(m, {Location::Kind::OnEdge, t, i});
  const VertexId v = r.vertex;
  setGeneration(v, newGeneration_);
  std::vector<BoundaryVertex>& boundary = curves_.vertices;  // taken after the insertion grew it
  boundary[v].t = tm;
  boundary[v].onSpline = onSpline;
  if (onSpline) {
    // An off-chord point changes the domain's angles at both ends of the segment, and makes one of its own.
    boundary[v].cornerAngle = domainAngle(pa, m, pb);
    boundary[a].cornerAngle = domainAngle(mesh_.point(beforeA), pa, m);
    boundary[b].cornerAngle = domainAngle(m, pb, mesh_.point(afterB));
  }
  // An off-line split point may leave its edges short of the criterion: let them swap.
  std::vector<std::pair<TriangleId, int>> star;
  forEachTriangleAround(mesh_, v, [&star](TriangleId t, int) {
    for (int k = 0; k < 3; ++k) star.push_back({t, k});
  });
  inserter_.optimiseEdges(std::move(star));
  pushChanged(v);
  ++cells_;
  ++report_.segmentSplits;
  return true;
}

Refiner::CellScan Refiner::scanCells() const {
  CellScan scan;
  for (TriangleId t = 0; t < mesh_.triangleSlotCount(); ++t) {
    if (!mesh_.isCell(t)) continue;
    const double b = badness(t);
    scan.worst = std::max(scan.worst, b);
    scan.bad += b > threshold_;
  }
  return scan;
}

void Refiner::report(bool final, double finalWorst) {
  if (!options_.onPass) return;
  // A pass line between the first and the last reads the worst cell off the heap (after dropping the stale
  // entries on top) and the cells left bad, instead of scanning the mesh: ten scans would cost as much as
  // the refinement itself at 10^5 cells. Once the queue orders cells by something other than their badness
  // (settled cells by generation), its top is not the worst cell and the line scans. The final line is
  // exact.
  double worst;
  if (final) {
    worst = finalWorst;
  } else {
    while (!heap_.empty() && stale(heap_.top())) heap_.pop();
    if (heap_.empty() || !(badness(heap_.top().triangle) > settled_)) {
      worst = scanCells().worst;
    } else {
      worst = std::max(badness(heap_.top().triangle), worstLeft_);
    }
  }
  options_.onPass({mesh_.vertexCount() - kBoxCornerCount, cells_, worstValue(worst), final});
}

// The loop proper: the worst bad cell off the queue, its Steiner point or a segment split, until the queue
// is empty or a limit is reached (report_.stop says which).
void Refiner::loop(ProgressTicker& ticker) {
  std::size_t nextPass = cells_ + passEvery_;
  report_.stop = RefinementStop::TargetReached;  // unless the loop ends otherwise
  while (!heap_.empty()) {
    const Entry e = heap_.top();
    if (stale(e)) {
      heap_.pop();
      continue;
    }
    if (options_.maxCells > 0 && cells_ + 1 > options_.maxCells) {
      report_.stop = RefinementStop::CellLimit;
      break;
    }
    if (options_.maxCells == 0 && cells_ >= kImplicitCellLimit) {
      report_.stop = RefinementStop::ImplicitCellLimit;
      break;
    }
    if (const Entry* next = heap_.peekNext()) {
      // The next cell is most likely elsewhere in the mesh (solution measures jump about): start loading it.
      __builtin_prefetch(&mesh_.triangle(next->triangle));
      for (VertexId v : next->v) __builtin_prefetch(&mesh_.point(v));
    }
    heap_.pop();
    if (options_.onTakeCell) options_.onTakeCell(e.triangle);
    if (hopeless(e.triangle)) {
      leave(e);
      continue;
    }
    {
      const std::uint16_t g = generation(e.triangle);
      newGeneration_ = badness(e.triangle) > settled_ || g == UINT16_MAX ? g : g + 1;
    }
    const Point2 p = steinerPoint(e.triangle);
    const WalkResult w = walk(e.triangle, p);
    ++report_.walks;
    TriangleId segT = w.blocked;
    int segI = w.blockedEdge;
    bool split = segT != kNoId;
    if (split && segT != e.triangle && !blockerEncroached(e.triangle, p, segT, segI)) {
      leave(e);  // splitting a segment the cell does not encroach cannot help it (see blockerEncroached)
      continue;
    }
    if (!split && w.location.triangle == kNoId) {
      leave(e);  // the line could not be followed (degenerate); leave the cell
      continue;
    }
    if (!split && w.location.kind == Location::Kind::OnVertex) {
      leave(e);
      continue;
    }
    if (!split && w.location.kind == Location::Kind::OnEdge &&
        mesh_.isConstrained(w.location.triangle, w.location.index)) {
      segT = w.location.triangle;
      segI = w.location.index;
      split = true;
    }
    if (!split) split = encroachedSegment(w.location, p, segT, segI);
    if (split) {
      if (!splitSegment(segT, segI))
        leave(e);
      else
        push(e.triangle);  // try the cell again once the segment is split (if it survived)
    } else {
      if (options_.maxCells > 0 && cells_ + 2 > options_.maxCells) {
        report_.stop = RefinementStop::CellLimit;
        heap_.push(e);
        break;
      }
      const Inserter::Result r = inserter_.insertAt(p, w.location);  // the observer books it on no curve
      setGeneration(r.vertex, newGeneration_);
      pushChanged(r.vertex);
      cells_ += 2;
      ++report_.circumcentres;
    }
    if (cells_ >= nextPass) {
      report(false);
      nextPass = cells_ + passEvery_;
    }
    ticker.tick(cells_);
  }
}

RefinementReport Refiner::run() {
  if (options_.maxCells == 0 && !measure_.hasTarget())
    throw ImpossibleRequest("refinement needs a target measure or a maximum number of cells");
  measure_.validate();
  threshold_ = measure_.threshold();
  setUpCurves();
  double minX = std::numeric_limits<double>::infinity(), maxX = -minX, minY = minX, maxY = -minX;
  for (const DomainCurve& c : domain_.curves)
    for (VertexId v : c.vertices) {
      minX = std::min(minX, mesh_.point(v).x);
      maxX = std::max(maxX, mesh_.point(v).x);
      minY = std::min(minY, mesh_.point(v).y);
      maxY = std::max(maxY, mesh_.point(v).y);
    }
  floorLength_ = 1e-10 * std::hypot(maxX - minX, maxY - minY);
  settled_ = measure_.settledBadness();
  if (!(settled_ > 0.0)) settled_ = -std::numeric_limits<double>::infinity();

  cells_ = mesh_.cellCount();
  if (options_.maxCells > cells_) {
    // Growing the arrays as the mesh grows would copy them over and over; the limit says how big they get.
    const std::size_t extra = options_.maxCells - cells_;
    mesh_.reserve(mesh_.vertexCount() + extra / 2 + 16, mesh_.triangleSlotCount() + extra + 16);
    curves_.vertices.reserve(mesh_.vertexCount() + extra / 2 + 16);
  }
  for (TriangleId t = 0; t < mesh_.triangleSlotCount(); ++t) push(t);
  const std::size_t span = options_.maxCells > cells_ ? options_.maxCells - cells_ : cells_;
  passEvery_ = std::max<std::size_t>(100, span / 10);
  ProgressTicker ticker(options_.observer, "Refining", options_.maxCells, 2048);
  try {
    loop(ticker);
  } catch (const OperationCancelled&) {
    writeCurves();  // the domain so far, with its curves' new points, is valid and kept
    throw;
  }

  const CellScan scan = scanCells();
  report_.worst = worstValue(scan.worst);
  report_.targetReached = scan.worst <= threshold_;
  // A cell can be given up on more than once (queued again unchanged); count the cells themselves. When the
  // queue ran dry, every cell still worse than the target is one refinement left.
  const bool queueEmptied = report_.stop == RefinementStop::TargetReached;
  report_.cellsLeftBad = queueEmptied ? scan.bad : std::min(scan.bad, report_.cellsLeftBad);
  if (queueEmptied && !report_.targetReached) report_.stop = RefinementStop::Unreachable;
  switch (report_.stop) {
    case RefinementStop::TargetReached:
      report_.stopReason = "target reached";
      break;
    case RefinementStop::CellLimit:
      report_.stopReason = "maximum number of cells reached";
      break;
    case RefinementStop::ImplicitCellLimit:
      report_.stopReason = "the target cannot be reached: stopped at " + std::to_string(cells_) +
                           " cells without meeting it (give a maximum number of cells to go further)";
      break;
    case RefinementStop::Unreachable:
      report_.stopReason = "the target cannot be reached: " + std::to_string(report_.cellsLeftBad) +
                           " cells were left worse than it, next to boundary corners sharper than it allows, "
                           "too small to split, or out of reach behind a boundary segment";
      break;
    case RefinementStop::AtRoundingLevel:  // decided before the loop by the solution adaptation
      report_.stopReason = "nothing needs refining";
      break;
  }
  report(true, scan.worst);

  writeCurves();
  return report_;
}

void Refiner::writeCurves() { curves_.index.writeTo(domain_.curves); }

}  // namespace

RefinementReport refineDomain(Domain& domain, const RefinementMeasure& measure,
                              const RefinementOptions& options) {
  Refiner refiner(domain, measure, options);
  return refiner.run();
}

RefinementReport refineDomain(Domain& domain, const RefinementOptions& options) {
  if (options.measure == ShapeMeasure::MinAngle)
    return refineDomain(domain, MinAngleMeasure(options.target), options);
  return refineDomain(domain, AspectRatioMeasure(options.target), options);
}

}  // namespace harley
