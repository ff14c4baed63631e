#include "model/PartitionState.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "mesh/GridConversion.h"
#include "pipeline/GridOutput.h"
#include "util/Errors.h"

namespace harley::ui {

std::optional<PartitionMethod> partitionMethodNamed(const std::string& v) {
  if (v == "1" || v == "coordinate") return PartitionMethod::CoordinateBisection;
  if (v == "2" || v == "cuthill-mckee") return PartitionMethod::CuthillMcKee;
  if (v == "3" || v == "spectral") return PartitionMethod::Spectral;
  if (v == "4" || v == "metis") return PartitionMethod::Metis;
  return std::nullopt;
}

const char* partitionMethodTitle(PartitionMethod method) {
  switch (method) {
    case PartitionMethod::CoordinateBisection:
      return "Coordinate bisection";
    case PartitionMethod::CuthillMcKee:
      return "Cuthill-McKee";
    case PartitionMethod::Spectral:
      return "Spectral";
    case PartitionMethod::Metis:
      return "METIS";
  }
  return "";
}

std::uint32_t colourParts(std::uint32_t partCount, std::span<const Exchange> exchanges,
                          std::vector<std::uint32_t>& colourOfPart) {
  std::vector<std::vector<std::uint32_t>> adjacent(partCount);
  for (const Exchange& e : exchanges) {
    if (e.a >= partCount || e.b >= partCount || e.a == e.b) continue;
    adjacent[e.a].push_back(e.b);
    adjacent[e.b].push_back(e.a);
  }
  // Welsh-Powell: the parts with most neighbours first, each the smallest colour no neighbour has yet.
  std::vector<std::uint32_t> order(partCount);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return adjacent[a].size() > adjacent[b].size(); });
  colourOfPart.assign(partCount, kNoId);
  std::uint32_t count = 0;
  std::vector<char> taken;
  for (const std::uint32_t p : order) {
    taken.assign(adjacent[p].size() + 1, 0);
    for (const std::uint32_t q : adjacent[p])
      if (colourOfPart[q] < taken.size()) taken[colourOfPart[q]] = 1;
    std::uint32_t c = 0;
    while (taken[c]) ++c;
    colourOfPart[p] = c;
    count = std::max(count, c + 1);
  }
  return count;
}

std::vector<std::array<double, 3>> categoricalPalette(std::uint32_t count) {
  // Well separated at a glance, none near the view's black lines or its grey "no value".
  static constexpr std::array<std::array<double, 3>, 10> kBase = {{
      {0.90, 0.30, 0.25},  // red
      {0.25, 0.55, 0.90},  // blue
      {0.35, 0.75, 0.30},  // green
      {0.98, 0.75, 0.20},  // yellow
      {0.60, 0.35, 0.80},  // purple
      {0.20, 0.80, 0.80},  // cyan
      {0.95, 0.55, 0.75},  // pink
      {0.65, 0.45, 0.25},  // brown
      {0.70, 0.90, 0.45},  // lime
      {0.98, 0.55, 0.15},  // orange
  }};
  std::vector<std::array<double, 3>> out;
  for (std::uint32_t k = 0; k < count; ++k) {
    if (k < kBase.size()) {
      out.push_back(kBase[k]);
      continue;
    }
    const double h = std::fmod(0.11 + k * 0.618033988749895, 1.0) * 6.0;
    const double s = k % 2 ? 0.55 : 0.85, v = k % 3 ? 0.95 : 0.75;
    const int i = int(h);
    const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    switch (i % 6) {
      case 0:
        out.push_back({v, t, p});
        break;
      case 1:
        out.push_back({q, v, p});
        break;
      case 2:
        out.push_back({p, v, t});
        break;
      case 3:
        out.push_back({p, q, v});
        break;
      case 4:
        out.push_back({t, p, v});
        break;
      default:
        out.push_back({v, p, q});
        break;
    }
  }
  return out;
}

PartitionState partitionMesh(const Domain& domain, const PartitionRequest& request,
                             ProgressObserver* observer) {
  if (domain.mesh.triangleSlotCount() == 0) throw ImpossibleRequest("there is no mesh to partition");
  const Mesh* mesh = &domain.mesh;
  PartitionState s;
  s.request = request;
  pipeline::GridOutcome grid = pipeline::gridOf(domain);
  s.grid = std::move(grid.grid);
  s.meshVertexOfGridPoint = std::move(grid.meshVertexOfGridPoint);
  if (request.dimension < 0 || request.dimension > kMaxPartitionDimension)
    throw ImpossibleRequest("the dimension of coloring is a whole number from 0 to " +
                            std::to_string(kMaxPartitionDimension));
  const std::uint64_t parts = std::uint64_t(1) << request.dimension;
  if (parts > s.grid.cellCount)
    throw ImpossibleRequest("cannot split " + std::to_string(s.grid.cellCount) + " cells into " +
                            std::to_string(parts) + " parts (dimension " + std::to_string(request.dimension) +
                            ")");
  PartitionOptions options;
  options.dimension = request.dimension;
  options.method = request.method;
  options.balance = request.balance;
  options.refineCut = request.refineCut && request.method != PartitionMethod::Metis;
  options.axis = request.axis;
  options.cuthillMcKeeSplit = request.cuthillMcKeeSplit;
  options.metisScheme = request.metisScheme;
  options.spectralSolver = request.spectralSolver;
  options.keepFiedlerVectors = true;
  options.progress = observer;
  s.result = partitionGrid(s.grid, options);

  // The grid's cells are the mesh's cells in slot order (gridFromDomain).
  s.partOfSlot.assign(mesh->triangleSlotCount(), kNoId);
  for (TriangleId t = 0; t < mesh->triangleSlotCount(); ++t)
    if (mesh->isCell(t)) {
      s.partOfSlot[t] = s.result.part[s.slotOfCell.size()];
      s.slotOfCell.push_back(t);
    }

  const std::vector<std::array<VertexId, 3>> corners = gridCellCorners(s.grid);
  s.communication = communicationGraph(corners, s.grid.points.size(), s.result.part, s.result.partCount);
  s.paletteSize = colourParts(s.result.partCount, s.communication.exchanges, s.colourOfPart);

  // The table: cells, interface vertices (a grid point is on an interface when cells of two parts meet at
  // it), neighbours and their message lengths.
  s.rows.assign(s.result.partCount, {});
  for (std::uint32_t p = 0; p < s.result.partCount; ++p) s.rows[p].cells = s.result.partCells[p];
  std::vector<std::vector<std::uint32_t>> partsAt(s.grid.points.size());
  for (std::size_t c = 0; c < corners.size(); ++c)
    for (const VertexId v : corners[c]) {
      std::vector<std::uint32_t>& at = partsAt[v];
      if (std::find(at.begin(), at.end(), s.result.part[c]) == at.end()) at.push_back(s.result.part[c]);
    }
  for (const std::vector<std::uint32_t>& at : partsAt)
    if (at.size() > 1)
      for (const std::uint32_t p : at) ++s.rows[p].interfaceVertices;
  const std::vector<Exchange>& byPart = s.communication.exchanges;
  for (const Exchange& e : byPart) {
    s.rows[e.a].neighbours.push_back(e.b);
    s.rows[e.a].messageLengths.push_back(e.sharedVertices);
  }
  for (const Exchange& e : byPart) {
    s.rows[e.b].neighbours.push_back(e.a);
    s.rows[e.b].messageLengths.push_back(e.sharedVertices);
  }
  for (PartRow& row : s.rows) {
    std::vector<std::size_t> order(row.neighbours.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(),
              [&](std::size_t x, std::size_t y) { return row.neighbours[x] < row.neighbours[y]; });
    PartRow sorted;
    for (const std::size_t k : order) {
      sorted.neighbours.push_back(row.neighbours[k]);
      sorted.messageLengths.push_back(row.messageLengths[k]);
    }
    row.neighbours = std::move(sorted.neighbours);
    row.messageLengths = std::move(sorted.messageLengths);
  }
  return s;
}

std::vector<double> fiedlerAtVertices(const Mesh& mesh, const PartitionState& state, std::size_t node) {
  if (node >= state.result.bisections.size()) return {};
  const BisectionRecord& b = state.result.bisections[node];
  if (b.fiedlerCells.empty() || b.fiedlerCells.size() != b.fiedlerVector.size()) return {};
  std::vector<double> sum(mesh.vertexCount(), 0.0);
  std::vector<std::uint32_t> count(mesh.vertexCount(), 0);
  for (std::size_t k = 0; k < b.fiedlerCells.size(); ++k) {
    const std::uint32_t cell = b.fiedlerCells[k];
    if (cell >= state.slotOfCell.size()) continue;
    for (const VertexId v : mesh.triangle(state.slotOfCell[cell]).v) {
      sum[v] += b.fiedlerVector[k];
      ++count[v];
    }
  }
  for (std::size_t v = 0; v < sum.size(); ++v)
    sum[v] = count[v] ? sum[v] / count[v] : std::numeric_limits<double>::quiet_NaN();
  return sum;
}

}  // namespace harley::ui
