#pragma once
/// \file RenderData.h
/// The mesh view's VTK data, built for drawing (the .vtu writer has its own, in model units: vtk/MeshToVtk).
///
/// Render coordinates. The view's data sets hold model coordinates, but it draws them in coordinates
/// normalised by the content's bounds (ViewFrame): render = (model - origin) / scale, so the content spans
/// about [-1, 1] whatever its units. MeshView gives every 3-D prop of its renderer the frame's matrix as
/// user matrix before each render (overlays added by other code included), so the camera, its clipping
/// range and VTK's tolerances see the same numbers for a mesh 1e-13 wide and one 1e6 wide. Picking, the
/// cursor's coordinates and every figure shown are converted back to model units.
///
/// Layout of the mesh data set (MeshView's, documented here for incremental updates too):
///   points     every mesh vertex, in vertex-id order (VTK point id = VertexId), in model coordinates
///              (double, z = 0); vertices of no cell are present but referenced by no cell;
///   polys      the SHOWN cells (all cells, or those passing the quality threshold), in triangle-slot
///              order, one VTK triangle each with the slot's corners as stored (counter-clockwise);
///              `slots[k]` is the triangle slot of VTK cell k;
///   cell data  at most the one array the mesh is coloured by, a value per VTK cell (same order);
///   point data at most the one array the mesh is coloured by, a value per mesh vertex.

#include <vtkSmartPointer.h>

#include <array>
#include <functional>
#include <span>
#include <vector>

#include "geometry/Point.h"
#include "mesh/Mesh.h"

class vtkCellArray;
class vtkDoubleArray;
class vtkPoints;
class vtkPolyData;

namespace harley::ui {

/// An axis-aligned box in model units; empty when nothing was added.
struct ModelBounds {
  double xmin = 0, xmax = -1, ymin = 0, ymax = -1;
  bool empty() const { return xmax < xmin || ymax < ymin; }
  void add(const Point2& p);
  double width() const { return empty() ? 0.0 : xmax - xmin; }
  double height() const { return empty() ? 0.0 : ymax - ymin; }
};

/// Model <-> render coordinates (see the file comment).
struct ViewFrame {
  double ox = 0.0, oy = 0.0, scale = 1.0;
  std::array<double, 2> toRender(const Point2& p) const { return {(p.x - ox) / scale, (p.y - oy) / scale}; }
  Point2 toModel(double x, double y) const { return {ox + x * scale, oy + y * scale}; }
  /// The frame centred on `b` whose unit is half its larger side (a point or empty box: unit 1 or |centre|).
  static ViewFrame around(const ModelBounds& b);
  /// Whether render coordinates of `b` in this frame are still well scaled (the extent within 1e-3 .. 1e3
  /// units of the frame and its centre within 1e3 units of the origin).
  bool suits(const ModelBounds& b) const;
  /// The 4x4 matrix (row major) taking model to render coordinates (z scaled like x and y).
  std::array<double, 16> matrix() const;
};

/// The bounds of the vertices of cells (the box corners a mesh keeps round its curves are not content).
ModelBounds cellBounds(const Mesh& mesh);

/// Every mesh vertex in id order (double, z = 0), written directly.
vtkSmartPointer<vtkPoints> renderPoints(const Mesh& mesh);
vtkSmartPointer<vtkPoints> renderPoints(std::span<const Point2> points);

/// The triangle slots of the cells `keep` accepts (all cells when it is empty), in slot order.
std::vector<TriangleId> shownSlots(const Mesh& mesh, const std::function<bool(TriangleId)>& keep = {});

/// One VTK triangle per slot, corners as stored; offsets and connectivity written directly.
vtkSmartPointer<vtkCellArray> triangleCells(const Mesh& mesh, std::span<const TriangleId> slots);

/// One vertex cell per mesh vertex that is a corner of a shown cell.
vtkSmartPointer<vtkCellArray> vertexCells(const Mesh& mesh, std::span<const TriangleId> slots);

/// values[slots[k]] for each k, as a cell-data array.
vtkSmartPointer<vtkDoubleArray> valuesOfSlots(std::span<const double> perSlot,
                                              std::span<const TriangleId> slots, const char* name);

/// Polylines (closed ones end at their first point), z = 0; line k's point i is point first_k + i.
vtkSmartPointer<vtkPolyData> polylines(std::span<const std::vector<Point2>> lines, bool closed);

}  // namespace harley::ui
