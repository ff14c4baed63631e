#pragma once
/// \file VtuWriter.h
/// Writing a mesh as a VTK XML unstructured grid (.vtu) that ParaView and VTK's own reader open.

#include <vtkSmartPointer.h>

#include <span>
#include <string>

#include "mesh/Mesh.h"
#include "solution/FlowState.h"

class vtkUnstructuredGrid;

namespace harley {
class ProgressObserver;
}

namespace harley::vtkio {

/// Writes any unstructured grid through VTK's XML writer (binary, zlib-compressed), atomically: to a
/// temporary file beside `path`, renamed over it on success. Throws OutputError naming the path. An
/// observer is told how far the writer is ("Writing the .vtu", in thousandths) and may cancel: the
/// temporary file is removed, nothing is left at `path`, and OperationCancelled is thrown.
void writeUnstructuredGrid(const std::string& path, vtkUnstructuredGrid* grid,
                           ProgressObserver* observer = nullptr);

/// Writes the mesh's cells (and only the vertices of cells: see meshToUnstructuredGrid) with the
/// cell-quality measures as cell data, through VTK's XML writer (binary,
/// zlib-compressed), atomically: to a temporary file in the same directory, renamed on success. Throws
/// OutputError naming the path. Progress and Cancel as writeUnstructuredGrid.
void writeVtu(const std::string& path, const Mesh& mesh, ProgressObserver* observer = nullptr);

/// A flow solution on the mesh, for the .vtu.
struct VtuSolution {
  std::span<const Conserved> values;  ///< U per mesh vertex id
  double gamma = kDefaultGamma;
  std::span<const double> cellMeasure;  ///< per triangle slot as solutionCellMeasures gives; may be empty
  std::string measureName;              ///< the cell-data array's name ("measure" when empty)
};

/// The unstructured grid writeVtu writes: the mesh's cells with the measures, and the solution when given.
/// Throws std::invalid_argument as writeVtu does.
struct VtuSolution;
vtkSmartPointer<vtkUnstructuredGrid> vtuGrid(const Mesh& mesh, const VtuSolution* solution);

/// The same with the solution (its values taken for the written points only): point data rho, momentum (a
/// 3-component vector, z = 0), E, p, Mach, s (entropy ln(p / rho^gamma)) and H (stagnation enthalpy), and the
/// refinement measure as cell data beside the quality measures. Throws std::invalid_argument when values has
/// not one entry per mesh vertex or the measure not one per triangle slot, and OutputError as above.
void writeVtu(const std::string& path, const Mesh& mesh, const VtuSolution& solution,
              ProgressObserver* observer = nullptr);

}  // namespace harley::vtkio
