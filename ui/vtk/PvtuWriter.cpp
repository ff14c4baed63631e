#include "vtk/PvtuWriter.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "io/AtomicFile.h"
#include "mesh/GridConversion.h"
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

// The XML type name VTK's writer gives an array of this type.
const char* xmlType(vtkAbstractArray* a) {
  switch (a->GetDataType()) {
    case VTK_DOUBLE:
      return "Float64";
    case VTK_FLOAT:
      return "Float32";
    case VTK_INT:
      return "Int32";
    case VTK_ID_TYPE:
      return sizeof(vtkIdType) == 8 ? "Int64" : "Int32";
    case VTK_LONG_LONG:
      return "Int64";
    default:
      return a->GetDataTypeAsString();
  }
}

void declareArrays(AtomicFileWriter& out, vtkFieldData* data) {
  for (int i = 0; i < data->GetNumberOfArrays(); ++i) {
    vtkAbstractArray* a = data->GetAbstractArray(i);
    out.write("      <PDataArray type=\"");
    out.write(xmlType(a));
    out.write("\" Name=\"");
    for (const char* c = a->GetName(); c && *c; ++c) {
      switch (*c) {
        case '&':
          out.write("&amp;");
          break;
        case '<':
          out.write("&lt;");
          break;
        case '>':
          out.write("&gt;");
          break;
        case '"':
          out.write("&quot;");
          break;
        default:
          out.write(*c);
      }
    }
    out.write("\"");
    if (a->GetNumberOfComponents() != 1) {
      out.write(" NumberOfComponents=\"");
      out.writeInt(a->GetNumberOfComponents());
      out.write("\"");
    }
    out.write("/>\n");
  }
}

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
  if (stem.size() > 5 && (stem.ends_with(".pvtu") || stem.ends_with(".PVTU"))) stem.resize(stem.size() - 5);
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
  vtkSmartPointer<vtkUnstructuredGrid> first;
  for (std::uint32_t p = 0; p < g.partCount; ++p) {
    const std::span<const std::uint32_t> mine(cells.data() + start[p], start[p + 1] - start[p]);
    vtkSmartPointer<vtkUnstructuredGrid> ug = piece(g, corners, mine, true, pointOf);
    writeUnstructuredGrid(pieces[p], ug);
    if (p == 0) first = ug;
  }
  // The summary file: the arrays as the pieces have them, and the pieces by name relative to it.
  AtomicFileWriter out(path);
  out.write("<?xml version=\"1.0\"?>\n");
  out.write(
      "<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n");
  out.write("  <PUnstructuredGrid GhostLevel=\"0\">\n");
  out.write("    <PPointData GlobalIds=\"GlobalPointId\"");
  if (!g.values.empty()) out.write(" Scalars=\"rho\" Vectors=\"momentum\"");
  out.write(">\n");
  declareArrays(out, first->GetPointData());
  out.write("    </PPointData>\n");
  out.write("    <PCellData Scalars=\"part\" GlobalIds=\"GlobalCellId\">\n");
  declareArrays(out, first->GetCellData());
  out.write("    </PCellData>\n");
  out.write("    <PPoints>\n      <PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n    </PPoints>\n");
  for (const std::string& name : pieces) {
    out.write("    <Piece Source=\"");
    out.write(baseName(name));
    out.write("\"/>\n");
  }
  out.write("  </PUnstructuredGrid>\n</VTKFile>\n");
  out.commit();
}

}  // namespace harley::vtkio
