#pragma once
/// \file SolverCommands.h
/// The commands of solver-ready meshes (issue 18) on the window's CommandRegistry: `marker K NAME [KIND]`
/// (a curve's boundary marker, as `harley --marker K:NAME[:KIND]`), `far-field circle:R:N|rect:...:N` and
/// `import-airfoil FILE...` (airfoil elements in a far field, as `harley -i A.dat --far-field ...`), and the
/// solver exports `export-su2`, `export-msh [--msh-version 4.1|2.2]`, `export-cgns`, `export-foam`,
/// `export-medit`, `export-triangle`, each written by the format registry's entry `harley -o` uses.

#include <QString>
#include <QStringList>
#include <vector>

#include "io/Markers.h"

namespace harley::ui {

class CommandRegistry;
class MainWindow;

void registerSolverCommands(CommandRegistry& registry, MainWindow& window);

/// The curves (1-based) whose markers still have their default names `curve_K`, and the sentence a solver
/// export adds ("curves 1 and 3 still have their default names curve_1, curve_3: ..."), empty when none.
std::vector<std::size_t> defaultNamedCurves(const std::vector<Marker>& markers);
QString defaultNamesWarning(const std::vector<Marker>& markers);

/// The polyMesh folder `export-foam DIR` writes: DIR when it ends in constant/polyMesh, else
/// DIR/constant/polyMesh.
QString polyMeshFolder(const QString& dir);

}  // namespace harley::ui
