#pragma once
// Exact oracles over a finished triangulation, shared by the engine's property tests.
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
/// No edge would be swapped by the criterion (MinMax: no swap lowers the larger maximum angle).
std::string localOptimalityViolation(const Mesh& mesh, SwapCriterion criterion);
/// The convex hull of `points` with collinear boundary points included (exact orientation), as a set.
std::set<std::pair<double, double>> exactHull(const std::vector<Point2>& points);
/// The mesh's hull vertices (the finite corners of its ghost triangles), as a set of coordinates.
std::set<std::pair<double, double>> meshHull(const Mesh& mesh);
/// The mesh's real edges as sorted coordinate pairs (to compare with another program's triangulation).
std::set<std::pair<std::pair<double, double>, std::pair<double, double>>> meshEdges(const Mesh& mesh);
/// Sum of the cells' areas (real triangles inside the domain; inexact, for area checks with a tolerance).
double meshArea(const Mesh& mesh);

}  // namespace harley::test
