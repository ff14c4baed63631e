#pragma once
/// \file RestartCsv.h
/// SU2's restart file in its CSV form (`restart_flow.csv`, `-is FILE.csv`, issue 18): a header line of
/// quoted column names, `"PointID","x","y","Density","Momentum_x","Momentum_y","Energy",...`, then one line
/// per point. Columns are found by name, in any order, separated by commas (SU2 7 and later; a header
/// without a comma: tabs, as earlier versions wrote it); blanks round a field are ignored, and so are
/// other columns.

#include <span>
#include <string>
#include <vector>

#include "io/PointSolution.h"

namespace harley {

/// Reads a restart_flow.csv. Throws InputError ("FILE:LINE: what") for a missing column (line 1), a line
/// with too few fields or a field that is not a finite number, or a file without points.
PointSolution readRestartCsv(const std::string& path);
/// The same from text in memory; `name` is used in messages.
PointSolution parseRestartCsv(const std::string& text, const std::string& name);

/// The restart_flow.csv of a solution at `points` (one value each), as SU2 7 writes it and the reader above
/// reads it: `"PointID","x","y","Density","Momentum_x","Momentum_y","Energy"`, then one line per point,
/// PointID from 0, every real with 17 significant digits (read back, they are the same doubles).
std::string formatRestartCsv(std::span<const Point2> points, std::span<const Conserved> values);
/// Writes it atomically. Throws OutputError naming the path, std::invalid_argument when the counts differ.
void writeRestartCsv(const std::string& path, std::span<const Point2> points,
                     std::span<const Conserved> values);

}  // namespace harley
