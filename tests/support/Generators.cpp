#include "support/Generators.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "triangulate/Triangulation.h"

namespace harley::test {

std::vector<Point2> uniformPoints(std::size_t n, std::uint64_t seed, double lo, double hi) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<Point2> pts(n);
  for (auto& p : pts) {
    p.x = u(rng);
    p.y = u(rng);
  }
  return pts;
}

std::vector<Point2> gaussianClusters(std::size_t n, std::size_t clusters, double sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, sigma);
  std::vector<Point2> centres(clusters);
  for (auto& c : centres) c = {u(rng), u(rng)};
  std::vector<Point2> pts(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& c = centres[i % clusters];
    pts[i] = {c.x + g(rng), c.y + g(rng)};
  }
  return pts;
}

std::vector<Point2> squareLattice(std::size_t side) {
  std::vector<Point2> pts;
  pts.reserve(side * side);
  for (std::size_t i = 0; i < side; ++i)
    for (std::size_t j = 0; j < side; ++j) pts.push_back({double(i), double(j)});
  return pts;
}

std::vector<Point2> circlePoints(std::size_t n, double r) {
  std::vector<Point2> pts(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * double(i) / double(n);
    pts[i] = {r * std::cos(a), r * std::sin(a)};
  }
  return pts;
}

std::vector<Point2> exactCocircularPoints() {
  // Integer points on the circle x^2 + y^2 = 25^2 = 625: exactly cocircular in double arithmetic.
  std::vector<Point2> pts;
  const int triples[][2] = {{25, 0}, {24, 7}, {20, 15}, {15, 20}, {7, 24}, {0, 25}};
  for (auto& t : triples) {
    for (int sx : {1, -1})
      for (int sy : {1, -1}) {
        for (int swap = 0; swap < 2; ++swap) {
          double x = sx * t[0], y = sy * t[1];
          if (swap) std::swap(x, y);
          Point2 p{x, y};
          if (std::find(pts.begin(), pts.end(), p) == pts.end()) pts.push_back(p);
        }
      }
  }
  pts.push_back({0, 0});  // the centre, so the result is not only a fan
  return pts;
}

std::vector<Point2> withDuplicates(std::size_t n, int copies, std::uint64_t seed) {
  std::vector<Point2> base = uniformPoints(n, seed);
  std::vector<Point2> pts;
  pts.reserve(n * copies);
  for (int c = 0; c < copies; ++c) pts.insert(pts.end(), base.begin(), base.end());
  std::mt19937_64 rng(seed + 1);
  std::shuffle(pts.begin(), pts.end(), rng);
  return pts;
}

std::vector<Point2> logSpreadPoints(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> e(-12.0, 12.0);
  std::uniform_real_distribution<double> a(0.0, 2.0 * std::numbers::pi);
  std::vector<Point2> pts(n);
  for (auto& p : pts) {
    const double r = std::pow(10.0, e(rng));
    const double t = a(rng);
    p = {r * std::cos(t), r * std::sin(t)};
  }
  return pts;
}

std::vector<Point2> offsetPoints(std::size_t n, double offset, std::uint64_t seed) {
  std::vector<Point2> pts = uniformPoints(n, seed);
  for (auto& p : pts) {
    p.x += offset;
    p.y += offset;
  }
  return pts;
}

std::vector<Point2> circleCurve(double cx, double cy, double r, int n) {
  std::vector<Point2> c;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    c.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return c;
}

double signedArea(const std::vector<Point2>& c) {
  double a = 0;
  for (std::size_t k = 0; k < c.size(); ++k)
    a += c[k].x * c[(k + 1) % c.size()].y - c[(k + 1) % c.size()].x * c[k].y;
  return 0.5 * a;
}

double segmentDistance(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double s = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(a.x + s * dx - p.x, a.y + s * dy - p.y);
}

double polygonDistance(const Point2& p, const std::vector<Point2>& polygon) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i)
    best = std::min(best, segmentDistance(p, polygon[i], polygon[(i + 1) % polygon.size()]));
  return best;
}

Mesh uniformCloudMesh(std::size_t n, std::uint64_t seed) {
  TriangulationOptions options;
  options.threads = 1;
  return triangulatePointCloud(uniformPoints(n, seed), options).mesh;
}

}  // namespace harley::test
