#include "panels/ViewActions.h"

#include <QAction>
#include <QMenu>

#include "panels/DisplayPanel.h"
#include "render/MeshView.h"

namespace harley::ui {

void addDisplayActions(QMenu* menu, DisplayPanel* panel, MeshView* view) {
  menu->setToolTipsVisible(true);
  const auto toggle = [&](const QString& text, const QString& tip, const char* name) {
    QAction* a = menu->addAction(text);
    a->setCheckable(true);
    a->setToolTip(tip);
    a->setObjectName(name);
    return a;
  };
  QAction* edges = toggle(QObject::tr("Show &edges"),
                          QObject::tr("Draw the cell edges (the Display panel's Edges: automatic hides them "
                                      "when they are denser than a few pixels)"),
                          "showEdges");
  QAction* vertices =
      toggle(QObject::tr("Show &vertices"), QObject::tr("Mark the cells' vertices"), "showVertices");
  QAction* curves =
      toggle(QObject::tr("Show &curves"), QObject::tr("Draw the boundary curves"), "showCurves");
  QAction* numbers = toggle(QObject::tr("Show cell &numbers"),
                            QObject::tr("Number the cells when few are in view"), "showCellNumbers");
  QAction* scale =
      toggle(QObject::tr("Show &scale bar"), QObject::tr("A scale bar in model units"), "showScaleBar");
  QAction* box =
      toggle(QObject::tr("&Box zoom"),
             QObject::tr("Drag a box to zoom to it (Z; or shift-drag at any time); Esc cancels"), "boxZoom");
  // Z: B is the edit toolbar's box region.
  box->setShortcut(QKeySequence(Qt::Key_Z));

  const auto sync = [=] {
    const DisplayOptions o = panel->options();
    for (auto [action, on] : {std::pair{vertices, o.vertices}, std::pair{curves, o.curves},
                              std::pair{numbers, o.cellNumbers}, std::pair{scale, o.scaleBar}}) {
      const QSignalBlocker block(action);
      action->setChecked(on);
    }
    const QSignalBlocker block(edges);
    edges->setChecked(view->edgesDrawn());
  };
  const auto set = [panel](auto field) {
    return [panel, field](bool on) {
      DisplayOptions o = panel->options();
      o.*field = on;
      panel->setOptions(o);
    };
  };
  QObject::connect(vertices, &QAction::toggled, panel, set(&DisplayOptions::vertices));
  QObject::connect(curves, &QAction::toggled, panel, set(&DisplayOptions::curves));
  QObject::connect(numbers, &QAction::toggled, panel, set(&DisplayOptions::cellNumbers));
  QObject::connect(scale, &QAction::toggled, panel, set(&DisplayOptions::scaleBar));
  QObject::connect(edges, &QAction::toggled, panel, [panel](bool on) {
    DisplayOptions o = panel->options();
    o.edges = on ? EdgeMode::Shown : EdgeMode::Hidden;
    panel->setOptions(o);
  });
  QObject::connect(box, &QAction::toggled, view, &MeshView::armBoxZoom);
  QObject::connect(view, &MeshView::boxZoomArmedChanged, box, [box](bool armed) {
    const QSignalBlocker block(box);
    box->setChecked(armed);
  });
  QObject::connect(panel, &DisplayPanel::optionsChanged, menu, sync);
  QObject::connect(view, &MeshView::edgesDrawnChanged, menu, sync);
  sync();
}

}  // namespace harley::ui
