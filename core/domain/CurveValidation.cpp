#include "domain/CurveValidation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>

#include "geometry/Predicates.h"
#include "util/Errors.h"

// How the check works, and why this way.
//
// Intersection search: a Shamos–Hoey sweep line, not a grid. A uniform grid is sized from the bounding box
// and degrades on the inputs HARLEY actually gets: a fine airfoil inside a far-field circle 20 chords away
// puts the whole airfoil in a handful of cells, and long thin or folded curves (accordions of long, nearly
// parallel segments) defeat any cell size. The sweep costs O(n log n) orient2d calls whatever the layout:
// events are the vertices in lexicographic (x, then y) order, which is a sweep by a line tilted an
// infinitesimal angle, so vertical segments need no special case; the status is the set of segments the
// line currently crosses, ordered bottom to top with orient2d alone. Two segments that share a point other
// than an allowed common end are adjacent in the status at some event before (or at) their first common
// point, so testing each newly adjacent pair, plus every vertex against the status segments through it,
// finds every meeting. Degeneracies are removed first so the sweep only ever sees distinct vertices and
// adjacent segments that meet at their common end alone: exact duplicate points are found by the same
// lexicographic sort, and a curve doubling back on itself (adjacent collinear segments that overlap) by a
// local test at each vertex.
//
// Containment: the same sweep yields the nesting of the curves. At the lexicographically smallest vertex of a
// curve, the status segment just below it bounds the region the curve lies in: the region is inside that
// segment's curve if its interior is above the segment, else it is the region that curve itself lies in.
// This is an exact ray shot from one vertex of each curve (valid because the sweep has shown that no curves
// meet, and no later event can change an answer already given), like a crossing count but O(log n) per curve
// instead of O(points of the other curve), so thousands of inner bodies stay cheap. pointInPolygon (the
// crossing count) is kept for callers and as the tests' oracle.

namespace harley {

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

bool lexLess(const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

/// orient2d, counted: the work measure validateCurves reports.
int orient(const Point2& a, const Point2& b, const Point2& c, std::size_t& count) {
  ++count;
  return orient2d(a, b, c);
}

/// How two segments meet.
enum class MeetingKind { kNone, kCross, kOverlap, kTouch };
struct Meeting {
  MeetingKind kind = MeetingKind::kNone;
  std::size_t touch = kNone;  ///< for kTouch: the vertex (global id) lying on the other segment
};

/// A point to locate in the sweep status (heterogeneous lookup).
struct PointKey {
  Point2 p;
};

/// Orders status segments bottom to top along the sweep line at the current event. Called only to compare a
/// segment being inserted (whose left end is the current event) with the segments already in the status,
/// none of which pass through that event, so the answer is the exact side of the new left end.
struct SegmentBelow {
  using is_transparent = void;
  const std::vector<Point2>* points;
  const std::vector<std::size_t>* left;
  const std::vector<std::size_t>* right;
  std::size_t* orientations;

  const Point2& l(std::size_t s) const { return (*points)[(*left)[s]]; }
  const Point2& r(std::size_t s) const { return (*points)[(*right)[s]]; }

  bool operator()(std::size_t a, std::size_t b) const {
    if (a == b) return false;
    const Point2& al = l(a);
    const Point2& bl = l(b);
    // Both start at the same vertex (two segments of one curve): the one turning counter-clockwise is above.
    // Never collinear: that would be a curve doubling back, rejected before the sweep.
    if (al == bl) return orient(al, r(a), r(b), *orientations) > 0;
    if (lexLess(bl, al)) {
      const int side = orient(bl, r(b), al, *orientations);
      if (side != 0) return side < 0;
      // Not reached on a consistent status; keeps the order total.
      return orient(bl, r(b), r(a), *orientations) < 0;
    }
    const int side = orient(al, r(a), bl, *orientations);
    if (side != 0) return side > 0;
    return orient(al, r(a), r(b), *orientations) > 0;
  }
  /// Segment below the point (the point is strictly above it).
  bool operator()(std::size_t s, const PointKey& k) const {
    return orient(l(s), r(s), k.p, *orientations) > 0;
  }
  /// Point strictly below the segment.
  bool operator()(const PointKey& k, std::size_t s) const {
    return orient(l(s), r(s), k.p, *orientations) < 0;
  }
};

class CurveChecker {
 public:
  explicit CurveChecker(const PointInput& input) : input_(input) {}
  std::vector<CurveSummary> run();
  std::size_t orientations() const { return orientations_; }

 private:
  // Phase 1, per curve: finite coordinates, duplicates merged, at least 3 points, not all collinear.
  void cleanCurve(std::size_t c);
  // Phase 2, global: exact duplicate points (a repeated point of one curve, or two curves sharing a point).
  void checkDuplicatePoints();
  // Phase 3, local: two adjacent segments that double back over each other.
  void checkFoldBacks();
  // Phase 4: the sweep (all other meetings, and the nesting of the curves).
  void sweep();
  void findParent(std::size_t v, const std::set<std::size_t, SegmentBelow>& status);
  // Phase 5: every inner curve directly inside the outer one.
  void checkContainment();

  std::size_t next(std::size_t g) const {
    const std::size_t c = curveOf_[g];
    return g + 1 == offset_[c + 1] ? offset_[c] : g + 1;
  }
  std::size_t prev(std::size_t g) const {
    const std::size_t c = curveOf_[g];
    return g == offset_[c] ? offset_[c + 1] - 1 : g - 1;
  }
  bool adjacent(std::size_t a, std::size_t b) const {
    return curveOf_[a] == curveOf_[b] && (next(a) == b || next(b) == a);
  }
  Meeting classify(std::size_t a, std::size_t b) const;
  void checkPair(std::size_t a, std::size_t b) const;
  /// Vertex v lies on segment s (not one of its own): reports it, as an overlap if one of v's segments runs
  /// along s.
  [[noreturn]] void vertexOnSegment(std::size_t v, std::size_t s) const;

  // Messages.
  std::string pointNumber(std::size_t g) const { return std::to_string(originalIndex_[g]); }
  std::string curveNumber(std::size_t g) const { return std::to_string(curveOf_[g] + 1); }
  std::string segmentText(std::size_t s) const {
    return "the segment from point " + pointNumber(s) + " to point " + pointNumber(next(s));
  }
  std::string segmentOfCurveText(std::size_t s) const {
    return segmentText(s) + " of curve " + curveNumber(s);
  }
  /// Throws the CurveError: `curve` and `point` (0-based, the point as counted in the file) are the ones the
  /// message names first.
  [[noreturn]] void fail(std::size_t line, const std::string& message, std::size_t curve,
                         std::size_t point) const {
    throw CurveError(input_.fileName, line, message, curve, point);
  }
  /// The same for global vertex g.
  [[noreturn]] void failAt(std::size_t line, const std::string& message, std::size_t g) const {
    fail(line, message, curveOf_[g], originalIndex_[g] - 1);
  }
  /// Reports segments a and b meeting as `m` says; `twin` is the vertex equal to m.touch for a repeated
  /// point.
  [[noreturn]] void reportPair(std::size_t a, std::size_t b, Meeting m, std::size_t twin = kNone) const;

  const PointInput& input_;
  std::vector<CurveSummary> summaries_;
  std::vector<std::vector<std::size_t>> originalIndices_;  // per curve, 1-based number of each kept point

  // Global numbering: the kept points of all curves, curve by curve. Segment g runs from vertex g to next(g).
  std::vector<std::size_t> offset_;  // first global id of each curve, plus the total at the end
  std::vector<Point2> points_;
  std::vector<std::size_t> lines_;
  std::vector<std::size_t> originalIndex_;
  std::vector<std::size_t> curveOf_;
  std::vector<std::size_t> order_;         // global ids sorted lexicographically by point (ties by id)
  std::vector<std::size_t> left_, right_;  // the lexicographically smaller / larger end of each segment
  std::vector<std::size_t> lexMin_;        // per curve: its lexicographically smallest vertex
  std::vector<bool> ccw_;
  std::vector<std::size_t> parent_;  // per curve: the innermost curve containing it, kNone if none
  std::vector<bool> insideOuter_;
  mutable std::size_t orientations_ = 0;  // orient2d evaluations so far
};

std::vector<CurveSummary> CurveChecker::run() {
  const std::size_t curveCount = input_.curves.size();
  summaries_.resize(curveCount);
  originalIndices_.resize(curveCount);
  for (std::size_t c = 0; c < curveCount; ++c) cleanCurve(c);
  if (curveCount == 0) return {};

  offset_.assign(1, 0);
  for (std::size_t c = 0; c < curveCount; ++c) {
    const CurveSummary& s = summaries_[c];
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      points_.push_back(s.points[i]);
      lines_.push_back(s.lines[i]);
      originalIndex_.push_back(originalIndices_[c][i]);
      curveOf_.push_back(c);
    }
    offset_.push_back(points_.size());
  }
  const std::size_t n = points_.size();
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  std::sort(order_.begin(), order_.end(), [this](std::size_t a, std::size_t b) {
    if (points_[a] == points_[b]) return a < b;
    return lexLess(points_[a], points_[b]);
  });

  checkDuplicatePoints();
  checkFoldBacks();

  // Orientation at the lexicographically smallest vertex: it is convex, and after the fold-back check its
  // neighbours are not collinear with it, so orient2d there is the exact sign of the area of a simple curve.
  lexMin_.assign(curveCount, kNone);
  for (std::size_t g : order_)
    if (lexMin_[curveOf_[g]] == kNone) lexMin_[curveOf_[g]] = g;
  ccw_.resize(curveCount);
  for (std::size_t c = 0; c < curveCount; ++c) {
    const std::size_t m = lexMin_[c];
    ccw_[c] = orient(points_[prev(m)], points_[m], points_[next(m)], orientations_) > 0;
    summaries_[c].counterClockwise = ccw_[c];
  }

  left_.resize(n);
  right_.resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    const bool forward = lexLess(points_[s], points_[next(s)]);
    left_[s] = forward ? s : next(s);
    right_[s] = forward ? next(s) : s;
  }
  parent_.assign(curveCount, kNone);
  insideOuter_.assign(curveCount, false);
  sweep();
  checkContainment();
  return std::move(summaries_);
}

void CurveChecker::cleanCurve(std::size_t c) {
  const InputCurve& in = input_.curves[c];
  CurveSummary& out = summaries_[c];
  std::vector<std::size_t>& numbers = originalIndices_[c];
  const std::string curve = "curve " + std::to_string(c + 1);
  auto lineOf = [&](std::size_t i) { return i < in.lines.size() ? in.lines[i] : std::size_t{0}; };

  for (std::size_t i = 0; i < in.points.size(); ++i) {
    const Point2& p = in.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      fail(lineOf(i), "point " + std::to_string(i + 1) + " of " + curve + " has a NaN or infinite coordinate",
           c, i);
    if (!out.points.empty() && out.points.back() == p) {
      ++out.mergedDuplicates;
      continue;
    }
    out.points.push_back(p);
    out.lines.push_back(lineOf(i));
    numbers.push_back(i + 1);
  }
  // The curve is closed: a last point equal to the first is a consecutive duplicate too.
  while (out.points.size() > 1 && out.points.back() == out.points.front()) {
    out.points.pop_back();
    out.lines.pop_back();
    numbers.pop_back();
    ++out.mergedDuplicates;
  }

  const std::size_t firstLine = out.lines.empty() ? lineOf(0) : out.lines.front();
  if (out.points.size() < 3) {
    const std::size_t k = out.points.size();
    fail(firstLine,
         curve + " has only " + std::to_string(k) + " distinct point" + (k == 1 ? "" : "s") +
             "; a boundary curve needs at least 3",
         c, 0);
  }
  // All collinear (exactly): every point on the line through the first two (distinct) points.
  const Point2& a = out.points[0];
  const Point2& b = out.points[1];
  bool collinear = true;
  for (std::size_t i = 2; i < out.points.size() && collinear; ++i)
    collinear = orient(a, b, out.points[i], orientations_) == 0;
  if (collinear)
    fail(firstLine,
         curve + " has all its " + std::to_string(out.points.size()) +
             " points on one straight line (zero area); a boundary curve must enclose an area",
         c, 0);

  // Area: shoelace relative to the first point (smaller terms, less cancellation), Neumaier-compensated.
  double sum = 0.0, compensation = 0.0;
  const std::size_t m = out.points.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Point2& p = out.points[i];
    const Point2& q = out.points[(i + 1) % m];
    const double term = (p.x - a.x) * (q.y - a.y) - (q.x - a.x) * (p.y - a.y);
    const double t = sum + term;
    compensation += std::abs(sum) >= std::abs(term) ? (sum - t) + term : (term - t) + sum;
    sum = t;
  }
  out.area = std::abs(sum + compensation) / 2.0;
}

void CurveChecker::checkDuplicatePoints() {
  for (std::size_t k = 0; k + 1 < order_.size(); ++k) {
    const std::size_t v = order_[k];
    const std::size_t w = order_[k + 1];  // v < w: ties are sorted by id
    if (!(points_[v] == points_[w])) continue;
    // A shared point; if the segments at it also run along each other, say so (a shared edge, for one).
    for (std::size_t sv : {v, prev(v)})
      for (std::size_t sw : {w, prev(w)}) {
        const Meeting m = classify(sv, sw);
        if (m.kind == MeetingKind::kOverlap) reportPair(sv, sw, m);
      }
    reportPair(v, w, Meeting{MeetingKind::kTouch, v}, w);
  }
}

void CurveChecker::checkFoldBacks() {
  for (std::size_t q = 0; q < points_.size(); ++q) {
    const Point2& p = points_[prev(q)];
    const Point2& r = points_[next(q)];
    if (orient(p, points_[q], r, orientations_) != 0) continue;
    // Collinear: the segments overlap unless q lies between p and r, i.e. unless p and r are on opposite
    // sides of q in lexicographic order (which is the order along the line).
    if (lexLess(p, points_[q]) != lexLess(r, points_[q])) continue;
    failAt(lines_[q],
           "curve " + curveNumber(q) + " doubles back on itself at point " + pointNumber(q) + ": " +
               segmentText(prev(q)) + " runs along " + segmentText(q),
           q);
  }
}

Meeting CurveChecker::classify(std::size_t a, std::size_t b) const {
  const std::size_t a1i = next(a), b1i = next(b);
  const Point2 &a0 = points_[a], &a1 = points_[a1i], &b0 = points_[b], &b1 = points_[b1i];
  const int d1 = orient(a0, a1, b0, orientations_);
  const int d2 = orient(a0, a1, b1, orientations_);
  // For a point collinear with a segment: lexicographic order is the order along the line.
  auto within = [](const Point2& p, const Point2& s0, const Point2& s1) {
    const Point2& lo = lexLess(s0, s1) ? s0 : s1;
    const Point2& hi = lexLess(s0, s1) ? s1 : s0;
    return !lexLess(p, lo) && !lexLess(hi, p);
  };
  if (d1 == 0 && d2 == 0) {
    const Point2& aLo = lexLess(a0, a1) ? a0 : a1;
    const Point2& aHi = lexLess(a0, a1) ? a1 : a0;
    const Point2& bLo = lexLess(b0, b1) ? b0 : b1;
    const Point2& bHi = lexLess(b0, b1) ? b1 : b0;
    const Point2& lo = lexLess(aLo, bLo) ? bLo : aLo;
    const Point2& hi = lexLess(aHi, bHi) ? aHi : bHi;
    if (lexLess(lo, hi)) return {MeetingKind::kOverlap, kNone};
    if (lo == hi) return {MeetingKind::kTouch, lo == a0 ? a : a1i};
    return {};
  }
  const int d3 = orient(b0, b1, a0, orientations_);
  const int d4 = orient(b0, b1, a1, orientations_);
  if (d1 * d2 < 0 && d3 * d4 < 0) return {MeetingKind::kCross, kNone};
  if (d1 == 0 && within(b0, a0, a1)) return {MeetingKind::kTouch, b};
  if (d2 == 0 && within(b1, a0, a1)) return {MeetingKind::kTouch, b1i};
  if (d3 == 0 && within(a0, b0, b1)) return {MeetingKind::kTouch, a};
  if (d4 == 0 && within(a1, b0, b1)) return {MeetingKind::kTouch, a1i};
  return {};
}

void CurveChecker::checkPair(std::size_t a, std::size_t b) const {
  // Adjacent segments meet at their common end only: the fold-back and duplicate checks made sure of that.
  if (a == b || adjacent(a, b)) return;
  const Meeting m = classify(a, b);
  if (m.kind == MeetingKind::kTouch) {
    // Report a touch the same way whichever of the vertex's two segments found it.
    vertexOnSegment(m.touch, m.touch == a || m.touch == next(a) ? b : a);
  }
  if (m.kind != MeetingKind::kNone) reportPair(a, b, m);
}

void CurveChecker::vertexOnSegment(std::size_t v, std::size_t s) const {
  // Canonical form: the vertex's outgoing segment and s, unless one of its segments runs along s.
  for (std::size_t t : {v, prev(v)}) {
    const Meeting m = classify(t, s);
    if (m.kind == MeetingKind::kOverlap) reportPair(t, s, m);
  }
  reportPair(v, s, Meeting{MeetingKind::kTouch, v});
}

void CurveChecker::reportPair(std::size_t a, std::size_t b, Meeting m, std::size_t twin) const {
  // Global ids run curve by curve, point by point: the smaller id is the first segment.
  if (b < a) std::swap(a, b);
  const bool self = curveOf_[a] == curveOf_[b];
  const std::string ca = "curve " + curveNumber(a);
  const std::string cb = "curve " + curveNumber(b);
  std::size_t line = lines_[a];
  std::size_t named = a;  // the vertex the message names first
  std::string message;
  switch (m.kind) {
    case MeetingKind::kCross:
      message =
          self ? ca + " crosses itself: " + segmentText(a) + " meets " + segmentText(b)
               : ca + " crosses " + cb + ": " + segmentOfCurveText(a) + " meets " + segmentOfCurveText(b);
      break;
    case MeetingKind::kOverlap:
      message = self ? ca + " overlaps itself: " + segmentText(a) + " runs along " + segmentText(b)
                     : ca + " overlaps " + cb + ": " + segmentOfCurveText(a) + " runs along " +
                           segmentOfCurveText(b);
      break;
    case MeetingKind::kTouch: {
      std::size_t t = m.touch;
      if (twin != kNone && t > twin) std::swap(t, twin);
      if (t == a || t == next(a)) line = lines_[t];
      named = t;
      if (twin != kNone) {
        message = self ? ca + " touches itself at point " + pointNumber(t) + ", repeated as point " +
                             pointNumber(twin) + ": " + segmentText(a) + " meets " + segmentText(b)
                       : ca + " touches " + cb + " at point " + pointNumber(t) + " of " + ca + " (point " +
                             pointNumber(twin) + " of " + cb + ")";
      } else {
        const std::size_t other = (t == a || t == next(a)) ? b : a;  // the segment t lies on
        message = self ? ca + " touches itself at point " + pointNumber(t) + ": " + segmentText(a) +
                             " meets " + segmentText(b)
                       : ca + " touches " + cb + " at point " + pointNumber(t) + " of curve " +
                             curveNumber(t) + " (on " + segmentOfCurveText(other) + ")";
      }
      break;
    }
    case MeetingKind::kNone:
      throw std::logic_error("CurveValidation: reporting segments that do not meet");
  }
  failAt(line, message, curveOf_[a] == curveOf_[named] ? named : a);
}

void CurveChecker::sweep() {
  using Status = std::set<std::size_t, SegmentBelow>;
  Status status(SegmentBelow{&points_, &left_, &right_, &orientations_});
  std::vector<Status::iterator> where(points_.size(), status.end());

  for (std::size_t v : order_) {
    const PointKey key{points_[v]};
    // Every status segment through v must be one of v's own (ending here); any other is a touch.
    const auto [first, last] = status.equal_range(key);
    for (auto it = first; it != last; ++it)
      if (*it != v && *it != prev(v)) vertexOnSegment(v, *it);

    bool removed = false;
    for (std::size_t s : {prev(v), v})
      if (right_[s] == v) {
        status.erase(where[s]);
        where[s] = status.end();
        removed = true;
      }
    if (v == lexMin_[curveOf_[v]]) findParent(v, status);

    std::size_t inserted[2];
    std::size_t insertedCount = 0;
    for (std::size_t s : {prev(v), v})
      if (left_[s] == v) {
        const auto [it, fresh] = status.insert(s);
        // Equivalent to a status segment: only possible if they meet, which classify then describes.
        if (!fresh) {
          checkPair(s, *it);
          throw std::logic_error("CurveValidation: inconsistent sweep status");
        }
        where[s] = it;
        inserted[insertedCount++] = s;
      }
    if (insertedCount == 0 && removed) {
      // The segments below and above v become neighbours.
      const auto above = status.lower_bound(key);
      if (above != status.end() && above != status.begin()) checkPair(*std::prev(above), *above);
    }
    for (std::size_t k = 0; k < insertedCount; ++k) {
      const auto it = where[inserted[k]];
      if (it != status.begin()) checkPair(*std::prev(it), *it);
      if (std::next(it) != status.end()) checkPair(*it, *std::next(it));
    }
  }
}

void CurveChecker::findParent(std::size_t v, const std::set<std::size_t, SegmentBelow>& status) {
  const std::size_t c = curveOf_[v];
  // No status segment passes through v here (checked just before), so lower_bound is the first above v.
  const auto above = status.lower_bound(PointKey{points_[v]});
  if (above == status.begin()) return;  // nothing below: c is not inside any curve
  const std::size_t u = *std::prev(above);
  const std::size_t d = curveOf_[u];
  // The interior of a counter-clockwise curve is on the left of each segment's direction; "left" of a
  // segment directed from its left end to its right end is "above".
  const bool interiorAbove = ccw_[d] == (left_[u] == u);
  // d's first vertex came before v (u is in the status), so parent_[d] is already known.
  const std::size_t p = interiorAbove ? d : parent_[d];
  const std::size_t outer = input_.curves.size() - 1;
  parent_[c] = p;
  insideOuter_[c] = p != kNone && (p == outer || insideOuter_[p]);
}

void CurveChecker::checkContainment() {
  const std::size_t outer = input_.curves.size() - 1;
  auto curveLine = [&](std::size_t c) { return summaries_[c].lines.front(); };
  auto named = [&](std::size_t c) {
    return "curve " + std::to_string(c + 1) + " (line " + std::to_string(curveLine(c)) + ")";
  };
  for (std::size_t c = 0; c < outer; ++c)
    if (!insideOuter_[c])
      fail(curveLine(c),
           named(c) + " is not inside the outer boundary (curve " + std::to_string(outer + 1) + ")", c, 0);
  for (std::size_t c = 0; c < outer; ++c)
    if (parent_[c] != outer)
      fail(curveLine(c),
           named(c) + " lies inside " + named(parent_[c]) +
               "; an inner curve inside another inner curve (nested bodies) is not a valid domain",
           c, 0);
}

}  // namespace

std::vector<CurveSummary> validateCurves(const PointInput& input, std::size_t* work) {
  CurveChecker checker(input);
  std::vector<CurveSummary> curves = checker.run();
  if (work) *work = checker.orientations();
  return curves;
}

bool pointInPolygon(const Point2& p, const std::vector<Point2>& polygon) {
  // Crossings of the ray from p towards +x; an edge counts when it straddles the ray's line (half-open in y,
  // so a vertex on the line is counted once) and orient2d puts p on the side facing the crossing.
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % n];
    if ((a.y > p.y) == (b.y > p.y)) continue;
    const int side = orient2d(a, b, p);
    if (b.y > a.y ? side > 0 : side < 0) inside = !inside;
  }
  return inside;
}

}  // namespace harley
