#pragma once
/// \file PartitionExport.h
/// The partition's files from the studio (docs/formats.md): the part file, the schedule, a .vtu with the
/// "part" cell array, and a .pvtu with one piece per part, each with the snapshot's solution as point data
/// when it has one.

#include <QString>

#include "model/Document.h"

namespace harley::ui {

enum class PartitionFile { Parts, Schedule, Vtu, Pvtu };

/// Writes the snapshot's partition as `kind` to `path`; returns the error message (no partition, a file
/// that cannot be written), or an empty string.
QString writePartitionFile(const DocumentView& snapshot, PartitionFile kind, const QString& path);

}  // namespace harley::ui
