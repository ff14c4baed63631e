#include "commands/RegionCommands.h"

#include <QLocale>
#include <memory>
#include <optional>

#include "MainWindow.h"
#include "commands/CommandRegistry.h"
#include "commands/EditCommands.h"
#include "commands/StudioCommands.h"
#include "model/OperationSettings.h"
#include "tools/EditToolbar.h"

namespace harley::ui {

namespace {

using P = CommandParam;

QString tr(const char* text) { return QObject::tr(text); }

std::vector<CommandParam> regionParams() {
  return {P::choice("SHAPE", {"box", "polygon"}), P::real("X Y", -1e300, 1e300).many()};
}

// The region the words give, or what is wrong with them.
std::optional<Region> regionOf(const CommandArgs& a, QString& problem) {
  const std::vector<double> xy = a.reals("X Y");
  if (a.text("SHAPE") == "box") {
    if (xy.size() != 4) {
      problem = tr("a box takes four numbers, two opposite corners X0 Y0 X1 Y1 (%1 given)").arg(xy.size());
      return std::nullopt;
    }
    const Point2 lo{std::min(xy[0], xy[2]), std::min(xy[1], xy[3])};
    const Point2 hi{std::max(xy[0], xy[2]), std::max(xy[1], xy[3])};
    Region r = Region::box(lo, hi);
    problem = QString::fromStdString(r.problem());
    if (!problem.isEmpty()) return std::nullopt;
    return r;
  }
  if (xy.size() % 2 != 0 || xy.size() < 6) {
    problem = tr("a polygon takes three or more points, X Y each (%1 numbers given)").arg(xy.size());
    return std::nullopt;
  }
  std::vector<Point2> points;
  for (std::size_t k = 0; k < xy.size(); k += 2) points.push_back({xy[k], xy[k + 1]});
  Region r = Region::polygon(std::move(points));
  problem = QString::fromStdString(r.problem());
  if (!problem.isEmpty()) return std::nullopt;
  return r;
}

// A region edit's run: the work prepared on the document, the job started, the editor's result the
// command's.
CommandResult runRegionEdit(MainWindow& w, bool refine, const QString& title,
                            std::function<RegionEditOutcome(ProgressObserver&)> work) {
  if (!work)  // the controller refused at once (no mesh)
    return CommandResult::refused(CommandRefusal::EditRefused, tr("there is no mesh to edit"));
  auto applied = std::make_shared<std::optional<EditResult>>();
  return startWindowJob(
      w, title,
      [&w, refine, &work, applied] {
        return w.startRegionEdit(refine, std::move(work), [applied](const EditResult& r) { *applied = r; });
      },
      [applied, title](const JobEnd&) {
        if (!*applied)
          return CommandResult::failed(tr("%1: the result was dropped, as the document changed").arg(title));
        return editCommandResult(**applied);
      });
}

void addRefineRegion(CommandRegistry& r, MainWindow& w) {
  Command c;
  c.name = "refine-region";
  c.title = tr("Cannot refine the region");
  c.params = regionParams();
  c.params.push_back(P::real("DEG", 0, 60).after("min-angle"));
  c.params.push_back(P::real("AR", 1, 1e6).after("aspect-ratio"));
  c.params.push_back(P::integer("N", 0, 1e8).after("max-cells"));
  c.help =
      tr("Refines the cells inside a box (two opposite corners) or a polygon (three or more points) to the "
         "target: a smallest angle of DEG degrees or an aspect ratio of AR, with at most N new cells, and "
         "the cells round the region that it made worse than the mesh was. What is not given is the refine "
         "settings' (the Refinement panel's); what is given becomes them. The Box and Lasso tools' Refine "
         "region runs it.");
  c.check = [](const CommandArgs& a) {
    if (a.has("min-angle") && a.has("aspect-ratio")) return tr("give min-angle or aspect-ratio, not both");
    if (a.has("min-angle") && a.real("min-angle") >= 60)
      return tr("min-angle: no triangle has all its angles above 60 degrees");
    QString problem;
    if (!regionOf(a, problem)) return problem;
    return QString();
  };
  c.run = [&w](const CommandArgs& a) {
    QString problem;
    const Region region = *regionOf(a, problem);
    RefineSettings s = w.operationSettings()->refine();
    if (a.has("min-angle")) {
      s.measure = ShapeMeasure::MinAngle;
      s.target = a.real("min-angle");
    } else if (a.has("aspect-ratio")) {
      s.measure = ShapeMeasure::AspectRatio;
      s.target = a.real("aspect-ratio");
    }
    if (a.has("max-cells")) s.maxCells = std::size_t(a.integer("max-cells"));
    w.operationSettings()->setRefine(s);
    RegionRefinementOptions o;
    o.refinement = s.options();
    o.maxNewCells = o.refinement.maxCells;
    return runRegionEdit(w, true, tr("Refine region"),
                         w.editing()->controller()->prepareRegionEdit(region, o));
  };
  r.add(std::move(c));
}

void addSmoothRegion(CommandRegistry& r, MainWindow& w) {
  Command c;
  c.name = "smooth-region";
  c.title = tr("Cannot smooth the region");
  c.params = regionParams();
  c.params.push_back(P::real("C", 0, 1).after("coefficient"));
  c.params.push_back(P::integer("N", 1, 1000).after("iterations"));
  c.help =
      tr("Laplacian smoothing of the vertices inside a box or a polygon: each moves C of the way to its "
         "neighbours' centre, N times. What is not given is the smooth settings' (the Smoothing panel's); "
         "what is given becomes them. The Box and Lasso tools' Smooth region runs it.");
  c.check = [](const CommandArgs& a) {
    QString problem;
    if (!regionOf(a, problem)) return problem;
    return QString();
  };
  c.run = [&w](const CommandArgs& a) {
    QString problem;
    const Region region = *regionOf(a, problem);
    SmoothSettings s = w.operationSettings()->smooth();
    if (a.has("coefficient")) s.coefficient = a.real("coefficient");
    if (a.has("iterations")) s.iterations = int(a.integer("iterations"));
    w.operationSettings()->setSmooth(s);
    RegionSmoothingOptions o;
    o.coefficient = s.coefficient;
    o.iterations = s.iterations;
    return runRegionEdit(w, false, tr("Smooth region"),
                         w.editing()->controller()->prepareRegionEdit(region, o));
  };
  r.add(std::move(c));
}

}  // namespace

void registerRegionCommands(CommandRegistry& registry, MainWindow& window) {
  addRefineRegion(registry, window);
  addSmoothRegion(registry, window);
}

QStringList regionCommandWords(const Region& region) {
  QStringList words{region.isBox() ? QStringLiteral("box") : QStringLiteral("polygon")};
  for (const Point2& p : region.points())
    words << QString::number(p.x, 'g', QLocale::FloatingPointShortest)
          << QString::number(p.y, 'g', QLocale::FloatingPointShortest);
  return words;
}

}  // namespace harley::ui
