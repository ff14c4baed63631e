#pragma once
/// \file SolverFileDialogs.h
/// The File menu's dialogs of solver-ready meshes (issue 18): *Import airfoil…* asks for the far field and
/// the element files and runs `far-field` and `import-airfoil`; *Export for solver…* lists the formats of
/// the registry `harley -o` chooses from, warns when a curve still has its default name `curve_K`, asks for
/// the file (the folder, for OpenFOAM) and runs the format's export command. The commands do the work.

#include <QString>
#include <QStringList>
#include <vector>

namespace harley::ui {

class MainWindow;

/// One entry of the Export for solver list: the registry format's name, its command and whether it writes
/// a folder.
struct SolverExportChoice {
  QString label;               ///< "SU2 (.su2)"
  QString command;             ///< "export-su2"
  QStringList extraArguments;  ///< "--msh-version 2.2" for the legacy Gmsh entry
  QString extension;           ///< what the save dialog suggests ("su2"); empty for a folder
};

/// The list, in the registry's order (a format no export command writes is left out; the HARLEY grid has
/// its own entry in the menu).
std::vector<SolverExportChoice> solverExportChoices();

void importAirfoilDialog(MainWindow& window);
void solverExportDialog(MainWindow& window);

}  // namespace harley::ui
