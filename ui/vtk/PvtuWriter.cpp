#include "vtk/PvtuWriter.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridAlgorithm.h>
#include <vtkXMLPUnstructuredGridWriter.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <stdexcept>

#include "mesh/GridConversion.h"
#include "pipeline/FormatRegistry.h"
#include "quality/CellQuality.h"
#include "util/Errors.h"
#include "vtk/MeshToVtk.h"
#include "vtk/VtuWriter.h"

namespace harley::vtkio {

namespace {

// A grid's cells (the `cells` listed, in that order) as an unstructured grid of the points they use.
// `pointOf` is scratch of the grid's point count, all kNoId; it is left so.
vtkSmartPointer<vtkUnstructuredGrid> piece(const PartitionedGrid& g,
                                           const std::vector<std::array<VertexId, 3>>& corners,
                                           std::span<const std::uint32_t> cells, bool globalIds,
                                           std::vector<VertexId>& pointOf) {
  const Grid& grid = *g.grid;
  std::vector<VertexId> points;  // grid point of each piece point
  vtkNew<vtkCellArray> triangles;
  triangles->AllocateExact(static_cast<vtkIdType>(cells.size()), 3 * static_cast<vtkIdType>(cells.size()));
  for (const std::uint32_t c : cells) {
    vtkIdType ids[3];
    for (int i = 0; i < 3; ++i) {
      const VertexId v = corners[c][i];
      if (pointOf[v] == kNoId) {
        pointOf[v] = static_cast<VertexId>(points.size());
        points.push_back(v);
      }
      ids[i] = pointOf[v];
    }
    triangles->InsertNextCell(3, ids);
  }
  for (const VertexId v : points) pointOf[v] = kNoId;

  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> xyz;
  xyz->SetDataTypeToDouble();
  xyz->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (std::size_t k = 0; k < points.size(); ++k)
    xyz->SetPoint(static_cast<vtkIdType>(k), grid.points[points[k]].x, grid.points[points[k]].y, 0.0);
  ug->SetPoints(xyz);
  ug->SetCells(VTK_TRIANGLE, triangles);

  vtkCellData* cd = ug->GetCellData();
  vtkNew<vtkIntArray> part;
  part->SetName("part");
  part->SetNumberOfValues(static_cast<vtkIdType>(cells.size()));
  for (std::size_t k = 0; k < cells.size(); ++k)
    part->SetValue(static_cast<vtkIdType>(k), static_cast<int>(g.part[cells[k]]));
  cd->AddArray(part);
  cd->SetActiveScalars("part");
  const CellMeasure measures[] = {CellMeasure::MinAngle, CellMeasure::MaxAngle, CellMeasure::AspectRatio,
                                  CellMeasure::Area};
  for (const CellMeasure m : measures) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(measureArrayName(m));
    a->SetNumberOfValues(static_cast<vtkIdType>(cells.size()));
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const Point2 &p = grid.points[corners[cells[k]][0]], &q = grid.points[corners[cells[k]][1]],
                   &r = grid.points[corners[cells[k]][2]];
      double value = 0;
      switch (m) {
        case CellMeasure::MinAngle:
          value = minAngleDegrees(p, q, r);
          break;
        case CellMeasure::MaxAngle:
          value = maxAngleDegrees(p, q, r);
          break;
        case CellMeasure::AspectRatio:
          value = aspectRatio(p, q, r);
          break;
        case CellMeasure::Area:
          value = 0.5 * ((q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x));
          break;
      }
      a->SetValue(static_cast<vtkIdType>(k), value);
    }
    cd->AddArray(a);
  }
  if (!g.cellMeasure.empty()) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(g.measureName.empty() ? "measure" : g.measureName.c_str());
    a->SetNumberOfValues(static_cast<vtkIdType>(cells.size()));
    for (std::size_t k = 0; k < cells.size(); ++k)
      a->SetValue(static_cast<vtkIdType>(k), g.cellMeasure[cells[k]]);
    cd->AddArray(a);
  }
  if (!g.values.empty()) {
    std::vector<Conserved> values(points.size());
    for (std::size_t k = 0; k < points.size(); ++k) values[k] = g.values[points[k]];
    addSolutionPointData(ug->GetPointData(), values, g.gamma);
  }
  if (globalIds) {
    vtkNew<vtkIdTypeArray> cellIds, pointIds;
    cellIds->SetName("GlobalCellId");
    cellIds->SetNumberOfValues(static_cast<vtkIdType>(cells.size()));
    for (std::size_t k = 0; k < cells.size(); ++k) cellIds->SetValue(static_cast<vtkIdType>(k), cells[k]);
    cd->SetGlobalIds(cellIds);
    pointIds->SetName("GlobalPointId");
    pointIds->SetNumberOfValues(static_cast<vtkIdType>(points.size()));
    for (std::size_t k = 0; k < points.size(); ++k) pointIds->SetValue(static_cast<vtkIdType>(k), points[k]);
    ug->GetPointData()->SetGlobalIds(pointIds);
  }
  return ug;
}

void check(const PartitionedGrid& g) {
  if (!g.grid) throw std::invalid_argument("PartitionedGrid: no grid");
  if (g.part.size() != g.grid->cellCount)
    throw std::invalid_argument("PartitionedGrid: one part per cell is needed");
  for (const std::uint32_t p : g.part)
    if (p >= g.partCount) throw std::invalid_argument("PartitionedGrid: a part is beyond partCount");
  if (!g.values.empty() && g.values.size() != g.grid->points.size())
    throw std::invalid_argument("PartitionedGrid: the solution needs one value per grid point");
  if (!g.cellMeasure.empty() && g.cellMeasure.size() != g.grid->cellCount)
    throw std::invalid_argument("PartitionedGrid: the cell measure needs one value per cell");
}

// VTK's parallel writer with one change: a piece without cells is written too, file and summary entry (VTK's
// leaves an empty piece out of both), so there is one piece per part. (Here and below no vtkTypeMacro: these
// classes are never asked their type, and the macro's use with a semicolon trips -Wpedantic.)
class EveryPieceWriter : public vtkXMLPUnstructuredGridWriter {
 public:
  static EveryPieceWriter* New();

 protected:
  int WritePieceInternal() override {
    const int piece = GetCurrentPiece();
    if (!WritePiece(piece)) {
      DeleteFiles();
      return 0;
    }
    PieceWrittenFlags[piece] = 1;
    return 1;
  }
};
vtkStandardNewMacro(EveryPieceWriter);

// A source whose piece p (of the writer's requests) is the unstructured grid `makePiece(p)` gives.
class PieceSource : public vtkUnstructuredGridAlgorithm {
 public:
  std::function<vtkSmartPointer<vtkUnstructuredGrid>(int)> makePiece;
  static PieceSource* New();

 protected:
  PieceSource() { SetNumberOfInputPorts(0); }
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override {
    out->GetInformationObject(0)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
    return 1;
  }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override {
    vtkInformation* info = out->GetInformationObject(0);
    const int p = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
    vtkUnstructuredGrid::GetData(info)->ShallowCopy(makePiece(p));
    return 1;
  }
};
vtkStandardNewMacro(PieceSource);

std::string baseName(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

void writePartitionedVtu(const std::string& path, const PartitionedGrid& g) {
  check(g);
  const std::vector<std::array<VertexId, 3>> corners = gridCellCorners(*g.grid);
  std::vector<std::uint32_t> all(g.grid->cellCount);
  for (std::uint32_t c = 0; c < all.size(); ++c) all[c] = c;
  std::vector<VertexId> pointOf(g.grid->points.size(), kNoId);
  writeUnstructuredGrid(path, piece(g, corners, all, false, pointOf));
}

std::vector<std::string> pvtuPiecePaths(const std::string& path, std::uint32_t parts) {
  std::string stem = path;
  // Any case, as harley and the format registry take the name.
  if (pipeline::endsInExtension(pipeline::lowerCaseName(stem), ".pvtu")) stem.resize(stem.size() - 5);
  std::vector<std::string> names;
  for (std::uint32_t p = 0; p < parts; ++p) names.push_back(stem + "_" + std::to_string(p) + ".vtu");
  return names;
}

void writePvtu(const std::string& path, const PartitionedGrid& g) {
  check(g);
  const std::vector<std::array<VertexId, 3>> corners = gridCellCorners(*g.grid);
  // The cells of each part, in grid order.
  std::vector<std::uint32_t> start(g.partCount + 1, 0), cells(g.grid->cellCount);
  for (const std::uint32_t p : g.part) ++start[p + 1];
  for (std::uint32_t p = 0; p < g.partCount; ++p) start[p + 1] += start[p];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::uint32_t c = 0; c < g.grid->cellCount; ++c) cells[fill[g.part[c]]++] = c;
  }
  const std::vector<std::string> pieces = pvtuPiecePaths(path, g.partCount);
  std::vector<VertexId> pointOf(g.grid->points.size(), kNoId);
  // VTK's parallel writer writes the pieces and the summary (the arrays as the pieces have them, the pieces
  // by name relative to it) into a temporary folder beside the target, under the target's stem; they are then
  // renamed into place, the pieces first and the summary last, each atomically (same file system).
  std::string folder = path + ".tmpXXXXXX";
  if (!::mkdtemp(folder.data())) throw OutputError("cannot write " + path + ": " + std::strerror(errno));
  const std::string first = pvtuPiecePaths(path, 1)[0];
  const std::string stem = baseName(first.substr(0, first.size() - 6));  // STEM of STEM_0.vtu
  const auto fail = [&](const std::string& reason) {
    std::error_code ignored;
    std::filesystem::remove_all(folder, ignored);
    throw OutputError("cannot write " + path + ": " + reason);
  };
  vtkNew<PieceSource> source;
  source->makePiece = [&](int p) {
    const std::span<const std::uint32_t> mine(cells.data() + start[p], start[p + 1] - start[p]);
    return piece(g, corners, mine, true, pointOf);
  };
  vtkNew<EveryPieceWriter> writer;
  writer->SetController(nullptr);  // no MPI: this process writes every piece and the summary
  writer->SetInputConnection(source->GetOutputPort());
  writer->SetFileName((folder + "/" + stem + ".pvtu").c_str());
  writer->SetNumberOfPieces(static_cast<int>(g.partCount));
  writer->SetStartPiece(0);
  writer->SetEndPiece(static_cast<int>(g.partCount) - 1);
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1 || writer->GetErrorCode() != 0) fail("the VTK writer failed");
  const auto moveIntoPlace = [&](const std::string& name, const std::string& target) {
    const std::string from = folder + "/" + name;
    ::chmod(from.c_str(), 0644);
    if (std::rename(from.c_str(), target.c_str()) != 0) fail(std::strerror(errno));
  };
  for (std::uint32_t p = 0; p < g.partCount; ++p)
    moveIntoPlace(stem + "_" + std::to_string(p) + ".vtu", pieces[p]);
  moveIntoPlace(stem + ".pvtu", path);
  ::rmdir(folder.c_str());
}

}  // namespace harley::vtkio
