#include "commands/PartitionCommands.h"

#include "MainWindow.h"
#include "commands/CommandRegistry.h"
#include "commands/StudioCommands.h"
#include "model/OperationSettings.h"
#include "model/PartitionState.h"

namespace harley::ui {

QString partitionMethodKey(PartitionMethod method) {
  switch (method) {
    case PartitionMethod::CoordinateBisection:
      return QStringLiteral("coordinate");
    case PartitionMethod::CuthillMcKee:
      return QStringLiteral("cuthill-mckee");
    case PartitionMethod::Spectral:
      return QStringLiteral("spectral");
    case PartitionMethod::Metis:
      return QStringLiteral("metis");
  }
  return QStringLiteral("coordinate");
}

void registerPartitionCommands(CommandRegistry& r, MainWindow& w) {
  using P = CommandParam;
  Command partition;
  partition.name = "partition";
  partition.title = QObject::tr("Cannot partition");
  partition.params = {
      P::integer("DIM", 0, kMaxPartitionDimension),
      P::choice("TYPE", {"coordinate", "cuthill-mckee", "spectral", "metis", "1", "2", "3", "4"}).orNot(),
      P::choice("B", {"cells", "edges"}).after("balance"),
      P::choice("yes|no", {"yes", "no"}).after("refine-cut"),
      P::choice("A", {"alternate", "longer"}).after("coordinate-axis"),
      P::choice("S", {"median", "level-set"}).after("cm-split"),
      P::choice("S", {"recursive", "kway"}).after("metis-scheme"),
      P::choice("S", {"multilevel", "exact"}).after("spectral-solver")};
  partition.help = QObject::tr(
      "Splits the mesh into 2^DIM parts by coordinate bisection, Cuthill-McKee, spectral bisection or METIS "
      "(harley's --partition-dim and --partition-type), balancing cells or edges, optionally refining each "
      "cut; coordinate-axis, cm-split and metis-scheme are harley's flags of those names, each used by its "
      "method, and spectral-solver multilevel|exact is harley's --spectral. What is not given is the "
      "partition settings' (the Partition panel's); what is given becomes "
      "them.");
  partition.run = [&w](const CommandArgs& a) {
    PartitionRequest request = w.operationSettings()->partition().request();
    request.dimension = int(a.integer("DIM"));
    if (a.has("TYPE")) request.method = *partitionMethodNamed(a.text("TYPE").toStdString());
    if (a.has("balance"))
      request.balance = a.text("balance") == "edges" ? PartitionBalance::Edges : PartitionBalance::Cells;
    if (a.has("refine-cut")) request.refineCut = a.text("refine-cut") == "yes";
    if (a.has("coordinate-axis")) request.axis = *coordinateAxisNamed(a.text("coordinate-axis"));
    if (a.has("cm-split")) request.cuthillMcKeeSplit = *cuthillMcKeeSplitNamed(a.text("cm-split"));
    if (a.has("metis-scheme")) request.metisScheme = *metisSchemeNamed(a.text("metis-scheme"));
    if (a.has("spectral-solver")) request.spectralSolver = *spectralSolverNamed(a.text("spectral-solver"));
    Document* document = w.document();
    return startWindowJob(
        w, QObject::tr("Partition"), [&w, request] { return w.startPartition(request); },
        [document](const JobEnd& end) {
          // The parts are dropped when the mesh changed meanwhile (the window says so): no partition, no
          // success.
          const auto& p = document->state().partition;
          if (!p)
            return CommandResult::failed(
                QObject::tr("%1: the parts were dropped (the mesh changed meanwhile)").arg(end.title));
          return CommandResult::ok(QObject::tr("%1: %2 parts, cut %3 edges, largest part %4 cells")
                                       .arg(end.title)
                                       .arg(p->result.partCount)
                                       .arg(p->result.cut)
                                       .arg(p->result.largestPartCells));
        });
  };
  r.add(std::move(partition));

  struct Export {
    const char* name;
    ExportKind kind;
    const char* help;
  };
  const Export exports[] = {
      {"export-part", ExportKind::PartFile, "Writes each cell's part, one a line, in grid cell order."},
      {"export-schedule", ExportKind::Schedule,
       "Writes the communication schedule: one line per exchange, \"cycle part_a part_b shared_vertices\"."},
      {"export-partitioned-vtu", ExportKind::PartitionedVtu,
       "Writes the grid as one .vtu with the \"part\" cell array."},
      {"export-pvtu", ExportKind::Pvtu, "Writes a .pvtu with one .vtu piece per part beside it."},
  };
  for (const Export& e : exports) {
    Command c;
    c.name = e.name;
    c.title = QObject::tr("Cannot write the file");
    c.params = {P::file()};
    c.help = QObject::tr(e.help);
    c.run = [&w, kind = e.kind](const CommandArgs& a) { return exportCommand(w, kind, a.text("FILE")); };
    r.add(std::move(c));
  }
}

}  // namespace harley::ui
