#include "panels/PanelsMenu.h"

#include <QAction>
#include <QDockWidget>
#include <QEvent>
#include <QMainWindow>
#include <QMenu>
#include <algorithm>

namespace harley::ui {

namespace {

// A dock's Close (its title bar's button, or a floating dock's window closed) becomes the command; the
// command hides the dock with setVisible, which sends no close event.
class DockCloseRoute : public QObject {
 public:
  DockCloseRoute(QMainWindow* window, RunCommand run) : QObject(window), run_(std::move(run)) {
    setObjectName(kName);
  }
  static constexpr const char* kName = "dockCloseRoute";
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() != QEvent::Close) return false;
    const auto* dock = qobject_cast<QDockWidget*>(watched);
    if (!dock || dockCommandName(dock).isEmpty()) return false;
    event->ignore();
    run_("panel", {dockCommandName(dock), "off"});
    return true;
  }

 private:
  RunCommand run_;
};

}  // namespace

void routeDockCloses(QMainWindow* window, const RunCommand& run) {
  QObject* route = window->findChild<QObject*>(DockCloseRoute::kName, Qt::FindDirectChildrenOnly);
  if (!route) route = new DockCloseRoute(window, run);
  for (QDockWidget* dock : window->findChildren<QDockWidget*>()) {
    dock->removeEventFilter(route);  // once each
    dock->installEventFilter(route);
  }
}

QString dockCommandName(const QDockWidget* dock) {
  QString name = dock->objectName();
  if (name.endsWith(QLatin1String("Dock"))) name.chop(4);
  return name;
}

QAction* panelToggleAction(QDockWidget* dock, const RunCommand& run, QObject* parent) {
  auto* a = new QAction(dock->windowTitle(), parent);
  a->setCheckable(true);
  a->setChecked(dock->isVisible());
  a->setToolTip(QMenu::tr("Show or hide the %1 panel").arg(dock->windowTitle()));
  bindToggleCommand(a, run, "panel", {dockCommandName(dock)});
  QObject::connect(dock, &QDockWidget::visibilityChanged, a, [a, dock] {
    const QSignalBlocker block(a);
    a->setChecked(!dock->isHidden());
  });
  return a;
}

void fillPanelsMenu(QMainWindow* window, QMenu* menu, const RunCommand& run) {
  menu->clear();  // deletes the items made here (the menu owns them), leaves the docks' own toggles
  routeDockCloses(window, run);
  QList<QDockWidget*> docks = window->findChildren<QDockWidget*>();
  std::sort(docks.begin(), docks.end(), [](const QDockWidget* a, const QDockWidget* b) {
    return a->windowTitle().localeAwareCompare(b->windowTitle()) < 0;
  });
  for (QDockWidget* dock : docks) {
    if (dockCommandName(dock).isEmpty()) {  // no name to give the command: the dock's own toggle
      menu->addAction(dock->toggleViewAction());
      continue;
    }
    QAction* a = panelToggleAction(dock, run, menu);
    a->setChecked(!dock->isHidden());
    menu->addAction(a);
  }
}

QMenu* addPanelsMenu(QMainWindow* window, QMenu* parent, const RunCommand& run) {
  QMenu* menu = parent->addMenu(QMenu::tr("&Panels"));
  menu->setObjectName("panelsMenu");
  menu->setToolTipsVisible(true);
  QObject::connect(menu, &QMenu::aboutToShow, window,
                   [window, menu, run] { fillPanelsMenu(window, menu, run); });
  fillPanelsMenu(window, menu, run);
  return menu;
}

}  // namespace harley::ui
