#pragma once
// Shared by the edit tests (tests/core/Edit*Test.cpp): the domains they edit, exact images of a domain for
// bit-for-bit comparisons, and oracles written apart from core/edit (a rational incircle test, the curves'
// rules checked against the mesh and by validateCurves, the grid file read back).
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "domain/CurveValidation.h"
#include "domain/DomainTriangulation.h"
#include "edit/DomainEditor.h"
#include "edit/EditHistory.h"
#include "io/GridFile.h"
#include "mesh/Connectivity.h"
#include "mesh/GridConversion.h"
#include "refine/Refinement.h"
#include "support/Shapes.h"

namespace harley::test::edit {

// ---- domains ----

// Random interior points (about cells / 2 of them in the outer curve's box, seeded), then Case 3
// refinement to a minimum angle of 20 degrees on straight boundaries: a fairly even mesh of about `cells`.
inline Domain buildDomain(const std::vector<std::vector<Point2>>& curves, const std::vector<bool>& ccw,
                          SwapCriterion criterion, std::size_t cells) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const Point2& p : curves.back()) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  std::mt19937_64 rng(cells);
  std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1);
  std::vector<Point2> interior;
  for (std::size_t i = 0; i < cells / 2; ++i) interior.push_back({ux(rng), uy(rng)});
  DomainOptions options;
  options.criterion = criterion;
  Domain d = triangulateDomain(curves, ccw, interior, options);
  RefinementOptions r;
  r.measure = ShapeMeasure::MinAngle;
  r.target = 20.0;
  r.maxCells = 3 * cells;
  r.criterion = criterion;
  r.straightBoundary = true;
  refineDomain(d, r);
  return d;
}

inline Domain squareDomain(SwapCriterion criterion, std::size_t cells = 400) {
  return buildDomain({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, {true}, criterion, cells);
}

inline Domain holeyDomain(SwapCriterion criterion, std::size_t cells = 600) {
  const Shape s = nestedHoles(1);
  return buildDomain(s.curves, orientations(s), criterion, cells);
}

// A NACA 0012 section of chord 1 (40 points, counter-clockwise) in the box [-1, 2] x [-1, 1].
inline std::vector<Point2> airfoil(int n = 40) {
  std::vector<Point2> p;
  for (int i = 0; i < n; ++i) {
    const double theta = 2.0 * std::numbers::pi * i / n;
    const double x = 0.5 * (1.0 + std::cos(theta));
    const double t = 0.12;
    const double y =
        5.0 * t *
        (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - 0.1036 * x * x * x * x);
    p.push_back({x, theta < std::numbers::pi ? -y : y});
  }
  // From the trailing edge along the lower side (theta in (0, pi): y < 0) to the leading edge and back over
  // the upper side: counter-clockwise.
  std::vector<Point2> unique;
  for (const Point2& q : p)
    if (unique.empty() || !(q == unique.back())) unique.push_back(q);
  return unique;
}

inline Domain airfoilDomain(SwapCriterion criterion, std::size_t cells = 700) {
  std::vector<Point2> wing = airfoil();
  const bool wingCcw = [&] {
    double a = 0.0;
    for (std::size_t i = 0; i < wing.size(); ++i) {
      const Point2 &p = wing[i], &q = wing[(i + 1) % wing.size()];
      a += p.x * q.y - q.x * p.y;
    }
    return a > 0.0;
  }();
  return buildDomain({wing, {{-1, -1}, {2, -1}, {2, 1}, {-1, 1}}}, {wingCcw, true}, criterion, cells);
}

// ---- bit-for-bit images ----

struct DomainImage {
  std::vector<Point2> points;
  std::vector<TriangleId> hints;
  TriangleId infiniteHint = kNoId;
  std::vector<Triangle> triangles;
  std::vector<std::uint8_t> flags;
  std::vector<std::vector<VertexId>> curves;
  std::vector<double> values;

  bool operator==(const DomainImage& o) const {
    if (points.size() != o.points.size() || triangles.size() != o.triangles.size()) return false;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (std::memcmp(&points[i], &o.points[i], sizeof(Point2)) != 0) return false;
    for (std::size_t i = 0; i < triangles.size(); ++i)
      if (triangles[i].v != o.triangles[i].v || triangles[i].n != o.triangles[i].n) return false;
    if (values.size() != o.values.size() ||
        (!values.empty() && std::memcmp(values.data(), o.values.data(), values.size() * sizeof(double)) != 0))
      return false;
    return hints == o.hints && infiniteHint == o.infiniteHint && flags == o.flags && curves == o.curves;
  }
};

inline DomainImage image(const Domain& d, const std::vector<double>* values = nullptr) {
  DomainImage m;
  const Mesh& mesh = d.mesh;
  m.points = mesh.points();
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) m.hints.push_back(mesh.vertexTriangle(v));
  m.infiniteHint = mesh.vertexTriangle(kInfiniteVertex);
  m.triangles = mesh.triangles();
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) m.flags.push_back(mesh.flags(t));
  for (const DomainCurve& c : d.curves) m.curves.push_back(c.vertices);
  if (values) m.values = *values;
  return m;
}

// The triangulation as a set of corner-coordinate triples (rotated to start at the smallest), with the
// constrained edges as coordinate pairs: what "the same mesh" means whatever the numbering.
using Coord = std::pair<double, double>;
inline std::pair<std::set<std::array<Coord, 3>>, std::set<std::pair<Coord, Coord>>> triangleSet(
    const Mesh& mesh) {
  std::set<std::array<Coord, 3>> cells;
  std::set<std::pair<Coord, Coord>> segments;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    const Triangle& T = mesh.triangle(t);
    std::array<Coord, 3> c;
    for (int k = 0; k < 3; ++k) c[k] = {mesh.point(T.v[k]).x, mesh.point(T.v[k]).y};
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
    cells.insert(c);
    for (int i = 0; i < 3; ++i)
      if (mesh.isConstrained(t, i)) {
        Coord a = c[0], b = c[0];
        a = {mesh.point(T.v[next3(i)]).x, mesh.point(T.v[next3(i)]).y};
        b = {mesh.point(T.v[prev3(i)]).x, mesh.point(T.v[prev3(i)]).y};
        segments.insert({std::min(a, b), std::max(a, b)});
      }
  }
  return {cells, segments};
}

// ---- oracles ----

// Whether d lies strictly inside the circumcircle of the counter-clockwise triangle a, b, c: a double
// evaluation when it is far from zero (the bound is a thousand times the worst rounding), else GMP rationals.
inline bool insideCircumcircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double adx = a.x - d.x, ady = a.y - d.y, bdx = b.x - d.x, bdy = b.y - d.y, cdx = c.x - d.x,
               cdy = c.y - d.y;
  const double al = adx * adx + ady * ady, bl = bdx * bdx + bdy * bdy, cl = cdx * cdx + cdy * cdy;
  const double det =
      al * (bdx * cdy - bdy * cdx) + bl * (cdx * ady - cdy * adx) + cl * (adx * bdy - ady * bdx);
  const double permanent = al * (std::abs(bdx * cdy) + std::abs(bdy * cdx)) +
                           bl * (std::abs(cdx * ady) + std::abs(cdy * adx)) +
                           cl * (std::abs(adx * bdy) + std::abs(ady * bdx));
  if (std::abs(det) > 1e-12 * permanent) return det > 0;
  const mpq_class qax(a.x), qay(a.y), qbx(b.x), qby(b.y), qcx(c.x), qcy(c.y), qdx(d.x), qdy(d.y);
  const mpq_class Adx = qax - qdx, Ady = qay - qdy, Bdx = qbx - qdx, Bdy = qby - qdy, Cdx = qcx - qdx,
                  Cdy = qcy - qdy;
  const mpq_class Al = Adx * Adx + Ady * Ady, Bl = Bdx * Bdx + Bdy * Bdy, Cl = Cdx * Cdx + Cdy * Cdy;
  const mpq_class e =
      Al * (Bdx * Cdy - Bdy * Cdx) + Bl * (Cdx * Ady - Cdy * Adx) + Cl * (Adx * Bdy - Ady * Bdx);
  return sgn(e) > 0;
}

// The free edges between two real triangles (cells or outside ones) that are not locally Delaunay, as
// vertex pairs (smaller id first). Empty for a constrained Delaunay triangulation.
inline std::vector<std::pair<VertexId, VertexId>> nonDelaunayEdges(const Mesh& mesh) {
  std::vector<std::pair<VertexId, VertexId>> bad;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    const Triangle& T = mesh.triangle(t);
    if (T.hasInfinite()) continue;
    for (int i = 0; i < 3; ++i) {
      const TriangleId u = T.n[i];
      if (u < t || mesh.isConstrained(t, i) || mesh.triangle(u).hasInfinite()) continue;
      const Triangle& U = mesh.triangle(u);
      const VertexId d = U.v[U.neighbourIndex(t)];
      if (insideCircumcircle(mesh.point(T.v[0]), mesh.point(T.v[1]), mesh.point(T.v[2]), mesh.point(d))) {
        const VertexId a = T.v[next3(i)], b = T.v[prev3(i)];
        bad.push_back({std::min(a, b), std::max(a, b)});
      }
    }
  }
  return bad;
}

// Everything a domain's curves must be after any edit: each a closed chain of at least 3 distinct vertices
// whose every segment is a constrained mesh edge with a cell on its left and no cell on its right; every
// constrained edge one curve segment; and the curves' polygons a valid HARLEY boundary (validateCurves).
inline std::string curveProblem(const Domain& d) {
  const Mesh& mesh = d.mesh;
  std::size_t segments = 0;
  std::set<VertexId> seen;
  for (std::size_t k = 0; k < d.curves.size(); ++k) {
    const std::vector<VertexId>& c = d.curves[k].vertices;
    if (c.size() < 3) return "curve " + std::to_string(k) + " has fewer than 3 points";
    for (std::size_t p = 0; p < c.size(); ++p) {
      if (!seen.insert(c[p]).second) return "vertex " + std::to_string(c[p]) + " is twice on the curves";
      const VertexId from = c[p], to = c[(p + 1) % c.size()];
      const EdgeRef e = findEdge(mesh, from, to);
      const std::string seg =
          "segment " + std::to_string(from) + "-" + std::to_string(to) + " of curve " + std::to_string(k);
      if (!e.found()) return seg + " is not a mesh edge";
      if (!mesh.isConstrained(e.triangle, e.index)) return seg + " is not constrained";
      if (!mesh.isCell(e.triangle)) return seg + " has no cell on its left";
      if (mesh.isCell(mesh.triangle(e.triangle).n[e.index])) return seg + " has a cell on its right";
      ++segments;
    }
  }
  std::size_t constrained = 0;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
    for (int i = 0; i < 3; ++i) constrained += mesh.isConstrained(t, i);
  if (constrained != 2 * segments)
    return std::to_string(constrained / 2) + " constrained edges for " + std::to_string(segments) +
           " curve segments";
  PointInput input;
  input.fileName = "edited";
  for (const DomainCurve& c : d.curves) {
    InputCurve ic;
    for (VertexId v : c.vertices) {
      ic.points.push_back(mesh.point(v));
      ic.lines.push_back(ic.points.size());
    }
    input.curves.push_back(ic);
  }
  try {
    validateCurves(input);
  } catch (const InputError& e) {
    return std::string("validateCurves: ") + e.what();
  }
  return {};
}

// The grid written from the domain reads back (the reader checks every rule of the format) with the mesh's
// cell and point counts.
inline std::string gridProblem(const Domain& d) {
  std::vector<std::vector<VertexId>> curves;
  for (const DomainCurve& c : d.curves) curves.push_back(c.vertices);
  try {
    const Grid g = gridFromDomain(d.mesh, curves);
    const Grid back = parseGridText(formatGrid(g), "edited.grid");
    if (back.cellCount != d.mesh.cellCount()) return "the grid read back has another cell count";
    if (back.points.size() != g.points.size()) return "the grid read back has another point count";
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

// A linear field carried as a vertex attribute: exact under every interpolation the editor makes.
inline double field(const Point2& p) { return 2.0 * p.x - 3.0 * p.y + 0.5; }
inline std::vector<double> fieldValues(const Mesh& mesh) {
  std::vector<double> v;
  for (const Point2& p : mesh.points()) v.push_back(field(p));
  return v;
}
inline std::string fieldProblem(const Mesh& mesh, const std::vector<double>& values) {
  if (values.size() != mesh.vertexCount())
    return "the field has " + std::to_string(values.size()) + " values";
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (std::abs(values[v] - field(mesh.point(v))) > 1e-9 * (1.0 + std::abs(field(mesh.point(v)))))
      return "vertex " + std::to_string(v) + " has value " + std::to_string(values[v]) + ", the field is " +
             std::to_string(field(mesh.point(v)));
  return {};
}

inline std::string validity(const Mesh& mesh) {
  std::string why;
  return mesh.isValid(&why) ? std::string() : why;
}

// A vertex of some cell that is not on a curve nor a box corner (for tests that want an interior vertex).
inline VertexId interiorVertexNear(const Domain& d, const Point2& p) {
  const Mesh& mesh = d.mesh;
  VertexId best = kNoId;
  double bestD = 1e300;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    bool ok = true, cell = false;
    forEachTriangleAround(mesh, v, [&](TriangleId t, int k) {
      ok = ok && !mesh.isGhost(t) && !mesh.isOutside(t) && !mesh.isConstrained(t, next3(k)) &&
           !mesh.isConstrained(t, prev3(k));
      cell = cell || mesh.isCell(t);
    });
    if (!ok || !cell) continue;
    const double dist = std::hypot(mesh.point(v).x - p.x, mesh.point(v).y - p.y);
    if (dist < bestD) {
      bestD = dist;
      best = v;
    }
  }
  return best;
}

}  // namespace harley::test::edit
