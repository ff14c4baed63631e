#pragma once
/// \file StudioCommands.h
/// The studio's own commands (open, triangulate, refine, smooth, adapt, undo, colour-by, export-..., quit,
/// ...), registered on the window's CommandRegistry: each is the one implementation behind its menu item,
/// panel button, console line and batch line. The partition commands are in PartitionCommands.cpp, the
/// editing commands in EditCommands.cpp.

#include <QString>
#include <functional>
#include <optional>

#include "commands/Command.h"
#include "model/ExportPlan.h"
#include "model/Fields.h"
#include "model/OperationSettings.h"

class QMenu;

namespace harley::ui {

class CommandRegistry;
class MainWindow;

void registerStudioCommands(CommandRegistry& registry, MainWindow& window);

/// Undo and Redo for the Edit menu: they run the `undo` and `redo` commands, and follow the undo stack's
/// state (enabled, and the text of the step they would undo).
void addUndoRedoActions(MainWindow& window, QMenu& menu);

/// A command's run of one of the window's start... operations: refused while a job runs; a refusal the
/// window reports (ReportCapture) is the failure; else Started, its final result from the job's end (a
/// failure or a cancellation fails; a finished job gives `complete`'s result, or the mesh's counts).
CommandResult startWindowJob(MainWindow& window, const QString& what, const std::function<bool()>& start,
                             std::function<CommandResult(const JobEnd&)> complete = {});
/// Whether an open may replace the document (MainWindow::mayReplaceDocument by the command's source, or
/// its --discard flag): Ok, or the typed refusal.
CommandResult mayReplace(MainWindow& window, const CommandArgs& arguments);
/// The parameters `[aspect-ratio|min-angle TARGET] [max-cells N]` of refine and refine-size, and their
/// rule between arguments (a minimum angle of 60 degrees or more is refused): one declaration for both.
struct RefineTargetParams {
  std::vector<CommandParam> params;
  std::function<QString(const CommandArgs&)> check;
};
RefineTargetParams refineTargetParams();
/// Those parameters' values into the refine settings; the settings as they are then.
RefineSettings applyRefineArguments(MainWindow& window, const CommandArgs& args);
/// A command's run of one of the window's exports: a job (MainWindow::startExport), refused while one runs;
/// "Wrote FILE" when written.
CommandResult exportCommand(MainWindow& window, ExportKind kind, const QString& path);

/// The colourings `colour-by` takes: density, pressure, mach, velocity, entropy, enthalpy (flow), measure
/// (the Adapt panel's), min-angle, max-angle, aspect-ratio, area (quality), part, fiedler (a partition's),
/// uniform.
std::optional<ColourBy> colourByName(const QString& name);
QStringList colourByNames();
/// The name of colourByNames() that stands for `colour` (its kind, and its measure or scalar for the quality
/// and flow colourings; a Measure's choice and a Fiedler's bisection are not in a name).
QString colourByNameOf(const ColourBy& colour);

}  // namespace harley::ui
