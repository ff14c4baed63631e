#pragma once
/// \file EditToolbar.h
/// The editing toolbar and what belongs to it: the edit controller, the tools (Select, Insert, Delete,
/// Move, Swap, Box region, Lasso region, each a checkable action with a key), Refine region and Smooth
/// region on the selected region, the Properties dock of what a click picks, the undo-limit preference, and
/// the status bar's tool label (the tool and what a click will do). MainWindow makes one and adds nothing
/// else for editing.

#include <QObject>
#include <functional>
#include <optional>
#include <vector>

#include "edit/DomainEditor.h"
#include "model/EditController.h"

class QAction;
class QActionGroup;
class QDockWidget;
class QLabel;
class QMainWindow;
class QToolBar;

namespace harley::ui {

class ClickTool;
class Document;
class EditController;
class EditTool;
class MeshView;
class MoveTool;
class PropertiesPanel;
class RegionTool;

class EditToolbar : public QObject {
  Q_OBJECT
 public:
  struct Options {
    std::function<bool()> busy;  ///< an engine job runs
    std::function<RegionRefinementOptions()> refinement;
    std::function<RegionSmoothingOptions()> smoothing;
    /// Runs a prepared region edit as a job (its progress in `refine`'s panel or the smoothing's); without
    /// it a region edit is made at once on the GUI thread.
    std::function<bool(bool refine, std::function<RegionEditOutcome(ProgressObserver&)> work)> startJob;
    /// Runs a command as the window's menus do: the click tools' edits are the editing commands.
    std::function<void(const QString& name, const QStringList& arguments)> runCommand;
  };
  EditToolbar(QMainWindow* window, Document* document, MeshView* view, Options options);

  EditController* controller() const { return controller_; }
  PropertiesPanel* propertiesPanel() const { return properties_; }
  QDockWidget* propertiesDock() const { return propertiesDock_; }
  QToolBar* toolBar() const { return toolBar_; }
  /// "Undo limit…": the preference, for the Edit menu.
  QAction* undoLimitAction() const { return undoLimitAction_; }
  /// The status bar's label: the tool's name and what a click does.
  QLabel* toolLabel() const { return toolLabel_; }

  enum class Tool { Select, Insert, Delete, Move, Swap, BoxRegion, LassoRegion };
  void setTool(Tool tool);
  Tool tool() const { return tool_; }
  QAction* toolAction(Tool tool) const;
  QAction* refineRegionAction() const { return refineRegion_; }
  QAction* smoothRegionAction() const { return smoothRegion_; }
  /// Forgets the active region tool's selection; false when there is none (the clear-region command).
  bool clearRegion();
  RegionTool* boxTool() const { return box_; }
  RegionTool* lassoTool() const { return lasso_; }

 private:
  void updateLabel();
  void updateRegionActions();
  RegionTool* activeRegion() const;
  void runOnRegion(bool refine);
  /// Where the shown pick was made (the Properties panel's), while the view keeps it.
  std::optional<Point2> pickedAt_;

  QMainWindow* window_;
  Document* document_;
  MeshView* view_;
  Options options_;
  EditController* controller_;
  PropertiesPanel* properties_;
  QDockWidget* propertiesDock_;
  QToolBar* toolBar_;
  QLabel* toolLabel_;
  QActionGroup* group_;
  std::vector<QAction*> actions_;  // by Tool
  std::vector<EditTool*> tools_;   // by Tool; null for Select
  RegionTool *box_, *lasso_;
  QAction *refineRegion_, *smoothRegion_, *clearRegion_, *undoLimitAction_;
  Tool tool_ = Tool::Select;
};

}  // namespace harley::ui
