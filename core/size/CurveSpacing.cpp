#include "size/CurveSpacing.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "util/Errors.h"

namespace harley {

namespace {

constexpr double kMaxPiecesPerRun = 1e7;

// A run of the curve as a polyline from one kept point to the next (both included), with a measure along
// it: arc length (uniform) or turning (curvature), cumulative at each vertex and linear on each half
// segment; points are put where the measure reaches k / n of the run's total.
struct Run {
  std::vector<Point2> points;
};

double segmentLength(const Point2& a, const Point2& b) { return std::hypot(b.x - a.x, b.y - a.y); }

// The points of the run strictly between its ends, at measure levels k * total / n, k = 1..n-1. The
// measure at a fraction along a polyline is given by its value at the polyline's vertices and the
// half-segment midpoints (`marks`: positions and cumulative values, increasing).
void emitCuts(const std::vector<Point2>& where, const std::vector<double>& value, int n,
              std::vector<Point2>& out) {
  const double total = value.back();
  std::size_t k = 1;
  for (int cut = 1; cut < n; ++cut) {
    const double level = total * cut / n;
    while (k + 1 < value.size() && value[k] < level) ++k;
    const double v0 = value[k - 1], v1 = value[k];
    const double t = v1 > v0 ? std::clamp((level - v0) / (v1 - v0), 0.0, 1.0) : 0.0;
    const Point2 &a = where[k - 1], &b = where[k];
    out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
  }
}

void resampleRun(const Run& run, const std::vector<double>& turning, const CurveSpacing& s,
                 std::vector<Point2>& out) {
  // The run's marks: every vertex and every segment midpoint, with the cumulative measure at each.
  const std::vector<Point2>& p = run.points;
  std::vector<Point2> where{p[0]};
  std::vector<double> value{0.0};
  for (std::size_t k = 0; k + 1 < p.size(); ++k) {
    const Point2 mid{(p[k].x + p[k + 1].x) / 2, (p[k].y + p[k + 1].y) / 2};
    const double half = segmentLength(p[k], p[k + 1]) / 2;
    // Turning of an interior vertex, half on each side of it (the run's end points are corners: none).
    const double before = k > 0 ? turning[k] / 2 : 0.0;
    const double after = k + 1 < p.size() - 1 ? turning[k + 1] / 2 : 0.0;
    const bool uniform = s.kind == CurveSpacing::Kind::Uniform;
    where.push_back(mid);
    value.push_back(value.back() + (uniform ? half : before));
    where.push_back(p[k + 1]);
    value.push_back(value.back() + (uniform ? half : after));
  }
  const double total = value.back();
  const double pieces = s.kind == CurveSpacing::Kind::Uniform ? std::round(total / s.spacing)
                                                              : std::ceil(s.pointsPerRadian * total - 1e-9);
  if (!(pieces <= kMaxPiecesPerRun)) {
    std::ostringstream m;
    m << "--curve-spacing " << s.curve << ":";
    if (s.kind == CurveSpacing::Kind::Uniform)
      m << s.spacing;
    else
      m << "curvature:" << s.pointsPerRadian;
    m << ": more than 10^7 points between two corners of curve " << s.curve;
    throw ImpossibleRequest(m.str());
  }
  const int n = std::max(1, static_cast<int>(pieces));
  out.push_back(p[0]);
  if (total > 0.0) emitCuts(where, value, n, out);
}

}  // namespace

std::vector<Point2> resampleCurve(const std::vector<Point2>& closedCurve, const CurveSpacing& s,
                                  double cornerAngle) {
  if (s.kind == CurveSpacing::Kind::Uniform && !(s.spacing > 0.0 && std::isfinite(s.spacing))) {
    std::ostringstream m;
    m << "--curve-spacing " << s.curve << ":" << s.spacing << ": the spacing must be a positive number";
    throw ImpossibleRequest(m.str());
  }
  if (s.kind == CurveSpacing::Kind::Curvature &&
      !(s.pointsPerRadian > 0.0 && std::isfinite(s.pointsPerRadian))) {
    std::ostringstream m;
    m << "--curve-spacing " << s.curve << ":curvature:" << s.pointsPerRadian
      << ": the number of points per radian must be positive";
    throw ImpossibleRequest(m.str());
  }
  const std::size_t n = closedCurve.size();
  if (n < 3) return closedCurve;
  const std::vector<bool> corner = findCorners(closedCurve, cornerAngle);
  const std::vector<double> degrees = turningAngles(closedCurve);
  std::vector<std::size_t> kept;
  for (std::size_t k = 0; k < n; ++k)
    if (corner[k]) kept.push_back(k);
  if (kept.empty()) kept.push_back(0);

  std::vector<Point2> out;
  for (std::size_t r = 0; r < kept.size(); ++r) {
    const std::size_t from = kept[r], to = r + 1 < kept.size() ? kept[r + 1] : kept[0] + n;
    Run run;
    std::vector<double> turning;
    for (std::size_t k = from; k <= to; ++k) {
      run.points.push_back(closedCurve[k % n]);
      turning.push_back(degrees[k % n] * std::numbers::pi / 180.0);
    }
    resampleRun(run, turning, s, out);
  }
  if (out.size() < 3) {
    // Too coarse for a closed curve: three points equally spaced along it instead.
    CurveSpacing three;
    double length = 0.0;
    for (std::size_t k = 0; k < n; ++k) length += segmentLength(closedCurve[k], closedCurve[(k + 1) % n]);
    three.spacing = length / 3.0;
    Run run;
    std::vector<double> none(n + 1, 0.0);
    for (std::size_t k = 0; k <= n; ++k) run.points.push_back(closedCurve[k % n]);
    out.clear();
    resampleRun(run, none, three, out);
  }
  return out;
}

}  // namespace harley
