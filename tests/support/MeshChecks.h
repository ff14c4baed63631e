#pragma once
// Exact oracles over a finished triangulation, shared by the engine's property tests.
#include <gmpxx.h>

#include <cstddef>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "mesh/Mesh.h"
#include "triangulate/SwapCriterion.h"

namespace harley::test {

/// Every edge between two real triangles passes the exact incircle test (no vertex strictly inside the
/// circumcircle of the triangle across). Returns an empty string or the first violation.
std::string delaunayViolation(const Mesh& mesh);
/// No edge would be swapped by the criterion. MaxMin asks the mechanism's rule (Inserter::shouldSwap, whose
/// decisions are the exact incircle test). MinMax asks the rational oracle below on every edge between two
/// real triangles, and the mechanism only for the structural rule of the edges at the infinite vertex.
std::string localOptimalityViolation(const Mesh& mesh, SwapCriterion criterion);

// ---- The MinMax oracle: exact rational arithmetic (GMP), written apart from core/geometry/AnglePredicates.

/// The signed squared cosine d |d| / (|u|^2 |w|^2) of the angle at q between p and r (u = p - q,
/// w = r - q, d = u.w), exactly. It decreases strictly as the angle grows from 0 to pi.
mpq_class signedSquaredCosine(const Point2& p, const Point2& q, const Point2& r);
/// The largest angle of a triangle as its key: the smallest signed squared cosine of its three corners
/// (no side lengths involved). A larger maximum angle has a smaller key.
mpq_class maxAngleKey(const Point2& a, const Point2& b, const Point2& c);
/// The oracle's MinMax decision for the edge b-c between the triangles (a, b, c) and (d, c, b): the
/// quadrilateral is strictly convex (rational orientation) and the larger maximum angle of (a, b, d) and
/// (a, d, c) is strictly smaller than that of (a, b, c) and (d, c, b).
bool minMaxSwapImprovesExact(const Point2& a, const Point2& b, const Point2& c, const Point2& d);
/// The number of free (unconstrained) edges between two cells of `mesh` that the oracle would swap; the
/// first is described in `first` if given.
std::size_t countMinMaxViolationsExact(const Mesh& mesh, std::string* first = nullptr);
/// The convex hull of `points` with collinear boundary points included (exact orientation), as a set.
std::set<std::pair<double, double>> exactHull(const std::vector<Point2>& points);
/// The mesh's hull vertices (the finite corners of its ghost triangles), as a set of coordinates.
std::set<std::pair<double, double>> meshHull(const Mesh& mesh);
/// The mesh's real edges as sorted coordinate pairs (to compare with another program's triangulation).
std::set<std::pair<std::pair<double, double>, std::pair<double, double>>> meshEdges(const Mesh& mesh);
/// Sum of the cells' areas (real triangles inside the domain; inexact, for area checks with a tolerance).
double meshArea(const Mesh& mesh);

}  // namespace harley::test
