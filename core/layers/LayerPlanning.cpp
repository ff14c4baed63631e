#include "layers/LayerPlanning.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "geometry/Predicates.h"
#include "layers/SegmentCrossings.h"

namespace harley {

const char* layerStopName(LayerStop stop) {
  switch (stop) {
    case LayerStop::Requested:
      return "requested";
    case LayerStop::OuterSize:
      return "outer size";
    case LayerStop::Gap:
      return "gap";
    case LayerStop::Fold:
      return "fold";
    case LayerStop::Collision:
      return "collision";
    case LayerStop::Neighbour:
      return "neighbour";
  }
  return "?";
}

namespace {

Point2 unit(double x, double y) {
  const double l = std::hypot(x, y);
  return {x / l, y / l};
}

double dot(const Point2& a, const Point2& b) { return a.x * b.x + a.y * b.y; }

// What a column's wall vertex says about it: the normals of its two wall segments and the wall's spacing.
struct ColumnSides {
  Point2 in, out;
  double spacing = 0.0;
};

// The columns of one wall curve (domain on its left), with their sides: one bisector column per vertex, or
// at a convex corner turning by more than a fan cell's angle, a fan from the incoming segment's normal to
// the outgoing one's.
void makeColumns(const Mesh& mesh, const DomainCurve& curve, int fanPerPi, WallLayerPlan& wall,
                 std::vector<ColumnSides>& sides) {
  const std::vector<VertexId>& v = curve.vertices;
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 &p = mesh.point(v[(i + n - 1) % n]), &q = mesh.point(v[i]), &r = mesh.point(v[(i + 1) % n]);
    const Point2 dIn = unit(q.x - p.x, q.y - p.y), dOut = unit(r.x - q.x, r.y - q.y);
    const Point2 nIn{-dIn.y, dIn.x}, nOut{-dOut.y, dOut.x};
    const double spacing = 0.5 * (std::hypot(q.x - p.x, q.y - p.y) + std::hypot(r.x - q.x, r.y - q.y));
    const double turn = std::atan2(dIn.x * dOut.y - dIn.y * dOut.x, dot(dIn, dOut));
    const double fanAngle = fanPerPi > 0 ? std::numbers::pi / fanPerPi : 0.0;
    if (fanPerPi > 0 && turn < 0.0 && -turn > fanAngle) {
      // Convex as the domain sees it (a right turn with the domain on the left): the fan.
      const int k = static_cast<int>(std::ceil(-turn / fanAngle));
      for (int s = 0; s <= k; ++s) {
        const double a = turn * s / k;
        LayerColumn c;
        c.wall = v[i];
        c.normal = s == 0   ? nIn
                   : s == k ? nOut
                            : Point2{nIn.x * std::cos(a) - nIn.y * std::sin(a),
                                     nIn.x * std::sin(a) + nIn.y * std::cos(a)};
        c.fan = true;
        wall.columns.push_back(c);
        sides.push_back({nIn, nOut, spacing});
      }
      continue;
    }
    LayerColumn c;
    c.wall = v[i];
    const double bx = nIn.x + nOut.x, by = nIn.y + nOut.y;
    c.normal = std::hypot(bx, by) > 1e-12 ? unit(bx, by) : dIn;  // a cusp: straight on from the tip
    wall.columns.push_back(c);
    sides.push_back({nIn, nOut, spacing});
  }
}

// Averages each non-fan normal with its neighbours (1:2:1), keeping it only while it still points strictly
// into the domain past both of its wall segments.
void smoothNormals(WallLayerPlan& wall, const std::vector<ColumnSides>& sides, int passes) {
  std::vector<LayerColumn>& c = wall.columns;
  const std::size_t n = c.size();
  for (int pass = 0; pass < passes; ++pass) {
    std::vector<Point2> next(n);
    for (std::size_t i = 0; i < n; ++i) {
      next[i] = c[i].normal;
      if (c[i].fan) continue;
      const Point2 &a = c[(i + n - 1) % n].normal, &b = c[i].normal, &d = c[(i + 1) % n].normal;
      const Point2 s = unit(a.x + 2.0 * b.x + d.x, a.y + 2.0 * b.y + d.y);
      if (std::isfinite(s.x) && dot(s, sides[i].in) > 0.0 && dot(s, sides[i].out) > 0.0) next[i] = s;
    }
    for (std::size_t i = 0; i < n; ++i) c[i].normal = next[i];
  }
}

// offset[j] = y0 (1 + r + ... + r^(j-1)) up to `count` layers, summed in long double; shorter when the
// thickness passes the largest double a coordinate may hold.
std::vector<double> offsets(double y0, double r, std::size_t count) {
  std::vector<double> offset{0.0};
  long double sum = 0.0L, h = y0;
  for (std::size_t j = 0; j < count; ++j) {
    sum += h;
    if (!(sum < 1e30L)) break;
    offset.push_back(static_cast<double>(sum));
    h *= r;
  }
  return offset;
}

// The layers each column may grow by the limits of its own: asked for, outer size, gap.
void initialCounts(const Domain& domain, const LayerSpec& spec, const SizeField* size, const LayerPlan& plan,
                   WallLayerPlan& wall, const std::vector<ColumnSides>& sides) {
  const Mesh& mesh = domain.mesh;
  for (std::size_t i = 0; i < wall.columns.size(); ++i) {
    LayerColumn& c = wall.columns[i];
    const Point2 base = mesh.point(c.wall);
    std::size_t limit = plan.offset.size() - 1;
    if (spec.thickness > 0.0)
      while (limit > 0 && plan.offset[limit] > spec.thickness) --limit;
    const double gap = rayDistanceToCurves(domain, c.wall, base, c.normal);
    c.layers = limit;
    c.stop = LayerStop::Requested;
    for (std::size_t j = 0; j < limit; ++j) {
      const double h = plan.offset[j + 1] - plan.offset[j];
      const Point2 p{base.x + c.normal.x * plan.offset[j], base.y + c.normal.y * plan.offset[j]};
      const double outer = size ? size->sizeAt(p) : sides[i].spacing;
      if (h >= outer) {
        c.layers = j;
        c.stop = LayerStop::OuterSize;
        break;
      }
      if (plan.offset[j + 1] > 0.45 * gap) {
        c.layers = j;
        c.stop = LayerStop::Gap;
        break;
      }
    }
  }
}

void cutColumn(LayerColumn& c, std::size_t layers, LayerStop why) {
  if (c.layers <= layers) return;
  c.layers = layers;
  c.stop = why;
}

// At most one layer more than either neighbour, round the ring; true when a column was cut.
bool levelNeighbours(WallLayerPlan& wall) {
  std::vector<LayerColumn>& c = wall.columns;
  const std::size_t n = c.size();
  bool any = false;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t limit = std::min(c[(i + n - 1) % n].layers, c[(i + 1) % n].layers) + 1;
      if (c[i].layers > limit) {
        cutColumn(c[i], limit, LayerStop::Neighbour);
        changed = any = true;
      }
    }
  }
  return any;
}

struct Cut {
  std::size_t wall;
  std::uint32_t column;
  std::uint32_t layers;
};

void addCuts(std::size_t w, const LayerCell& cell, std::vector<Cut>& cuts) {
  for (int k = 0; k < cell.cutCount; ++k) cuts.push_back({w, cell.cutColumn[k], cell.cut[k]});
}

// Cells that would fold: a triangle not strictly counter-clockwise, a quadrilateral not strictly convex.
std::vector<Cut> foldedCells(const Mesh& mesh, const LayerPlan& plan) {
  std::vector<Cut> cuts;
  for (std::size_t w = 0; w < plan.walls.size(); ++w) {
    const WallLayerPlan& wall = plan.walls[w];
    for (std::uint32_t a = 0; a < wall.columns.size(); ++a)
      forEachRegionCell(wall, a, [&](const LayerCell& cell) {
        Point2 p[4];
        for (int k = 0; k < cell.count; ++k) p[k] = plan.point(mesh, wall, cell.corner[k]);
        bool ok = true;
        for (int k = 0; k < cell.count && ok; ++k)
          ok = orient2d(p[k], p[(k + 1) % cell.count], p[(k + 2) % cell.count]) > 0;
        if (!ok) addCuts(w, cell, cuts);
      });
  }
  return cuts;
}

// A node's identity: a wall vertex, or a layer point of a column.
std::uint64_t nodeKey(const WallLayerPlan& wall, std::size_t w, const LayerNode& n) {
  if (n.level == 0) return wall.columns[n.column].wall;
  return (std::uint64_t{1} << 63) | (std::uint64_t(w) << 52) | (std::uint64_t(n.column) << 20) | n.level;
}

// Layer edges that cross or touch a curve segment or an edge of another cell (exact).
std::vector<Cut> collidingCells(const Domain& domain, const LayerPlan& plan) {
  const Mesh& mesh = domain.mesh;
  std::vector<CrossingSegment> segments;
  struct Owner {
    std::size_t wall;
    LayerCell cell;
  };
  std::vector<Owner> owners;
  for (std::size_t w = 0; w < plan.walls.size(); ++w) {
    const WallLayerPlan& wall = plan.walls[w];
    for (std::uint32_t a = 0; a < wall.columns.size(); ++a)
      forEachRegionCell(wall, a, [&](const LayerCell& cell) {
        const auto owner = static_cast<std::uint32_t>(owners.size());
        owners.push_back({w, cell});
        for (int k = 0; k < cell.count; ++k) {
          const LayerNode &u = cell.corner[k], &v = cell.corner[(k + 1) % cell.count];
          if (u.level == 0 && v.level == 0) continue;  // the wall's own segment: a curve segment below
          segments.push_back({plan.point(mesh, wall, u), plan.point(mesh, wall, v), nodeKey(wall, w, u),
                              nodeKey(wall, w, v), owner});
        }
      });
  }
  if (segments.empty()) return {};
  for (const DomainCurve& c : domain.curves)
    for (std::size_t p = 0; p < c.vertices.size(); ++p) {
      const VertexId a = c.vertices[p], b = c.vertices[(p + 1) % c.vertices.size()];
      segments.push_back({mesh.point(a), mesh.point(b), a, b, kNoOwner});
    }
  std::vector<Cut> cuts;
  for (const auto& [i, j] : crossingPairs(segments)) {
    for (const std::uint32_t o : {segments[i].owner, segments[j].owner})
      if (o != kNoOwner) addCuts(owners[o].wall, owners[o].cell, cuts);
  }
  return cuts;
}

// Cells that would hold a vertex already in the mesh that is not on a curve (an interior point of the
// input): inside or on the cell, by exact orientation. The points are bucketed over the cells' bounding box.
std::vector<Cut> cellsHoldingPoints(const Domain& domain, const LayerPlan& plan) {
  const Mesh& mesh = domain.mesh;
  std::vector<bool> onCurve(mesh.vertexCount(), false);
  for (const DomainCurve& c : domain.curves)
    for (const VertexId v : c.vertices) onCurve[v] = true;
  struct Placed {
    std::size_t wall;
    LayerCell cell;
    Point2 p[4];
  };
  std::vector<Placed> cells;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (std::size_t w = 0; w < plan.walls.size(); ++w)
    for (std::uint32_t a = 0; a < plan.walls[w].columns.size(); ++a)
      forEachRegionCell(plan.walls[w], a, [&](const LayerCell& cell) {
        Placed c{w, cell, {}};
        for (int k = 0; k < cell.count; ++k) {
          c.p[k] = plan.point(mesh, plan.walls[w], cell.corner[k]);
          x0 = std::min(x0, c.p[k].x);
          x1 = std::max(x1, c.p[k].x);
          y0 = std::min(y0, c.p[k].y);
          y1 = std::max(y1, c.p[k].y);
        }
        cells.push_back(c);
      });
  std::vector<Point2> points;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    const Point2& p = mesh.point(v);
    if (!onCurve[v] && p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1) points.push_back(p);
  }
  if (points.empty()) return {};
  const double w = std::max(x1 - x0, 1e-300), h = std::max(y1 - y0, 1e-300);
  const double size =
      std::max(std::sqrt(w * h / static_cast<double>(points.size())), std::max(w, h) / 2048.0);
  const int nx = std::max(1, static_cast<int>(std::ceil(w / size)));
  const int ny = std::max(1, static_cast<int>(std::ceil(h / size)));
  const auto column = [&](double x) { return std::clamp(static_cast<int>((x - x0) / size), 0, nx - 1); };
  const auto row = [&](double y) { return std::clamp(static_cast<int>((y - y0) / size), 0, ny - 1); };
  std::vector<std::vector<std::uint32_t>> buckets(static_cast<std::size_t>(nx) * ny);
  for (std::uint32_t i = 0; i < points.size(); ++i)
    buckets[static_cast<std::size_t>(row(points[i].y)) * nx + column(points[i].x)].push_back(i);
  std::vector<Cut> cuts;
  for (const Placed& c : cells) {
    double cx0 = c.p[0].x, cx1 = cx0, cy0 = c.p[0].y, cy1 = cy0;
    for (int k = 1; k < c.cell.count; ++k) {
      cx0 = std::min(cx0, c.p[k].x);
      cx1 = std::max(cx1, c.p[k].x);
      cy0 = std::min(cy0, c.p[k].y);
      cy1 = std::max(cy1, c.p[k].y);
    }
    bool holds = false;
    for (int r = row(cy0); r <= row(cy1) && !holds; ++r)
      for (int q = column(cx0); q <= column(cx1) && !holds; ++q)
        for (const std::uint32_t i : buckets[static_cast<std::size_t>(r) * nx + q]) {
          bool inside = true;
          for (int k = 0; k < c.cell.count && inside; ++k)
            inside = orient2d(c.p[k], c.p[(k + 1) % c.cell.count], points[i]) >= 0;
          if (inside) {
            holds = true;
            break;
          }
        }
    if (holds) addCuts(c.wall, c.cell, cuts);
  }
  return cuts;
}

}  // namespace

double rayDistanceToCurves(const Domain& domain, VertexId wall, const Point2& p, const Point2& d) {
  const Mesh& mesh = domain.mesh;
  double best = std::numeric_limits<double>::infinity();
  for (const DomainCurve& c : domain.curves)
    for (std::size_t k = 0; k < c.vertices.size(); ++k) {
      const VertexId ia = c.vertices[k], ib = c.vertices[(k + 1) % c.vertices.size()];
      if (ia == wall || ib == wall) continue;
      const Point2 &a = mesh.point(ia), &b = mesh.point(ib);
      const double ex = b.x - a.x, ey = b.y - a.y;
      const double denom = d.x * ey - d.y * ex;
      if (denom == 0.0) continue;
      const double wx = a.x - p.x, wy = a.y - p.y;
      const double t = (wx * ey - wy * ex) / denom;
      const double s = (wx * d.y - wy * d.x) / denom;
      if (t > 0.0 && s >= 0.0 && s <= 1.0) best = std::min(best, t);
    }
  return best;
}

LayerPlan planLayers(const Domain& domain, const LayerSpec& spec, const SizeField* size,
                     ProgressObserver* observer) {
  LayerPlan plan;
  plan.firstHeight = spec.firstHeight;
  plan.growth = spec.growth;
  plan.offset =
      offsets(spec.firstHeight, spec.growth, spec.maxLayers > 0 ? spec.maxLayers : kLayerCountCeiling);
  for (const std::size_t k : spec.walls) {
    WallLayerPlan wall;
    wall.curve = k;
    std::vector<ColumnSides> sides;
    makeColumns(domain.mesh, domain.curves[k], spec.fanPerPi, wall, sides);
    smoothNormals(wall, sides, spec.smoothingPasses);
    initialCounts(domain, spec, size, plan, wall, sides);
    plan.walls.push_back(std::move(wall));
  }
  // Folds, collisions and steps, until none is left: every cut lowers a column, so this ends.
  for (std::size_t round = 0;; ++round) {
    if (observer) {
      observer->progress(kLayerPlanStage, round, 0);
      if (observer->cancelRequested()) throw OperationCancelled();
    }
    for (WallLayerPlan& wall : plan.walls) levelNeighbours(wall);
    std::vector<Cut> cuts = foldedCells(domain.mesh, plan);
    LayerStop why = LayerStop::Fold;
    if (cuts.empty()) {
      cuts = collidingCells(domain, plan);
      why = LayerStop::Collision;
    }
    if (cuts.empty()) cuts = cellsHoldingPoints(domain, plan);
    if (cuts.empty()) break;
    for (const Cut& c : cuts) cutColumn(plan.walls[c.wall].columns[c.column], c.layers, why);
  }
  return plan;
}

}  // namespace harley
