#pragma once
/// \file OpenFile.h
/// Opening a file into the document, split so the reading runs off the GUI thread: `readDocumentFile` reads
/// and checks a grid or a point/curve file completely (in an EngineJob, with progress and Cancel) and
/// returns an OpenOutcome; the window then installs it into the document in one step. A file that fails
/// to read never touches the document. The sniffing that tells the kinds of file apart is here too.

#include <QString>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/PointFile.h"
#include "model/Document.h"
#include "util/Progress.h"

namespace harley::ui {

/// What a file holds, told by its content (fileKindOf).
enum class FileKind { Points, Grid, Solution };

/// A file read completely: a grid as the document's mesh snapshot, or a point/curve input.
struct OpenOutcome {
  QString path;
  std::optional<DocumentCopy> grid;  ///< set for a grid file
  PointInput input;                  ///< a point/curve file's contents (when `grid` is empty)
  std::vector<Marker> markers;       ///< the input's curves' markers (its sidecar's; the defaults)
};

/// A solution file read and checked for the document's grid (readSolutionFor): its values per mesh vertex.
struct SolutionOutcome {
  QString path;
  std::shared_ptr<SolutionState> state;
};

/// A grid file starts with four counts on its first record; a point file with one (ncurves). Reads only
/// the file's beginning; any problem is left for the real reader to report (false).
bool looksLikeGrid(const std::string& path);
/// A binary solution file starts with the 4-byte record marker of its first record (n_points), whose
/// value is 4, in either byte order.
bool startsWithRecordMarker(const std::string& path);
/// A grid, a binary solution, an ASCII solution (the solution reader takes it) or a point file (anything
/// else).
FileKind fileKindOf(const std::string& path);

/// Reads `path` as a mesh made elsewhere (.su2, .msh: a grid, its markers the curves'), a Triangle .poly
/// (an input: its curves and points), a grid (looksLikeGrid) or a point/curve file, reporting progress to
/// `observer` (which may cancel: OperationCancelled). Throws InputError for a malformed file, and InputError
/// naming the file for a grid whose cells do not make a triangulation.
OpenOutcome readDocumentFile(const QString& path, ProgressObserver* observer = nullptr);

}  // namespace harley::ui
