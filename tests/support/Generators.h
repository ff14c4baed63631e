#pragma once
// Deterministic point-set generators for property tests and benchmarks.
#include <cstdint>
#include <vector>

#include "geometry/Point.h"
#include "mesh/Mesh.h"

namespace harley::test {

std::vector<Point2> uniformPoints(std::size_t n, std::uint64_t seed, double lo = 0.0, double hi = 1.0);
/// The Delaunay mesh of uniformPoints(n, seed), made on one thread (the run in order).
Mesh uniformCloudMesh(std::size_t n, std::uint64_t seed);
/// Points in `clusters` Gaussian blobs of standard deviation `sigma` in the unit square.
std::vector<Point2> gaussianClusters(std::size_t n, std::size_t clusters, double sigma, std::uint64_t seed);
/// A side x side square lattice with unit spacing (every cell's four corners cocircular).
std::vector<Point2> squareLattice(std::size_t side);
/// n points exactly representable on (or rounded to nearest double on) a circle of radius r.
std::vector<Point2> circlePoints(std::size_t n, double r);
/// Points on a circle at the 8 exact lattice-like positions and integer Pythagorean triples: cocircular
/// exactly.
std::vector<Point2> exactCocircularPoints();
/// `n` uniform points where every point appears `copies` times, shuffled.
std::vector<Point2> withDuplicates(std::size_t n, int copies, std::uint64_t seed);
/// Points spread over magnitudes 1e-12 .. 1e12 (log-uniform radius, random sign and angle).
std::vector<Point2> logSpreadPoints(std::size_t n, std::uint64_t seed);
/// Uniform points in the unit square translated by `offset` (1e9 loses most mantissa bits).
std::vector<Point2> offsetPoints(std::size_t n, double offset, std::uint64_t seed);

/// A closed curve of n points on a circle, counter-clockwise from angle 0.
std::vector<Point2> circleCurve(double cx, double cy, double r, int n);
/// The shoelace signed area of a closed polygon (positive when counter-clockwise).
double signedArea(const std::vector<Point2>& polygon);
/// The distance from p to the closed segment a-b (inexact: for checks with a tolerance).
double segmentDistance(const Point2& p, const Point2& a, const Point2& b);
/// The distance from p to the nearest segment of a closed polygon (its last point joins its first).
double polygonDistance(const Point2& p, const std::vector<Point2>& polygon);

}  // namespace harley::test
