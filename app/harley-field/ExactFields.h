#pragma once
/// \file ExactFields.h
/// Exact solutions of the steady 2-D Euler equations, evaluated at any point as the conserved state
/// U = (rho, rho u, rho v, E) of an ideal gas (E = p/(gamma-1) + rho |u|^2 / 2). No flow solver ships with
/// HARLEY, so these stand in for one: `harley-field` samples them on a grid to make the solution files of
/// Case 4 (solution-adaptive refinement), and the tests use them as oracles.
///
/// Every field here is non-dimensional. Each one's parameters are public members with the usual values as
/// defaults; each one has a standard domain, given as a closed polygon (counter-clockwise) by
/// domainBoundary(n), for meshing with `harley -i`.
///
/// Errors: a constructor or setter given parameters the field cannot have throws std::invalid_argument; a
/// point where the field has no state (outside the region where the exact solution exists) makes state()
/// throw std::domain_error. Both messages say what is wrong, with the numbers.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "geometry/Point.h"
#include "solution/FlowState.h"

namespace harley::fields {

/// Primitive variables of a flow state.
struct Primitive {
  double rho = 1.0;
  double u = 0.0;
  double v = 0.0;
  double p = 1.0;
};

/// A closed polygon: the first point is not repeated at the end; counter-clockwise.
using Polygon = std::vector<Point2>;

/// The conserved state of primitive variables (through core's conservedFromPrimitive).
Conserved toConserved(const Primitive& w, double gamma);

// --------------------------------------------------------------------------------------------------------

/// `linear`: every conserved variable an affine function of the position, q(x, y) = c0 + cx x + cy y.
/// For checks of interpolation that must be exact for linear data. The defaults keep rho >= 0.7 and
/// p >= 1.54 (gamma 1.4) on [-10, 10]^2, the field's standard domain; other coefficients may give rho <= 0
/// or p <= 0 somewhere (harley-field refuses to write such a solution).
struct LinearField {
  struct Affine {
    double c0 = 0.0, cx = 0.0, cy = 0.0;
    double at(Point2 p) const { return c0 + cx * p.x + cy * p.y; }
  };
  Affine rho{1.0, 0.01, 0.02};
  Affine rhoU{0.5, 0.03, -0.01};
  Affine rhoV{-0.2, 0.01, 0.02};
  Affine E{5.0, 0.05, 0.04};
  double halfWidth = 10.0;  ///< the standard domain is [-halfWidth, halfWidth]^2

  Conserved state(Point2 p) const;
  Polygon domainBoundary(std::size_t resolution) const;
};

// --------------------------------------------------------------------------------------------------------

/// The weak-shock angle beta (radians, measured from the upstream flow direction) of the oblique shock that
/// turns a flow of Mach number `mach` by `deflection` radians: the smaller root of the theta-beta-M relation
///   tan(theta) = 2 cot(beta) (M^2 sin^2 beta - 1) / (M^2 (gamma + cos 2 beta) + 2),
/// solved by bisection between the Mach angle asin(1/M) and the angle of largest deflection, to rounding.
/// Throws std::invalid_argument for M <= 1, a deflection outside (0, pi/2), or one larger than the largest
/// an attached shock gives at this M.
double weakObliqueShockAngle(double mach, double deflection, double gamma);
/// The deflection (radians) of an oblique shock at angle beta in a flow of Mach number M (the relation
/// above).
double obliqueShockDeflection(double mach, double beta, double gamma);
/// The state behind a shock of unit normal (nx, ny) pointing downstream, from the state ahead of it: the
/// normal-shock relations on the normal Mach number, the tangential velocity unchanged. Throws
/// std::invalid_argument when the normal Mach number is not above 1.
Primitive stateBehindShock(const Primitive& ahead, double nx, double ny, double gamma);

/// `oblique-shock`: the regular reflection of an oblique shock in a channel, the classic test of Yee,
/// Warming and Harten (1985). Channel [0, 4] x [0, 1]; gamma = 1.4 (the states are given for it).
///   state 1 (inflow):              (rho, u, v, p) = (1, 2.9, 0, 1/1.4), Mach 2.9
///   state 2 (behind the incident): (1.69997, 2.61934, -0.50632, 1.52819), the published values
///   state 3 (behind the reflected shock): computed here, flow parallel to the wall (v = 0).
/// The incident shock starts at the top wall's left end (0, 1) and runs down to the bottom wall at the angle
/// that states 1 and 2 imply: the tangential velocity is continuous across a shock, so
///   tan(beta1) = (u1 - u2) / (-v2)  ->  beta1 = 29.00019 deg below the horizontal
/// (the theta-beta-M relation with M1 = 2.9 and the deflection atan(-v2/u2) = 10.94038 deg gives 29.00000
/// deg; the mass, momentum and energy fluxes through that shock agree to 6e-6 relative, the digits given). It
/// meets the bottom wall at x_r = 1/tan(beta1) = 1.80403. The reflected shock turns state 2 (Mach 2.37808,
/// flowing 10.94038 deg downwards) back to the wall's direction: the weak solution of theta-beta-M is
/// 34.21943 deg from state 2's direction, so the reflected shock rises at beta2 = 23.27905 deg above the
/// wall from (x_r, 0) and leaves the channel through the outflow (it would reach y = 1 at x = 4.12835).
///   state 3 = (2.687234, 2.401504, 0, 2.933976) (see the accessors for every digit).
/// Regions: 1 upstream (left) of the incident shock; 3 downstream of the reflected one (between it and the
/// bottom wall, x > x_r); 2 in between.
/// Smoothing: with width W > 0 the states blend across each shock with H(d) = (1 + tanh(d / W)) / 2, d the
/// signed distance to the shock line (positive downstream): U = U1 + H(d1) [(U2 - U1) + H(d2) (U3 - U2)],
/// so region 1 never sees the reflected shock. W = 0 is the sharp field (a point exactly on a shock line
/// gets the downstream state).
class ObliqueShockReflection {
 public:
  /// Throws std::invalid_argument for a negative or non-finite width or a gamma other than 1.4.
  explicit ObliqueShockReflection(double width = 0.0, double gamma = kDefaultGamma);

  const Primitive& state1() const { return w1_; }
  const Primitive& state2() const { return w2_; }
  const Primitive& state3() const { return w3_; }
  /// Angle of the incident shock below the horizontal (radians).
  double incidentAngle() const { return beta1_; }
  /// The same angle from the theta-beta-M relation with M1 and the deflection of states 1 -> 2 (a check).
  double incidentAngleThetaBetaM() const { return beta1Tbm_; }
  /// Angle of the reflected shock above the bottom wall (radians).
  double reflectedAngle() const { return beta2_; }
  /// The flow deflection across each shock (radians): atan(-v2/u2).
  double deflection() const { return theta_; }
  /// Where the incident shock meets the bottom wall: (1 / tan(beta1), 0).
  Point2 reflectionPoint() const { return {xr_, 0.0}; }
  double width() const { return width_; }
  double gamma() const { return gamma_; }
  /// The free-stream Mach number, state 1's: 2.9.
  double freestreamMach() const;

  /// Signed distances of p to the incident and the reflected shock lines, positive downstream.
  double distanceToIncident(Point2 p) const;
  double distanceToReflected(Point2 p) const;
  /// 1, 2 or 3: the region of the sharp field that p is in.
  int region(Point2 p) const;

  Conserved state(Point2 p) const;
  /// The channel [0, 4] x [0, 1].
  Polygon domainBoundary(std::size_t resolution) const;

  static constexpr double kLength = 4.0;
  static constexpr double kHeight = 1.0;

 private:
  double width_, gamma_;
  Primitive w1_, w2_, w3_;
  Conserved u1_, u2_, u3_;
  double beta1_ = 0, beta1Tbm_ = 0, beta2_ = 0, theta_ = 0, xr_ = 0;
};

// --------------------------------------------------------------------------------------------------------

/// `ringleb`: Ringleb's flow, an exact hodograph solution of the Euler equations (irrotational, isentropic
/// and homenthalpic), for gamma = 1.4. With the speed of sound c (the stagnation sound speed is 1), the
/// speed q, density rho = c^5, pressure p = c^7 / gamma, q^2 = 5 (1 - c^2), and
///   J(c) = 1/c + 1/(3 c^3) + 1/(5 c^5) - ln((1 + c) / (1 - c)) / 2,
/// the streamline of parameter k (k >= q) and the flow angle theta (sin theta = q / k) are
///   x = (1/q^2 - 2/k^2) / (2 rho) + J/2,   y = cos(theta) / (k rho q),   (u, v) = q (cos theta, sin theta).
/// So (x - J/2)^2 + y^2 = 1 / (4 rho^2 q^4); state() solves that for c by the usual fixed-point iteration
/// (c -> q -> c, from c = 0.9, to |dc| <= 1e-15: at most about 40 steps on the standard domain), and takes
/// theta from cos 2 theta = 2 rho q^2 (x - J/2), sin 2 theta = 2 rho q^2 y. s = ln(1/gamma), H = 1/(gamma-1)
/// = 2.5 everywhere. The flow comes up the lower branch (y < 0, u < 0), turns round the nose on y = 0 and
/// leaves up the upper branch.
/// Standard domain: between the streamlines k = kMin = 0.7 (the outer wall) and k = kMax = 1.2 (the inner
/// wall, where the flow is supersonic round the nose: q > sqrt(5/6) = 0.913), cut off by the iso-speed line
/// q = qMin = 0.5 at both ends (inflow y < 0, outflow y > 0). It spans about x in [-1.38, 1.20],
/// y in [-2.27, 2.27].
class RinglebFlow {
 public:
  double kMin = 0.7, kMax = 1.2, qMin = 0.5;

  /// Throws std::invalid_argument for a gamma other than 1.4 (J(c) above is that gas's).
  explicit RinglebFlow(double gamma = kDefaultGamma);

  struct Hodograph {
    double c = 0, q = 0, k = 0, theta = 0;
    int iterations = 0;
  };
  /// The hodograph variables at p. Throws std::domain_error where the iteration finds no state (near the
  /// point (J/2, 0) the speed would exceed the limit sqrt(5), or the iteration does not settle).
  Hodograph solve(Point2 p) const;
  /// The point of streamline k where the speed is q, on the branch y >= 0 (upper) or y <= 0.
  static Point2 position(double k, double q, bool upper);
  static double J(double c);

  Conserved state(Point2 p) const;
  /// The standard domain (kMin, kMax, qMin); throws std::invalid_argument unless qMin < kMin < kMax < sqrt(5)
  /// Note: for kMax above about 1.5 the streamlines reach the flow's limit line and the map folds.
  Polygon domainBoundary(std::size_t resolution) const;
};

// --------------------------------------------------------------------------------------------------------

/// `supersonic-vortex`: isentropic, irrotational flow turning between two concentric circular arcs (the
/// test of Aftosmis, Gaitonde and Tavares, 1995). Non-dimensionalised by the inner radius and by the inner
/// wall's density and speed of sound (rho_i = 1, c_i = 1, so p_i = 1/gamma). With M_i the inner wall's
/// Mach number, at radius r:
///   rho = rho_i (1 + (gamma-1)/2 M_i^2 (1 - r_i^2 / r^2))^(1/(gamma-1)),  p = p_i (rho / rho_i)^gamma,
///   speed = c_i M_i r_i / r, counter-clockwise: (u, v) = speed (-y, x) / r.
/// Constant entropy and stagnation enthalpy H = c_i^2 / (gamma-1) + (c_i M_i)^2 / 2; radial equilibrium
/// dp/dr = rho speed^2 / r. rhoInner scales rho and p together (c_i stays 1).
/// Standard domain: the quarter annulus r_i <= r <= r_o in the first quadrant (the classic one; the flow
/// enters through the segment on the x axis and leaves through the one on the y axis), r_i = 1,
/// r_o = 1.384, M_i = 2.25 (supersonic everywhere: M = 1.3346 at r_o).
struct SupersonicVortex {
  double gamma = kDefaultGamma;
  double machInner = 2.25;
  double rInner = 1.0;
  double rOuter = 1.384;
  double rhoInner = 1.0;

  /// Throws std::invalid_argument for parameters out of range (gamma <= 1, M_i <= 0, r_o <= r_i <= 0, ...).
  void validate() const;
  /// Throws std::domain_error where the density would not be positive (r too small for M_i).
  Conserved state(Point2 p) const;
  /// The quarter annulus, counter-clockwise: the x-axis segment, the outer arc, the y-axis segment, the
  /// inner arc.
  Polygon domainBoundary(std::size_t resolution) const;
};

// --------------------------------------------------------------------------------------------------------

/// `isentropic-vortex`: the isentropic vortex of Shu (1998) and Yee, Sandham and Djomehri (1999), a steady
/// vortex carried by a uniform stream (the Euler equations' exact solution at time 0; steady here means
/// the snapshot). Free stream rho = 1, p = 1, T = p / rho = 1, velocity (uInf, vInf); with r the distance
/// to the centre (xc, yc) and strength beta:
///   (du, dv) = beta / (2 pi) exp((1 - r^2) / 2) (-(y - yc), x - xc),
///   T = 1 - (gamma - 1) beta^2 / (8 gamma pi^2) exp(1 - r^2),  rho = T^(1/(gamma-1)),  p = rho T.
/// Entropy p / rho^gamma = 1 everywhere. Defaults: beta = 5, centre (5, 5), (uInf, vInf) = (1, 1) (Shu's),
/// free-stream Mach |u_inf| / sqrt(gamma). Standard domain: the square of half-width 5 about the centre.
struct IsentropicVortex {
  double gamma = kDefaultGamma;
  double beta = 5.0;
  double xc = 5.0, yc = 5.0;
  double uInf = 1.0, vInf = 1.0;
  double halfWidth = 5.0;

  /// Throws std::invalid_argument when the centre's temperature would not be positive (beta too large for
  /// gamma: beta^2 < 8 gamma pi^2 / ((gamma - 1) e), beta < 10.08 for gamma 1.4) or gamma <= 1.
  void validate() const;
  double freestreamMach() const;
  Conserved state(Point2 p) const;
  Polygon domainBoundary(std::size_t resolution) const;
};

// --------------------------------------------------------------------------------------------------------

/// A closed polygon through `sides` (each a curve given by a function of t in [0, 1]; side k ends where
/// side k+1 starts), with about `resolution` segments in all, shared out by arc length, at least 2 per
/// side, each side's points equally spaced along its arc. Exposed for the tests.
using ParametricSide = std::function<Point2(double t)>;
Polygon samplePolygon(const std::vector<ParametricSide>& sides, std::size_t resolution);

/// Interior points for a near-uniform grid of `polygon`: the points of an equilateral triangular lattice of
/// spacing h (rows h sqrt(3)/2 apart, every other row shifted by h/2, anchored at the polygon's lower left
/// corner) that lie inside the polygon at least 0.6 h from its boundary. Give the boundary about the same
/// spacing (resolution ~ perimeter / h) and the triangulation is a grid of near-equilateral cells of
/// area about sqrt(3)/4 h^2. Throws std::invalid_argument for h <= 0 or more than 10^7 points.
std::vector<Point2> latticePoints(const Polygon& polygon, double h);
/// The polygon's perimeter.
double perimeter(const Polygon& polygon);

}  // namespace harley::fields
