#pragma once
/// \file QualityReport.h
/// The Quality panel's report on one cell measure, as data: how many cells are below a threshold, the
/// histogram (model/MeasureHistogram.h), and the worst cells (smallest minimum angle or area, largest
/// maximum angle or aspect ratio), numbered as the exported grid numbers them (cells in slot order, from 1).
/// `qualityReportCsv` is the `export-quality` file.

#include <QString>
#include <cstddef>
#include <vector>

#include "mesh/Mesh.h"
#include "model/MeasureHistogram.h"

namespace harley::ui {

struct WorstCell {
  std::size_t cell = 0;     ///< 1-based, as in the exported grid
  TriangleId slot = kNoId;  ///< the mesh's triangle slot
  double value = 0.0;
};

struct QualityReport {
  CellMeasure measure = CellMeasure::MinAngle;
  double threshold = 0.0;
  std::size_t cells = 0;
  std::size_t below = 0;  ///< cells whose measure is below the threshold
  MeasureHistogram histogram;
  std::vector<WorstCell> worst;  ///< worst first
};

/// Whether a cell of value `a` is worse than one of value `b` for `measure` (a NaN is worst of all).
bool worseCell(CellMeasure measure, double a, double b);

/// The report on `mesh` for `measure`, with at most `worstCount` worst cells.
QualityReport qualityReport(const Mesh& mesh, CellMeasure measure, double threshold, std::size_t worstCount);

/// The triangle slot of cell `cell` (1-based, as in the exported grid), or kNoId when there is none.
TriangleId cellSlot(const Mesh& mesh, std::size_t cell);

/// The report as CSV: a header line `kind,number,lower,upper,count,cell,value`; a `below` row (upper: the
/// threshold, count: the cells below it); one `bin` row per histogram bin (number from 1, its edges and
/// count); one `worst` row per worst cell (its rank, cell number and value).
QString qualityReportCsv(const QualityReport& report);

}  // namespace harley::ui
