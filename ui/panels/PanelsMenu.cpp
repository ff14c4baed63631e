#include "panels/PanelsMenu.h"

#include <QAction>
#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>
#include <algorithm>

namespace harley::ui {

void fillPanelsMenu(QMainWindow* window, QMenu* menu) {
  // The items are the docks' own actions: removing them from the menu leaves them to their docks.
  menu->clear();
  QList<QDockWidget*> docks = window->findChildren<QDockWidget*>();
  std::sort(docks.begin(), docks.end(), [](const QDockWidget* a, const QDockWidget* b) {
    return a->windowTitle().localeAwareCompare(b->windowTitle()) < 0;
  });
  for (QDockWidget* dock : docks) {
    QAction* toggle = dock->toggleViewAction();
    toggle->setToolTip(QMenu::tr("Show or hide the %1 panel").arg(dock->windowTitle()));
    menu->addAction(toggle);
  }
}

QMenu* addPanelsMenu(QMainWindow* window, QMenu* parent) {
  QMenu* menu = parent->addMenu(QMenu::tr("&Panels"));
  menu->setObjectName("panelsMenu");
  menu->setToolTipsVisible(true);
  QObject::connect(menu, &QMenu::aboutToShow, window, [window, menu] { fillPanelsMenu(window, menu); });
  fillPanelsMenu(window, menu);
  return menu;
}

}  // namespace harley::ui
