#pragma once
/// \file Picking.h
/// What a click on the mesh picks, as data (no widgets): the cell under the point, its nearest corner and
/// nearest edge, the curve they lie on, with the ids the exported grid gives them (gridFromDomain's
/// numbering: curve points first, curve by curve, then the other vertices of cells in mesh order; cells in
/// slot order; all 1-based as in the grid file), the cell's angles, aspect ratio and area, and the solution's
/// values at the vertex. The properties panel shows it.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "model/Document.h"
#include "solution/FlowState.h"

namespace harley::ui {

struct PickResult {
  Point2 at;
  bool inCell = false;
  // The cell (when inCell).
  TriangleId slot = kNoId;
  std::size_t cellId = 0;                  ///< 1-based, as in the exported grid
  std::array<VertexId, 3> corners{};       ///< mesh ids, counter-clockwise
  std::array<std::size_t, 3> cornerIds{};  ///< grid ids (1-based)
  std::array<double, 3> angles{};          ///< at each corner, degrees
  double aspectRatio = 0.0, area = 0.0;
  std::uint32_t part = kNoId;  ///< the cell's part (0-based, as the Partition panel numbers them), or kNoId
  std::size_t parts = 0;       ///< how many parts the document's partition has (0: none)
  // The vertex: the cell's corner nearest to the point (or the nearest vertex of any cell outside cells).
  VertexId vertex = kNoId;   ///< mesh id
  std::size_t vertexId = 0;  ///< grid id (1-based); 0 when the vertex is in no cell
  Point2 vertexPoint;
  std::uint32_t vertexCurve = kNoId;  ///< 0-based curve the vertex is a point of, or kNoId
  std::optional<Conserved> vertexSolution;
  double gamma = kDefaultGamma;
  // The cell's edge nearest to the point (when inCell): mesh and grid ids, whether a boundary segment.
  std::array<VertexId, 2> edge{kNoId, kNoId};
  std::array<std::size_t, 2> edgeIds{};
  double edgeLength = 0.0;
  std::uint32_t edgeCurve = kNoId;  ///< the curve the edge is a segment of, or kNoId
};

/// The number (0-based) of cell t among the mesh's cells in slot order, as the exported grid numbers cells.
std::size_t cellNumber(const Mesh& mesh, TriangleId t);

/// The grid id (1-based) of every mesh vertex as the exported grid numbers them (0 for a vertex of no
/// cell). A point cloud's grid (gridFromMesh) numbers its hull first; its mesh order is reported instead.
std::vector<std::size_t> gridVertexIds(const DocumentView& snapshot);

/// What a click at `at` picks (inCell false outside every cell; the nearest vertex is still reported).
PickResult pick(const DocumentView& snapshot, const Point2& at);

}  // namespace harley::ui
