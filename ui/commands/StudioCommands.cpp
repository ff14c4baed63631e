#include "commands/StudioCommands.h"

#include <QAction>
#include <QFileInfo>
#include <QImage>
#include <QMenu>
#include <QUndoStack>
#include <algorithm>

#include "KeyboardRules.h"
#include "MainWindow.h"
#include "commands/ActionBinding.h"
#include "commands/CommandRegistry.h"
#include "commands/HelpCommands.h"
#include "commands/HistoryCommands.h"
#include "commands/LayerCommands.h"
#include "commands/PartitionCommands.h"
#include "commands/QualityCommands.h"
#include "commands/SizeCommands.h"
#include "model/DisplaySettings.h"
#include "model/EngineJob.h"
#include "model/OperationSettings.h"
#include "model/PartitionState.h"
#include "model/SizeFieldTask.h"
#include "model/SizeStatisticsTask.h"
#include "render/MeshView.h"
#include "vtk/MeshToVtk.h"

namespace harley::ui {

namespace {

using P = CommandParam;

QString tr(const char* text) { return QObject::tr(text); }

// "123 cells, 70 vertices; target reached" for the document's mesh (its grid's counts; the note of the step
// that made it when `withNote`).
QString meshSummary(const Document& document, bool withNote = true) {
  const DocumentView m = document.view();
  if (!m.mesh) return tr("no mesh");
  QString s = tr("%1 cells, %2 vertices")
                  .arg(m.mesh->cellCount())
                  .arg(vtkio::cellVertices(*m.mesh).size());  // the grid's points: no box corner
  if (withNote && !m.note.isEmpty()) s += "; " + m.note;
  return s;
}

// A synchronous operation of the window returning its error message (empty on success).
CommandResult fromError(const QString& error, const QString& done) {
  return error.isEmpty() ? CommandResult::ok(done) : CommandResult::failed(error);
}

void addOpening(CommandRegistry& r, MainWindow& w) {
  Command open;
  open.name = "open";
  open.title = tr("Cannot open the file");
  open.params = {P::flag("--discard"), P::file()};
  open.help =
      tr("Opens a point/curve file or a HARLEY grid (told apart by content). A mesh with changes that are "
         "not exported is never dropped silently: the console asks as the menus do (Export, Discard or "
         "Cancel); a commands file fails here unless --discard says to drop them.");
  open.run = [&w](const CommandArgs& a) {
    const QString path = a.text("FILE");
    if (CommandResult kept = mayReplace(w, a); kept.failedNow()) return kept;
    // Read off the GUI thread; the summary when the document holds the file.
    return startWindowJob(
        w, tr("Open"), [&w, &path] { return w.startOpen(path); },
        [&w, path](const JobEnd&) {
          const Document& d = *w.document();
          if (d.hasMesh()) return CommandResult::ok(tr("Opened the grid %1: %2").arg(path, meshSummary(d)));
          return CommandResult::ok(tr("Opened %1: %2 curves, %3 interior points")
                                       .arg(path)
                                       .arg(d.input().curves.size())
                                       .arg(d.input().interior.size()));
        });
  };
  r.add(std::move(open));

  Command solution;
  solution.name = "open-solution";
  solution.title = tr("Cannot open the solution");
  solution.params = {P::file()};
  solution.help = tr("Opens a flow solution for the grid that is open (as many points, in its order).");
  solution.run = [&w](const CommandArgs& a) {
    const QString path = a.text("FILE");
    // Read off the GUI thread (a job, as `open`).
    return startWindowJob(
        w, tr("Open solution"), [&w, &path] { return w.startOpenSolution(path); },
        [path](const JobEnd&) { return CommandResult::ok(tr("Opened the solution %1").arg(path)); });
  };
  r.add(std::move(solution));

  Command drop;
  drop.name = "drop";
  drop.title = tr("Cannot open the file");
  drop.params = {P::flag("--discard"), P::file().many()};
  drop.help = tr(
      "Opens files as dropping them on the window does: each told apart by its content, the grids and point "
      "files first, then the solutions for the grid. One file that is not a solution is `open FILE`; "
      "unexported changes are kept or asked about as `open` does.");
  drop.run = [&w, &r](const CommandArgs& a) {
    const QStringList files = a.words("FILE");
    const bool replaces = std::any_of(files.begin(), files.end(), [](const QString& f) {
      return MainWindow::fileKind(f) != FileKind::Solution;
    });
    if (files.size() == 1 && replaces) {  // one file: the open command itself, its job and its question
      CommandArgs open = a;
      open.set("FILE", files.first());
      return r.find("open")->run(open);
    }
    if (replaces)
      if (CommandResult kept = mayReplace(w, a); kept.failedNow()) return kept;
    return fromError(w.openFiles(files), tr("Opened %1").arg(files.join(", ")));
  };
  r.add(std::move(drop));
}

void addMeshing(CommandRegistry& r, MainWindow& w) {
  Command triangulate;
  triangulate.name = "triangulate";
  triangulate.title = tr("Cannot triangulate");
  triangulate.params = {P::choice("CRITERION", {"maxmin", "minmax"}).orNot()};
  triangulate.help =
      tr("Triangulates the open input with MaxMin or MinMax swapping (without: the triangulate settings' "
         "choice, the Triangulate panel's; the one given becomes it).");
  triangulate.run = [&w](const CommandArgs& a) {
    return startWindowJob(w, tr("Triangulate"), [&w, &a] {
      if (!a.has("CRITERION")) return w.startTriangulation();
      return w.startTriangulation(a.text("CRITERION") == "maxmin" ? SwapCriterion::MaxMin
                                                                  : SwapCriterion::MinMax);
    });
  };
  r.add(std::move(triangulate));

  Command refine;
  refine.name = "refine";
  refine.title = tr("Cannot refine");
  const RefineTargetParams target = refineTargetParams();
  refine.params = target.params;
  refine.check = target.check;
  refine.help =
      tr("Steiner refinement of the domain mesh until every cell meets TARGET (maximum aspect ratio, or "
         "minimum angle in degrees) or the mesh has N cells. What is not given is the refine settings' (the "
         "Refinement panel's); what is given becomes them.");
  refine.run = [&w](const CommandArgs& a) {
    const RefineSettings s = applyRefineArguments(w, a);
    const std::size_t before = w.document()->hasMesh() ? w.document()->view().mesh->cellCount() : 0;
    Document* document = w.document();
    return startWindowJob(
        w, tr("Refine"), [&w] { return w.startRefinement(); },
        [document, before, limit = s.maxCells](const JobEnd& end) {
          // A refinement that added no cell says why, not only the stop (issue 17: a limit below the
          // triangulation's count "reached" the limit at once).
          const std::size_t after = document->view().mesh->cellCount();
          if (after != before) return CommandResult::ok(end.title + ": " + meshSummary(*document));
          if (limit != 0 && before >= limit)
            return CommandResult::ok(
                tr("%1: nothing was refined: the mesh has %2 cells already, and max-cells "
                   "is %3 (give a larger max-cells, or 0 for none)")
                    .arg(end.title)
                    .arg(before)
                    .arg(limit));
          return CommandResult::ok(tr("%1: nothing was refined: %2").arg(end.title, meshSummary(*document)));
        });
  };
  r.add(std::move(refine));

  Command smooth;
  smooth.name = "smooth";
  smooth.title = tr("Cannot smooth");
  smooth.params = {P::real("COEFF", 0, 1).orNot(), P::integer("ITERS", 1, 1000).withPrevious()};
  smooth.help = tr(
      "Laplacian smoothing: each vertex moves COEFF of the way to its neighbours' centre, ITERS times "
      "(boundary points stay; without arguments: the smooth settings', the Smoothing panel's; the ones given "
      "become them).");
  smooth.run = [&w](const CommandArgs& a) {
    if (a.has("COEFF")) {
      SmoothSettings s = w.operationSettings()->smooth();
      s.coefficient = a.real("COEFF");
      s.iterations = int(a.integer("ITERS"));
      w.operationSettings()->setSmooth(s);
    }
    return startWindowJob(w, tr("Smooth"), [&w] { return w.startSmoothing(); });
  };
  r.add(std::move(smooth));

  Command adapt;
  adapt.name = "adapt";
  adapt.title = tr("Cannot adapt");
  adapt.params = {P::integer("IVAL", 1, 10).orNot(), P::real("P", 0, 1).after("power"),
                  P::real("E", 0, 1e12).after("max-error"), P::integer("N", 0, 1e8).after("max-cells")};
  adapt.help =
      tr("One cycle of adaptation to the solution by refinement measure IVAL (the -r of harley) with the "
         "divided difference's power P, until the worst measure is at most E or the mesh has N cells. What "
         "is not given is the adapt settings' (the Adapt panel's); what is given becomes them.");
  adapt.run = [&w](const CommandArgs& a) {
    AdaptSettings s = w.operationSettings()->adapt();
    if (a.has("IVAL")) s.measure = int(a.integer("IVAL"));
    if (a.has("power")) s.power = a.real("power");
    if (a.has("max-error")) s.maxError = a.real("max-error");
    if (a.has("max-cells")) s.maxCells = std::size_t(a.integer("max-cells"));
    w.operationSettings()->setAdapt(s);
    return startWindowJob(w, tr("Adapt"), [&w] { return w.startAdaptation(); });
  };
  r.add(std::move(adapt));

  Command again;
  again.name = "adapt-again";
  again.title = tr("Cannot adapt again");
  again.help =
      tr("The next adaptation cycle on an adaptation's result, its cell limit grown by the last "
         "cycle's factor.");
  again.run = [&w](const CommandArgs&) {
    return startWindowJob(w, tr("Adapt again"), [&w] { return w.startAdaptAgain(); });
  };
  r.add(std::move(again));

  Command cancel;
  cancel.name = "cancel";
  cancel.help = tr("Asks the running operation to stop (a refinement keeps the mesh so far).");
  cancel.whileBusy = true;
  cancel.run = [&w](const CommandArgs&) {
    if (!w.job()->isRunning())
      return CommandResult::refused(CommandRefusal::NotApplicable, tr("nothing is running"));
    w.job()->cancel();
    return CommandResult::ok(tr("Cancelling"));
  };
  r.add(std::move(cancel));
}

void addHistory(CommandRegistry& r, MainWindow& w) {
  for (const bool isUndo : {true, false}) {
    Command c;
    c.name = isUndo ? "undo" : "redo";
    c.title = isUndo ? tr("Cannot undo") : tr("Cannot redo");
    c.help = isUndo ? tr("Undoes the last change of the mesh (an operation, or opening a solution).")
                    : tr("Redoes the change undo undid.");
    c.run = [&w, isUndo](const CommandArgs&) {
      QUndoStack* stack = w.document()->undoStack();
      if (isUndo ? !stack->canUndo() : !stack->canRedo())
        return CommandResult::failed(isUndo ? tr("nothing to undo") : tr("nothing to redo"));
      const QString step = isUndo ? stack->undoText() : stack->redoText();
      isUndo ? stack->undo() : stack->redo();
      // The summary of the mesh now, with its note only after a redo: after an undo the note is the step
      // before's, not the undone step's.
      return CommandResult::ok((isUndo ? tr("Undid %1: back to %2") : tr("Redid %1: %2"))
                                   .arg(step, meshSummary(*w.document(), !isUndo)));
    };
    r.add(std::move(c));
  }
}

void addDisplay(CommandRegistry& r, MainWindow& w) {
  Command colour;
  colour.name = "colour-by";
  colour.params = {P::choice("NAME", colourByNames()), P::integer("N", 0, 1e6).after("bisection")};
  colour.help =
      tr("Colours the cells by a quality measure, a flow scalar of the solution, the Adapt panel's "
         "refinement measure, the size field h (size), the partition's parts, a spectral bisection's Fiedler "
         "vector (bisection N, "
         "breadth-first from 0, the whole mesh's), or one colour (uniform). Parts and the Fiedler vector "
         "need a partition (a spectral one for the Fiedler vector).");
  colour.whileBusy = true;
  colour.check = [](const CommandArgs& a) {
    if (a.has("bisection") && a.text("NAME") != "fiedler") return tr("bisection N is for colour-by fiedler");
    return QString();
  };
  colour.run = [&w](const CommandArgs& a) {
    ColourBy c = *colourByName(a.text("NAME"));
    if (c.kind == ColourBy::Kind::Measure) c.measure = w.operationSettings()->adapt().measureChoice();
    if (a.has("bisection")) c.bisection = int(a.integer("bisection"));
    const DocumentView m = w.document()->view();
    const PartitionState* partition = m.partition;
    if (c.kind == ColourBy::Kind::Part && !partition)
      return CommandResult::refused(CommandRefusal::NotApplicable,
                                    tr("there is no partition to colour by: partition the mesh first "
                                       "(partition DIM)"));
    const auto hasFiedler = [partition](std::size_t node) {
      return partition && node < partition->result.bisections.size() &&
             !partition->result.bisections[node].fiedlerVector.empty();
    };
    if (c.kind == ColourBy::Kind::Fiedler && !hasFiedler(std::size_t(c.bisection)))
      return CommandResult::refused(
          CommandRefusal::NotApplicable,
          tr("there is no Fiedler vector of bisection %1 to show: partition the mesh "
             "by spectral bisection first (partition DIM spectral)")
              .arg(c.bisection));
    w.displaySettings()->setColourBy(c);
    const bool needsSolution = c.kind == ColourBy::Kind::Flow || c.kind == ColourBy::Kind::Measure;
    QString out = tr("Colouring by %1").arg(a.text("NAME"));
    if (needsSolution && !m.solution) out += tr(" (shown when a solution is open)");
    if (c.kind == ColourBy::Kind::Size && w.operationSettings()->size().spec.empty())
      out += tr(" (shown over a domain's curves once the size field has parts)");
    return CommandResult::ok(out);
  };
  r.add(std::move(colour));

  Command contours;
  contours.name = "contours";
  contours.params = {P::integer("N", 0, 200)};
  contours.help = tr("Draws N contour levels of the flow scalar the cells are coloured by (0: none).");
  contours.whileBusy = true;
  contours.run = [&w](const CommandArgs& a) {
    const int n = int(a.integer("N"));
    DisplaySettings* d = w.displaySettings();
    d->setContours(n > 0, n > 0 ? n : d->contourLevels());
    return CommandResult::ok(n > 0 ? tr("%1 contour levels").arg(n) : tr("No contours"));
  };
  r.add(std::move(contours));

  Command fit;
  fit.name = "fit";
  fit.help = tr("Fits the view to the mesh.");
  fit.whileBusy = true;
  fit.run = [&w](const CommandArgs&) {
    w.view()->fitToView();
    return CommandResult::ok();
  };
  r.add(std::move(fit));
}

void addExports(CommandRegistry& r, MainWindow& w) {
  struct Export {
    const char* name;
    ExportKind kind;
    const char* help;
  };
  const Export exports[] = {
      {"export-grid", ExportKind::Grid, "Writes the mesh as a HARLEY grid file."},
      {"export-vtu", ExportKind::Vtu,
       "Writes the mesh as a VTK .vtu file (with the solution and the Adapt panel's measure when there is a "
       "solution)."},
      {"export-solution", ExportKind::Solution,
       "Writes the solution in the order of the grid export-grid writes, in the encoding it was read in."},
  };
  for (const Export& e : exports) {
    Command c;
    c.name = e.name;
    c.title = tr("Cannot write the file");
    c.params = {P::file()};
    c.help = tr(e.help);
    c.run = [&w, kind = e.kind](const CommandArgs& a) { return exportCommand(w, kind, a.text("FILE")); };
    r.add(std::move(c));
  }
  // The mesh in whichever registered format the name selects, as `harley -o` chooses.
  QStringList formats;
  for (const pipeline::MeshFormat* f : meshFormats().formats())
    formats << QString::fromStdString(f->name() + " (" + f->extensions().front() + ")");
  Command any;
  any.name = "export";
  any.title = tr("Cannot write the file");
  any.params = {P::file()};
  any.help = tr("Writes the mesh in the format the file name's extension selects: %1; any other name is a "
                "HARLEY grid.")
                 .arg(formats.join(", "));
  any.run = [&w](const CommandArgs& a) { return exportCommand(w, ExportKind::ByName, a.text("FILE")); };
  r.add(std::move(any));
  Command screenshot;
  screenshot.name = "screenshot";
  screenshot.title = tr("Cannot write the file");
  screenshot.params = {P::file(), P::integer("W", 16, 8192).orNot(),
                       P::integer("H", 16, 8192).withPrevious()};
  screenshot.help =
      tr("Saves the mesh view as a PNG image: at the view's size, or W by H pixels showing what the view "
         "shows (the view's part of the model fitted into the picture, centred).");
  screenshot.run = [&w](const CommandArgs& a) {
    const QString path = a.text("FILE");
    std::optional<QSize> size;
    if (a.has("W")) size = QSize(int(a.integer("W")), int(a.integer("H")));
    return fromError(w.exportPng(path, size), tr("Wrote %1").arg(path));
  };
  r.add(std::move(screenshot));
  Command window;
  window.name = "window-screenshot";
  window.params = {P::file()};
  window.help = tr("Saves the whole window, panels included, as a PNG image (for documentation).");
  window.whileBusy = true;
  window.run = [&w](const CommandArgs& a) {
    const QString path = a.text("FILE");
    // The document's picture, not the one before it (a large mesh's is built on a worker, as h is).
    w.sizeFieldTask()->deliverNow();
    w.sizeStatisticsTask()->deliverNow();  // the Size panel's statistics of that field
    w.view()->waitForScene(true);
    const QImage image = w.grab().toImage();
    if (image.isNull() || !image.save(path, "PNG"))
      return CommandResult::failed(tr("cannot write %1").arg(path));
    return CommandResult::ok(tr("Wrote %1").arg(path));
  };
  r.add(std::move(window));

  Command quit;
  quit.name = "quit";
  quit.help = tr("Ends the session (a commands file ends here with status 0; the window closes).");
  quit.whileBusy = true;
  quit.run = [](const CommandArgs&) { return CommandResult::endSession(); };
  r.add(std::move(quit));
}

}  // namespace

CommandResult mayReplace(MainWindow& w, const CommandArgs& a) {
  const ChangesRule rule = a.flag("--discard")                   ? ChangesRule::Discard
                           : a.source() == CommandSource::Script ? ChangesRule::Keep
                                                                 : ChangesRule::Ask;
  switch (w.mayReplaceDocument(rule)) {
    case ChangesVerdict::GoOn:
      break;
    case ChangesVerdict::Cancelled:
      return CommandResult::refused(CommandRefusal::Cancelled,
                                    tr("cancelled: the mesh and its unexported changes are kept"));
    case ChangesVerdict::Kept:
      return CommandResult::refused(
          CommandRefusal::UnexportedChanges,
          tr("the mesh has changes that are not exported; they are kept: export them first (export-grid "
             "FILE), or write open --discard FILE to drop them"));
  }
  return CommandResult::ok();
}

CommandResult startWindowJob(MainWindow& w, const QString& what, const std::function<bool()>& start,
                             std::function<CommandResult(const JobEnd&)> complete) {
  // Busy was answered by the registry (CommandRegistry::refusalNow) before the handler ran.
  MainWindow::ReportCapture capture(w);
  if (!start()) {
    const QString why = capture.text();
    return CommandResult::failed(why.isEmpty() ? tr("%1 did not start").arg(what) : why);
  }
  Document* document = w.document();
  return CommandResult::started(
      tr("%1 running").arg(what), [document, complete = std::move(complete)](const JobEnd& end) {
        switch (end.kind) {
          case JobEnd::Kind::Finished:
            return complete ? complete(end) : CommandResult::ok(end.title + ": " + meshSummary(*document));
          case JobEnd::Kind::Failed:
            return CommandResult::failed(end.message);
          case JobEnd::Kind::Cancelled:
            break;
        }
        return CommandResult::refused(CommandRefusal::Cancelled,
                                      tr("%1 cancelled; the mesh is as it was").arg(end.title));
      });
}

RefineTargetParams refineTargetParams() {
  RefineTargetParams t;
  t.params = {P::choice("MEASURE", {"aspect-ratio", "min-angle"}).orNot(),
              P::real("TARGET", 0, 1e6).withPrevious(), P::integer("N", 0, 1e8).after("max-cells")};
  t.check = [](const CommandArgs& a) {
    if (a.text("MEASURE") == "min-angle" && a.real("TARGET") >= 60)
      return tr("TARGET: no triangle has all its angles above 60 degrees");
    return QString();
  };
  return t;
}

RefineSettings applyRefineArguments(MainWindow& w, const CommandArgs& a) {
  RefineSettings s = w.operationSettings()->refine();
  if (a.has("MEASURE")) {
    s.measure = a.text("MEASURE") == "min-angle" ? ShapeMeasure::MinAngle : ShapeMeasure::AspectRatio;
    s.target = a.real("TARGET");
  }
  if (a.has("max-cells")) s.maxCells = std::size_t(a.integer("max-cells"));
  w.operationSettings()->setRefine(s);
  return s;
}

CommandResult exportCommand(MainWindow& w, ExportKind kind, const QString& path) {
  return startWindowJob(
      w, tr("Export"), [&w, kind, &path] { return w.startExport(kind, path); },
      [path](const JobEnd&) { return CommandResult::ok(tr("Wrote %1").arg(path)); });
}

std::optional<ColourBy> colourByName(const QString& name) {
  for (FlowScalar f : kFlowScalars)
    if (name == QLatin1String(flowScalarKey(f))) return ColourBy::byFlow(f);
  if (name == "measure") return ColourBy::byMeasure({});
  if (name == "min-angle") return ColourBy::byQuality(CellMeasure::MinAngle);
  if (name == "max-angle") return ColourBy::byQuality(CellMeasure::MaxAngle);
  if (name == "aspect-ratio") return ColourBy::byQuality(CellMeasure::AspectRatio);
  if (name == "area") return ColourBy::byQuality(CellMeasure::Area);
  if (name == "part") return ColourBy::byPart();
  if (name == "fiedler") return ColourBy::byFiedler(0);
  if (name == "size") return ColourBy::bySize();
  if (name == "uniform") return ColourBy::uniform();
  return std::nullopt;
}

QStringList colourByNames() {
  QStringList names;
  for (FlowScalar f : kFlowScalars) names << QLatin1String(flowScalarKey(f));
  names << "measure"
        << "min-angle"
        << "max-angle"
        << "aspect-ratio"
        << "area"
        << "part"
        << "fiedler"
        << "size"
        << "uniform";
  return names;
}

QString colourByNameOf(const ColourBy& colour) {
  for (const QString& name : colourByNames()) {
    const ColourBy c = *colourByName(name);
    if (c.kind == colour.kind && (c.kind != ColourBy::Kind::Quality || c.quality == colour.quality) &&
        (c.kind != ColourBy::Kind::Flow || c.flow == colour.flow))
      return name;
  }
  return {};
}

void registerStudioCommands(CommandRegistry& registry, MainWindow& window) {
  addOpening(registry, window);
  addMeshing(registry, window);
  addHistory(registry, window);
  addDisplay(registry, window);
  addExports(registry, window);
  registerPartitionCommands(registry, window);
  registerQualityCommands(registry, window);
  registerSizeCommands(registry, window);
  registerLayerCommands(registry, window);
  registerHelpCommands(registry, window);
  registerHistoryCommands(registry);
}

void addUndoRedoActions(MainWindow& window, QMenu& menu) {
  QUndoStack* stack = window.document()->undoStack();
  const RunCommand run = [&window](const QString& name, const QStringList& arguments) {
    window.runCommand(name, arguments);
  };
  QAction* undo = menu.addAction(QObject::tr("&Undo"));
  bindCommand(undo, run, "undo");
  undo->setShortcuts(KeyboardRules::undoKeys());  // the window's whatever has the focus (KeyboardRules.h)
  undo->setToolTip(QObject::tr("Undo the last change of the mesh (the undo command)"));
  QAction* redo = menu.addAction(QObject::tr("&Redo"));
  bindCommand(redo, run, "redo");
  redo->setShortcuts(KeyboardRules::redoKeys());
  redo->setToolTip(QObject::tr("Redo the change undo undid (the redo command)"));
  const auto follow = [stack, undo, redo] {
    undo->setEnabled(stack->canUndo());
    redo->setEnabled(stack->canRedo());
    undo->setText(stack->canUndo() ? QObject::tr("&Undo %1").arg(stack->undoText()) : QObject::tr("&Undo"));
    redo->setText(stack->canRedo() ? QObject::tr("&Redo %1").arg(stack->redoText()) : QObject::tr("&Redo"));
  };
  QObject::connect(stack, &QUndoStack::indexChanged, undo, follow);
  QObject::connect(stack, &QUndoStack::cleanChanged, undo, follow);
  follow();
}

}  // namespace harley::ui
