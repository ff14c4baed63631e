#include "panels/SolverFileDialogs.h"

#include <QFileDialog>
#include <QInputDialog>
#include <QLineEdit>

#include "MainWindow.h"
#include "commands/SolverCommands.h"
#include "model/ExportPlan.h"
#include "model/Settings.h"
#include "panels/ExportDialog.h"
#include "pipeline/GridOutput.h"

namespace harley::ui {

namespace {

struct FormatCommand {
  const char* extension;  ///< the registry's first extension
  const char* command;
  const char* suggested;  ///< the save dialog's extension; empty for a folder
};

constexpr FormatCommand kFormatCommands[] = {
    {".su2", "export-su2", "su2"},     {".msh", "export-msh", "msh"},
    {".cgns", "export-cgns", "cgns"},  {"constant/polyMesh", "export-foam", ""},
    {".mesh", "export-medit", "mesh"}, {".node", "export-triangle", "node"},
    {".vtu", "export-vtu", "vtu"},
};

}  // namespace

std::vector<SolverExportChoice> solverExportChoices() {
  std::vector<SolverExportChoice> choices;
  for (const pipeline::MeshFormat* f : meshFormats().formats()) {
    const std::string first = f->extensions().front();
    for (const FormatCommand& c : kFormatCommands) {
      if (first != c.extension) continue;
      const QString label = QString::fromStdString(f->name() + " (" + first + ")");
      if (first == ".msh") {
        choices.push_back({label + QObject::tr(", MSH 4.1"), c.command, {}, c.suggested});
        choices.push_back(
            {label + QObject::tr(", MSH 2.2"), c.command, {"--msh-version", "2.2"}, c.suggested});
      } else {
        choices.push_back({label, c.command, {}, c.suggested});
      }
    }
  }
  return choices;
}

void importAirfoilDialog(MainWindow& w) {
  bool ok = false;
  const QString farField = QInputDialog::getText(
      &w, QObject::tr("Import airfoil"),
      QObject::tr("The far field round the elements, in chords about the first element's centre:\n"
                  "circle:R:N (radius R, N points) or rect:XMIN,YMIN,XMAX,YMAX:N (N points a side)"),
      QLineEdit::Normal, QStringLiteral("circle:20:64"), &ok);
  if (!ok || farField.isEmpty()) return;
  const QStringList files =
      QFileDialog::getOpenFileNames(&w, QObject::tr("Import airfoil: the element files, in order"),
                                    settings::startFolder("points", w.document()->inputPath()),
                                    QObject::tr("Airfoil files (*.dat *.txt);;All files (*)"));
  if (files.isEmpty()) return;
  settings::rememberFolder("points", files.first());
  if (!w.runCommandToEnd("far-field", {farField})) return;
  w.runCommandToEnd("import-airfoil", files);
}

void solverExportDialog(MainWindow& w) {
  const std::vector<SolverExportChoice> choices = solverExportChoices();
  QStringList labels;
  for (const SolverExportChoice& c : choices) labels << c.label;
  QString text = QObject::tr("The format (each written as harley -o writes it):");
  if (w.document()->hasMesh())
    if (const QString warning = defaultNamesWarning(pipeline::gridOf(w.document()->domain()).markers);
        !warning.isEmpty())
      text = warning + "\n\n" + text;
  bool ok = false;
  const QString chosen =
      QInputDialog::getItem(&w, QObject::tr("Export for solver"), text, labels, 0, false, &ok);
  if (!ok) return;
  const SolverExportChoice& c = choices[std::size_t(labels.indexOf(chosen))];
  QString path;
  if (c.extension.isEmpty()) {
    path = QFileDialog::getExistingDirectory(&w, QObject::tr("Export OpenFOAM: the case folder"),
                                             lastExportFolder());
  } else {
    path = askExportPath(&w, QObject::tr("Export for solver"),
                         QStringLiteral("%1 (*.%2);;All files (*)").arg(c.label, c.extension), c.extension,
                         w.document()->inputPath());
  }
  if (path.isEmpty()) return;
  w.runCommandToEnd(c.command, QStringList{path} + c.extraArguments);
}

}  // namespace harley::ui
