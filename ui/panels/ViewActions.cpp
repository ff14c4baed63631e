#include "panels/ViewActions.h"

#include <QAction>
#include <QMenu>

#include "model/DisplaySettings.h"
#include "render/MeshView.h"

namespace harley::ui {

void addDisplayActions(QMenu* menu, DisplaySettings* display, MeshView* view, const RunCommand& run) {
  menu->setToolTipsVisible(true);
  const auto toggle = [&](const QString& text, const QString& tip, const char* name, const char* item) {
    QAction* a = menu->addAction(text);
    a->setCheckable(true);
    a->setToolTip(tip);
    a->setObjectName(name);
    bindToggleCommand(a, run, "show", {item});
    return a;
  };
  QAction* edges = toggle(QObject::tr("Show &edges"),
                          QObject::tr("Draw the cell edges (the Display panel's Edges: automatic hides them "
                                      "when they are denser than a few pixels)"),
                          "showEdges", "edges");
  QAction* vertices = toggle(QObject::tr("Show &vertices"), QObject::tr("Mark the cells' vertices"),
                             "showVertices", "vertices");
  QAction* curves =
      toggle(QObject::tr("Show &curves"), QObject::tr("Draw the boundary curves"), "showCurves", "curves");
  QAction* markers =
      toggle(QObject::tr("Boundary &markers"),
             QObject::tr("Colour each boundary curve by its marker, with the markers' names in a "
                         "legend (when no field is coloured)"),
             "showMarkers", "markers");
  QAction* numbers =
      toggle(QObject::tr("Show cell &numbers"), QObject::tr("Number the cells when few are in view"),
             "showCellNumbers", "cell-numbers");
  QAction* scale = toggle(QObject::tr("Show &scale bar"), QObject::tr("A scale bar in model units"),
                          "showScaleBar", "scale-bar");
  QAction* box = menu->addAction(QObject::tr("&Box zoom"));
  box->setCheckable(true);
  box->setToolTip(QObject::tr("Drag a box to zoom to it (Z; or shift-drag at any time); Esc cancels"));
  box->setObjectName("boxZoom");
  bindToggleCommand(box, run, "box-zoom");
  // Z: B is the edit toolbar's box region.
  box->setShortcut(QKeySequence(Qt::Key_Z));

  const auto sync = [=] {
    const DisplayOptions o = display->options();
    for (auto [action, on] :
         {std::pair{vertices, o.vertices}, std::pair{curves, o.curves}, std::pair{markers, o.markers},
          std::pair{numbers, o.cellNumbers}, std::pair{scale, o.scaleBar}}) {
      const QSignalBlocker block(action);
      action->setChecked(on);
    }
    const QSignalBlocker block(edges);
    edges->setChecked(view->edgesDrawn());
  };
  QObject::connect(view, &MeshView::boxZoomArmedChanged, box, [box](bool armed) {
    const QSignalBlocker block(box);
    box->setChecked(armed);
  });
  QObject::connect(display, &DisplaySettings::optionsChanged, menu, sync);
  QObject::connect(view, &MeshView::edgesDrawnChanged, menu, sync);
  sync();
}

}  // namespace harley::ui
