// The level-of-detail copy (issue 16): our vertex clustering (render/VertexClustering, what
// render/InteractionLod draws while the camera moves) against VTK 9.1's vtkBinnedDecimation, which also
// keeps point and cell data, on 10^6-cell meshes (the unit square with uniform random interior points, and
// a graded one with the points in Gaussian blobs). Both run on the same grid of bins (ours chooses it for
// the target, then vtkBinnedDecimation gets the same divisions over the same bounds, the unit square) in each
// of its point modes; each is timed (best of 5) and its output counted, and the copy's quality as a picture
// is measured by drawing it into a raster of 1000 x 1000 pixel centres over the square: the share of pixels
// the copy leaves uncovered (holes) or covers twice or more (overlaps, which z-fight), the triangles turned
// over, and the RMS error of the point field f = sin(6x) cos(5y) interpolated on the copy against f itself
// (its values are carried as point data, as the studio's fields are). Run by hand in Release (figures in
// docs/performance.md); not a CTest test. Arguments: cells (10^6), target cells (100 000).
#include <vtkBinnedDecimation.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkLogger.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMP.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "BenchSupport.h"
#include "domain/DomainTriangulation.h"
#include "render/VertexClustering.h"
#include "support/Generators.h"
#include "vtk/MeshToVtk.h"

using namespace harley;
using namespace harley::ui;

namespace {

using Clock = std::chrono::steady_clock;

double field(double x, double y) { return std::sin(6.0 * x) * std::cos(5.0 * y); }

// The mesh as the view holds it (points, triangles, the measures as cell data) with f as point data.
vtkSmartPointer<vtkPolyData> withField(const Mesh& mesh) {
  vtkSmartPointer<vtkPolyData> poly = vtkio::meshToPolyData(mesh, true);
  vtkNew<vtkDoubleArray> f;
  f->SetName("f");
  f->SetNumberOfValues(poly->GetNumberOfPoints());
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
    double p[3];
    poly->GetPoint(i, p);
    f->SetValue(i, field(p[0], p[1]));
  }
  poly->GetPointData()->SetScalars(f);
  return poly;
}

struct Quality {
  double holes = 0, overlaps = 0;  // shares of the pixels
  long long flipped = 0;
  long long duplicates = 0;  // triangles on the same three points as an earlier one
  double fieldRms = 0;
  bool hasField = false;
};

// Draws the copy's triangles into an n x n raster of pixel centres over [0, 1]^2.
Quality qualityOf(vtkPolyData* copy, int n = 1000) {
  std::vector<unsigned char> cover(std::size_t(n) * n, 0);
  std::vector<double> value(std::size_t(n) * n, 0.0);
  vtkDataArray* f = copy->GetPointData()->GetArray("f");
  Quality q;
  q.hasField = f != nullptr;
  vtkCellArray* polys = copy->GetPolys();
  const vtkIdType cells = polys->GetNumberOfCells();
  vtkNew<vtkIdList> ids;
  std::set<std::array<vtkIdType, 3>> triples;
  for (vtkIdType c = 0; c < cells; ++c) {
    polys->GetCellAtId(c, ids);
    if (ids->GetNumberOfIds() != 3) continue;
    std::array<vtkIdType, 3> triple{ids->GetId(0), ids->GetId(1), ids->GetId(2)};
    std::sort(triple.begin(), triple.end());
    q.duplicates += !triples.insert(triple).second;
    double a[3], b[3], d[3];
    copy->GetPoint(ids->GetId(0), a);
    copy->GetPoint(ids->GetId(1), b);
    copy->GetPoint(ids->GetId(2), d);
    const double area2 = (b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]);
    if (area2 < 0) ++q.flipped;
    if (area2 == 0) continue;
    const double fa = f ? f->GetComponent(ids->GetId(0), 0) : 0,
                 fb = f ? f->GetComponent(ids->GetId(1), 0) : 0,
                 fd = f ? f->GetComponent(ids->GetId(2), 0) : 0;
    const double xmin = std::min({a[0], b[0], d[0]}), xmax = std::max({a[0], b[0], d[0]});
    const double ymin = std::min({a[1], b[1], d[1]}), ymax = std::max({a[1], b[1], d[1]});
    const int i0 = std::max(0, int(std::ceil(xmin * n - 0.5))),
              i1 = std::min(n - 1, int(std::floor(xmax * n - 0.5)));
    const int j0 = std::max(0, int(std::ceil(ymin * n - 0.5))),
              j1 = std::min(n - 1, int(std::floor(ymax * n - 0.5)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double x = (i + 0.5) / n, y = (j + 0.5) / n;
        // Barycentric coordinates; a pixel centre on an edge goes to one side only (half-open).
        const double l1 = ((x - a[0]) * (d[1] - a[1]) - (y - a[1]) * (d[0] - a[0])) / area2;
        const double l2 = ((b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0])) / area2;
        const double l0 = 1.0 - l1 - l2;
        if (l0 < 0 || l1 < 0 || l2 < 0 || l1 == 0 || l2 == 0) continue;
        const std::size_t k = std::size_t(j) * n + i;
        if (cover[k] < 255) ++cover[k];
        value[k] = l0 * fa + l1 * fb + l2 * fd;
      }
  }
  long long holes = 0, overlaps = 0, once = 0;
  double sq = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::size_t k = std::size_t(j) * n + i;
      holes += cover[k] == 0;
      overlaps += cover[k] > 1;
      if (cover[k] == 1) {
        ++once;
        const double e = value[k] - field((i + 0.5) / n, (j + 0.5) / n);
        sq += e * e;
      }
    }
  q.holes = double(holes) / (double(n) * n);
  q.overlaps = double(overlaps) / (double(n) * n);
  q.fieldRms = once ? std::sqrt(sq / double(once)) : 0.0;
  return q;
}

// The best of `runs` times of `make`, and its last output.
vtkSmartPointer<vtkPolyData> timed(const std::function<vtkSmartPointer<vtkPolyData>()>& make, double& best,
                                   int runs = 5) {
  vtkSmartPointer<vtkPolyData> out;
  best = 1e300;
  for (int r = 0; r < runs; ++r) {
    const auto start = Clock::now();
    out = make();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - start).count());
  }
  return out;
}

void report(const char* name, double seconds, vtkPolyData* out) {
  const Quality q = qualityOf(out);
  std::printf(
      "  %-50s %8.1f ms  %8lld points %8lld cells  holes %6.3f%%  overlaps %6.3f%%  flipped %6lld  "
      "duplicates %5lld  ",
      name, 1000.0 * seconds, (long long)out->GetNumberOfPoints(), (long long)out->GetNumberOfPolys(),
      100.0 * q.holes, 100.0 * q.overlaps, q.flipped, q.duplicates);
  if (q.hasField)
    std::printf("field RMS %.5f", q.fieldRms);
  else
    std::printf("field lost");
  std::printf("  cell arrays %d\n", out->GetCellData()->GetNumberOfArrays());
}

void compare(const char* title, const Mesh& mesh, long long target) {
  vtkSmartPointer<vtkPolyData> input = withField(mesh);
  std::printf("%s: %lld cells, %lld points; target %lld cells\n", title, (long long)input->GetNumberOfPolys(),
              (long long)input->GetNumberOfPoints(), target);
  const Quality full = qualityOf(input);
  std::printf(
      "  %-34s %8s     %8lld points %8lld cells  holes %6.3f%%  overlaps %6.3f%%  flipped %6lld  field RMS "
      "%.5f\n",
      "(the full mesh)", "", (long long)input->GetNumberOfPoints(), (long long)input->GetNumberOfPolys(),
      100.0 * full.holes, 100.0 * full.overlaps, full.flipped, full.fieldRms);

  ClusterGrid grid;
  double seconds = 0;
  vtkSmartPointer<vtkPolyData> ours = timed([&] { return clusterToTarget(input, target, &grid); }, seconds);
  std::printf("  (bins %d x %d)\n", grid.nx, grid.ny);
  report("ours (clusterToTarget)", seconds, ours);
  ours = timed([&] { return clusterVertices(input, grid); }, seconds);
  report("ours (clusterVertices, that grid)", seconds, ours);

  const struct {
    int mode;
    const char* name;
  } modes[] = {{vtkBinnedDecimation::INPUT_POINTS, "vtkBinnedDecimation INPUT_POINTS"},
               {vtkBinnedDecimation::BIN_POINTS, "vtkBinnedDecimation BIN_POINTS"},
               {vtkBinnedDecimation::BIN_CENTERS, "vtkBinnedDecimation BIN_CENTERS"},
               {vtkBinnedDecimation::BIN_AVERAGES, "vtkBinnedDecimation BIN_AVERAGES"}};
  for (const auto& m : modes) {
    vtkSmartPointer<vtkPolyData> vtk = timed(
        [&] {
          vtkNew<vtkBinnedDecimation> decimate;
          decimate->SetInputData(input);
          decimate->AutoAdjustNumberOfDivisionsOff();
          // Our grid's bins exactly (SetNumberOfDivisions(nx, ny, 1) on this flat input gives fewer: 24 x
          // 24 when asked for 70 x 70).
          decimate->SetDivisionOrigin(grid.x0, grid.y0, -0.5);
          decimate->SetDivisionSpacing(grid.size, grid.size, 1.0);
          decimate->SetPointGenerationMode(m.mode);
          decimate->ProducePointDataOn();
          decimate->ProduceCellDataOn();
          decimate->Update();
          vtkSmartPointer<vtkPolyData> out = decimate->GetOutput();
          return out;
        },
        seconds);
    report(m.name, seconds, vtk);
  }
}

}  // namespace

int main(int argc, char** argv) {
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_WARNING);  // vtkBinnedDecimation logs its bins
  // vtkBinnedDecimation is threaded with vtkSMPTools (its default backend: all cores unless
  // VTK_SMP_MAX_THREADS says otherwise); ours runs on one thread.
  const char* maxThreads = std::getenv("VTK_SMP_MAX_THREADS");
  std::printf("VTK's default SMP backend %s, VTK_SMP_MAX_THREADS %s\n", VTK_SMP_BACKEND,
              maxThreads ? maxThreads : "unset");
  const std::size_t cells = argc > 1 ? std::size_t(std::atof(argv[1])) : 1000000;
  const long long target = argc > 2 ? std::atoll(argv[2]) : 100000;
  {
    std::mt19937_64 rng(2026);
    const Domain uniform = bench::randomSquareDomain(cells, rng);
    compare("uniform square", uniform.mesh, target);
  }
  {
    const std::vector<Point2> points = test::gaussianClusters(cells / 2, 8, 0.08, 2026);
    std::vector<Point2> inside;
    for (const Point2& p : points)
      if (p.x > 0.0 && p.x < 1.0 && p.y > 0.0 && p.y < 1.0) inside.push_back(p);
    const Domain graded = triangulateDomain({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, {true}, inside, {});
    compare("graded square (8 Gaussian blobs)", graded.mesh, target);
  }
  return 0;
}
