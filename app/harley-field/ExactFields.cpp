#include "ExactFields.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace harley::fields {

namespace {

constexpr double kPi = std::numbers::pi;

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::string at(Point2 p) { return "(" + num(p.x) + ", " + num(p.y) + ")"; }

void requireGamma14(double gamma, const char* field) {
  if (!(std::abs(gamma - kDefaultGamma) <= 1e-12))
    throw std::invalid_argument(std::string(field) +
                                " is the solution for gamma = 1.4 only (its data are that " +
                                "gas's), not gamma = " + num(gamma));
}

void requireGamma(double gamma) {
  if (!std::isfinite(gamma) || gamma <= 1.0)
    throw std::invalid_argument("gamma must be a finite number above 1, not " + num(gamma));
}

// The blend weight across a shock at signed distance d (positive downstream).
double blend(double d, double width) {
  if (width == 0.0) return d >= 0.0 ? 1.0 : 0.0;
  return 0.5 * (1.0 + std::tanh(d / width));
}

Conserved mix(const Conserved& a, const Conserved& b, double t) {
  return {a.rho + t * (b.rho - a.rho), a.rhoU + t * (b.rhoU - a.rhoU), a.rhoV + t * (b.rhoV - a.rhoV),
          a.E + t * (b.E - a.E)};
}

Polygon square(double xc, double yc, double h, std::size_t resolution) {
  const Point2 c[4] = {{xc - h, yc - h}, {xc + h, yc - h}, {xc + h, yc + h}, {xc - h, yc + h}};
  std::vector<ParametricSide> sides;
  for (int k = 0; k < 4; ++k) {
    const Point2 a = c[k], b = c[(k + 1) % 4];
    sides.push_back([a, b](double t) { return Point2{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}; });
  }
  return samplePolygon(sides, resolution);
}

}  // namespace

Conserved toConserved(const Primitive& w, double gamma) {
  return conservedFromPrimitive(w.rho, w.u, w.v, w.p, gamma);
}

// ---------------------------------------------------------------------------------------------------------

Polygon samplePolygon(const std::vector<ParametricSide>& sides, std::size_t resolution) {
  if (sides.empty()) throw std::invalid_argument("a polygon needs at least one side");
  if (resolution < 2 * sides.size() || resolution > 10000000)
    throw std::invalid_argument("the boundary resolution must be from " + std::to_string(2 * sides.size()) +
                                " to 10000000 segments, not " + std::to_string(resolution));
  // Each side's arc length, tabulated on a fine parameter grid.
  constexpr int kTable = 2048;
  std::vector<std::vector<double>> length(sides.size());
  double total = 0.0;
  for (std::size_t k = 0; k < sides.size(); ++k) {
    auto& s = length[k];
    s.assign(kTable + 1, 0.0);
    Point2 prev = sides[k](0.0);
    for (int i = 1; i <= kTable; ++i) {
      const Point2 cur = sides[k](static_cast<double>(i) / kTable);
      s[i] = s[i - 1] + std::hypot(cur.x - prev.x, cur.y - prev.y);
      prev = cur;
    }
    total += s.back();
  }
  if (!(total > 0.0) || !std::isfinite(total))
    throw std::invalid_argument("the domain boundary has no length");
  Polygon polygon;
  for (std::size_t k = 0; k < sides.size(); ++k) {
    const auto& s = length[k];
    const auto n = std::max<std::size_t>(
        2, static_cast<std::size_t>(std::llround(static_cast<double>(resolution) * s.back() / total)));
    for (std::size_t j = 0; j < n; ++j) {
      // The parameter where the arc length is j/n of the side's, by linear interpolation in the table.
      const double target = s.back() * static_cast<double>(j) / static_cast<double>(n);
      const auto it = std::lower_bound(s.begin(), s.end(), target);
      std::size_t i = static_cast<std::size_t>(it - s.begin());
      double t = 0.0;
      if (i > 0) {
        const double f = s[i] > s[i - 1] ? (target - s[i - 1]) / (s[i] - s[i - 1]) : 0.0;
        t = (static_cast<double>(i - 1) + f) / kTable;
      }
      polygon.push_back(sides[k](t));
    }
  }
  return polygon;
}

double perimeter(const Polygon& polygon) {
  double length = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    length += std::hypot(b.x - a.x, b.y - a.y);
  }
  return length;
}

namespace {

bool insidePolygon(const Polygon& polygon, Point2 p) {
  bool inside = false;  // crossings of the ray to +x
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Point2 a = polygon[i], b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
  }
  return inside;
}

double distanceToBoundary(const Polygon& polygon, Point2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    const double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy));
  }
  return best;
}

}  // namespace

std::vector<Point2> latticePoints(const Polygon& polygon, double h) {
  if (!(h > 0.0) || !std::isfinite(h)) throw std::invalid_argument("the lattice spacing must be positive");
  if (polygon.size() < 3) throw std::invalid_argument("the polygon needs at least 3 points");
  double x0 = polygon[0].x, x1 = x0, y0 = polygon[0].y, y1 = y0;
  for (const Point2& p : polygon) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  const double dy = h * std::sqrt(3.0) / 2.0;
  const double columns = std::floor((x1 - x0) / h) + 2, rows = std::floor((y1 - y0) / dy) + 2;
  if (!(columns * rows <= 1e7))
    throw std::invalid_argument("a lattice of spacing " + num(h) + " would have over 10^7 points");
  std::vector<Point2> points;
  for (long j = 0; j < static_cast<long>(rows); ++j) {
    const double y = y0 + static_cast<double>(j) * dy;
    const double shift = (j % 2) ? h / 2 : 0.0;
    for (long i = 0; i < static_cast<long>(columns); ++i) {
      const Point2 p{x0 + shift + static_cast<double>(i) * h, y};
      if (insidePolygon(polygon, p) && distanceToBoundary(polygon, p) >= 0.6 * h) points.push_back(p);
    }
  }
  return points;
}

// ---------------------------------------------------------------------------------------------------------

Conserved LinearField::state(Point2 p) const { return {rho.at(p), rhoU.at(p), rhoV.at(p), E.at(p)}; }

Polygon LinearField::domainBoundary(std::size_t resolution) const {
  if (!(halfWidth > 0.0) || !std::isfinite(halfWidth))
    throw std::invalid_argument("linear: the domain half-width must be positive, not " + num(halfWidth));
  return square(0.0, 0.0, halfWidth, resolution);
}

// ---------------------------------------------------------------------------------------------------------

double obliqueShockDeflection(double mach, double beta, double gamma) {
  const double m2 = mach * mach, s = std::sin(beta);
  return std::atan(2.0 / std::tan(beta) * (m2 * s * s - 1.0) / (m2 * (gamma + std::cos(2.0 * beta)) + 2.0));
}

double weakObliqueShockAngle(double mach, double deflection, double gamma) {
  requireGamma(gamma);
  if (!(mach > 1.0) || !std::isfinite(mach))
    throw std::invalid_argument("an oblique shock needs a supersonic flow, not Mach " + num(mach));
  if (!(deflection > 0.0 && deflection < kPi / 2))
    throw std::invalid_argument("the deflection must be between 0 and 90 degrees, not " +
                                num(deflection * 180 / kPi) + " degrees");
  const double mu = std::asin(1.0 / mach);
  // The deflection rises from 0 at the Mach angle to its largest value, then falls to 0 at 90 degrees:
  // golden-section search for the largest.
  double a = mu, b = kPi / 2;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int i = 0; i < 200 && b - a > 1e-15; ++i) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (obliqueShockDeflection(mach, c, gamma) > obliqueShockDeflection(mach, d, gamma))
      b = d;
    else
      a = c;
  }
  const double betaMax = 0.5 * (a + b);
  if (deflection > obliqueShockDeflection(mach, betaMax, gamma))
    throw std::invalid_argument("a deflection of " + num(deflection * 180 / kPi) + " degrees at Mach " +
                                num(mach) + " is above the largest an attached shock gives (" +
                                num(obliqueShockDeflection(mach, betaMax, gamma) * 180 / kPi) + " degrees)");
  // Bisection on the rising branch, to rounding.
  double lo = mu, hi = betaMax;
  for (int i = 0; i < 400; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (obliqueShockDeflection(mach, mid, gamma) < deflection)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

Primitive stateBehindShock(const Primitive& ahead, double nx, double ny, double gamma) {
  requireGamma(gamma);
  const double un = ahead.u * nx + ahead.v * ny;
  const double c = std::sqrt(gamma * ahead.p / ahead.rho);
  const double mn = un / c;
  if (!(mn > 1.0))
    throw std::invalid_argument("the normal Mach number ahead of a shock must be above 1, not " + num(mn));
  const double m2 = mn * mn;
  Primitive behind;
  behind.rho = ahead.rho * (gamma + 1.0) * m2 / ((gamma - 1.0) * m2 + 2.0);
  behind.p = ahead.p * (1.0 + 2.0 * gamma / (gamma + 1.0) * (m2 - 1.0));
  const double unBehind = un * ahead.rho / behind.rho;  // mass flux continuity
  behind.u = ahead.u + (unBehind - un) * nx;            // tangential component unchanged
  behind.v = ahead.v + (unBehind - un) * ny;
  return behind;
}

ObliqueShockReflection::ObliqueShockReflection(double width, double gamma) : width_(width), gamma_(gamma) {
  if (!(width >= 0.0) || !std::isfinite(width))
    throw std::invalid_argument("oblique-shock: the smoothing width must be 0 or positive, not " +
                                num(width));
  requireGamma14(gamma, "oblique-shock");
  w1_ = {1.0, 2.9, 0.0, 1.0 / 1.4};
  w2_ = {1.69997, 2.61934, -0.50632, 1.52819};
  // Tangential velocity continuity across the incident shock, tangent (cos b, -sin b).
  beta1_ = std::atan((w1_.u - w2_.u) / (w1_.v - w2_.v));
  theta_ = std::atan2(-w2_.v, w2_.u);
  beta1Tbm_ = weakObliqueShockAngle(freestreamMach(), theta_, gamma_);
  xr_ = 1.0 / std::tan(beta1_);
  // The reflected shock turns state 2 back by theta: its angle to state 2's direction is the weak solution,
  // so its angle above the wall is that minus theta.
  const double c2 = std::sqrt(gamma_ * w2_.p / w2_.rho);
  const double m2 = std::hypot(w2_.u, w2_.v) / c2;
  beta2_ = weakObliqueShockAngle(m2, theta_, gamma_) - theta_;
  w3_ = stateBehindShock(w2_, std::sin(beta2_), -std::cos(beta2_), gamma_);
  // The deflection was solved to rounding, so state 3 flows along the wall to rounding: make it exact.
  if (!(std::abs(w3_.v) <= 1e-12 * std::abs(w3_.u)))
    throw std::logic_error("oblique-shock: state 3 is not parallel to the wall (v = " + num(w3_.v) + ")");
  w3_.v = 0.0;
  u1_ = toConserved(w1_, gamma_);
  u2_ = toConserved(w2_, gamma_);
  u3_ = toConserved(w3_, gamma_);
}

double ObliqueShockReflection::freestreamMach() const {
  return std::hypot(w1_.u, w1_.v) / std::sqrt(gamma_ * w1_.p / w1_.rho);
}

double ObliqueShockReflection::distanceToIncident(Point2 p) const {
  // Through (0, 1), downstream normal (sin b1, cos b1).
  return p.x * std::sin(beta1_) + (p.y - kHeight) * std::cos(beta1_);
}

double ObliqueShockReflection::distanceToReflected(Point2 p) const {
  // Through (x_r, 0), downstream normal (sin b2, -cos b2).
  return (p.x - xr_) * std::sin(beta2_) - p.y * std::cos(beta2_);
}

int ObliqueShockReflection::region(Point2 p) const {
  if (distanceToIncident(p) < 0.0) return 1;
  return distanceToReflected(p) >= 0.0 ? 3 : 2;
}

Conserved ObliqueShockReflection::state(Point2 p) const {
  if (width_ == 0.0) {
    switch (region(p)) {
      case 1:
        return u1_;
      case 2:
        return u2_;
      default:
        return u3_;
    }
  }
  const double h1 = blend(distanceToIncident(p), width_);
  const double h2 = blend(distanceToReflected(p), width_);
  // U1 + h1 [(U2 - U1) + h2 (U3 - U2)]: a convex combination, so rho and p stay positive.
  return mix(u1_, mix(u2_, u3_, h2), h1);
}

Polygon ObliqueShockReflection::domainBoundary(std::size_t resolution) const {
  return samplePolygon({[](double t) {
                          return Point2{t * kLength, 0.0};
                        },
                        [](double t) {
                          return Point2{kLength, t * kHeight};
                        },
                        [](double t) {
                          return Point2{(1.0 - t) * kLength, kHeight};
                        },
                        [](double t) {
                          return Point2{0.0, (1.0 - t) * kHeight};
                        }},
                       resolution);
}

// ---------------------------------------------------------------------------------------------------------

RinglebFlow::RinglebFlow(double gamma) { requireGamma14(gamma, "ringleb"); }

double RinglebFlow::J(double c) {
  const double c2 = c * c, c3 = c2 * c, c5 = c3 * c2;
  return 1.0 / c + 1.0 / (3.0 * c3) + 1.0 / (5.0 * c5) - 0.5 * std::log((1.0 + c) / (1.0 - c));
}

namespace {

// The point of streamline k at flow angle theta (speed q = k sin theta).
Point2 ringlebPoint(double k, double theta) {
  const double q = k * std::sin(theta);
  const double c = std::sqrt(1.0 - 0.2 * q * q);
  const double rho = std::pow(c, 5);
  return {std::cos(2.0 * theta) / (2.0 * rho * q * q) + RinglebFlow::J(c) / 2.0,
          std::cos(theta) / (k * rho * q)};
}

}  // namespace

Point2 RinglebFlow::position(double k, double q, bool upper) {
  const double theta = std::asin(std::clamp(q / k, -1.0, 1.0));
  return ringlebPoint(k, upper ? theta : kPi - theta);
}

RinglebFlow::Hodograph RinglebFlow::solve(Point2 p) const {
  Hodograph h;
  double c = 0.9;
  constexpr int kMaxIterations = 500;
  bool settled = false;
  double rho = 0, q = 0, j = 0;
  for (int it = 1; it <= kMaxIterations; ++it) {
    j = J(c);
    rho = std::pow(c, 5);
    const double r = std::hypot(p.x - j / 2.0, p.y);
    const double q2 = 1.0 / (2.0 * rho * r);
    const double c2 = 1.0 - 0.2 * q2;
    if (!(c2 > 0.0) || !std::isfinite(q2))
      throw std::domain_error("ringleb: no state at " + at(p) +
                              ": the speed there would reach the limit sqrt(5) (outside the flow)");
    const double next = std::sqrt(c2);
    h.iterations = it;
    const double change = std::abs(next - c);
    c = next;
    if (change <= 1e-15) {
      settled = true;
      break;
    }
  }
  if (!settled)
    throw std::domain_error("ringleb: no state at " + at(p) +
                            ": the iteration for the speed of sound did not " + "settle in " +
                            std::to_string(kMaxIterations) + " steps (outside the flow)");
  j = J(c);
  rho = std::pow(c, 5);
  q = std::sqrt(5.0 * (1.0 - c * c));
  const double scale = 2.0 * rho * q * q;
  double twoTheta = std::atan2(scale * p.y, scale * (p.x - j / 2.0));
  if (twoTheta < 0.0) twoTheta += 2.0 * kPi;
  h.c = c;
  h.q = q;
  h.theta = twoTheta / 2.0;
  h.k = q / std::sin(h.theta);
  return h;
}

Conserved RinglebFlow::state(Point2 p) const {
  const Hodograph h = solve(p);
  const double rho = std::pow(h.c, 5);
  return toConserved({rho, h.q * std::cos(h.theta), h.q * std::sin(h.theta), rho * h.c * h.c / kDefaultGamma},
                     kDefaultGamma);
}

Polygon RinglebFlow::domainBoundary(std::size_t resolution) const {
  if (!(qMin > 0.0 && qMin < kMin && kMin < kMax && kMax < std::sqrt(5.0)))
    throw std::invalid_argument("ringleb: the domain needs 0 < qmin < kmin < kmax < sqrt(5), not qmin " +
                                num(qMin) + ", kmin " + num(kMin) + ", kmax " + num(kMax));
  const double k0 = kMin, k1 = kMax, q0 = qMin;
  const double t0 = std::asin(q0 / k0), t1 = std::asin(q0 / k1);
  return samplePolygon(
      {// the outer wall k = kmin, from the outflow end (y > 0) round the nose to the inflow end
       [=](double t) { return ringlebPoint(k0, t0 + t * (kPi - 2.0 * t0)); },
       // the inflow, q = qmin at y < 0, from kmin to kmax
       [=](double t) {
         const double k = k0 + t * (k1 - k0);
         return ringlebPoint(k, kPi - std::asin(q0 / k));
       },
       // the inner wall k = kmax, back round the nose
       [=](double t) { return ringlebPoint(k1, kPi - t1 - t * (kPi - 2.0 * t1)); },
       // the outflow, q = qmin at y > 0, from kmax to kmin
       [=](double t) {
         const double k = k1 + t * (k0 - k1);
         return ringlebPoint(k, std::asin(q0 / k));
       }},
      resolution);
}

// ---------------------------------------------------------------------------------------------------------

void SupersonicVortex::validate() const {
  requireGamma(gamma);
  if (!(machInner > 0.0) || !std::isfinite(machInner))
    throw std::invalid_argument("supersonic-vortex: the inner Mach number must be positive, not " +
                                num(machInner));
  if (!(rInner > 0.0 && rOuter > rInner) || !std::isfinite(rOuter))
    throw std::invalid_argument("supersonic-vortex: the radii need 0 < r_inner < r_outer, not " +
                                num(rInner) + " and " + num(rOuter));
  if (!(rhoInner > 0.0) || !std::isfinite(rhoInner))
    throw std::invalid_argument("supersonic-vortex: the inner density must be positive, not " +
                                num(rhoInner));
}

Conserved SupersonicVortex::state(Point2 p) const {
  const double r2 = p.x * p.x + p.y * p.y;
  const double a = 1.0 + 0.5 * (gamma - 1.0) * machInner * machInner * (1.0 - rInner * rInner / r2);
  if (!(r2 > 0.0) || !(a > 0.0))
    throw std::domain_error("supersonic-vortex: no state at " + at(p) +
                            ": the density would not be positive " +
                            "that close to the centre (r = " + num(std::sqrt(r2)) + ")");
  const double rho = rhoInner * std::pow(a, 1.0 / (gamma - 1.0));
  const double p0 = rhoInner / gamma;  // c_i = 1
  const double pr = p0 * std::pow(a, gamma / (gamma - 1.0));
  // speed M_i r_i / r, counter-clockwise: (u, v) = speed (-y, x) / r = M_i r_i (-y, x) / r^2.
  const double s = machInner * rInner / r2;
  return toConserved({rho, -s * p.y, s * p.x, pr}, gamma);
}

Polygon SupersonicVortex::domainBoundary(std::size_t resolution) const {
  validate();
  const double ri = rInner, ro = rOuter;
  return samplePolygon({[=](double t) {
                          return Point2{ri + t * (ro - ri), 0.0};
                        },
                        [=](double t) {
                          const double a = t * kPi / 2;
                          return t == 1.0 ? Point2{0.0, ro} : Point2{ro * std::cos(a), ro * std::sin(a)};
                        },
                        [=](double t) {
                          return Point2{0.0, ro + t * (ri - ro)};
                        },
                        [=](double t) {
                          const double a = (1.0 - t) * kPi / 2;
                          return t == 0.0 ? Point2{0.0, ri} : Point2{ri * std::cos(a), ri * std::sin(a)};
                        }},
                       resolution);
}

// ---------------------------------------------------------------------------------------------------------

void IsentropicVortex::validate() const {
  requireGamma(gamma);
  const double limit = std::sqrt(8.0 * gamma * kPi * kPi / ((gamma - 1.0) * std::exp(1.0)));
  if (!(beta >= 0.0 && beta < limit))
    throw std::invalid_argument("isentropic-vortex: the strength beta must be from 0 to below " + num(limit) +
                                " (the centre's temperature must stay positive), not " + num(beta));
  if (!std::isfinite(xc) || !std::isfinite(yc) || !std::isfinite(uInf) || !std::isfinite(vInf))
    throw std::invalid_argument("isentropic-vortex: the centre and the free stream must be finite numbers");
}

double IsentropicVortex::freestreamMach() const { return std::hypot(uInf, vInf) / std::sqrt(gamma); }

Conserved IsentropicVortex::state(Point2 p) const {
  const double dx = p.x - xc, dy = p.y - yc;
  const double f = std::exp(0.5 * (1.0 - (dx * dx + dy * dy)));
  const double w = beta / (2.0 * kPi) * f;
  const double T = 1.0 - (gamma - 1.0) * beta * beta / (8.0 * gamma * kPi * kPi) * f * f;
  const double rho = std::pow(T, 1.0 / (gamma - 1.0));
  return toConserved({rho, uInf - w * dy, vInf + w * dx, rho * T}, gamma);
}

Polygon IsentropicVortex::domainBoundary(std::size_t resolution) const {
  validate();
  if (!(halfWidth > 0.0) || !std::isfinite(halfWidth))
    throw std::invalid_argument("isentropic-vortex: the domain half-width must be positive, not " +
                                num(halfWidth));
  return square(xc, yc, halfWidth, resolution);
}

}  // namespace harley::fields
