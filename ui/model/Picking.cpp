#include "model/Picking.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/Connectivity.h"
#include "model/PartitionState.h"
#include "quality/CellQuality.h"
#include "triangulate/Locate.h"

namespace harley::ui {

namespace {

double distance(const Point2& a, const Point2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

double distanceToSegment(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return distance(p, {a.x + t * dx, a.y + t * dy});
}

// The angle at a between a-b and a-c, in degrees.
double angleAt(const Point2& a, const Point2& b, const Point2& c) {
  const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - a.x, vy = c.y - a.y;
  return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180.0 / M_PI;
}

}  // namespace

std::size_t cellNumber(const Mesh& mesh, TriangleId t) {
  std::size_t n = 0;
  for (TriangleId u = 0; u < t; ++u) n += mesh.isCell(u) ? 1 : 0;
  return n;
}

std::vector<std::size_t> gridVertexIds(const DocumentView& snapshot) {
  std::vector<std::size_t> ids;
  if (!snapshot.mesh) return ids;
  const Mesh& m = *snapshot.mesh;
  ids.assign(m.vertexCount(), 0);
  const std::vector<bool> inCell = cellVertexFlags(m);
  std::size_t next = 0;
  for (const DomainCurve& curve : snapshot.curves)
    for (VertexId v : curve.vertices)
      if (ids[v] == 0) ids[v] = ++next;
  for (VertexId v = 0; v < m.vertexCount(); ++v)
    if (inCell[v] && ids[v] == 0) ids[v] = ++next;
  return ids;
}

PickResult pick(const DocumentView& snapshot, const Point2& at) {
  PickResult r;
  r.at = at;
  if (!snapshot.mesh) return r;
  const Mesh& m = *snapshot.mesh;
  const std::vector<std::size_t> ids = gridVertexIds(snapshot);
  // The cell under the point, located by the engine's walk (the lowest slot on a shared edge or vertex).
  if (const TriangleId t = cellContaining(m, at); t != kNoId) {
    r.inCell = true;
    r.slot = t;
    r.cellId = cellNumber(m, t) + 1;
  }
  if (r.inCell) {
    const Triangle& T = m.triangle(r.slot);
    for (int k = 0; k < 3; ++k) {
      r.corners[k] = T.v[k];
      r.cornerIds[k] = ids[T.v[k]];
      r.angles[k] = angleAt(m.point(T.v[k]), m.point(T.v[(k + 1) % 3]), m.point(T.v[(k + 2) % 3]));
    }
    const Point2 &a = m.point(T.v[0]), &b = m.point(T.v[1]), &c = m.point(T.v[2]);
    r.aspectRatio = aspectRatio(a, b, c);
    if (const PartitionState* parts = snapshot.partition; parts && r.slot < parts->partOfSlot.size()) {
      r.part = parts->partOfSlot[r.slot];
      r.parts = parts->rows.size();
    }
    r.area = 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
    double best = std::numeric_limits<double>::infinity(), bestEdge = best;
    for (int k = 0; k < 3; ++k) {
      if (const double d = distance(m.point(T.v[k]), at); d < best) {
        best = d;
        r.vertex = T.v[k];
      }
      // Edge k is opposite corner k.
      const VertexId p = T.v[(k + 1) % 3], q = T.v[(k + 2) % 3];
      if (const double d = distanceToSegment(at, m.point(p), m.point(q)); d < bestEdge) {
        bestEdge = d;
        r.edge = {p, q};
        r.edgeLength = distance(m.point(p), m.point(q));
      }
    }
  } else {
    double best = std::numeric_limits<double>::infinity();
    for (VertexId v = 0; v < m.vertexCount(); ++v)
      if (ids[v] != 0 || snapshot.curves.empty())
        if (const double d = distance(m.point(v), at); d < best) {
          best = d;
          r.vertex = v;
        }
  }
  if (r.vertex == kNoId) return r;
  r.vertexId = ids[r.vertex];
  r.vertexPoint = m.point(r.vertex);
  if (r.edge[0] != kNoId) r.edgeIds = {ids[r.edge[0]], ids[r.edge[1]]};
  for (std::uint32_t k = 0; k < snapshot.curves.size(); ++k) {
    const std::vector<VertexId>& curve = snapshot.curves[k].vertices;
    for (std::size_t i = 0; i < curve.size(); ++i) {
      if (curve[i] == r.vertex) r.vertexCurve = k;
      const VertexId next = curve[(i + 1) % curve.size()];
      if ((curve[i] == r.edge[0] && next == r.edge[1]) || (curve[i] == r.edge[1] && next == r.edge[0]))
        r.edgeCurve = k;
    }
  }
  if (snapshot.solution && r.vertex < snapshot.solution->values.size()) {
    r.vertexSolution = snapshot.solution->values[r.vertex];
    r.gamma = snapshot.solution->gamma;
  }
  return r;
}

}  // namespace harley::ui
