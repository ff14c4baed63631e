#include "commands/QualityCommands.h"

#include <QObject>
#include <QSaveFile>

#include "MainWindow.h"
#include "commands/CommandRegistry.h"
#include "model/DisplaySettings.h"
#include "model/QualityReport.h"
#include "panels/QualityPanel.h"
#include "render/MeshView.h"

namespace harley::ui {

namespace {

using P = CommandParam;

QString tr(const char* text) { return QObject::tr(text); }

QString noMesh() { return tr("there is no mesh: triangulate or open a grid first"); }

// The report on the document's mesh with the Quality panel's measure and threshold value, as the display
// settings keep them.
QualityReport currentReport(MainWindow& w, std::size_t worst) {
  const QualityChoice& choice = w.displaySettings()->quality();
  return qualityReport(w.document()->domain().mesh, choice.measure, choice.below, worst);
}

QString valueText(const QualityReport& r, const WorstCell& c) {
  return QStringLiteral("%1 %2").arg(QString::fromUtf8(cellMeasureName(r.measure))).arg(c.value, 0, 'g', 6);
}

}  // namespace

void registerQualityCommands(CommandRegistry& r, MainWindow& w) {
  Command goTo;
  goTo.name = "go-to-cell";
  goTo.params = {P::integer("N", 1, 1e12)};
  goTo.help = tr("Centres the view on cell N (numbered as in the exported grid, from 1) and outlines it.");
  goTo.run = [&w](const CommandArgs& a) {
    if (!w.document()->hasMesh()) return CommandResult::failed(noMesh());
    const Mesh& mesh = w.document()->domain().mesh;
    const std::size_t cell = std::size_t(a.integer("N"));
    const TriangleId slot = cellSlot(mesh, cell);
    if (slot == kNoId) return CommandResult::failed(tr("the mesh has %1 cells").arg(mesh.cellCount()));
    w.view()->focusCell(slot);
    return CommandResult::ok(tr("Cell %1").arg(cell));
  };
  goTo.whileBusy = true;  // the mesh is only read
  r.add(std::move(goTo));

  Command worst;
  worst.name = "go-to-worst";
  worst.params = {P::integer("RANK", 1, 1e6).orNot()};
  worst.help =
      tr("Centres the view on the worst cell of the Quality panel's measure (or the RANK-th worst) and "
         "outlines it.");
  worst.run = [&w](const CommandArgs& a) {
    if (!w.document()->hasMesh()) return CommandResult::failed(noMesh());
    const std::size_t rank = a.has("RANK") ? std::size_t(a.integer("RANK")) : 1;
    const QualityReport report = currentReport(w, rank);
    if (report.worst.size() < rank)
      return CommandResult::failed(tr("the mesh has %1 cells").arg(report.cells));
    const WorstCell& c = report.worst[rank - 1];
    w.view()->focusCell(c.slot);
    return CommandResult::ok(tr("Cell %1: %2").arg(c.cell).arg(valueText(report, c)));
  };
  worst.whileBusy = true;  // the mesh is only read
  r.add(std::move(worst));

  Command mark;
  mark.name = "mark-worst";
  mark.params = {P::choice("on|off", {"on", "off"})};
  mark.help = tr("Outlines the Quality panel's worst cells in the view (on), or stops (off).");
  mark.run = [&w](const CommandArgs& a) {
    const bool on = a.text("on|off") == "on";
    w.displaySettings()->setMarkWorst(on);
    return CommandResult::ok(on ? tr("Outlining the %1 worst cells").arg(QualityPanel::kWorstCells)
                                : tr("No cells outlined"));
  };
  mark.whileBusy = true;  // the mesh is only read
  r.add(std::move(mark));

  Command csv;
  csv.name = "export-quality";
  csv.title = tr("Cannot write the file");
  csv.params = {P::file()};
  csv.help =
      tr("Writes the quality report of the Quality panel's measure as CSV: the cells below the panel's "
         "value, one row per histogram bin, and the worst cells.");
  csv.run = [&w](const CommandArgs& a) {
    if (!w.document()->hasMesh()) return CommandResult::failed(noMesh());
    const QString path = a.text("FILE");
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text) ||
        file.write(qualityReportCsv(currentReport(w, QualityPanel::kWorstCells)).toUtf8()) < 0 ||
        !file.commit())
      return CommandResult::failed(tr("cannot write %1: %2").arg(path, file.errorString()));
    return CommandResult::ok(tr("Wrote %1").arg(path));
  };
  csv.whileBusy = true;  // the mesh is only read
  r.add(std::move(csv));
}

}  // namespace harley::ui
