#pragma once
/// \file MeshToVtk.h
/// The engine's meshes and point sets as VTK data sets (the adapter at the edge of the engine: VTK never
/// appears in core/).

#include <vtkSmartPointer.h>

#include <span>

#include "geometry/Point.h"
#include "mesh/Mesh.h"
#include "quality/CellQuality.h"

class vtkPolyData;
class vtkUnstructuredGrid;

namespace harley::vtkio {

/// Name of the cell-data array holding a measure ("MinAngle", "MaxAngle", "AspectRatio", "Area").
const char* measureArrayName(CellMeasure measure);

/// The cells of `mesh` as an unstructured grid: its vertices as points (z = 0) in mesh order and one
/// VTK_TRIANGLE per cell, in the cell order of cellMeasure() and gridFromMesh(); with `withMeasures`, one
/// cell-data array per CellMeasure.
vtkSmartPointer<vtkUnstructuredGrid> meshToUnstructuredGrid(const Mesh& mesh, bool withMeasures = true);

/// The same cells as polygons, for rendering; the measures as cell data too.
vtkSmartPointer<vtkPolyData> meshToPolyData(const Mesh& mesh, bool withMeasures = true);

/// Points as vertex cells (the input view before triangulation).
vtkSmartPointer<vtkPolyData> pointsToPolyData(std::span<const Point2> points);

/// A closed polyline per curve (the input's boundary curves).
vtkSmartPointer<vtkPolyData> curvesToPolyData(std::span<const std::vector<Point2>> curves);

}  // namespace harley::vtkio
