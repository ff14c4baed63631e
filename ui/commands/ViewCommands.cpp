#include "commands/ViewCommands.h"

#include <QDockWidget>

#include "MainWindow.h"
#include "commands/CommandRegistry.h"
#include "model/DisplaySettings.h"
#include "panels/AboutDialog.h"
#include "panels/PanelsMenu.h"
#include "render/MeshView.h"
#include "tools/EditToolbar.h"

namespace harley::ui {

namespace {

using P = CommandParam;

QString tr(const char* text) { return QObject::tr(text); }

Command viewCommand(const QString& name, std::vector<CommandParam> params, const QString& help) {
  Command c;
  c.name = name;
  c.params = std::move(params);
  c.help = help;
  c.whileBusy = true;
  return c;
}

// The docks by the name `panel` takes (PanelsMenu.h: the object name without "Dock").
std::vector<std::pair<QString, QDockWidget*>> docksByName(MainWindow& w) {
  std::vector<std::pair<QString, QDockWidget*>> out;
  for (QDockWidget* d : w.findChildren<QDockWidget*>())
    if (const QString name = dockCommandName(d); !name.isEmpty()) out.emplace_back(name, d);
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return out;
}

const std::pair<const char*, EditToolbar::Tool> kTools[] = {
    {"select", EditToolbar::Tool::Select},     {"insert", EditToolbar::Tool::Insert},
    {"delete", EditToolbar::Tool::Delete},     {"move", EditToolbar::Tool::Move},
    {"swap", EditToolbar::Tool::Swap},         {"box", EditToolbar::Tool::BoxRegion},
    {"lasso", EditToolbar::Tool::LassoRegion},
};

void addShow(CommandRegistry& r, MainWindow& w) {
  Command show = viewCommand(
      "show",
      {P::choice("ITEM", {"edges", "vertices", "curves", "markers", "cell-numbers", "scale-bar"}),
       P::choice("STATE", {"on", "off", "auto"})},
      tr("Shows or hides the cell edges, the vertices, the boundary curves, their markers' colours (with "
         "the markers' legend), the cell numbers or the scale bar "
         "(the View menu's toggles and the Display panel's boxes); edges auto: drawn when not denser than a "
         "few pixels."));
  show.check = [](const CommandArgs& a) {
    if (a.text("STATE") == "auto" && a.text("ITEM") != "edges") return tr("auto is for the edges only");
    return QString();
  };
  show.run = [&w](const CommandArgs& a) {
    const QString item = a.text("ITEM"), state = a.text("STATE");
    const bool on = state == "on";
    DisplayOptions o = w.displaySettings()->options();
    if (item == "edges")
      o.edges = state == "auto" ? EdgeMode::Automatic : on ? EdgeMode::Shown : EdgeMode::Hidden;
    else if (item == "vertices")
      o.vertices = on;
    else if (item == "curves")
      o.curves = on;
    else if (item == "markers")
      o.markers = on;
    else if (item == "cell-numbers")
      o.cellNumbers = on;
    else
      o.scaleBar = on;
    w.displaySettings()->setOptions(o);
    return CommandResult::ok(tr("%1 %2").arg(item, state));
  };
  r.add(std::move(show));

  Command box = viewCommand("box-zoom", {P::choice("on|off", {"on", "off"})},
                            tr("Arms the box zoom: the next drag on the view zooms to the box it spans (off: "
                               "drops it)."));
  box.run = [&w](const CommandArgs& a) {
    const bool on = a.text("on|off") == "on";
    w.view()->armBoxZoom(on);
    return CommandResult::ok(on ? tr("Drag a box to zoom to it") : tr("Box zoom off"));
  };
  r.add(std::move(box));
}

void addWindow(CommandRegistry& r, MainWindow& w) {
  QStringList panels;
  for (const auto& [name, dock] : docksByName(w)) panels << name;
  Command panel = viewCommand(
      "panel", {P::file("NAME"), P::choice("on|off", {"on", "off"})},
      tr("Shows (on) or hides (off) a panel of the window (View > Panels): %1.").arg(panels.join(", ")));
  panel.run = [&w](const CommandArgs& a) {
    for (const auto& [name, dock] : docksByName(w)) {
      if (name != a.text("NAME")) continue;
      const bool on = a.text("on|off") == "on";
      dock->setVisible(on);
      if (on) dock->raise();
      return CommandResult::ok(tr("%1 panel %2").arg(dock->windowTitle(), on ? tr("shown") : tr("hidden")));
    }
    QStringList known;
    for (const auto& [name, dock] : docksByName(w)) known << name;
    return CommandResult::failed(tr("no panel '%1' (panels: %2)").arg(a.text("NAME"), known.join(", ")));
  };
  r.add(std::move(panel));

  QStringList tools;
  for (const auto& [name, tool] : kTools) tools << name;
  Command tool = viewCommand("tool", {P::choice("NAME", tools)},
                             tr("Chooses the editing tool: select, insert, delete, move, swap, or the box or "
                                "lasso region (the Edit tools toolbar and its keys)."));
  tool.run = [&w](const CommandArgs& a) {
    for (const auto& [name, t] : kTools)
      if (a.text("NAME") == QLatin1String(name)) w.editing()->setTool(t);
    return CommandResult::ok(tr("Tool: %1").arg(a.text("NAME")));
  };
  r.add(std::move(tool));

  Command clear = viewCommand("clear-region", {},
                              tr("Forgets the region the box or lasso tool selected (the toolbar's Clear "
                                 "region)."));
  clear.run = [&w](const CommandArgs&) {
    if (!w.editing()->clearRegion())
      return CommandResult::refused(CommandRefusal::NotApplicable, tr("no region is selected"));
    return CommandResult::ok(tr("Region cleared"));
  };
  r.add(std::move(clear));

  Command limit = viewCommand("undo-limit", {P::integer("N", 0, 1000000)},
                              tr("How many steps Undo keeps (0: no limit); applies at once when the history "
                                 "is empty, else from the next file (Edit > Undo limit)."));
  limit.run = [&w](const CommandArgs& a) {
    w.editing()->controller()->setUndoLimit(int(a.integer("N")));
    return CommandResult::ok(tr("Undo keeps %1 steps").arg(a.integer("N")));
  };
  r.add(std::move(limit));

  Command about = viewCommand("about", {}, tr("Shows the About box: the version and the licences."));
  about.run = [&w](const CommandArgs&) {
    auto* box = new AboutDialog(&w);
    box->setObjectName("aboutDialog");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();  // not exec(): a command never waits for a person
    return CommandResult::ok(QStringLiteral("HARLEY Studio"));
  };
  r.add(std::move(about));
}

}  // namespace

void registerViewCommands(CommandRegistry& registry, MainWindow& window) {
  addShow(registry, window);
  addWindow(registry, window);
}

}  // namespace harley::ui
