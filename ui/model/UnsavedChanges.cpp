#include "model/UnsavedChanges.h"

#include <QAbstractButton>
#include <QMessageBox>

#include "model/Document.h"

namespace harley::ui {

ChangesVerdict decideUnexportedChanges(const Document& document, ChangesRule rule,
                                       const std::function<bool()>& ask) {
  if (!document.isModified()) return ChangesVerdict::GoOn;
  switch (rule) {
    case ChangesRule::Ask:
      return ask() ? ChangesVerdict::GoOn : ChangesVerdict::Cancelled;
    case ChangesRule::Keep:
      return ChangesVerdict::Kept;
    case ChangesRule::Discard:
      break;
  }
  return ChangesVerdict::GoOn;
}

bool mayLoseMesh(QWidget* parent, const Document& document, const QString& question,
                 const std::function<bool()>& exportMesh) {
  if (!document.isModified()) return true;
  QMessageBox box(QMessageBox::Question, QMessageBox::tr("Unsaved mesh"),
                  QMessageBox::tr("The mesh has changed since it was last exported. %1").arg(question),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, parent);
  box.button(QMessageBox::Save)->setText(QMessageBox::tr("Export…"));
  box.button(QMessageBox::Save)->setToolTip(QMessageBox::tr("Export the mesh as a HARLEY grid first"));
  box.button(QMessageBox::Discard)->setToolTip(QMessageBox::tr("Lose the changes"));
  box.button(QMessageBox::Cancel)->setToolTip(QMessageBox::tr("Keep the mesh and do nothing"));
  box.setDefaultButton(QMessageBox::Save);
  box.setEscapeButton(QMessageBox::Cancel);
  switch (box.exec()) {
    case QMessageBox::Save:
      return exportMesh();
    case QMessageBox::Discard:
      return true;
    default:
      return false;
  }
}

}  // namespace harley::ui
