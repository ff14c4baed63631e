#pragma once
/// \file GridFile.h
/// Reading and writing the HARLEY grid file, shared/guides/formats.md section 2.

#include <string>

#include "io/Grid.h"

namespace harley {
class ProgressObserver;
}

namespace harley {

/// Reads a grid file and checks it against every rule of the format: counts consistent with the records
/// present, ids in range, each cell bounded by exactly three edges that close a positively oriented triangle
/// (left cell on the left), boundary edges with c2 = 0 listed once each in b_e, curve ranges increasing and
/// covering the boundary vertices. Throws InputError ("FILE:LINE: what"). An observer is told of the
/// records read ("Reading the grid": points, then edges twice) and may cancel (OperationCancelled).
Grid readGridFile(const std::string& path, ProgressObserver* observer = nullptr);
Grid parseGridText(const std::string& text, const std::string& name, ProgressObserver* observer = nullptr);

/// Writes a grid with 17 significant digits (reading it back gives bit-identical coordinates), atomically.
/// Throws OutputError.
void writeGridFile(const std::string& path, const Grid& grid);
/// The text writeGridFile would write (for tests and small grids).
std::string formatGrid(const Grid& grid);

}  // namespace harley
