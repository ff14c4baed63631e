#include "geometry/CurveSpline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

// The mathematics, briefly.
//
// Parameter. s is cumulative chord length: piece i spans h_i = |P_{i+1} - P_i| in s. Chord length (rather
// than the point index) makes x(s), y(s) follow the geometry when the spacing varies, as it does strongly on
// an airfoil (fine at the leading edge, coarse mid-chord), and makes a straight run of points a linear
// function of s whatever its spacing.
//
// Pieces. On piece i, with t = (s - s_i) / h_i, each coordinate is the cubic Hermite interpolant
//   v(t) = v_i + H(t) (v_{i+1} - v_i) + h_i (t (1-t)^2 m_i - t^2 (1-t) m_{i+1}),   H(t) = t^2 (3 - 2t),
// with v the data and m the slopes dv/ds at the points. Each point has one slope, shared by the pieces
// either side, so the curve is C1 in s there.
//
// Slopes. With the secant slopes d_i = (v_{i+1} - v_i) / h_i:
//  - if d_{i-1} and d_i differ in sign or either is zero, v has a local extremum (or a flat piece) at P_i,
//    and m_i = 0;
//  - otherwise m_i starts as the derivative at P_i of the parabola through P_{i-1}, P_i, P_{i+1},
//      (h_i d_{i-1} + h_{i-1} d_i) / (h_{i-1} + h_i),
//    a convex combination of the two secants (so of their sign) and second-order accurate, and is then
//    limited to |m_i| <= 3 min(|d_{i-1}|, |d_i|).
// Fritsch & Carlson (Monotone piecewise cubic interpolation, SIAM J. Numer. Anal. 17, 1980) show that a
// cubic Hermite piece is monotone when alpha = m_i / d_i and beta = m_{i+1} / d_i both lie in [0, 3] (a
// sufficient square inside their monotonicity region). The two rules above put every piece there: a zero
// slope gives 0, a limited one at most 3 against either neighbouring secant. So each coordinate is monotone
// on EVERY piece, not only where the data around it is monotone, and every piece stays in the bounding box
// of its end points. That is what keeps a sharp trailing edge from looping: at such a corner both
// coordinates are extremal, both slopes vanish, and the two pieces leave the corner within their own boxes.
//
// Why not the weighted harmonic mean of the secants (Fritsch–Butland, as in PCHIP)? It satisfies the same
// bound, but it is only first-order accurate next to an extremum: sampling a circle at 64 points, the
// harmonic mean leaves the worst piece only 4x closer to the circle than the chord; the limited parabola
// slope is exact there to second order and gives about 500x (see CurveSplineTest).
//
// Straight runs. If P_{i-1}, P_i, P_{i+1}, P_{i+2} are collinear and in order, d_{i-1} = d_i = d_{i+1} per
// coordinate (the direction cosines), the parabola slope is that common value and the limit (3x) does not
// bite, so m_i = m_{i+1} = d_i and the cubic degenerates to v_i + t (v_{i+1} - v_i): a straight piece.

namespace harley {

namespace {

// Bisection steps for splitParameter: each halves the bracket, so 40 steps place the split to 2^-40 of the
// sub-piece's parameter range, far below any mesh spacing, at the price of 40 cubic evaluations.
constexpr int kSplitSteps = 40;

// The limited slope at a point from its two neighbouring secant slopes and piece lengths (see above).
double limitedSlope(double dPrev, double dNext, double hPrev, double hNext) {
  // Compared by sign rather than by the product, which could underflow to zero for tiny secants.
  if (dPrev == 0.0 || dNext == 0.0 || (dPrev > 0.0) != (dNext > 0.0)) return 0.0;
  const double parabola = (hNext * dPrev + hPrev * dNext) / (hPrev + hNext);
  const double limit = 3.0 * std::min(std::abs(dPrev), std::abs(dNext));
  return std::copysign(std::min(std::abs(parabola), limit), dPrev);
}

// One coordinate of a piece at 0 < t < 1. The form v0 + H (v1 - v0) + ... rather than the symmetric
// basis-function sum keeps a coordinate that is constant along the piece (an axis-parallel side: v1 = v0,
// slopes zero) exactly constant. The result is clamped into [v0, v1]: the cubic lies there mathematically
// (it is monotone, see above), and the clamp makes that hold after rounding too.
double hermite(double v0, double v1, double m0, double m1, double h, double t) {
  const double u = 1.0 - t;
  const double blend = t * t * (3.0 - 2.0 * t);
  const double v = v0 + blend * (v1 - v0) + h * (t * u * u * m0 - t * t * u * m1);
  return std::clamp(v, std::min(v0, v1), std::max(v0, v1));
}

double squaredDistance(const Point2& a, const Point2& b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}

}  // namespace

CurveSpline::CurveSpline(std::vector<Point2> closedCurve) : points_(std::move(closedCurve)) {
  const std::size_t n = points_.size();
  if (n < 3) throw std::invalid_argument("CurveSpline: a closed curve needs at least 3 points");
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& p = points_[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      throw std::invalid_argument("CurveSpline: point " + std::to_string(i) + " is not finite");
    if (p == points_[(i + 1) % n])
      throw std::invalid_argument("CurveSpline: points " + std::to_string(i) + " and " +
                                  std::to_string((i + 1) % n) +
                                  " are equal (a closed curve must not repeat its first point at the end)");
  }

  chord_.resize(n);
  std::vector<Point2> secant(n);  // secant[i] = (P_{i+1} - P_i) / h_i, per coordinate
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = points_[i];
    const Point2& b = points_[(i + 1) % n];
    chord_[i] = std::hypot(b.x - a.x, b.y - a.y);
    secant[i] = {(b.x - a.x) / chord_[i], (b.y - a.y) / chord_[i]};
  }

  slope_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n;
    slope_[i] = {limitedSlope(secant[prev].x, secant[i].x, chord_[prev], chord_[i]),
                 limitedSlope(secant[prev].y, secant[i].y, chord_[prev], chord_[i])};
  }
}

Point2 CurveSpline::pointOn(std::size_t segment, double t) const {
  const std::size_t n = points_.size();
  if (segment >= n) throw std::out_of_range("CurveSpline::pointOn: no piece " + std::to_string(segment));
  if (!(t >= 0.0 && t <= 1.0)) throw std::out_of_range("CurveSpline::pointOn: t outside [0, 1]");
  const std::size_t next = (segment + 1) % n;
  // The end points exactly, not v0 + (v1 - v0), which can differ from v1 in the last bit.
  if (t == 0.0) return points_[segment];
  if (t == 1.0) return points_[next];
  const Point2& a = points_[segment];
  const Point2& b = points_[next];
  const Point2& ma = slope_[segment];
  const Point2& mb = slope_[next];
  const double h = chord_[segment];
  return {hermite(a.x, b.x, ma.x, mb.x, h, t), hermite(a.y, b.y, ma.y, mb.y, h, t)};
}

double CurveSpline::splitParameter(std::size_t segment, double t0, double t1) const {
  if (segment >= points_.size())
    throw std::out_of_range("CurveSpline::splitParameter: no piece " + std::to_string(segment));
  if (!(t0 >= 0.0 && t0 <= t1 && t1 <= 1.0))
    throw std::out_of_range("CurveSpline::splitParameter: need 0 <= t0 <= t1 <= 1");
  if (t0 == t1) return t0;
  const Point2 a = pointOn(segment, t0);
  const Point2 b = pointOn(segment, t1);
  // g(t) = |P(t) - a|^2 - |P(t) - b|^2 is non-decreasing on [t0, t1]: both coordinates are monotone on the
  // piece, so each moves away from a and towards b as t grows. It is negative at t0 and positive at t1, so
  // bisection brackets its single crossing (squared distances: same sign as the difference of distances).
  double lo = t0, hi = t1;
  for (int step = 0; step < kSplitSteps; ++step) {
    const double mid = 0.5 * (lo + hi);
    const Point2 p = pointOn(segment, mid);
    if (squaredDistance(p, a) < squaredDistance(p, b))
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

Point2 CurveSpline::pointOnSubsegment(std::size_t segment, double t0, double t1) const {
  return pointOn(segment, splitParameter(segment, t0, t1));
}

}  // namespace harley
