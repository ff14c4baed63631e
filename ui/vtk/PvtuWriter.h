#pragma once
/// \file PvtuWriter.h
/// A partitioned grid as VTK XML files (Case 5): one .vtu with the parts as a cell array, or a parallel
/// .pvtu with one .vtu piece per part, which ParaView and VTK's vtkXMLPUnstructuredGridReader open.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "io/Grid.h"
#include "solution/FlowState.h"

namespace harley::vtkio {

/// A grid's cells with their parts and, for Case 4, the flow solution.
struct PartitionedGrid {
  const Grid* grid = nullptr;
  std::span<const std::uint32_t> part;  ///< per cell, in grid cell order
  std::uint32_t partCount = 1;
  std::span<const Conserved> values;  ///< U per grid point (empty: no solution)
  double gamma = kDefaultGamma;
  std::span<const double> cellMeasure;  ///< per grid cell (empty: none)
  std::string measureName;              ///< its array's name ("measure" when empty)
};

/// The grid as one .vtu: points in grid order (z = 0), one triangle per cell in grid cell order, cell data
/// "part" (Int32) and the quality measures (MinAngle, MaxAngle, AspectRatio, Area), point data the solution
/// (as writeVtu names it) when given. Binary, zlib-compressed, written atomically. Throws OutputError, and
/// std::invalid_argument for arrays of the wrong length.
void writePartitionedVtu(const std::string& path, const PartitionedGrid& grid);

/// The names of the pieces of `path` (a .pvtu): STEM_0.vtu .. STEM_{P-1}.vtu beside it, STEM being the path
/// without its .pvtu extension.
std::vector<std::string> pvtuPiecePaths(const std::string& path, std::uint32_t parts);

/// The grid as a .pvtu and its pieces: piece p holds the cells of part p and their points (a point on an
/// interface is in every piece round it), with the arrays of writePartitionedVtu plus "GlobalCellId" and
/// "GlobalPointId" (vtkIdType, 0-based grid cell and point numbers, set as the pieces' global ids). A part
/// without cells gives an empty piece. The pieces are written first, each atomically, then the .pvtu.
void writePvtu(const std::string& path, const PartitionedGrid& grid);

}  // namespace harley::vtkio
