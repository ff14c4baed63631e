#pragma once
/// \file UndoActions.h
/// Edit > Undo and Redo for the document's stack, named after the step they undo or redo, that first ask
/// a policy whether the step may be taken now: while an engine job runs the studio refuses them with a
/// message (the job's result belongs to the mesh it started from), as it refuses opening a file.

#include <QObject>
#include <QString>
#include <functional>

class QAction;
class QUndoStack;

namespace harley::ui {

class UndoActions : public QObject {
  Q_OBJECT
 public:
  /// `refusal` returns why the step cannot be taken now, or an empty string; `report` shows that reason.
  UndoActions(QUndoStack* stack, std::function<QString(const QString& step)> refusal,
              std::function<void(const QString&)> report, QObject* parent);

  QAction* undoAction() const { return undo_; }
  QAction* redoAction() const { return redo_; }
  /// Undoes (redoes) one step unless refused; returns the refusal or an empty string.
  QString undo();
  QString redo();

 private:
  QUndoStack* stack_;
  std::function<QString(const QString&)> refusal_;
  std::function<void(const QString&)> report_;
  QAction* undo_;
  QAction* redo_;
};

}  // namespace harley::ui
