#include "support/MeshChecks.h"

#include <algorithm>
#include <sstream>
#include <vector>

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
  const auto message = [](TriangleId t, int i) {
    return "the edge opposite corner " + std::to_string(i) + " of triangle " + std::to_string(t) +
           " would still be swapped";
  };
  if (criterion == SwapCriterion::MinMax) {
    std::string first;
    if (countMinMaxViolationsExact(mesh, &first) > 0) return first;
  }
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
    for (int i = 0; i < 3; ++i) {
      // MinMax between two real triangles is the oracle's; the rest is the structural rule.
      if (criterion == SwapCriterion::MinMax && !mesh.triangle(t).hasInfinite() &&
          !mesh.triangle(mesh.triangle(t).n[i]).hasInfinite())
        continue;
      if (Inserter::shouldSwap(mesh, criterion, t, i)) return message(t, i);
    }
  return {};
}

namespace {

// Every finite double is a dyadic rational, and mpq_class(double) is exact.
struct Q {
  mpq_class x, y;
};
Q rational(const Point2& p) { return {mpq_class(p.x), mpq_class(p.y)}; }
Q minus(const Q& p, const Q& q) { return {p.x - q.x, p.y - q.y}; }
mpq_class dot(const Q& u, const Q& w) { return u.x * w.x + u.y * w.y; }
mpq_class cross(const Q& u, const Q& w) { return u.x * w.y - u.y * w.x; }

mpq_class signedSquaredCosine(const Q& p, const Q& q, const Q& r) {
  const Q u = minus(p, q), w = minus(r, q);
  const mpq_class d = dot(u, w);
  const mpq_class lengths = dot(u, u) * dot(w, w);
  if (lengths == 0) return 0;  // a zero leg: no angle; counted as a right one
  return d * abs(d) / lengths;
}

mpq_class maxAngleKey(const Q& a, const Q& b, const Q& c) {
  mpq_class key = signedSquaredCosine(b, a, c);
  const mpq_class atB = signedSquaredCosine(c, b, a), atC = signedSquaredCosine(a, c, b);
  if (atB < key) key = atB;
  if (atC < key) key = atC;
  return key;
}

bool strictlyConvex(const Q& a, const Q& b, const Q& c, const Q& d) {
  // (a, b, c) and (d, c, b) counter-clockwise: convex iff b and c lie strictly on either side of a-d.
  return cross(minus(b, a), minus(d, a)) > 0 && cross(minus(d, a), minus(c, a)) > 0;
}

}  // namespace

mpq_class signedSquaredCosine(const Point2& p, const Point2& q, const Point2& r) {
  return signedSquaredCosine(rational(p), rational(q), rational(r));
}

mpq_class maxAngleKey(const Point2& a, const Point2& b, const Point2& c) {
  return maxAngleKey(rational(a), rational(b), rational(c));
}

bool minMaxSwapImprovesExact(const Point2& pa, const Point2& pb, const Point2& pc, const Point2& pd) {
  const Q a = rational(pa), b = rational(pb), c = rational(pc), d = rational(pd);
  if (!strictlyConvex(a, b, c, d)) return false;
  const mpq_class before = std::min(maxAngleKey(a, b, c), maxAngleKey(d, c, b));
  return std::min(maxAngleKey(a, b, d), maxAngleKey(a, d, c)) > before;
}

std::size_t countMinMaxViolationsExact(const Mesh& mesh, std::string* first) {
  // Each cell's key once; each free edge between two cells once.
  const std::size_t n = mesh.triangleSlotCount();
  std::vector<mpq_class> key(n);
  std::vector<bool> known(n, false);
  const auto cellKey = [&](TriangleId t) -> const mpq_class& {
    if (!known[t]) {
      const Triangle& T = mesh.triangle(t);
      key[t] = maxAngleKey(mesh.point(T.v[0]), mesh.point(T.v[1]), mesh.point(T.v[2]));
      known[t] = true;
    }
    return key[t];
  };
  std::size_t violations = 0;
  for (TriangleId t = 0; t < n; ++t) {
    if (!mesh.isCell(t)) continue;
    const Triangle& T = mesh.triangle(t);
    for (int i = 0; i < 3; ++i) {
      const TriangleId u = T.n[i];
      if (u < t || mesh.isConstrained(t, i) || !mesh.isCell(u)) continue;
      const Triangle& U = mesh.triangle(u);
      const Q a = rational(mesh.point(T.v[i])), b = rational(mesh.point(T.v[next3(i)]));
      const Q c = rational(mesh.point(T.v[prev3(i)])), d = rational(mesh.point(U.v[U.neighbourIndex(t)]));
      if (!strictlyConvex(a, b, c, d)) continue;
      const mpq_class before = std::min(cellKey(t), cellKey(u));
      if (maxAngleKey(a, b, d) <= before || maxAngleKey(a, d, c) <= before) continue;
      if (violations++ == 0 && first) {
        std::ostringstream s;
        s.precision(17);
        s << "MinMax: the edge opposite corner " << i << " of triangle " << t << " (" << b.x.get_d() << ", "
          << b.y.get_d() << ")-(" << c.x.get_d() << ", " << c.y.get_d() << ") would lower the larger maximum "
          << "angle if swapped (exact)";
        *first = s.str();
      }
    }
  }
  return violations;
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
