#include "model/UndoActions.h"

#include <QAction>
#include <QKeySequence>
#include <QUndoStack>

namespace harley::ui {

UndoActions::UndoActions(QUndoStack* stack, std::function<QString(const QString&)> refusal,
                         std::function<void(const QString&)> report, QObject* parent)
    : QObject(parent), stack_(stack), refusal_(std::move(refusal)), report_(std::move(report)) {
  undo_ = new QAction(tr("&Undo"), this);
  undo_->setShortcut(QKeySequence::Undo);
  undo_->setToolTip(tr("Undo the last step"));
  redo_ = new QAction(tr("&Redo"), this);
  redo_->setShortcut(QKeySequence::Redo);
  redo_->setToolTip(tr("Redo the step last undone"));
  const auto name = [](QAction* action, const QString& verb, const QString& step) {
    action->setText(step.isEmpty() ? verb : tr("%1 %2").arg(verb, step));
  };
  connect(stack_, &QUndoStack::canUndoChanged, undo_, &QAction::setEnabled);
  connect(stack_, &QUndoStack::canRedoChanged, redo_, &QAction::setEnabled);
  connect(stack_, &QUndoStack::undoTextChanged, undo_,
          [this, name](const QString& step) { name(undo_, tr("&Undo"), step); });
  connect(stack_, &QUndoStack::redoTextChanged, redo_,
          [this, name](const QString& step) { name(redo_, tr("&Redo"), step); });
  undo_->setEnabled(stack_->canUndo());
  redo_->setEnabled(stack_->canRedo());
  connect(undo_, &QAction::triggered, this, [this] { undo(); });
  connect(redo_, &QAction::triggered, this, [this] { redo(); });
}

QString UndoActions::undo() {
  if (const QString why = refusal_(tr("Undo")); !why.isEmpty()) {
    report_(why);
    return why;
  }
  stack_->undo();
  return {};
}

QString UndoActions::redo() {
  if (const QString why = refusal_(tr("Redo")); !why.isEmpty()) {
    report_(why);
    return why;
  }
  stack_->redo();
  return {};
}

}  // namespace harley::ui
