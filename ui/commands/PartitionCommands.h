#pragma once
/// \file PartitionCommands.h
/// The partitioning commands (manual Case 5) on the window's CommandRegistry: `partition DIM [TYPE]
/// [balance cells|edges] [refine-cut yes|no] [coordinate-axis A] [cm-split S] [metis-scheme S]` and the
/// partition's exports (`export-part`, `export-schedule`, `export-partitioned-vtu`, `export-pvtu`), behind
/// the Partition panel, its File menu entries, the console and batch mode.

#include <QString>

#include "partition/Partition.h"

namespace harley::ui {

class CommandRegistry;
class MainWindow;

void registerPartitionCommands(CommandRegistry& registry, MainWindow& window);

/// The method's word in `partition DIM TYPE`: coordinate, cuthill-mckee, spectral, metis.
QString partitionMethodKey(PartitionMethod method);

}  // namespace harley::ui
