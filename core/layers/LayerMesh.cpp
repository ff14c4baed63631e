#include "layers/LayerMesh.h"

#include <algorithm>
#include <stdexcept>

#include "mesh/Connectivity.h"
#include "triangulate/Inserter.h"

namespace harley {

bool LayerCells::contains(VertexId a, VertexId b, VertexId c) const {
  std::array<VertexId, 3> key{a, b, c};
  std::sort(key.begin(), key.end());
  return std::binary_search(cells.begin(), cells.end(), key);
}

namespace {

using VertexPair = std::pair<VertexId, VertexId>;

// Every layer point, column by column, by the one insertion mechanism; vertexOf gets their ids.
void insertPoints(Domain& domain, const LayerPlan& plan, LayerMeshResult& result, ProgressTicker& ticker) {
  Mesh& mesh = domain.mesh;
  Inserter inserter(mesh, SwapCriterion::MinMax);
  result.vertexOf.resize(plan.walls.size());
  for (std::size_t w = 0; w < plan.walls.size(); ++w) {
    const WallLayerPlan& wall = plan.walls[w];
    result.vertexOf[w].resize(wall.columns.size());
    for (std::uint32_t c = 0; c < wall.columns.size(); ++c) {
      std::vector<VertexId>& ids = result.vertexOf[w][c];
      ids.push_back(wall.columns[c].wall);
      TriangleId hint = mesh.vertexTriangle(wall.columns[c].wall);
      for (std::uint32_t j = 1; j <= wall.columns[c].layers; ++j) {
        const Point2 p = plan.point(mesh, wall, {c, j});
        const Location where = inserter.locate(p, hint);
        const bool onCurve =
            where.kind == Location::Kind::OnEdge && mesh.isConstrained(where.triangle, where.index);
        if (where.kind == Location::Kind::OnVertex || where.kind == Location::Kind::Outside || onCurve ||
            !mesh.isCell(where.triangle))
          throw std::logic_error("a boundary-layer point is outside the domain or on a curve");
        const Inserter::Result r = inserter.insertAt(p, where);
        ids.push_back(r.vertex);
        hint = r.triangle;
        ticker.tick(++result.pointsInserted);
      }
    }
  }
}

VertexId vertexAt(const LayerMeshResult& r, std::size_t w, const LayerNode& n) {
  return r.vertexOf[w][n.column][n.level];
}

// The triangle left of u -> w.
TriangleId leftOf(const Mesh& mesh, VertexId u, VertexId w) {
  const EdgeRef e = findEdge(mesh, u, w);
  if (!e.found()) throw std::logic_error("a boundary-layer edge is missing after its recovery");
  return e.triangle;
}

}  // namespace

LayerMeshResult insertLayers(Domain& domain, const LayerPlan& plan, SwapCriterion outerCriterion,
                             ProgressObserver* observer) {
  std::vector<std::pair<std::size_t, LayerCell>> cells;
  for (std::size_t w = 0; w < plan.walls.size(); ++w)
    for (std::uint32_t a = 0; a < plan.walls[w].columns.size(); ++a)
      forEachRegionCell(plan.walls[w], a, [&](const LayerCell& cell) { cells.push_back({w, cell}); });
  std::size_t points = 0;
  for (const WallLayerPlan& wall : plan.walls)
    for (const LayerColumn& c : wall.columns) points += c.layers;
  // The work: each point, then each cell's sides; about a hundred reports whatever the size.
  const std::size_t total = points + cells.size();
  ProgressTicker ticker(observer, kLayerInsertStage, total, std::max<std::size_t>(1, total / 128));

  LayerMeshResult result;
  insertPoints(domain, plan, result, ticker);
  Mesh& mesh = domain.mesh;

  // Recover every side of every cell (a quadrilateral's four, a triangle's three).
  std::vector<VertexPair> made;
  std::size_t done = points;
  for (const auto& [w, cell] : cells) {
    for (int k = 0; k < cell.count; ++k) {
      const std::vector<VertexPair> m = recoverConstrainedEdge(
          mesh, vertexAt(result, w, cell.corner[k]), vertexAt(result, w, cell.corner[(k + 1) % cell.count]));
      made.insert(made.end(), m.begin(), m.end());
    }
    ticker.tick(++done);
  }

  // The layer's triangles as they stand now: those left of each cell's first side, and for a
  // quadrilateral left of its third too.
  std::vector<TriangleId> layer;
  for (const auto& [w, cell] : cells) {
    layer.push_back(leftOf(mesh, vertexAt(result, w, cell.corner[0]), vertexAt(result, w, cell.corner[1])));
    if (cell.count == 4)
      layer.push_back(leftOf(mesh, vertexAt(result, w, cell.corner[2]), vertexAt(result, w, cell.corner[3])));
  }
  std::vector<TriangleId> sorted = layer;
  std::sort(sorted.begin(), sorted.end());
  const auto inLayer = [&](TriangleId t) { return std::binary_search(sorted.begin(), sorted.end(), t); };

  // The recovery's new edges outside the layer go back to the outer criterion; the diagonals to MinMax.
  std::vector<std::pair<TriangleId, int>> outer, diagonals;
  for (const VertexPair& e : made)
    if (const EdgeRef r = findEdge(mesh, e.first, e.second);
        r.found() && !mesh.isConstrained(r.triangle, r.index) && !inLayer(r.triangle) &&
        !inLayer(mesh.triangle(r.triangle).n[r.index]))
      outer.push_back({r.triangle, r.index});
  Inserter(mesh, outerCriterion).optimiseEdges(std::move(outer));
  for (const auto& [w, cell] : cells) {
    if (cell.count != 4) continue;
    const TriangleId t =
        leftOf(mesh, vertexAt(result, w, cell.corner[0]), vertexAt(result, w, cell.corner[1]));
    for (int i = 0; i < 3; ++i)
      if (!mesh.isConstrained(t, i)) diagonals.push_back({t, i});
  }
  Inserter(mesh, SwapCriterion::MinMax).optimiseEdges(std::move(diagonals));

  for (const auto& [w, cell] : cells) {
    std::vector<TriangleId> ts{
        leftOf(mesh, vertexAt(result, w, cell.corner[0]), vertexAt(result, w, cell.corner[1]))};
    if (cell.count == 4)
      ts.push_back(leftOf(mesh, vertexAt(result, w, cell.corner[2]), vertexAt(result, w, cell.corner[3])));
    for (const TriangleId t : ts) {
      std::array<VertexId, 3> key = mesh.triangle(t).v;
      for (const VertexId v : key) {
        bool corner = false;
        for (int k = 0; k < cell.count; ++k) corner = corner || vertexAt(result, w, cell.corner[k]) == v;
        if (!corner) throw std::logic_error("a vertex lies inside a boundary-layer cell");
      }
      std::sort(key.begin(), key.end());
      result.cells.cells.push_back(key);
    }
  }
  std::sort(result.cells.cells.begin(), result.cells.cells.end());
  ticker.finish();
  return result;
}

}  // namespace harley
