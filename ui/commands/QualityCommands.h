#pragma once
/// \file QualityCommands.h
/// The quality report's commands (model/QualityReport.h) on the window's CommandRegistry, behind the
/// Quality panel's buttons, the console and batch mode: `go-to-cell N` (centres the view on cell N and
/// outlines it), `go-to-worst [RANK]` (the same for the worst cell, or the RANK-th worst, of the panel's
/// measure), `mark-worst on|off` (outlines the listed worst cells in the view) and `export-quality FILE`
/// (the report as CSV).

namespace harley::ui {

class CommandRegistry;
class MainWindow;

void registerQualityCommands(CommandRegistry& registry, MainWindow& window);

}  // namespace harley::ui
