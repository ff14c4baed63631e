// The exact Euler fields of app/harley-field (ExactFields.h) against the physics they claim, checked with
// formulas written here apart from the library's (fluxes across a shock, Ringleb's forward map, radial
// equilibrium by finite differences), and the `harley-field` program as a user runs it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "ExactFields.h"
#include "io/GridFile.h"
#include "io/PointFile.h"
#include "io/SolutionFile.h"
#include "solution/FlowState.h"
#include "solution/SolutionCheck.h"
#include "support/RunProgram.h"
#include "support/TestData.h"

namespace harley {
namespace {

namespace fs = std::filesystem;
using namespace harley::fields;

constexpr double kPi = std::numbers::pi;
constexpr double kGamma = 1.4;

// ---- the test's own gas dynamics ----------------------------------------------------------------------

struct Prim {
  double rho, u, v, p;
};

Prim primitive(const Conserved& c, double gamma = kGamma) {
  const double u = c.rhoU / c.rho, v = c.rhoV / c.rho;
  return {c.rho, u, v, (gamma - 1.0) * (c.E - 0.5 * c.rho * (u * u + v * v))};
}

double entropyOf(const Conserved& c, double gamma = kGamma) {
  const Prim w = primitive(c, gamma);
  return std::log(w.p / std::pow(w.rho, gamma));
}

double enthalpyOf(const Conserved& c, double gamma = kGamma) { return (c.E + primitive(c, gamma).p) / c.rho; }

// The fluxes of mass, normal momentum, tangential momentum and energy through a line of unit normal n.
std::array<double, 4> fluxes(const Primitive& w, double nx, double ny, double gamma = kGamma) {
  const double un = w.u * nx + w.v * ny, ut = -w.u * ny + w.v * nx;
  const double E = w.p / (gamma - 1.0) + 0.5 * w.rho * (w.u * w.u + w.v * w.v);
  return {w.rho * un, w.rho * un * un + w.p, w.rho * un * ut, un * (E + w.p)};
}

double relativeJump(double a, double b) { return std::abs(a - b) / std::max(std::abs(a), std::abs(b)); }

double maxRelative(const Conserved& a, const Conserved& b) {
  return std::max({relativeJump(a.rho, b.rho), std::abs(a.rhoU - b.rhoU) / (std::abs(a.rhoU) + 1.0),
                   std::abs(a.rhoV - b.rhoV) / (std::abs(a.rhoV) + 1.0), relativeJump(a.E, b.E)});
}

Conserved conservedOf(const Prim& w, double gamma = kGamma) {
  return {w.rho, w.rho * w.u, w.rho * w.v, w.p / (gamma - 1.0) + 0.5 * w.rho * (w.u * w.u + w.v * w.v)};
}

double signedArea(const Polygon& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2 &s = p[i], &t = p[(i + 1) % p.size()];
    a += s.x * t.y - t.x * s.y;
  }
  return a / 2;
}

// ---- linear ---------------------------------------------------------------------------------------------

TEST(ExactFields, LinearFieldIsTheAffineFunctionOfItsCoefficients) {
  LinearField f;
  f.rho = {2.0, -0.03, 0.07};
  f.rhoU = {0.25, 0.5, -1.5};
  f.rhoV = {-3.0, 0.125, 2.0};
  f.E = {40.0, 1.0, -0.75};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-10.0, 10.0);
  for (int i = 0; i < 1000; ++i) {
    const double x = coord(rng), y = coord(rng);
    const Conserved u = f.state({x, y});
    EXPECT_NEAR(u.rho, 2.0 - 0.03 * x + 0.07 * y, 1e-14);
    EXPECT_NEAR(u.rhoU, 0.25 + 0.5 * x - 1.5 * y, 1e-13);
    EXPECT_NEAR(u.rhoV, -3.0 + 0.125 * x + 2.0 * y, 1e-13);
    EXPECT_NEAR(u.E, 40.0 + x - 0.75 * y, 1e-13);
  }
}

TEST(ExactFields, DefaultLinearFieldIsAffineAndPhysicalOnItsDomain) {
  const LinearField f;
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> coord(-10.0, 10.0), unit(0.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const Point2 a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)};
    const double t = unit(rng);
    const Conserved ua = f.state(a), ub = f.state(b),
                    um = f.state({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    EXPECT_NEAR(um.rho, ua.rho + t * (ub.rho - ua.rho), 1e-13);
    EXPECT_NEAR(um.rhoU, ua.rhoU + t * (ub.rhoU - ua.rhoU), 1e-13);
    EXPECT_NEAR(um.rhoV, ua.rhoV + t * (ub.rhoV - ua.rhoV), 1e-13);
    EXPECT_NEAR(um.E, ua.E + t * (ub.E - ua.E), 1e-13);
    // What the header promises on [-10, 10]^2.
    EXPECT_GE(ua.rho, 0.7 - 1e-12);
    EXPECT_GE(primitive(ua).p, 1.54);
  }
  const Polygon d = f.domainBoundary(80);
  EXPECT_NEAR(signedArea(d), 400.0, 1e-9);
}

// ---- oblique shock --------------------------------------------------------------------------------------

TEST(ExactFields, ObliqueShockStatesSatisfyTheRankineHugoniotRelations) {
  const ObliqueShockReflection s;
  // The published states, as given.
  const Primitive w1 = s.state1(), w2 = s.state2(), w3 = s.state3();
  EXPECT_EQ(w1.rho, 1.0);
  EXPECT_EQ(w1.u, 2.9);
  EXPECT_EQ(w1.v, 0.0);
  EXPECT_EQ(w1.p, 1.0 / 1.4);
  EXPECT_EQ(w2.rho, 1.69997);
  EXPECT_EQ(w2.u, 2.61934);
  EXPECT_EQ(w2.v, -0.50632);
  EXPECT_EQ(w2.p, 1.52819);
  EXPECT_DOUBLE_EQ(s.freestreamMach(), 2.9);

  // Incident shock: line from (0, 1) going down at beta1, downstream normal (sin b1, cos b1). The given
  // states have 6 significant digits, so the fluxes agree to about that.
  const double b1 = s.incidentAngle();
  const auto f1 = fluxes(w1, std::sin(b1), std::cos(b1)), f2 = fluxes(w2, std::sin(b1), std::cos(b1));
  for (int k = 0; k < 4; ++k) EXPECT_LT(relativeJump(f1[k], f2[k]), 1e-5) << "flux " << k;
  // The angle that mass conservation alone gives (rho1 un1 = rho2 un2) is the same to the given digits.
  const double bMass = std::atan(w2.rho * w2.v / (w1.rho * w1.u - w2.rho * w2.u));
  EXPECT_NEAR(bMass, b1, 2e-5);
  EXPECT_NEAR(s.incidentAngleThetaBetaM(), b1, 2e-5);
  // Supersonic normal flow into the shock, and entropy rises across it.
  EXPECT_GT(f1[0] / w1.rho / std::sqrt(kGamma * w1.p / w1.rho), 1.0);

  // Reflected shock: from (x_r, 0) rising at beta2, downstream normal (sin b2, -cos b2); state 3 is
  // computed from state 2, so the fluxes agree to rounding.
  const double b2 = s.reflectedAngle();
  const auto g2 = fluxes(w2, std::sin(b2), -std::cos(b2)), g3 = fluxes(w3, std::sin(b2), -std::cos(b2));
  for (int k = 0; k < 4; ++k) EXPECT_LT(relativeJump(g2[k], g3[k]), 1e-13) << "flux " << k;
  EXPECT_EQ(w3.v, 0.0);  // parallel to the wall
  EXPECT_GT(w3.u, 0.0);
  EXPECT_GT(g2[0] / w2.rho / std::sqrt(kGamma * w2.p / w2.rho), 1.0);

  const double sEntropy1 = std::log(w1.p / std::pow(w1.rho, kGamma));
  const double sEntropy2 = std::log(w2.p / std::pow(w2.rho, kGamma));
  const double sEntropy3 = std::log(w3.p / std::pow(w3.rho, kGamma));
  EXPECT_LT(sEntropy1, sEntropy2);
  EXPECT_LT(sEntropy2, sEntropy3);

  // The classic test's numbers (Yee, Warming and Harten): shocks at about 29 and 23.28 degrees, state 3
  // about (2.687, 2.401, 0, 2.934), the reflected shock leaving through the outflow x = 4.
  EXPECT_NEAR(b1 * 180 / kPi, 29.0, 1e-3);
  EXPECT_NEAR(b2 * 180 / kPi, 23.28, 1e-2);
  EXPECT_NEAR(w3.rho, 2.687, 1e-3);
  EXPECT_NEAR(w3.u, 2.401, 1e-3);
  EXPECT_NEAR(w3.p, 2.934, 1e-3);
  EXPECT_GT(s.reflectionPoint().x + 1.0 / std::tan(b2), 4.0);
}

TEST(ExactFields, ObliqueShockRegionsAreBoundedByTheDocumentedShockLines) {
  const ObliqueShockReflection s;
  // The header's numbers: incident shock at 29.00019 degrees from (0, 1), meeting the wall at x = 1.80403,
  // reflected at 23.27905 degrees.
  const double b1 = 29.00019 * kPi / 180, b2 = 23.27905 * kPi / 180, xr = 1.80403;
  EXPECT_NEAR(s.incidentAngle(), b1, 1e-7);
  EXPECT_NEAR(s.reflectedAngle(), b2, 1e-7);
  EXPECT_NEAR(s.reflectionPoint().x, xr, 1e-5);
  EXPECT_EQ(s.reflectionPoint().y, 0.0);

  const Conserved u1 = conservedOf({1.0, 2.9, 0.0, 1.0 / 1.4});
  const Conserved u2 = conservedOf({1.69997, 2.61934, -0.50632, 1.52819});
  const Prim w3{s.state3().rho, s.state3().u, s.state3().v, s.state3().p};
  const Conserved u3 = conservedOf(w3);
  const double eps = 1e-4;  // well above the 1e-7 uncertainty of the documented angles
  for (int i = 1; i < 20; ++i) {
    // Along the incident shock, on both sides of it.
    const double t = 0.9 * i / 20.0;
    const Point2 on{t * xr, 1.0 - t};
    const Point2 up{on.x - eps * std::sin(b1), on.y - eps * std::cos(b1)};
    const Point2 down{on.x + eps * std::sin(b1), on.y + eps * std::cos(b1)};
    EXPECT_EQ(s.region(up), 1);
    EXPECT_EQ(s.region(down), 2);
    EXPECT_LT(maxRelative(s.state(up), u1), 1e-14);
    EXPECT_LT(maxRelative(s.state(down), u2), 1e-14);
    // Along the reflected shock up to the outflow.
    const double x = xr + (4.0 - xr) * i / 20.0;
    const Point2 on2{x, (x - xr) * std::tan(b2)};
    const Point2 above{on2.x - eps * std::sin(b2), on2.y + eps * std::cos(b2)};
    const Point2 below{on2.x + eps * std::sin(b2), on2.y - eps * std::cos(b2)};
    EXPECT_EQ(s.region(above), 2);
    EXPECT_EQ(s.region(below), 3);
    EXPECT_LT(maxRelative(s.state(above), u2), 1e-14);
    EXPECT_LT(maxRelative(s.state(below), u3), 1e-14);
  }
  // Random points of the channel away from the shocks: the region by the test's own geometry.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> X(0.0, 4.0), Y(0.0, 1.0);
  int counts[4] = {0, 0, 0, 0};
  for (int i = 0; i < 2000; ++i) {
    const Point2 p{X(rng), Y(rng)};
    const double d1 = p.x * std::sin(b1) + (p.y - 1.0) * std::cos(b1);
    const double d2 = (p.x - xr) * std::sin(b2) - p.y * std::cos(b2);
    if (std::abs(d1) < eps || std::abs(d2) < eps) continue;
    const int expected = d1 < 0 ? 1 : (d2 > 0 ? 3 : 2);
    ++counts[expected];
    EXPECT_EQ(s.region(p), expected) << p.x << " " << p.y;
  }
  EXPECT_GT(counts[1], 100);
  EXPECT_GT(counts[2], 100);
  EXPECT_GT(counts[3], 100);
  const Polygon d = s.domainBoundary(100);
  EXPECT_NEAR(signedArea(d), 4.0, 1e-12);
}

TEST(ExactFields, SmoothedObliqueShockBlendsAcrossEachShockWithTheGivenWidth) {
  const double W = 0.02;
  const ObliqueShockReflection sharp, smooth(W);
  const double b1 = sharp.incidentAngle();
  const Conserved u1 = sharp.state({0.0, 0.5}), u2 = sharp.state({2.0, 0.9});
  for (int i = 1; i <= 10; ++i) {
    const double t = 0.05 * i;  // on the incident shock, far from the reflected one
    const Point2 on{t * sharp.reflectionPoint().x, 1.0 - t};
    const Conserved mid = smooth.state(on);
    EXPECT_NEAR(mid.rho, 0.5 * (u1.rho + u2.rho), 1e-12);
    EXPECT_NEAR(mid.E, 0.5 * (u1.E + u2.E), 1e-12);
    // The profile is tanh of distance / W: at distance W the weight is (1 + tanh 1) / 2.
    const Point2 at1{on.x + W * std::sin(b1), on.y + W * std::cos(b1)};
    EXPECT_NEAR(smooth.state(at1).rho, u1.rho + 0.5 * (1.0 + std::tanh(1.0)) * (u2.rho - u1.rho), 1e-12);
    // Far from the shocks the field is the sharp one.
    const Point2 far{on.x - 25 * W * std::sin(b1), on.y - 25 * W * std::cos(b1)};
    EXPECT_LT(maxRelative(smooth.state(far), sharp.state(far)), 1e-14);
    // Density rises monotonically through the shock.
    double last = 0;
    for (int j = -50; j <= 50; ++j) {
      const double d = 0.2 * W * j;
      const double r = smooth.state({on.x + d * std::sin(b1), on.y + d * std::cos(b1)}).rho;
      EXPECT_GE(r, last);
      last = r;
    }
  }
  // Positive density and pressure everywhere in the channel.
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> X(0.0, 4.0), Y(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const Conserved u = smooth.state({X(rng), Y(rng)});
    EXPECT_GT(u.rho, 0.0);
    EXPECT_GT(primitive(u).p, 0.0);
  }
  EXPECT_THROW(ObliqueShockReflection(-1.0), std::invalid_argument);
  EXPECT_THROW(ObliqueShockReflection(0.0, 1.3), std::invalid_argument);
}

TEST(ExactFields, ThetaBetaMachRelationIsInvertedOnItsWeakBranch) {
  for (double m : {1.5, 2.0, 2.9, 5.0}) {
    for (double theta : {2.0, 5.0, 10.0, 15.0}) {
      const double th = theta * kPi / 180;
      if (m == 1.5 && theta == 15.0) {
        EXPECT_THROW(weakObliqueShockAngle(m, th, kGamma), std::invalid_argument);  // detached (max 12.1)
        continue;
      }
      const double beta = weakObliqueShockAngle(m, th, kGamma);
      EXPECT_GT(beta, std::asin(1 / m));
      // The state behind a shock at that angle (the test's own normal-shock relations) is turned by theta.
      const double mn = m * std::sin(beta);
      const double r = (kGamma + 1) * mn * mn / ((kGamma - 1) * mn * mn + 2);
      const double un = m * std::sin(beta) / r, ut = m * std::cos(beta);
      EXPECT_NEAR(beta - std::atan2(un, ut), th, 1e-12) << m << " " << theta;
    }
  }
}

// ---- Ringleb
// -----------------------------------------------------------------------------------------------

// Ringleb's forward map, written here from the hodograph solution: streamline k, flow angle theta.
struct RinglebPoint {
  Point2 x;
  double q, c;
};
RinglebPoint ringlebForward(double k, double theta) {
  const double q = k * std::sin(theta);
  const double c = std::sqrt(1 - (kGamma - 1) / 2 * q * q);
  const double rho = std::pow(c, 2 / (kGamma - 1));
  const double J =
      1 / c + 1 / (3 * std::pow(c, 3)) + 1 / (5 * std::pow(c, 5)) - std::log((1 + c) / (1 - c)) / 2;
  return {{J / 2 + (1 / (q * q) - 2 / (k * k)) / (2 * rho), std::cos(theta) / (k * rho * q)}, q, c};
}

TEST(ExactFields, RinglebIsIsentropicHomenthalpicAndInvertsItsHodographMap) {
  const RinglebFlow flow;
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> K(0.7, 1.2), unit(0.0, 1.0);
  const double s0 = std::log(1 / kGamma), H0 = 1 / (kGamma - 1);
  for (int i = 0; i < 500; ++i) {
    const double k = K(rng), t0 = std::asin(0.5 / k);
    const double theta = t0 + unit(rng) * (kPi - 2 * t0);
    const RinglebPoint r = ringlebForward(k, theta);
    const Conserved u = flow.state(r.x);
    const Prim w = primitive(u);
    EXPECT_NEAR(std::hypot(w.u, w.v), r.q, 1e-12 * r.q);
    EXPECT_NEAR(w.u, r.q * std::cos(theta), 1e-12);
    EXPECT_NEAR(w.v, r.q * std::sin(theta), 1e-12);
    EXPECT_NEAR(entropyOf(u), s0, 1e-12 * std::abs(s0));
    EXPECT_NEAR(enthalpyOf(u), H0, 1e-12 * H0);
    const RinglebFlow::Hodograph h = flow.solve(r.x);
    EXPECT_NEAR(h.k, k, 1e-10);
    EXPECT_LE(h.iterations, 100);
  }
}

TEST(ExactFields, RinglebConservesMassAndIsIrrotational) {
  const RinglebFlow flow;
  const double h = 1e-5;
  for (double k : {0.75, 0.9, 1.1, 1.15}) {
    for (double f : {0.1, 0.3, 0.5, 0.7, 0.9}) {
      const double t0 = std::asin(0.5 / k), theta = t0 + f * (kPi - 2 * t0);
      const Point2 p = ringlebForward(k, theta).x;
      const auto U = [&](double dx, double dy) { return flow.state({p.x + dx, p.y + dy}); };
      const double div = (U(h, 0).rhoU - U(-h, 0).rhoU + U(0, h).rhoV - U(0, -h).rhoV) / (2 * h);
      const auto vel = [&](double dx, double dy) { return primitive(U(dx, dy)); };
      const double curl = (vel(h, 0).v - vel(-h, 0).v - vel(0, h).u + vel(0, -h).u) / (2 * h);
      EXPECT_NEAR(div, 0.0, 1e-6) << k << " " << f;
      EXPECT_NEAR(curl, 0.0, 1e-6) << k << " " << f;
    }
  }
}

TEST(ExactFields, RinglebDomainIsBoundedByTwoStreamlinesAndTheIsoSpeedLine) {
  RinglebFlow flow;
  const Polygon d = flow.domainBoundary(200);
  EXPECT_GE(d.size(), 190u);
  EXPECT_GT(signedArea(d), 0.0);
  int walls = 0, ends = 0;
  for (const Point2& p : d) {
    const RinglebFlow::Hodograph h = flow.solve(p);
    const bool wall = std::abs(h.k - 0.7) < 1e-9 || std::abs(h.k - 1.2) < 1e-9;
    const bool end = std::abs(h.q - 0.5) < 1e-9;
    EXPECT_TRUE(wall || end) << p.x << " " << p.y << " k " << h.k << " q " << h.q;
    walls += wall;
    ends += end;
  }
  EXPECT_GT(walls, 100);
  EXPECT_GT(ends, 4);
  flow.kMax = 0.6;
  EXPECT_THROW(flow.domainBoundary(200), std::invalid_argument);
  EXPECT_THROW(RinglebFlow(1.3), std::invalid_argument);
  // Right of the inner wall's nose the iteration reaches the limit speed: no state.
  EXPECT_THROW(RinglebFlow().solve({0.3, 0.05}), std::domain_error);
}

// ---- supersonic vortex ------------------------------------------------------------------------------------

TEST(ExactFields, SupersonicVortexIsIsentropicHomenthalpicAndInRadialEquilibrium) {
  const SupersonicVortex v;
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> R(1.0, 1.384), A(0.0, kPi / 2);
  const Conserved inner = v.state({1.0, 0.0});
  const double s0 = entropyOf(inner), H0 = enthalpyOf(inner);
  // At the inner wall: rho 1, sound speed 1, Mach 2.25.
  const Prim wi = primitive(inner);
  EXPECT_NEAR(wi.rho, 1.0, 1e-15);
  EXPECT_NEAR(kGamma * wi.p / wi.rho, 1.0, 1e-14);
  EXPECT_NEAR(std::hypot(wi.u, wi.v), 2.25, 1e-14);
  for (int i = 0; i < 500; ++i) {
    const double r = R(rng), a = A(rng);
    const Point2 p{r * std::cos(a), r * std::sin(a)};
    const Conserved u = v.state(p);
    EXPECT_NEAR(entropyOf(u), s0, 1e-12 * std::abs(s0));
    EXPECT_NEAR(enthalpyOf(u), H0, 1e-12 * H0);
    const Prim w = primitive(u);
    EXPECT_NEAR(w.u * std::cos(a) + w.v * std::sin(a), 0.0, 1e-13);        // tangential
    EXPECT_NEAR(-w.u * std::sin(a) + w.v * std::cos(a), 2.25 / r, 1e-13);  // counter-clockwise, ~ 1/r
    // Radial equilibrium dp/dr = rho v_t^2 / r, central differences along the radius.
    const double h = 1e-5;
    const double pp = primitive(v.state({(r + h) * std::cos(a), (r + h) * std::sin(a)})).p;
    const double pm = primitive(v.state({(r - h) * std::cos(a), (r - h) * std::sin(a)})).p;
    const double vt = std::hypot(w.u, w.v);
    EXPECT_NEAR((pp - pm) / (2 * h), w.rho * vt * vt / r, 1e-7 * w.rho * vt * vt / r);
  }
  const Polygon d = v.domainBoundary(120);
  EXPECT_NEAR(signedArea(d), kPi / 4 * (1.384 * 1.384 - 1), 2e-3);
  for (const Point2& p : d) {
    const double r = std::hypot(p.x, p.y);
    const bool arc = std::abs(r - 1.0) < 1e-12 || std::abs(r - 1.384) < 1e-12;
    const bool axis = (p.x == 0.0 || p.y == 0.0) && r >= 1.0 - 1e-12 && r <= 1.384 + 1e-12;
    EXPECT_TRUE(arc || axis) << p.x << " " << p.y;
  }
  EXPECT_THROW(v.state({0.1, 0.1}), std::domain_error);
  SupersonicVortex bad;
  bad.rOuter = 0.5;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

// ---- isentropic vortex ------------------------------------------------------------------------------------

TEST(ExactFields, IsentropicVortexIsIsentropicAndBalancedAboutItsCentre) {
  const IsentropicVortex v;
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> X(0.0, 10.0);
  for (int i = 0; i < 500; ++i) {
    const Conserved u = v.state({X(rng), X(rng)});
    EXPECT_NEAR(entropyOf(u), 0.0, 1e-12);  // p / rho^gamma = 1
  }
  // Far away, the free stream (rho = p = 1, velocity (1, 1)).
  const Prim far = primitive(v.state({45.0, 5.0}));
  EXPECT_NEAR(far.rho, 1.0, 1e-14);
  EXPECT_NEAR(far.u, 1.0, 1e-14);
  EXPECT_NEAR(far.v, 1.0, 1e-14);
  EXPECT_NEAR(far.p, 1.0, 1e-14);
  EXPECT_NEAR(v.freestreamMach(), std::sqrt(2.0 / kGamma), 1e-15);
  // Without the free stream, a steady vortex: tangential velocity (counter-clockwise for beta > 0) and
  // radial equilibrium dp/dr = rho v_t^2 / r, by central differences.
  IsentropicVortex still = v;
  still.uInf = still.vInf = 0.0;
  for (double r : {0.3, 0.8, 1.0, 1.7, 2.5}) {
    for (double a : {0.0, 1.0, 2.5, 4.0}) {
      const auto at = [&](double rr) { return Point2{5.0 + rr * std::cos(a), 5.0 + rr * std::sin(a)}; };
      const Prim w = primitive(still.state(at(r)));
      EXPECT_NEAR(w.u * std::cos(a) + w.v * std::sin(a), 0.0, 1e-14);
      const double vt = -w.u * std::sin(a) + w.v * std::cos(a);
      EXPECT_GT(vt, 0.0);
      const double h = 1e-5;
      const double dpdr =
          (primitive(still.state(at(r + h))).p - primitive(still.state(at(r - h))).p) / (2 * h);
      EXPECT_NEAR(dpdr, w.rho * vt * vt / r, 1e-7);
    }
  }
  IsentropicVortex strong;
  strong.beta = 11.0;
  EXPECT_THROW(strong.validate(), std::invalid_argument);
  EXPECT_NEAR(signedArea(v.domainBoundary(100)), 100.0, 1e-9);
}

// ---- interior lattice ----------------------------------------------------------------------------------

double distanceToSegments(const Polygon& poly, Point2 p) {
  double best = 1e300;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Point2 a = poly[i], b = poly[(i + 1) % poly.size()];
    // The nearest point of segment ab: the foot of the perpendicular, or an end.
    const double ux = b.x - a.x, uy = b.y - a.y, wx = p.x - a.x, wy = p.y - a.y;
    const double t = (wx * ux + wy * uy) / (ux * ux + uy * uy);
    if (t > 0 && t < 1) best = std::min(best, std::abs(wx * uy - wy * ux) / std::hypot(ux, uy));
    best = std::min({best, std::hypot(wx, wy), std::hypot(p.x - b.x, p.y - b.y)});
  }
  return best;
}

TEST(ExactFields, LatticePointsFillTheDomainEvenlyAwayFromTheBoundary) {
  const SupersonicVortex v;
  const Polygon d = v.domainBoundary(120);
  const double h = 0.03;
  const std::vector<Point2> pts = latticePoints(d, h);
  // Inside the annulus and the quadrant, at least 0.6 h from the boundary.
  for (const Point2& p : pts) {
    const double r = std::hypot(p.x, p.y);
    EXPECT_GT(r, 1.0);
    EXPECT_LT(r, 1.384);
    EXPECT_GT(p.x, 0.0);
    EXPECT_GT(p.y, 0.0);
    EXPECT_GE(distanceToSegments(d, p), 0.6 * h * (1 - 1e-12));
  }
  // Nearest neighbours h apart: a triangular lattice.
  for (std::size_t i = 0; i < pts.size(); i += 17) {
    double nearest = 1e300;
    for (std::size_t j = 0; j < pts.size(); ++j)
      if (j != i) nearest = std::min(nearest, std::hypot(pts[i].x - pts[j].x, pts[i].y - pts[j].y));
    EXPECT_NEAR(nearest, h, 1e-12);
  }
  // As many as the area holds: one point per sqrt(3)/2 h^2, less a boundary strip.
  const double area = kPi / 4 * (1.384 * 1.384 - 1.0);
  const double full = area / (std::sqrt(3.0) / 2 * h * h);
  EXPECT_GT(static_cast<double>(pts.size()), 0.6 * full);
  EXPECT_LT(static_cast<double>(pts.size()), full);
  EXPECT_NEAR(perimeter(d), 2 * 0.384 + kPi / 2 * (1.0 + 1.384), 1e-3);
  EXPECT_THROW(latticePoints(d, 0.0), std::invalid_argument);
}

// ---- the program ------------------------------------------------------------------------------------------

using Outcome = test::ProgramOutcome;

Outcome runIn(const std::string& dir, const std::string& exe, const std::string& args) {
  return test::runProgram(dir, exe, args);
}

Outcome field(const std::string& dir, const std::string& args) { return runIn(dir, HARLEY_FIELD_EXE, args); }
Outcome harleyRun(const std::string& dir, const std::string& args) { return runIn(dir, HARLEY_EXE, args); }

// The supersonic vortex's domain, meshed by harley (once per test).
std::string vortexGrid(const std::string& dir) {
  Outcome r = field(dir, "supersonic-vortex --domain-points sv.input --resolution 60");
  EXPECT_EQ(r.exitCode, 0) << r.out;
  r = harleyRun(dir, "-i sv.input -o sv.grid --max-cells 400 --smooth 0 --smooth-iters 0");
  EXPECT_EQ(r.exitCode, 0) << r.out;
  return dir + "/sv.grid";
}

TEST(HarleyField, WritesTheFieldAtEveryGridPointInGridOrder) {
  const std::string dir = test::scratchDirectory("field_write");
  const Grid grid = readGridFile(vortexGrid(dir));
  const PointInput domain = readPointFile(dir + "/sv.input");
  ASSERT_EQ(domain.curves.size(), 1u);
  EXPECT_NEAR(static_cast<double>(domain.curves[0].points.size()), 60.0, 4.0);
  EXPECT_TRUE(domain.interior.empty());
  // --fill adds the lattice, and spaces the boundary as it unless --resolution says otherwise.
  Outcome filled = field(dir, "supersonic-vortex --domain-points filled.input --fill 0.05");
  ASSERT_EQ(filled.exitCode, 0) << filled.out;
  const PointInput f = readPointFile(dir + "/filled.input");
  ASSERT_EQ(f.curves.size(), 1u);
  EXPECT_NEAR(static_cast<double>(f.curves[0].points.size()), (2 * 0.384 + kPi / 2 * 2.384) / 0.05, 2.0);
  EXPECT_EQ(f.interior, latticePoints(f.curves[0].points, 0.05));
  filled = field(dir, "supersonic-vortex --domain-points filled.input --fill 0.05 --resolution 30");
  ASSERT_EQ(filled.exitCode, 0) << filled.out;
  EXPECT_NEAR(static_cast<double>(readPointFile(dir + "/filled.input").curves[0].points.size()), 30.0, 2.0);

  Outcome r = field(dir, "supersonic-vortex -ig sv.grid -os sv.soln");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const Solution s = readSolutionFile(dir + "/sv.soln");
  ASSERT_EQ(s.values.size(), grid.points.size());
  EXPECT_EQ(s.encoding, SolutionEncoding{});  // binary little-endian REAL*8 by default
  EXPECT_EQ(s.fsmach, 2.25);
  EXPECT_EQ(s.alpha, 0.0);
  EXPECT_EQ(s.re, 0.0);
  EXPECT_EQ(s.time, 0.0);
  const SupersonicVortex v;
  const double s0 = entropyOf(s.values[0]);
  for (std::size_t i = 0; i < grid.points.size(); ++i) {
    EXPECT_EQ(s.values[i], v.state(grid.points[i])) << i;
    EXPECT_NEAR(entropyOf(s.values[i]), s0, 1e-12 * std::abs(s0));
  }
  EXPECT_NO_THROW(checkSolution(s, grid.points.size(), kGamma, "sv.soln"));

  // The other encodings, and the header's Mach number on request.
  r = field(dir, "supersonic-vortex -ig sv.grid -os sv.ascii --ascii --fsmach 0.85");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const Solution a = readSolutionFile(dir + "/sv.ascii");
  EXPECT_EQ(a.encoding.kind, SolutionEncoding::Kind::Ascii);
  EXPECT_EQ(a.fsmach, 0.85);
  EXPECT_EQ(a.values, s.values);  // 17 significant digits read back exactly
  r = field(dir, "supersonic-vortex -IG sv.grid -OS sv.r4 --real4 --big-endian");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const Solution b = readSolutionFile(dir + "/sv.r4");
  EXPECT_EQ(b.encoding.realBytes, 4);
  EXPECT_TRUE(b.encoding.bigEndian);
  ASSERT_EQ(b.values.size(), s.values.size());
  for (std::size_t i = 0; i < s.values.size(); ++i)
    EXPECT_EQ(b.values[i].E, static_cast<double>(static_cast<float>(s.values[i].E)));

  // Each field on a grid of its own domain: as many values as points, all physical.
  struct Case {
    const char* name;
    const char* options;
  };
  for (const Case& c : {Case{"linear", ""}, Case{"oblique-shock", "--width 0.05"}, Case{"ringleb", ""},
                        Case{"isentropic-vortex", "--beta 4 --center 0,0 --uinf 0.5 --vinf 0"}}) {
    const std::string name = c.name;
    r = field(dir, name + " --domain-points " + name + ".input --resolution 40 " + c.options);
    ASSERT_EQ(r.exitCode, 0) << r.out;
    r = harleyRun(dir,
                  "-i " + name + ".input -o " + name + ".grid --max-cells 150 --smooth 0 --smooth-iters 0");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    r = field(dir, name + " -ig " + name + ".grid -os " + name + ".soln " + c.options);
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const Grid g = readGridFile(dir + "/" + name + ".grid");
    const Solution sol = readSolutionFile(dir + "/" + name + ".soln");
    EXPECT_EQ(sol.values.size(), g.points.size()) << name;
    EXPECT_NO_THROW(checkSolution(sol, g.points.size(), kGamma, name)) << name;
    if (name == "oblique-shock") {
      EXPECT_DOUBLE_EQ(sol.fsmach, 2.9);
    }
    if (name == "isentropic-vortex") {
      EXPECT_DOUBLE_EQ(sol.fsmach, 0.5 / std::sqrt(kGamma));
    }
    if (name == "linear" || name == "ringleb") {
      EXPECT_EQ(sol.fsmach, 0.0);
    }
  }
}

TEST(HarleyField, Case4ExampleSolutionIsTheExactFieldOnTheExampleGrid) {
  // examples/case4 (made by its make-case4.sh): the channel, its grid and the sharp oblique-shock field.
  const PointInput channel = readPointFile(test::sourcePath("examples/case4/channel.input"));
  ASSERT_EQ(channel.curves.size(), 1u);
  for (const Point2& p : channel.curves[0].points)
    EXPECT_TRUE(p.x == 0.0 || p.x == 4.0 || p.y == 0.0 || p.y == 1.0) << p.x << " " << p.y;
  EXPECT_GT(channel.interior.size(), 800u);  // the lattice that makes the grid near-uniform
  for (const Point2& p : channel.interior) EXPECT_TRUE(p.x > 0.0 && p.x < 4.0 && p.y > 0.0 && p.y < 1.0);
  const Grid grid = readGridFile(test::sourcePath("examples/case4/channel.grid"));
  EXPECT_NEAR(static_cast<double>(grid.cellCount), 2000.0, 10.0);
  const Solution s = readSolutionFile(test::sourcePath("examples/case4/channel.soln"));
  ASSERT_EQ(s.values.size(), grid.points.size());
  EXPECT_DOUBLE_EQ(s.fsmach, 2.9);
  const ObliqueShockReflection shock;
  int inRegion[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < grid.points.size(); ++i) {
    EXPECT_EQ(s.values[i], shock.state(grid.points[i])) << i;
    ++inRegion[shock.region(grid.points[i])];
  }
  EXPECT_GT(inRegion[1], 100);
  EXPECT_GT(inRegion[2], 100);
  EXPECT_GT(inRegion[3], 100);
}

TEST(HarleyField, BadCommandLinesAndInputsAreRefusedClearlyAndWriteNothing) {
  const std::string dir = test::scratchDirectory("field_bad");
  vortexGrid(dir);
  struct Case {
    std::string args;
    int exitCode;
    std::string message;
  };
  const Case cases[] = {
      {"", 2, "usage"},
      {"-ig sv.grid -os out.soln", 2, "no field given"},
      {"shock -ig sv.grid -os out.soln", 2, "unknown field \"shock\""},
      {"oblique-shock -ig sv.grid", 2, "give -os"},
      {"oblique-shock -os out.soln", 2, "give -ig"},
      {"oblique-shock", 2, "nothing to do"},
      {"oblique-shock -ig sv.grid -os out.soln --width abc", 2, "--width takes a number, not \"abc\""},
      {"oblique-shock -ig sv.grid -os out.soln --width -1", 2, "smoothing width"},
      {"oblique-shock -ig sv.grid -os out.soln --beta 5", 2, "--beta is not a parameter of oblique-shock"},
      {"oblique-shock -ig sv.grid -os out.soln --gamma 1.3", 2, "gamma = 1.4 only"},
      {"oblique-shock -ig sv.grid -os out.soln --ascii --real4", 2, "--ascii cannot be combined"},
      {"oblique-shock -ig sv.grid -os out.soln --frobnicate", 2, "unknown option \"--frobnicate\""},
      {"oblique-shock -ig sv.grid -os out.soln --width", 2, "--width needs"},
      {"linear -ig sv.grid -os out.soln --rho 1,2", 2, "--rho takes 3 comma-separated numbers"},
      {"isentropic-vortex -ig sv.grid -os out.soln --beta 20", 2, "beta"},
      {"ringleb --domain-points out.soln --kmin 0.4 --kmax 0.3", 2, "kmin"},
      {"ringleb --domain-points out.soln --resolution 3", 2, "--resolution"},
      {"ringleb --domain-points out.soln --fill 0", 2, "--fill takes a positive"},
      {"ringleb --domain-points out.soln --fill 1e-9", 2, "--fill"},
      {"ringleb -ig sv.grid -os out.soln --fill 0.1", 2, "give --domain-points"},
      {"oblique-shock -ig missing.grid -os out.soln", 1, "missing.grid"},
      {"oblique-shock -ig sv.input -os out.soln", 1, "sv.input"},
      // The field has no state there, or an unphysical one: the message names the grid point.
      {"supersonic-vortex -ig sv.grid -os out.soln --r-inner 2 --r-outer 3", 1, "sv.grid: point "},
      {"linear -ig sv.grid -os out.soln --rho -2,1,0", 1, "density -"},
      {"oblique-shock -ig sv.grid -os no-such-dir/out.soln", 1, "no-such-dir/out.soln"},
  };
  for (const Case& c : cases) {
    const Outcome r = field(dir, c.args);
    EXPECT_EQ(r.exitCode, c.exitCode) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.message), std::string::npos) << c.args << "\n" << r.out;
    EXPECT_FALSE(fs::exists(dir + "/out.soln")) << c.args;
  }
  // A failed run leaves an existing file as it was.
  test::writeFile(dir + "/old.soln", "old");
  EXPECT_EQ(field(dir, "linear -ig sv.grid -os old.soln --rho -2,1,0").exitCode, 1);
  EXPECT_EQ(test::readFile(dir + "/old.soln"), "old");

  const Outcome help = field(dir, "--help");
  EXPECT_EQ(help.exitCode, 0);
  for (const char* word :
       {"linear", "oblique-shock", "ringleb", "supersonic-vortex", "isentropic-vortex", "--width",
        "--domain-points", "--resolution", "--fill", "--gamma", "--fsmach", "--ascii", "--real4",
        "--big-endian", "--beta", "--center", "--kmin", "--mach-inner"})
    EXPECT_NE(help.out.find(word), std::string::npos) << word;
}

}  // namespace
}  // namespace harley
