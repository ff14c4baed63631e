#pragma once
/// \file MeshToVtk.h
/// The engine's meshes and point sets as VTK data sets (the adapter at the edge of the engine: VTK never
/// appears in core/).

#include <vtkSmartPointer.h>

#include <span>
#include <vector>

#include "geometry/Point.h"
#include "mesh/Mesh.h"
#include "quality/CellQuality.h"
#include "solution/FlowState.h"

class vtkDoubleArray;
class vtkPointData;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace harley::vtkio {

/// Name of the cell-data array holding a measure ("MinAngle", "MaxAngle", "AspectRatio", "Area").
const char* measureArrayName(CellMeasure measure);

/// The mesh vertices that are a corner of some cell, in increasing id order. A curve domain's mesh keeps the
/// four corners of the box round its curves, which no cell uses: they are left out here.
std::vector<VertexId> cellVertices(const Mesh& mesh);

/// The cells of `mesh` as an unstructured grid: point k (z = 0) is mesh vertex cellVertices(mesh)[k], so
/// only vertices of cells are written and the bounds are the cells' own; one VTK_TRIANGLE per cell, in the
/// cell order of cellMeasure() and gridFromMesh(); with `withMeasures`, one cell-data array per CellMeasure.
/// Point data per mesh vertex must be gathered through cellVertices() the same way.
vtkSmartPointer<vtkUnstructuredGrid> meshToUnstructuredGrid(const Mesh& mesh, bool withMeasures = true);

/// The same cells as polygons, for rendering; the measures as cell data too.
vtkSmartPointer<vtkPolyData> meshToPolyData(const Mesh& mesh, bool withMeasures = true);

/// A cell-data array for the cells of meshToPolyData / meshToUnstructuredGrid from values given per triangle
/// slot (entries of slots that are not cells are skipped). perSlot.size() must be the slot count.
vtkSmartPointer<vtkDoubleArray> cellArrayFromSlots(const Mesh& mesh, std::span<const double> perSlot,
                                                   const char* name);
/// A one-component array of the given values (per cell in cell order, or per mesh vertex id).
vtkSmartPointer<vtkDoubleArray> scalarArray(std::span<const double> values, const char* name);

/// The flow solution as point data (U per mesh vertex id, one per mesh vertex): "rho", "momentum" (3
/// components, z = 0), "E", "p", "Mach", "s" (entropy) and "H" (stagnation enthalpy).
void addSolutionPointData(vtkPointData* data, std::span<const Conserved> values, double gamma);

/// Points as vertex cells (the input view before triangulation).
vtkSmartPointer<vtkPolyData> pointsToPolyData(std::span<const Point2> points);

/// A closed polyline per curve (the input's boundary curves).
vtkSmartPointer<vtkPolyData> curvesToPolyData(std::span<const std::vector<Point2>> curves);

}  // namespace harley::vtkio
