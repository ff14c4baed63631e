#include "support/MeshChecks.h"

#include <algorithm>
#include <sstream>

#include "geometry/Predicates.h"
#include "triangulate/Inserter.h"

namespace harley::test {

std::string delaunayViolation(const Mesh& mesh) {
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    const Triangle& T = mesh.triangle(t);
    if (T.hasInfinite()) continue;
    for (int i = 0; i < 3; ++i) {
      const Triangle& U = mesh.triangle(T.n[i]);
      if (U.hasInfinite()) continue;
      const VertexId d = U.v[U.neighbourIndex(t)];
      if (incircle(mesh.point(T.v[0]), mesh.point(T.v[1]), mesh.point(T.v[2]), mesh.point(d)) > 0) {
        std::ostringstream s;
        s << "vertex " << d << " lies inside the circumcircle of triangle " << t;
        return s.str();
      }
    }
  }
  return {};
}

std::string localOptimalityViolation(const Mesh& mesh, SwapCriterion criterion) {
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
    for (int i = 0; i < 3; ++i)
      if (Inserter::shouldSwap(mesh, criterion, t, i))
        return "the edge opposite corner " + std::to_string(i) + " of triangle " + std::to_string(t) +
               " would still be swapped";
  return {};
}

std::set<std::pair<double, double>> exactHull(const std::vector<Point2>& input) {
  std::vector<Point2> p = input;
  std::sort(p.begin(), p.end(),
            [](const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  // Monotone chain keeping collinear points: pop only on a strict clockwise turn.
  std::vector<Point2> lower, upper;
  for (const Point2& q : p) {
    while (lower.size() >= 2 && orient2d(lower[lower.size() - 2], lower.back(), q) < 0) lower.pop_back();
    lower.push_back(q);
  }
  for (auto it = p.rbegin(); it != p.rend(); ++it) {
    while (upper.size() >= 2 && orient2d(upper[upper.size() - 2], upper.back(), *it) < 0) upper.pop_back();
    upper.push_back(*it);
  }
  std::set<std::pair<double, double>> hull;
  for (const Point2& q : lower) hull.insert({q.x, q.y});
  for (const Point2& q : upper) hull.insert({q.x, q.y});
  return hull;
}

std::set<std::pair<double, double>> meshHull(const Mesh& mesh) {
  std::set<std::pair<double, double>> hull;
  for (const Triangle& T : mesh.triangles())
    if (T.hasInfinite())
      for (VertexId v : T.v)
        if (v != kInfiniteVertex) hull.insert({mesh.point(v).x, mesh.point(v).y});
  return hull;
}

std::set<std::pair<std::pair<double, double>, std::pair<double, double>>> meshEdges(const Mesh& mesh) {
  std::set<std::pair<std::pair<double, double>, std::pair<double, double>>> edges;
  for (const Triangle& T : mesh.triangles()) {
    if (T.hasInfinite()) continue;
    for (int i = 0; i < 3; ++i) {
      std::pair<double, double> a{mesh.point(T.v[i]).x, mesh.point(T.v[i]).y};
      std::pair<double, double> b{mesh.point(T.v[next3(i)]).x, mesh.point(T.v[next3(i)]).y};
      if (b < a) std::swap(a, b);
      edges.insert({a, b});
    }
  }
  return edges;
}

double meshArea(const Mesh& mesh) {
  double area = 0.0;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    const Triangle& T = mesh.triangle(t);
    const Point2 &a = mesh.point(T.v[0]), &b = mesh.point(T.v[1]), &c = mesh.point(T.v[2]);
    area += 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  }
  return area;
}

}  // namespace harley::test
