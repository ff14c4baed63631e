// Solution-adaptive refinement on exact Euler fields (app/harley-field's library): the oblique shock
// reflection draws the new points to its two shock lines, and two adaptation cycles (each on the exact field
// sampled at the current grid's vertices, as the next solver run would give) leave an L1 interpolation error
// of the density far below a uniform grid's of the same cell count; and on isentropic, homenthalpic flows
// (Ringleb, the supersonic vortex) the entropy and enthalpy measures are rounding noise, so nothing is
// refined.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "ExactFields.h"
#include "domain/DomainTriangulation.h"
#include "mesh/GridConversion.h"
#include "refine/Refinement.h"
#include "solution/Adaptation.h"
#include "support/Generators.h"

namespace harley {
namespace {

using Field = std::function<Conserved(const Point2&)>;

// A near-uniform grid of the channel [0,4] x [0,1]: its corners and boundary points every h, and a
// triangular lattice of spacing h inside.
Grid uniformChannel(double h) {
  std::vector<Point2> outer;
  const int nx = static_cast<int>(std::round(4.0 / h)), ny = static_cast<int>(std::round(1.0 / h));
  for (int i = 0; i < nx; ++i) outer.push_back({4.0 * i / nx, 0.0});
  for (int j = 0; j < ny; ++j) outer.push_back({4.0, 1.0 * j / ny});
  for (int i = nx; i > 0; --i) outer.push_back({4.0 * i / nx, 1.0});
  for (int j = ny; j > 0; --j) outer.push_back({0.0, 1.0 * j / ny});
  std::vector<Point2> inside;
  const double dy = h * std::sqrt(3.0) / 2.0;
  for (int j = 1; j * dy < 1.0 - 0.5 * dy; ++j)
    for (double x = (j % 2 ? 0.5 * h : h); x < 4.0 - 0.4 * h; x += h) inside.push_back({x, j * dy});
  Domain d = triangulateDomain({outer}, {true}, inside, {});
  return gridFromDomain(d.mesh, {d.curves[0].vertices});
}

// The grid and solution of a domain polygon refined to about `cells` cells, sampled from `field`.
Grid meshOf(const std::vector<Point2>& polygon, std::size_t cells) {
  Domain d = triangulateDomain({polygon}, {test::signedArea(polygon) > 0}, {}, {});
  RefinementOptions r;
  r.maxCells = cells;
  refineDomain(d, r);
  return gridFromDomain(d.mesh, {d.curves[0].vertices});
}

Solution sample(const Grid& grid, const Field& f) {
  Solution s;
  for (const Point2& p : grid.points) s.values.push_back(f(p));
  return s;
}

struct Cycle {
  Grid grid;
  RefinementReport report;
};

Cycle adaptOnce(const Grid& grid, const Field& exact, std::size_t cells) {
  AdaptiveDomain a = adaptiveDomainFromGrid(grid, sample(grid, exact));
  const InputSolution input(a.domain.mesh, a.values);
  AdaptationOptions o;
  o.measure.ival = 6;  // density divided difference
  o.measure.power = 0.2;
  o.maxCells = cells;
  Cycle c;
  c.report = adaptDomain(a.domain, a.values, input, o);
  std::string why;
  EXPECT_TRUE(a.domain.mesh.isValid(&why)) << why;
  c.grid = gridFromDomain(a.domain.mesh, {a.domain.curves[0].vertices});
  return c;
}

// The L1 norm over the domain of rho_h - rho, rho_h the P1 interpolant of the exact density at the grid's
// vertices: each cell split into 64 similar triangles, the difference taken at their centroids.
double densityL1Error(const Grid& grid, const fields::ObliqueShockReflection& shock) {
  double total = 0.0;
  constexpr int n = 8;
  for (const auto& c : gridCellCorners(grid)) {
    const Point2 &a = grid.points[c[0]], &b = grid.points[c[1]], &d = grid.points[c[2]];
    const double ra = shock.state(a).rho, rb = shock.state(b).rho, rd = shock.state(d).rho;
    const double area = 0.5 * ((b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n - i; ++j)
        for (int up = 0; up < (j < n - i - 1 ? 2 : 1); ++up) {
          // Barycentric centroid of the small triangle (i, j) pointing up or down.
          const double s = up ? (i + 2.0 / 3.0) / n : (i + 1.0 / 3.0) / n;
          const double t = up ? (j + 2.0 / 3.0) / n : (j + 1.0 / 3.0) / n;
          const Point2 p{a.x + s * (b.x - a.x) + t * (d.x - a.x), a.y + s * (b.y - a.y) + t * (d.y - a.y)};
          const double interpolated = ra + s * (rb - ra) + t * (rd - ra);
          total += std::abs(interpolated - shock.state(p).rho) * area / (n * n);
        }
  }
  return total;
}

TEST(AdaptationOnExactFields, TheObliqueShockDrawsTheNewPointsToItsShockLines) {
  const fields::ObliqueShockReflection shock;  // the sharp field
  const Field exact = [&](const Point2& p) { return shock.state(p); };
  const double h = 0.068;
  const Grid start = uniformChannel(h);
  ASSERT_GT(start.cellCount, 1500u);
  const Cycle one = adaptOnce(start, exact, 6000);
  std::size_t near = 0, added = 0;
  for (std::size_t i = 0; i < one.grid.points.size(); ++i) {
    const Point2& p = one.grid.points[i];
    bool isInput = false;  // input points keep their coordinates exactly
    for (const Point2& q : start.points)
      if (q.x == p.x && q.y == p.y) {
        isInput = true;
        break;
      }
    if (isInput) continue;
    ++added;
    const double d = std::min(std::abs(shock.distanceToIncident(p)), std::abs(shock.distanceToReflected(p)));
    near += d < 2.0 * h;
  }
  RecordProperty("new_points", static_cast<int>(added));
  RecordProperty("near_shock_per_mille", static_cast<int>(1000.0 * near / added));
  EXPECT_GT(added, 1500u);
  // A band two input cells wide either side of the shocks is about a third of the channel; nearly every new
  // point lies in it.
  EXPECT_GT(double(near) / double(added), 0.9) << near << " of " << added;

  // Cycle 2, on the exact field at the new grid's vertices; then compare with a uniform grid of as many
  // cells.
  const Cycle two = adaptOnce(one.grid, exact, 12000);
  const Grid uniform = uniformChannel(std::sqrt(2.0 * 4.0 / (std::sqrt(3.0) / 2.0 * two.grid.cellCount)));
  const double adaptedError = densityL1Error(two.grid, shock), uniformError = densityL1Error(uniform, shock);
  RecordProperty("adapted_cells", static_cast<int>(two.grid.cellCount));
  RecordProperty("uniform_cells", static_cast<int>(uniform.cellCount));
  RecordProperty("error_ratio_per_mille", static_cast<int>(1000.0 * adaptedError / uniformError));
  EXPECT_NEAR(double(uniform.cellCount) / two.grid.cellCount, 1.0, 0.1);
  EXPECT_LT(adaptedError, 0.4 * uniformError)
      << "adapted " << adaptedError << " (" << two.grid.cellCount << " cells), uniform " << uniformError
      << " (" << uniform.cellCount << " cells)";
}

TEST(AdaptationOnExactFields, EntropyAndEnthalpyOfIsentropicHomenthalpicFlowsNeedNoRefinement) {
  const fields::RinglebFlow ringleb;
  const fields::SupersonicVortex vortex;
  const std::vector<std::pair<Grid, Field>> cases = {
      {meshOf(ringleb.domainBoundary(40), 1500), [&](const Point2& p) { return ringleb.state(p); }},
      {meshOf(vortex.domainBoundary(40), 1500), [&](const Point2& p) { return vortex.state(p); }},
  };
  for (const auto& [grid, field] : cases) {
    for (const int ival : {7, 8, 9, 10}) {
      AdaptiveDomain a = adaptiveDomainFromGrid(grid, sample(grid, field));
      const InputSolution input(a.domain.mesh, a.values);
      AdaptationOptions o;
      o.measure.ival = ival;
      o.measure.power = 0.5;
      o.maxCells = 6000;
      const RefinementReport r = adaptDomain(a.domain, a.values, input, o);
      EXPECT_EQ(r.stop, RefinementStop::AtRoundingLevel) << ival << ": " << r.stopReason;
      EXPECT_EQ(a.domain.mesh.cellCount(), grid.cellCount) << ival;
      // ... while the density, which varies, is refined.
      o.measure.ival = 6;
      EXPECT_EQ(adaptDomain(a.domain, a.values, input, o).stop, RefinementStop::CellLimit);
    }
  }
}

}  // namespace
}  // namespace harley
