#pragma once
/// \file ContourLines.h
/// Contour lines of a per-point scalar over a triangle mesh, and dashed lines (VTK's OpenGL2 renderer draws
/// no line stipple, so a dashed line is cut into pieces). The mesh view draws every field's contours with
/// these; the Fiedler vector's lines below its median split are dashed (manual figure 2.2.4(c)).

#include <vtkSmartPointer.h>

#include <span>

class vtkCellArray;
class vtkPoints;
class vtkPolyData;

namespace harley::ui {

/// The lines where the scalar (one value per point) crosses each level, joined into polylines. Triangles
/// with a corner whose value is not finite are left out (the field is not defined there).
vtkSmartPointer<vtkPolyData> contourLines(vtkPoints* points, vtkCellArray* triangles,
                                          std::span<const double> scalar, std::span<const double> levels);

/// The polylines of `lines` cut into dashes: pieces `dash` long with `gap` between them, measured along
/// each polyline from its start. Each dash is one line cell.
vtkSmartPointer<vtkPolyData> dashedLines(vtkPolyData* lines, double dash, double gap);

}  // namespace harley::ui
