#pragma once
/// \file EditTool.h
/// A tool of the editing toolbar: what a left-button press, drag and release on the mesh view do. The view
/// hands those to the active tool (MeshView::setTool); a tool that declines a press (returns false) leaves
/// it to the view, which pans and picks. Every tool names itself and says what a click will do, for the
/// status bar. A tool's edit is a command of the command language (commands/EditCommands.h), run through
/// the window's registry, so it is echoed in the console and the log as every command is. Ctrl
/// (kForceModifier) with a Delete click or a Move drag forces an edit that changes the domain's shape (the
/// command's --force), which is otherwise refused with its reason.

#include <QObject>
#include <QString>
#include <QStringList>
#include <Qt>
#include <functional>

#include "geometry/Point.h"

namespace harley::ui {

class EditController;
class MeshView;

class EditTool : public QObject {
  Q_OBJECT
 public:
  /// Runs a command by name with its arguments, as the window's menus do.
  using RunCommand = std::function<void(const QString& name, const QStringList& arguments)>;

  EditTool(EditController* controller, MeshView* view, QObject* parent = nullptr)
      : QObject(parent), controller_(controller), view_(view) {}

  void setRunCommand(RunCommand run) { runCommand_ = std::move(run); }

  /// "Insert", "Move", ...
  virtual QString name() const = 0;
  /// What a click (or drag) does now, for the status bar.
  virtual QString hint() const = 0;
  /// A left-button press at a world point; true when the tool takes the drag.
  virtual bool press(const Point2& at) = 0;
  virtual void drag(const Point2& at) { (void)at; }
  virtual void release(const Point2& at) { (void)at; }
  /// Drops a drag in progress (Esc, another tool chosen); nothing is edited.
  virtual void cancel();
  /// The keyboard modifiers of the mouse event handed over next (MeshView sets them before each press,
  /// drag and release).
  void setModifiers(Qt::KeyboardModifiers modifiers) { modifiers_ = modifiers; }
  /// Held with a click or drag, it forces an edit that changes the domain's shape (Delete, Move).
  static constexpr Qt::KeyboardModifier kForceModifier = Qt::ControlModifier;

 signals:
  /// The hint changed (a region was selected, ...).
  void hintChanged();

 protected:
  /// Runs the edit command `name` with model coordinates as its arguments (written so they read back
  /// exactly), and --force when `force`.
  void runEdit(const QString& name, std::initializer_list<double> coordinates, bool force = false);
  bool forced() const { return modifiers_.testFlag(kForceModifier); }

  EditController* controller_;
  MeshView* view_;
  RunCommand runCommand_;
  Qt::KeyboardModifiers modifiers_;
};

}  // namespace harley::ui
