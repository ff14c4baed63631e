#pragma once
/// \file LayerPlan.h
/// Where a boundary layer's points go, before any is inserted (issue 19): per wall curve a closed ring of
/// columns, each a wall vertex, a straight unit normal into the domain and a number of layers, layer point
/// j at base + normal * offset(j) with offset(j) = y0 (1 + r + ... + r^(j-1)), so that layer j (0-based)
/// is exactly y0 r^j high. Several columns share a wall vertex at a convex corner (the fan). Between two
/// neighbouring columns lies a region of cells (`forEachRegionCell`): quadrilaterals level by level, a
/// triangle at a fan's base, and a fan of triangles where one column stops below the other.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "geometry/Point.h"
#include "mesh/Mesh.h"

namespace harley {

/// The progress stages of a boundary layer: its planning's rounds, then its points and cells put in.
inline constexpr const char* kLayerPlanStage = "Planning the boundary layer";
inline constexpr const char* kLayerInsertStage = "Boundary layer";

/// Why a column stopped where it did (the first rule that held it).
enum class LayerStop : std::uint8_t {
  Requested,  ///< the number of layers or the thickness asked for
  OuterSize,  ///< its next layer would be as high as the outer field's size there: the layer blends in
  Gap,        ///< its next layer would take more than its share of the gap to the curve ahead
  Fold,       ///< its next layer would fold a cell (exact orientation)
  Collision,  ///< its next layer would cross or touch another front or a curve, or hold a point (exact)
  Neighbour,  ///< held to one layer more than a neighbour, so that the front steps gently
};

/// "requested", "outer size", "gap", "fold", "collision", "neighbour".
const char* layerStopName(LayerStop stop);

struct LayerColumn {
  VertexId wall = kNoId;  ///< the wall vertex it grows from (level 0)
  Point2 normal;          ///< unit, into the domain
  std::size_t layers = 0;
  LayerStop stop = LayerStop::Requested;
  bool fan = false;  ///< one of several columns at a convex corner
};

struct WallLayerPlan {
  std::size_t curve = 0;             ///< index into the domain's curves
  std::vector<LayerColumn> columns;  ///< in the curve's order, a closed ring
};

/// A node of the layer: level 0 is the column's wall vertex.
struct LayerNode {
  std::uint32_t column = 0;
  std::uint32_t level = 0;
};

/// One cell of a region, counter-clockwise (3 or 4 corners); a quadrilateral's diagonal is left to MinMax.
/// `cut` is what a column keeps when the cell must go: its layers become at most cut[0] on column
/// `cutColumn[0]` (and cut[1] on cutColumn[1] when cutCount is 2).
struct LayerCell {
  std::array<LayerNode, 4> corner{};
  int count = 0;
  std::array<std::uint32_t, 2> cutColumn{};
  std::array<std::uint32_t, 2> cut{};
  int cutCount = 0;
};

struct LayerPlan {
  double firstHeight = 0.0;
  double growth = 1.0;
  /// offset[j]: the distance of layer point j from its wall point (offset[0] = 0).
  std::vector<double> offset;
  std::vector<WallLayerPlan> walls;

  Point2 point(const Mesh& mesh, const WallLayerPlan& wall, const LayerNode& n) const {
    const LayerColumn& c = wall.columns[n.column];
    const Point2& b = mesh.point(c.wall);
    return n.level == 0 ? b : Point2{b.x + c.normal.x * offset[n.level], b.y + c.normal.y * offset[n.level]};
  }
};

/// Calls visit(cell) for each cell between column a and the next one (a + 1, round the ring) of `wall`.
template <class Visit>
void forEachRegionCell(const WallLayerPlan& wall, std::uint32_t a, Visit&& visit) {
  const std::uint32_t b = static_cast<std::uint32_t>((a + 1) % wall.columns.size());
  const std::uint32_t n = static_cast<std::uint32_t>(wall.columns[a].layers);
  const std::uint32_t m = static_cast<std::uint32_t>(wall.columns[b].layers);
  const bool shared = wall.columns[a].wall == wall.columns[b].wall;
  const std::uint32_t low = n < m ? n : m;
  std::uint32_t first = 0;
  if (shared) {
    if (low == 0) return;
    LayerCell c;
    c.corner = {LayerNode{a, 0}, LayerNode{b, 1}, LayerNode{a, 1}, LayerNode{}};
    c.count = 3;
    c.cutColumn = {a, b};
    c.cut = {0, 0};
    c.cutCount = 2;
    visit(c);
    first = 1;
  }
  for (std::uint32_t j = first; j < low; ++j) {
    LayerCell c;
    c.corner = {LayerNode{a, j}, LayerNode{b, j}, LayerNode{b, j + 1}, LayerNode{a, j + 1}};
    c.count = 4;
    c.cutColumn = {a, b};
    c.cut = {j, j};
    c.cutCount = 2;
    visit(c);
  }
  for (std::uint32_t j = low; j < n; ++j) {  // column a goes on alone: a fan round b's top
    LayerCell c;
    c.corner = {LayerNode{b, m}, LayerNode{a, j + 1}, LayerNode{a, j}, LayerNode{}};
    c.count = 3;
    c.cutColumn = {a, a};
    c.cut = {j, j};
    c.cutCount = 1;
    visit(c);
  }
  for (std::uint32_t j = low; j < m; ++j) {  // column b goes on alone: a fan round a's top
    LayerCell c;
    c.corner = {LayerNode{a, n}, LayerNode{b, j}, LayerNode{b, j + 1}, LayerNode{}};
    c.count = 3;
    c.cutColumn = {b, b};
    c.cut = {j, j};
    c.cutCount = 1;
    visit(c);
  }
}

}  // namespace harley
