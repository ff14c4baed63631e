#include "commands/SizeCommands.h"

#include <sstream>
#include <stdexcept>

#include "MainWindow.h"
#include "commands/CommandRegistry.h"
#include "commands/StudioCommands.h"
#include "model/Document.h"
#include "model/OperationSettings.h"
#include "model/SizeFieldTask.h"
#include "panels/SizePanel.h"
#include "size/EdgeSizeRatios.h"
#include "size/SizeSpecText.h"
#include "util/Errors.h"

namespace harley::ui {

namespace {

using P = CommandParam;

QString tr(const char* text) { return QObject::tr(text); }

// The number of curves a part may name: the mesh's domain's, else the open input's (0: nothing to check
// against yet; buildSizeField checks again when the field is built).
std::size_t curvesOf(MainWindow& w) {
  const Document& d = *w.document();
  if (d.hasMesh()) return d.view().curves.size();
  return d.input().curves.size();
}

// What is wrong with `spec` for the document (empty: nothing): validateSizeSpec's message, or the curve a
// part names that the document does not have.
QString problemOf(const SizeSpec& spec, std::size_t curves) {
  try {
    validateSizeSpec(spec);
    if (curves == 0) return {};
    validateSizeSpecCurves(spec, curves);
    for (const CurveSpacing& s : spec.curveSpacing)
      if (s.curve > curves)
        return tr("--curve-spacing %1: there is no curve %2 (the input has %3 curves)")
            .arg(QString::fromStdString(curveSpacingText(s)))
            .arg(s.curve)
            .arg(curves);
  } catch (const ImpossibleRequest& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

// "2 attractors, 1 box, grading 1.2": the parts the settings hold now.
QString partsSummary(const SizeSpec& s) {
  QStringList parts;
  if (s.sizeMax) parts << tr("max %1").arg(*s.sizeMax);
  if (s.sizeMin) parts << tr("min %1").arg(*s.sizeMin);
  const auto count = [&parts](std::size_t n, const char* one, const char* many) {
    if (n) parts << QStringLiteral("%1 %2").arg(n).arg(n == 1 ? tr(one) : tr(many));
  };
  count(s.attractors.size(), "attractor", "attractors");
  count(s.boxes.size(), "box", "boxes");
  count(s.discs.size(), "disc", "discs");
  count(s.expressions.size(), "expression", "expressions");
  count(s.curveSpacing.size(), "curve spacing", "curve spacings");
  parts << tr("grading %1").arg(s.grading);
  if (s.smoothingSweeps) parts << tr("size smoothing %1").arg(*s.smoothingSweeps);
  return parts.join(", ");
}

// Sets the size settings to `spec` when the document can take it; else fails with the reason, the settings
// unchanged.
CommandResult setSpec(MainWindow& w, const SizeSpec& spec, const QString& done) {
  if (const QString problem = problemOf(spec, curvesOf(w)); !problem.isEmpty())
    return CommandResult::failed(problem);
  SizeSettings settings = w.operationSettings()->size();  // the parts switched off stay so
  settings.spec = spec;
  w.operationSettings()->setSize(settings);
  return CommandResult::ok(tr("%1; the size field: %2").arg(done, partsSummary(spec)));
}

struct PartCommand {
  const char* name;
  const char* value;
  const char* help;
};

void addParts(CommandRegistry& r, MainWindow& w) {
  const PartCommand parts[] = {
      {"size-max", "H",
       "No size above H (harley's --size-max; by default the longer side of the curves' box)."},
      {"size-min", "H", "No size below H, whatever the other parts say (--size-min)."},
      {"attractor", "curve:K:HMIN:D1:HMAX:D2",
       "Adds a Threshold attractor: HMIN within D1 of curve K (or point:X,Y:...), HMAX beyond D2, linear "
       "between (--attractor)."},
      {"size-box", "X0,Y0,X1,Y1:H:W", "Adds a box: H inside, growing to the maximum over W (--size-box)."},
      {"size-disc", "X,Y,R:H:W",
       "Adds a disc: H within R of (X,Y), growing to the maximum over W (--size-disc)."},
      {"size-expr", "EXPR", "Adds a muParser expression of x and y, quoted as one word (--size-expr)."},
      {"curve-spacing", "K:H",
       "Adds a resampling of curve K (K:H, or K:curvature:N) to the size field file (--curve-spacing)."},
      {"grading", "R", "The gradation ratio, at least 1 (--grading; 1.2 by default)."},
      {"size-smoothing", "N",
       "Sweeps of the size smoothing after refinement to size, which brings neighbouring cells within the "
       "grading; 0 turns it off, the fastest (--size-smoothing; 3 by default)."},
  };
  for (const PartCommand& part : parts) {
    Command c;
    c.name = part.name;
    c.title = tr("Cannot set the size field");
    c.params = {P::file(part.value)};
    c.help = tr(part.help);
    c.run = [&w, name = std::string(part.name), key = QString(part.value)](const CommandArgs& a) {
      SizeSpec spec = w.operationSettings()->size().spec;
      const std::string value = a.text(key).toStdString();
      try {
        applySizeOption(name, value, spec);
      } catch (const SizeTextError& e) {
        return CommandResult::failed(QString::fromStdString(e.what()));
      }
      return setSpec(w, spec, QString::fromStdString(name + " " + value));
    };
    r.add(std::move(c));
  }
}

void addFiles(CommandRegistry& r, MainWindow& w) {
  Command open;
  open.name = "size-field";
  open.title = tr("Cannot read the size field");
  open.params = {P::file()};
  open.help =
      tr("Reads a size-field file (harley --size-field's, docs/formats.md): its parts replace the size "
         "settings'.");
  open.run = [&w](const CommandArgs& a) {
    const QString path = a.text("FILE");
    SizeSpec spec;
    try {
      spec = readSizeFieldFile(path.toStdString());
    } catch (const InputError& e) {
      return CommandResult::failed(QString::fromStdString(e.what()));
    }
    return setSpec(w, spec, tr("Read %1").arg(path));
  };
  r.add(std::move(open));

  Command save;
  save.name = "save-size-field";
  save.title = tr("Cannot write the file");
  save.params = {P::file()};
  save.help = tr("Writes the size settings as a size-field file that harley --size-field reads.");
  save.run = [&w](const CommandArgs& a) {
    const QString path = a.text("FILE");
    try {
      writeSizeFieldFile(path.toStdString(), w.operationSettings()->size().spec);
    } catch (const std::exception& e) {
      return CommandResult::failed(QString::fromStdString(e.what()));
    }
    return CommandResult::ok(tr("Wrote %1").arg(path));
  };
  r.add(std::move(save));

  Command clear;
  clear.name = "clear-size";
  clear.help = tr("Removes every part of the size field, those switched off too (the grading back to 1.2).");
  clear.run = [&w](const CommandArgs&) {
    w.operationSettings()->setSize({});
    return CommandResult::ok(tr("The size field has no parts"));
  };
  r.add(std::move(clear));
}

void addRefineToSize(CommandRegistry& r, MainWindow& w) {
  Command refine;
  refine.name = "refine-size";
  refine.title = tr("Cannot refine");
  const RefineTargetParams target = refineTargetParams();
  refine.params = target.params;
  refine.check = target.check;
  refine.help =
      tr("Refines the domain mesh until every cell's longest edge is at most 1.4 times the size field's h at "
         "its centroid, and meets TARGET (aspect-ratio or min-angle; 0: none) if one is set, up to N cells "
         "(0: no "
         "limit), as harley refines with a size field. What is not given is the refine settings'.");
  refine.run = [&w](const CommandArgs& a) {
    if (const QString problem = problemOf(w.operationSettings()->size().spec, curvesOf(w));
        !problem.isEmpty())
      return CommandResult::failed(problem);
    applyRefineArguments(w, a);
    return startWindowJob(w, tr("Refine to size"), [&w] { return w.startRefinement(true); });
  };
  r.add(std::move(refine));
}

void addStatistics(CommandRegistry& r, MainWindow& w) {
  Command statistics;
  statistics.name = "size-statistics";
  statistics.help =
      tr("Prints how the mesh follows the size field, as the Size panel shows it: the share of its edges "
         "within [0.7, 1.4] of h at their midpoint, and the histogram of length / h (each bin's count).");
  statistics.run = [&w](const CommandArgs&) {
    if (!w.document()->hasMesh())
      return CommandResult::refused(CommandRefusal::NotApplicable, tr("there is no mesh: triangulate first"));
    if (w.operationSettings()->size().spec.empty())
      return CommandResult::refused(CommandRefusal::NotApplicable,
                                    tr("the size field has no parts: add one (size-max H, attractor ...)"));
    w.sizeFieldTask()->deliverNow();  // the field of the parts as they are now, if it is being built
    const std::shared_ptr<const GradedSizeField>& field = w.sizeFieldTask()->field();
    if (!field) return CommandResult::failed(w.sizeFieldTask()->note());
    const EdgeSizeRatios ratios = edgeSizeRatios(w.document()->domain().mesh, *field);
    return CommandResult::ok(sizeShareText(ratios) + "\n" + sizeHistogramText(ratios));
  };
  r.add(std::move(statistics));
}

}  // namespace

void registerSizeCommands(CommandRegistry& registry, MainWindow& window) {
  addParts(registry, window);
  addFiles(registry, window);
  addRefineToSize(registry, window);
  addStatistics(registry, window);
}

}  // namespace harley::ui
