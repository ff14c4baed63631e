#include "commands/LayerCommands.h"

#include <QStringList>
#include <algorithm>
#include <cmath>
#include <limits>

#include "MainWindow.h"
#include "commands/CommandRegistry.h"
#include "commands/StudioCommands.h"
#include "io/Markers.h"
#include "model/Document.h"
#include "model/LayerState.h"
#include "model/OperationSettings.h"
#include "pipeline/LayerReport.h"
#include "util/Errors.h"

namespace harley::ui {

namespace {

using P = CommandParam;

QString tr(const char* text) { return QObject::tr(text); }

constexpr double kAnyReal = std::numeric_limits<double>::infinity();

// What is wrong with `s` as a request (the engine's message), or empty. With `walls`, the walls are
// checked against the document's curves too (when it has any).
QString problemOf(const LayerSettings& s, bool walls, std::size_t curves) {
  try {
    const pipeline::BoundaryLayerRequest r = s.request();
    (void)pipeline::firstLayerHeight(r);
    pipeline::checkLayerOptions(r);
    if (walls && curves > 0 && !r.walls.empty()) pipeline::checkLayerWalls(r, curves);
  } catch (const ImpossibleRequest& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

QString wallsText(const std::vector<std::size_t>& walls) {
  QStringList words;
  for (const std::size_t k : walls) words << QString::number(k);
  return words.isEmpty() ? tr("none") : words.join(',');
}

// "walls 1,2; y+ 1 at Re 6e+06, L 1; growth 1.2; fan 12": the settings as they are now.
QString summaryOf(const LayerSettings& s) {
  QStringList parts{tr("walls %1").arg(wallsText(s.walls))};
  if (s.fromYPlus)
    parts << tr("y+ %1 at Re %2, L %3").arg(s.yplus).arg(s.reynolds).arg(s.refLength);
  else
    parts << tr("first height %1").arg(s.firstHeight);
  parts << tr("growth %1").arg(s.growth);
  if (s.maxLayers) parts << tr("at most %1 layers").arg(s.maxLayers);
  if (s.thickness > 0) parts << tr("at most %1 thick").arg(s.thickness);
  parts << tr("fan %1").arg(s.fan);
  return parts.join("; ");
}

// Sets the layer settings to `s` when they are a request the engine takes (the walls checked against
// the document's curves when `walls`); else fails with the engine's message, the settings unchanged.
CommandResult setLayers(MainWindow& w, const LayerSettings& s, bool walls, const QString& extra = {}) {
  if (const QString problem = problemOf(s, walls, w.document()->markedCurveCount()); !problem.isEmpty())
    return CommandResult::failed(problem);
  w.operationSettings()->setLayers(s);
  return CommandResult::ok((extra.isEmpty() ? QString() : extra + "\n") +
                           tr("Boundary layer: %1").arg(summaryOf(s)));
}

// `N|none` of max-layers and layer-thickness: none is 0 (not given); `value` set, or what is wrong.
QString limitOf(const QString& option, const QString& word, bool whole, double& value) {
  if (word == "none") {
    value = 0;
    return {};
  }
  bool ok = false;
  const double x = word.toDouble(&ok);
  if (!ok || !std::isfinite(x) || (whole && (x != std::floor(x) || x < 0 || x > 1e6)))
    return tr("%1 takes %2 or none, not \"%3\"")
        .arg(option, whole ? tr("a whole number from 0 to 10^6") : tr("a number"), word);
  value = x;
  return {};
}

void addWalls(CommandRegistry& r, MainWindow& w) {
  Command walls;
  walls.name = "layers";
  walls.title = tr("Cannot set the boundary layer");
  walls.params = {P::file("WALLS")};
  walls.help =
      tr("The wall curves of the boundary layer, as harley --layers K[,K...]: curve numbers from 1, or "
         "marker names (a name takes every curve it names), comma-separated; none for no wall. The Boundary "
         "layer panel's wall list and a click on a curve in the view while Pick walls is on run it.");
  walls.run = [&w](const CommandArgs& a) {
    LayerSettings s = w.operationSettings()->layers();
    if (const QString problem = layerWallsOf(
            a.text("WALLS"),
            markersForCurves(w.document()->domain().markers, w.document()->markedCurveCount()), s.walls);
        !problem.isEmpty())
      return CommandResult::failed(problem);
    return setLayers(w, s, true);
  };
  r.add(std::move(walls));
}

void addHeights(CommandRegistry& r, MainWindow& w) {
  Command height;
  height.name = "first-height";
  height.title = tr("Cannot set the boundary layer");
  height.params = {P::real("H", -kAnyReal, kAnyReal)};
  height.help = tr("The first layer's height, the wall to its first point (harley --first-height H).");
  height.run = [&w](const CommandArgs& a) {
    LayerSettings s = w.operationSettings()->layers();
    s.fromYPlus = false;
    s.firstHeight = a.real("H");
    return setLayers(w, s, false);
  };
  r.add(std::move(height));

  Command yplus;
  yplus.name = "yplus";
  yplus.title = tr("Cannot compute the first height");
  yplus.params = {P::real("Y", -kAnyReal, kAnyReal), P::real("RE", -kAnyReal, kAnyReal).after("reynolds"),
                  P::real("L", -kAnyReal, kAnyReal).after("ref-length")};
  yplus.help =
      tr("The y+ calculator: the first height from y+ Y at Reynolds number RE and reference length L (what "
         "is not given is the layer settings'), by the flat-plate estimate Cf = (2 log10 RE - 0.65)^-2.3, "
         "H = Y L / (RE sqrt(Cf / 2)), printed as harley prints it (First layer height: 4.465e-06); the "
         "layers then grow from it (harley --yplus Y --reynolds RE --ref-length L).");
  yplus.run = [&w](const CommandArgs& a) {
    LayerSettings s = w.operationSettings()->layers();
    s.fromYPlus = true;
    s.yplus = a.real("Y");
    if (a.has("reynolds")) s.reynolds = a.real("reynolds");
    if (a.has("ref-length")) s.refLength = a.real("ref-length");
    if (const QString problem = problemOf(s, false, 0); !problem.isEmpty())
      return CommandResult::failed(problem);
    const double h = pipeline::firstLayerHeight(s.request());
    return setLayers(w, s, false, QString::fromStdString(pipeline::firstHeightLine(h)));
  };
  r.add(std::move(yplus));
}

void addShape(CommandRegistry& r, MainWindow& w) {
  Command growth;
  growth.name = "growth";
  growth.title = tr("Cannot set the boundary layer");
  growth.params = {P::real("R", -kAnyReal, kAnyReal)};
  growth.help = tr("The growth ratio: layer j (from 0) is H R^j high, R >= 1 (harley --growth R).");
  growth.run = [&w](const CommandArgs& a) {
    LayerSettings s = w.operationSettings()->layers();
    s.growth = a.real("R");
    return setLayers(w, s, false);
  };
  r.add(std::move(growth));

  const struct {
    const char* name;
    const char* option;
    bool whole;
    const char* help;
  } limits[] = {
      {"max-layers", "--max-layers", true,
       "At most N layers per wall point (harley --max-layers N); none: no limit of its own."},
      {"layer-thickness", "--layer-thickness", false,
       "At most T thick (harley --layer-thickness T): growing fails where a gap holds the layer below it; "
       "none: no limit of its own."},
  };
  for (const auto& l : limits) {
    Command c;
    c.name = l.name;
    c.title = tr("Cannot set the boundary layer");
    c.params = {P::file(l.whole ? "N|none" : "T|none")};
    c.help = tr(l.help);
    c.run = [&w, l](const CommandArgs& a) {
      double value = 0;
      if (const QString problem = limitOf(l.name, a.text(l.whole ? "N|none" : "T|none"), l.whole, value);
          !problem.isEmpty())
        return CommandResult::failed(problem);
      LayerSettings s = w.operationSettings()->layers();
      if (l.whole) {
        pipeline::BoundaryLayerRequest check = s.request();
        check.maxLayers = std::size_t(value);
        check.maxLayersGiven = a.text("N|none") != "none";
        try {
          pipeline::checkLayerOptions(check);  // 0 is "grow at least one layer", as harley says
        } catch (const ImpossibleRequest& e) {
          return CommandResult::failed(QString::fromStdString(e.what()));
        }
        s.maxLayers = std::size_t(value);
      } else {
        pipeline::BoundaryLayerRequest check = s.request();
        check.thickness = value;
        check.thicknessGiven = a.text("T|none") != "none";
        try {
          pipeline::checkLayerOptions(check);
        } catch (const ImpossibleRequest& e) {
          return CommandResult::failed(QString::fromStdString(e.what()));
        }
        s.thickness = value;
      }
      return setLayers(w, s, false);
    };
    r.add(std::move(c));
  }

  Command fan;
  fan.name = "fan";
  fan.title = tr("Cannot set the boundary layer");
  fan.params = {P::integer("N", 0, 1000)};
  fan.help =
      tr("N fan cells per pi of turning at convex corners and trailing edges (harley --fan N; 0: none).");
  fan.run = [&w](const CommandArgs& a) {
    LayerSettings s = w.operationSettings()->layers();
    s.fan = int(a.integer("N"));
    return setLayers(w, s, false);
  };
  r.add(std::move(fan));
}

void addGrowing(CommandRegistry& r, MainWindow& w) {
  Command grow;
  grow.name = "grow-layers";
  grow.title = tr("Cannot grow the boundary layer");
  grow.help =
      tr("Grows the boundary layer of the layer settings on the domain mesh, as harley --layers does (the "
         "size field's parts, when there are any, give the outer size), as one undo step; later refinements "
         "mesh only the region outside it. Says per wall the layers grown and where the fronts stopped, and "
         "the layer's statistics measured from the mesh, as harley prints them.");
  grow.run = [&w](const CommandArgs&) {
    Document* document = w.document();
    return startWindowJob(
        w, tr("Grow boundary layer"), [&w] { return w.startLayers(); },
        [document](const JobEnd&) {
          const LayerState* layers = document->state().layers.get();
          if (!layers) return CommandResult::failed(tr("no boundary layer was grown"));
          pipeline::BoundaryLayerOutcome report;
          report.firstHeight = layers->firstHeight;
          report.walls = layers->walls;
          report.statistics = layers->statistics;
          return CommandResult::ok(QString::fromStdString(pipeline::layerReport(report)).trimmed());
        });
  };
  r.add(std::move(grow));

  Command clear;
  clear.name = "clear-layers";
  clear.help =
      tr("Sets the boundary layer's settings back to their defaults (no wall); a layer grown stays in the "
         "mesh (undo removes it).");
  clear.run = [&w](const CommandArgs&) {
    w.operationSettings()->setLayers({});
    return CommandResult::ok(tr("Boundary layer: %1").arg(summaryOf({})));
  };
  r.add(std::move(clear));
}

}  // namespace

QString layerWallsOf(const QString& walls, const std::vector<Marker>& markers,
                     std::vector<std::size_t>& out) {
  std::vector<std::size_t> curves;
  if (walls != "none") {
    for (const QString& word : walls.split(',')) {
      bool number = false;
      const qlonglong k = word.toLongLong(&number);
      if (number) {
        if (k < 1) return tr("layers %1: curves are numbered from 1").arg(word);
        curves.push_back(std::size_t(k));
        continue;
      }
      const std::size_t before = curves.size();
      for (std::size_t c = 0; c < markers.size(); ++c)
        if (QString::fromStdString(markers[c].name) == word) curves.push_back(c + 1);
      if (curves.size() == before) {
        QStringList names;
        for (const Marker& m : markers) names << QString::fromStdString(m.name);
        return tr("layers %1: no curve is named %1 (the curves' markers: %2)")
            .arg(word, names.isEmpty() ? tr("none") : names.join(", "));
      }
    }
  }
  std::sort(curves.begin(), curves.end());
  curves.erase(std::unique(curves.begin(), curves.end()), curves.end());
  out = std::move(curves);
  return {};
}

void registerLayerCommands(CommandRegistry& registry, MainWindow& window) {
  addWalls(registry, window);
  addHeights(registry, window);
  addShape(registry, window);
  addGrowing(registry, window);
}

}  // namespace harley::ui
