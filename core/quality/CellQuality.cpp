#include "quality/CellQuality.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace harley {

namespace {

double length(const Point2& p, const Point2& q) { return std::hypot(q.x - p.x, q.y - p.y); }

// The three interior angles (radians), each from atan2(|cross|, dot) at its corner, which stays accurate
// for angles near 0 and 180 degrees.
std::array<double, 3> angles(const Point2& a, const Point2& b, const Point2& c) {
  const auto at = [](const Point2& o, const Point2& p, const Point2& q) {
    const double ux = p.x - o.x, uy = p.y - o.y, vx = q.x - o.x, vy = q.y - o.y;
    return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
  };
  return {at(a, b, c), at(b, c, a), at(c, a, b)};
}

constexpr double kDegrees = 180.0 / std::numbers::pi;

}  // namespace

double aspectRatio(const Point2& a, const Point2& b, const Point2& c) {
  // R = abc / (4K) and r = K / s give R / (2r) = abc s / (8 K^2).
  const double la = length(b, c), lb = length(c, a), lc = length(a, b);
  const double s = 0.5 * (la + lb + lc);
  const double twiceArea = std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  if (twiceArea == 0.0) return std::numeric_limits<double>::infinity();
  const double area = 0.5 * twiceArea;
  return la * lb * lc * s / (8.0 * area * area);
}

double minAngleDegrees(const Point2& a, const Point2& b, const Point2& c) {
  const auto t = angles(a, b, c);
  return kDegrees * std::min({t[0], t[1], t[2]});
}

double maxAngleDegrees(const Point2& a, const Point2& b, const Point2& c) {
  const auto t = angles(a, b, c);
  return kDegrees * std::max({t[0], t[1], t[2]});
}

const char* cellMeasureName(CellMeasure m) {
  switch (m) {
    case CellMeasure::MinAngle:
      return "Minimum angle (degrees)";
    case CellMeasure::MaxAngle:
      return "Maximum angle (degrees)";
    case CellMeasure::AspectRatio:
      return "Aspect ratio";
    case CellMeasure::Area:
      return "Area";
  }
  return "";
}

std::vector<double> cellMeasure(const Mesh& mesh, CellMeasure measure) {
  std::vector<double> values;
  values.reserve(mesh.triangleSlotCount() / 2 + 1);
  for (TriangleId id = 0; id < mesh.triangleSlotCount(); ++id) {
    if (!mesh.isCell(id)) continue;
    const Triangle& t = mesh.triangle(id);
    const Point2 &a = mesh.point(t.v[0]), &b = mesh.point(t.v[1]), &c = mesh.point(t.v[2]);
    switch (measure) {
      case CellMeasure::MinAngle:
        values.push_back(minAngleDegrees(a, b, c));
        break;
      case CellMeasure::MaxAngle:
        values.push_back(maxAngleDegrees(a, b, c));
        break;
      case CellMeasure::AspectRatio:
        values.push_back(aspectRatio(a, b, c));
        break;
      case CellMeasure::Area:
        values.push_back(0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)));
        break;
    }
  }
  return values;
}

MeshQuality meshQuality(const Mesh& mesh) {
  MeshQuality q;
  // The points of the cells: a domain's mesh also holds vertices outside it (its box's corners).
  std::vector<char> used(mesh.vertexCount(), 0);
  q.minAngle = 180.0;
  std::size_t halfEdgesToCells = 0;
  for (TriangleId id = 0; id < mesh.triangleSlotCount(); ++id) {
    if (!mesh.isCell(id)) continue;
    const Triangle& t = mesh.triangle(id);
    ++q.cells;
    for (VertexId v : t.v) used[v] = 1;
    const Point2 &a = mesh.point(t.v[0]), &b = mesh.point(t.v[1]), &c = mesh.point(t.v[2]);
    const double lo = minAngleDegrees(a, b, c), hi = maxAngleDegrees(a, b, c);
    q.minAngle = std::min(q.minAngle, lo);
    q.maxAngle = std::max(q.maxAngle, hi);
    q.maxAspectRatio = std::max(q.maxAspectRatio, aspectRatio(a, b, c));
    q.minAngleHistogram[std::min<std::size_t>(9, static_cast<std::size_t>(lo / 6.0))]++;
    for (TriangleId n : t.n) {
      if (mesh.isCell(n))
        ++halfEdgesToCells;
      else
        ++q.boundaryEdges;
    }
  }
  for (char u : used) q.points += u ? 1 : 0;
  // Interior edges are seen from both sides, boundary edges once.
  q.edges = halfEdgesToCells / 2 + q.boundaryEdges;
  if (q.cells == 0) q.minAngle = 0.0;
  return q;
}

}  // namespace harley
