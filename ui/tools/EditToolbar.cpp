#include "tools/EditToolbar.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QDockWidget>
#include <QInputDialog>
#include <QLabel>
#include <QMainWindow>
#include <QStatusBar>
#include <QToolBar>

#include "commands/ActionBinding.h"
#include "commands/RegionCommands.h"
#include "model/EditController.h"
#include "model/Picking.h"
#include "panels/PropertiesPanel.h"
#include "render/MeshView.h"
#include "tools/ClickTools.h"
#include "tools/MoveTool.h"
#include "tools/RegionTool.h"

namespace harley::ui {

EditToolbar::EditToolbar(QMainWindow* window, Document* document, MeshView* view, Options options)
    : QObject(window), window_(window), document_(document), view_(view), options_(std::move(options)) {
  controller_ = new EditController(document, this);
  controller_->setBusyCheck(options_.busy);

  properties_ = new PropertiesPanel;
  propertiesDock_ = new QDockWidget(tr("Properties"), window);
  propertiesDock_->setObjectName("propertiesDock");
  propertiesDock_->setWidget(properties_);
  window->addDockWidget(Qt::RightDockWidgetArea, propertiesDock_);

  box_ = new RegionTool(RegionTool::Shape::Box, controller_, view, this);
  lasso_ = new RegionTool(RegionTool::Shape::Lasso, controller_, view, this);
  tools_ = {nullptr,
            ClickTool::insert(controller_, view, this),
            ClickTool::remove(controller_, view, this),
            new MoveTool(controller_, view, this),
            ClickTool::swap(controller_, view, this),
            box_,
            lasso_};

  toolBar_ = window->addToolBar(tr("Edit tools"));
  toolBar_->setObjectName("editToolBar");
  group_ = new QActionGroup(this);
  struct Entry {
    Tool tool;
    const char* command;  // the word of `tool NAME`
    QString text;
    Qt::Key key;
    QString tip;
  };
  const Entry entries[] = {
      {Tool::Select, "select", tr("Select"), Qt::Key_S,
       tr("Select (S): click a cell to see its properties; drag to pan")},
      {Tool::Insert, "insert", tr("Insert"), Qt::Key_I, tr("Insert (I): click to insert a vertex")},
      {Tool::Delete, "delete", tr("Delete"), Qt::Key_D, tr("Delete (D): click to delete the nearest vertex")},
      {Tool::Move, "move", tr("Move"), Qt::Key_M, tr("Move (M): drag a vertex to a new place")},
      {Tool::Swap, "swap", tr("Swap"), Qt::Key_W, tr("Swap (W): click to swap the nearest edge")},
      {Tool::BoxRegion, "box", tr("Box"), Qt::Key_B, tr("Box region (B): drag a box to select cells")},
      {Tool::LassoRegion, "lasso", tr("Lasso"), Qt::Key_L,
       tr("Lasso region (L): draw round the cells to select")},
  };
  for (const Entry& e : entries) {
    QAction* a = toolBar_->addAction(e.text);
    a->setCheckable(true);
    a->setShortcut(QKeySequence(e.key));
    a->setToolTip(e.tip);
    a->setStatusTip(e.tip);
    group_->addAction(a);
    // The choice is the `tool NAME` command (echoed in the console); without a runner, made here.
    if (options_.runCommand)
      bindCommand(a, options_.runCommand, "tool", {e.command});
    else
      connect(a, &QAction::triggered, this, [this, tool = e.tool] { setTool(tool); });
    actions_.push_back(a);
  }
  actions_[0]->setChecked(true);
  toolBar_->addSeparator();
  refineRegion_ = toolBar_->addAction(tr("Refine region"), this, [this] { runOnRegion(true); });
  refineRegion_->setToolTip(
      tr("Refine the cells inside the selected region to the Refinement panel's target (its cell limit "
         "caps the new cells)"));
  smoothRegion_ = toolBar_->addAction(tr("Smooth region"), this, [this] { runOnRegion(false); });
  smoothRegion_->setToolTip(
      tr("Smooth the vertices inside the selected region with the Smoothing panel's coefficient and "
         "iterations"));
  clearRegion_ = toolBar_->addAction(tr("Clear region"), this, [this] {
    if (options_.runCommand)
      options_.runCommand("clear-region", {});
    else
      clearRegion();
  });
  nameCommand(clearRegion_, "clear-region");
  // The region's words come from the selection when the action runs.
  nameCommand(refineRegion_, "refine-region", {}, true);
  nameCommand(smoothRegion_, "smooth-region", {}, true);
  clearRegion_->setToolTip(tr("Forget the selected region"));
  for (RegionTool* r : {box_, lasso_})
    connect(r, &RegionTool::regionChanged, this, &EditToolbar::updateRegionActions);
  for (EditTool* t : tools_)
    if (t) {
      connect(t, &EditTool::hintChanged, this, &EditToolbar::updateLabel);
      t->setRunCommand(options_.runCommand);
    }

  undoLimitAction_ = new QAction(tr("Undo &limit…"), this);
  undoLimitAction_->setToolTip(
      tr("How many steps Undo keeps (0: no limit); applies from the next file opened "
         "when the history is not empty"));
  connect(undoLimitAction_, &QAction::triggered, this, [this] {
    bool ok = false;
    const int limit = QInputDialog::getInt(window_, tr("Undo limit"), tr("Steps kept (0: no limit):"),
                                           document_->undoLimit(), 0, 1000000, 1, &ok);
    if (!ok) return;
    if (options_.runCommand)
      options_.runCommand("undo-limit", {QString::number(limit)});
    else
      controller_->setUndoLimit(limit);
  });
  nameCommand(undoLimitAction_, "undo-limit", {}, true);  // the number is asked for first

  toolLabel_ = new QLabel;
  toolLabel_->setToolTip(tr("The editing tool and what a click on the mesh does"));
  window->statusBar()->addPermanentWidget(toolLabel_);

  connect(controller_, &EditController::edited, this, [this](const EditResult& r) {
    window_->statusBar()->showMessage(QString::fromStdString(r.message));
    if (RegionTool* region = activeRegion()) region->showRegion();
  });
  connect(controller_, &EditController::refused, this, [this](const EditResult& r) {
    QString message = tr("Refused: %1").arg(QString::fromStdString(r.message));
    if (r.refusal == EditRefusal::ChangesDomain)
      message += tr(" (with the Delete or Move tool, hold Ctrl to force it)");
    window_->statusBar()->showMessage(message);
    QApplication::beep();
  });
  connect(view_, &MeshView::pickedAt, this, [this](const Point2& at) {
    pickedAt_ = at;
    if (document_->hasMesh()) properties_->setPick(pick(document_->view(), at));
  });
  // The properties follow the document (undo, redo, an operation, another file): what is at the point
  // picked now while the view keeps its pick, nothing once it dropped it.
  connect(view_, &MeshView::shown, this, [this] {
    if (pickedAt_ && view_->pickedCell() && document_->hasMesh()) {
      properties_->setPick(pick(document_->view(), *pickedAt_));
    } else {
      pickedAt_.reset();
      properties_->clear();
    }
  });
  updateRegionActions();
  updateLabel();
}

QAction* EditToolbar::toolAction(Tool tool) const { return actions_[std::size_t(tool)]; }

void EditToolbar::setTool(Tool tool) {
  tool_ = tool;
  actions_[std::size_t(tool)]->setChecked(true);
  EditTool* t = tools_[std::size_t(tool)];
  view_->setTool(t);
  view_->setOverlay({});
  if (RegionTool* r = activeRegion()) r->showRegion();
  updateRegionActions();
  updateLabel();
}

RegionTool* EditToolbar::activeRegion() const {
  return tool_ == Tool::BoxRegion ? box_ : tool_ == Tool::LassoRegion ? lasso_ : nullptr;
}

void EditToolbar::updateRegionActions() {
  const RegionTool* r = activeRegion();
  const bool selected = r && r->region();
  refineRegion_->setEnabled(selected);
  smoothRegion_->setEnabled(selected);
  clearRegion_->setEnabled(selected);
}

void EditToolbar::updateLabel() {
  const EditTool* t = tools_[std::size_t(tool_)];
  const QString text = t ? tr("%1: %2").arg(t->name(), t->hint())
                         : tr("Select: click a cell to see its properties; drag to pan, wheel to zoom");
  toolLabel_->setText(text);
}

bool EditToolbar::clearRegion() {
  RegionTool* r = activeRegion();
  if (!r || !r->region()) return false;
  r->clear();
  return true;
}

void EditToolbar::runOnRegion(bool refine) {
  const RegionTool* r = activeRegion();
  if (!r || !r->region()) return;
  if (options_.runCommand) {  // the command, with the selection's words (echoed and logged as any)
    options_.runCommand(refine ? "refine-region" : "smooth-region", regionCommandWords(*r->region()));
    return;
  }
  const RegionRefinementOptions refinement =
      options_.refinement ? options_.refinement() : RegionRefinementOptions{};
  const RegionSmoothingOptions smoothing =
      options_.smoothing ? options_.smoothing() : RegionSmoothingOptions{};
  if (options_.startJob) {
    // Off the GUI thread: the region is edited on a copy, and the step redone here when it is made (no
    // work when the controller refused: a job runs, or there is no mesh).
    auto work = refine ? controller_->prepareRegionEdit(*r->region(), refinement)
                       : controller_->prepareRegionEdit(*r->region(), smoothing);
    if (work) options_.startJob(refine, std::move(work));
    return;
  }
  QApplication::setOverrideCursor(Qt::WaitCursor);
  if (refine)
    controller_->refineRegion(*r->region(), refinement);
  else
    controller_->smoothRegion(*r->region(), smoothing);
  QApplication::restoreOverrideCursor();
}

}  // namespace harley::ui
