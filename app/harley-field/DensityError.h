#pragma once
/// \file DensityError.h
/// The L1 error of a solution's density against an exact field, integrated over a grid's cells: how far a
/// flow solver's answer on that grid is from the truth (examples/shock-reflection compares adapted and
/// uniform grids with it). The solution is the grid's point values, linear in each cell as HARLEY's Case 4
/// interpolates them; the exact density is evaluated, not interpolated, so a shock that crosses a cell
/// counts as the solver's error there.
#include <functional>
#include <span>

#include "geometry/Point.h"
#include "io/Grid.h"
#include "solution/FlowState.h"

namespace harley::fields {

/// Subdivisions of each cell edge for the quadrature: a cell is cut into n^2 similar triangles and each is
/// integrated at its centroid (exact for the linear part; a shock inside a cell is placed to 1/n of it).
inline constexpr int kDensityErrorSubdivisions = 8;

/// The integral over the grid's cells of |rho_h - rho_exact|, rho_h linear in each cell through
/// `values[k].rho` at grid point k. `exactDensity` may throw (std::domain_error) at a point where the
/// field has no state. Throws std::invalid_argument when values has not one entry per grid point.
double l1DensityError(const Grid& grid, std::span<const Conserved> values,
                      const std::function<double(Point2)>& exactDensity,
                      int subdivisions = kDensityErrorSubdivisions);

}  // namespace harley::fields
