#include "render/VertexClustering.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>
#include <vector>

namespace harley::ui {

std::int64_t ClusterGrid::binOf(double x, double y) const {
  const auto index = [&](double v, double origin, int n) {
    const double f = std::floor((v - origin) / size);
    return f < 0.0 ? 0 : f >= n ? n - 1 : int(f);
  };
  return std::int64_t(index(x, x0, nx)) + std::int64_t(nx) * index(y, y0, ny);
}

ClusterGrid clusterGridFor(vtkPolyData* input, double bins) {
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  vtkPoints* points = input->GetPoints();
  vtkCellArray* polys = input->GetPolys();
  if (points && polys) {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c) {
      polys->GetCellAtId(c, n, ids);
      for (vtkIdType k = 0; k < n; ++k) {
        double p[3];
        points->GetPoint(ids[k], p);
        xmin = std::min(xmin, p[0]);
        xmax = std::max(xmax, p[0]);
        ymin = std::min(ymin, p[1]);
        ymax = std::max(ymax, p[1]);
      }
    }
  }
  ClusterGrid grid;
  if (!(xmax >= xmin && ymax >= ymin)) return grid;
  const double w = xmax - xmin, h = ymax - ymin;
  bins = std::max(1.0, bins);
  // Square bins of about w h / bins each; a box flat in one direction is a row of bins along the other.
  double size = w > 0.0 && h > 0.0 ? std::sqrt(w * h / bins) : std::max(w, h) / bins;
  if (!(size > 0.0)) size = 1.0;
  grid.x0 = xmin;
  grid.y0 = ymin;
  grid.size = size;
  grid.nx = int(std::clamp(std::ceil(w / size), 1.0, 1e6));
  grid.ny = int(std::clamp(std::ceil(h / size), 1.0, 1e6));
  return grid;
}

vtkSmartPointer<vtkPolyData> clusterVertices(vtkPolyData* input, const ClusterGrid& grid) {
  auto output = vtkSmartPointer<vtkPolyData>::New();
  vtkPoints* points = input->GetPoints();
  vtkCellArray* polys = input->GetPolys();
  auto outPoints = vtkSmartPointer<vtkPoints>::New();
  outPoints->SetDataTypeToDouble();
  auto outPolys = vtkSmartPointer<vtkCellArray>::New();
  output->SetPoints(outPoints);
  output->SetPolys(outPolys);
  if (!points || !polys) return output;
  const vtkIdType pointCount = points->GetNumberOfPoints();
  const vtkIdType cellCount = polys->GetNumberOfCells();

  // The bin of every corner of a cell (-1: a point of no cell), and each bin's mean.
  std::vector<std::int64_t> binOf(std::size_t(pointCount), -1);
  const std::size_t binCount = std::size_t(grid.binCount());
  std::vector<double> sumX(binCount, 0.0), sumY(binCount, 0.0);
  std::vector<std::int32_t> members(binCount, 0);
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  for (vtkIdType c = 0; c < cellCount; ++c) {
    polys->GetCellAtId(c, n, ids);
    for (vtkIdType k = 0; k < n; ++k) {
      std::int64_t& bin = binOf[std::size_t(ids[k])];
      if (bin >= 0) continue;
      double p[3];
      points->GetPoint(ids[k], p);
      bin = grid.binOf(p[0], p[1]);
      sumX[std::size_t(bin)] += p[0];
      sumY[std::size_t(bin)] += p[1];
      ++members[std::size_t(bin)];
    }
  }
  // Each bin's representative: its point nearest the mean (the lowest id among equals).
  std::vector<vtkIdType> representative(binCount, -1);
  std::vector<double> best(binCount, std::numeric_limits<double>::infinity());
  for (vtkIdType v = 0; v < pointCount; ++v) {
    const std::int64_t bin = binOf[std::size_t(v)];
    if (bin < 0) continue;
    const std::size_t b = std::size_t(bin);
    double p[3];
    points->GetPoint(v, p);
    const double dx = p[0] - sumX[b] / members[b], dy = p[1] - sumY[b] / members[b];
    const double d = dx * dx + dy * dy;
    if (d < best[b]) {
      best[b] = d;
      representative[b] = v;
    }
  }
  std::vector<double>().swap(sumX);
  std::vector<double>().swap(sumY);
  std::vector<std::int32_t>().swap(members);

  // The surviving triangles, one per set of three bins.
  vtkPointData* inPointData = input->GetPointData();
  vtkCellData* inCellData = input->GetCellData();
  vtkPointData* outPointData = output->GetPointData();
  vtkCellData* outCellData = output->GetCellData();
  outPointData->CopyAllocate(inPointData);
  outCellData->CopyAllocate(inCellData);
  std::vector<vtkIdType> outId(binCount, -1);
  std::unordered_set<std::uint64_t> seen;
  const auto pointFor = [&](std::int64_t bin) {
    vtkIdType& id = outId[std::size_t(bin)];
    if (id < 0) {
      const vtkIdType v = representative[std::size_t(bin)];
      double p[3];
      points->GetPoint(v, p);
      id = outPoints->InsertNextPoint(p);
      outPointData->CopyData(inPointData, v, id);
    }
    return id;
  };
  for (vtkIdType c = 0; c < cellCount; ++c) {
    polys->GetCellAtId(c, n, ids);
    if (n != 3) continue;
    std::int64_t b[3] = {binOf[std::size_t(ids[0])], binOf[std::size_t(ids[1])], binOf[std::size_t(ids[2])]};
    if (b[0] == b[1] || b[1] == b[2] || b[0] == b[2]) continue;
    std::int64_t s[3] = {b[0], b[1], b[2]};
    std::sort(s, s + 3);
    // Bins are numbered below 2^21 per coordinate of the key when there are fewer than 2^21 of them; with
    // more, a hash of the three (a collision only drops a triangle of a picture in motion).
    const std::uint64_t key =
        binCount < (std::size_t(1) << 21)
            ? (std::uint64_t(s[0]) << 42) | (std::uint64_t(s[1]) << 21) | std::uint64_t(s[2])
            : (std::uint64_t(s[0]) * 0x9E3779B97F4A7C15ull) ^ (std::uint64_t(s[1]) * 0xC2B2AE3D27D4EB4Full) ^
                  std::uint64_t(s[2]);
    if (!seen.insert(key).second) continue;
    // Corners in the input's order, so the orientation is the input cell's where it survives unfolded.
    const vtkIdType corners[3] = {pointFor(b[0]), pointFor(b[1]), pointFor(b[2])};
    const vtkIdType id = outPolys->InsertNextCell(3, corners);
    outCellData->CopyData(inCellData, c, id);
  }
  outPointData->Squeeze();
  outCellData->Squeeze();
  return output;
}

vtkSmartPointer<vtkPolyData> clusterToTarget(vtkPolyData* input, long long targetCells,
                                             ClusterGrid* gridOut) {
  const long long target = std::max(1LL, targetCells);
  double bins = double(target) / kCellsPerBin;
  ClusterGrid grid = clusterGridFor(input, bins);
  vtkSmartPointer<vtkPolyData> lod = clusterVertices(input, grid);
  for (int attempt = 0; attempt < 4 && lod->GetNumberOfPolys() > target; ++attempt) {
    // Triangles scale with the bins: aim 5% under the target.
    bins *= 0.95 * double(target) / double(lod->GetNumberOfPolys());
    grid = clusterGridFor(input, bins);
    lod = clusterVertices(input, grid);
  }
  if (gridOut) *gridOut = grid;
  return lod;
}

}  // namespace harley::ui
