#include "panels/RecoveryPrompt.h"

#include <QFileInfo>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>

#include "MainWindow.h"
#include "model/Autosave.h"
#include "model/OperationSettings.h"
#include "render/MeshView.h"

namespace harley::ui {

RecoveryChoice offerRecovery(MainWindow& window, const QString& root) {
  const std::vector<RecoveryInfo> recoveries = Autosave::findRecoveries(root);
  if (recoveries.empty()) return RecoveryChoice::None;
  const RecoveryInfo& info = recoveries.front();

  const QString name =
      info.documentPath.isEmpty() ? QObject::tr("an unnamed mesh") : QFileInfo(info.documentPath).fileName();
  QMessageBox box(QMessageBox::Question, QObject::tr("Restore the autosaved mesh?"),
                  QObject::tr("HARLEY Studio did not end cleanly last time. The mesh of %1 (%2 cells%3) was "
                              "autosaved at %4 and never exported.")
                      .arg(name)
                      .arg(info.cells)
                      .arg(info.hasSolution ? QObject::tr(", with its solution") : QString())
                      .arg(QLocale().toString(info.savedAt, QLocale::ShortFormat)),
                  QMessageBox::NoButton, &window);
  box.setObjectName("recoveryPrompt");
  box.setInformativeText(QObject::tr("Restore it now, discard it, or decide at the next start."));
  QPushButton* restore = box.addButton(QObject::tr("&Restore"), QMessageBox::AcceptRole);
  restore->setObjectName("restoreButton");
  restore->setToolTip(QObject::tr("Open the autosaved mesh as an unexported change"));
  QPushButton* discard = box.addButton(QObject::tr("&Discard"), QMessageBox::DestructiveRole);
  discard->setObjectName("discardButton");
  discard->setToolTip(QObject::tr("Delete the autosaved mesh"));
  QPushButton* later = box.addButton(QObject::tr("&Later"), QMessageBox::RejectRole);
  later->setObjectName("laterButton");
  later->setToolTip(QObject::tr("Keep the autosaved mesh and ask again at the next start"));
  box.setDefaultButton(restore);
  box.exec();

  if (box.clickedButton() == discard) {
    Autosave::discardRecovery(info);
    return RecoveryChoice::Discarded;
  }
  if (box.clickedButton() != restore) return RecoveryChoice::Kept;

  RecoveryRead read = Autosave::readRecovery(info);
  if (!read.snapshot) {
    QMessageBox::critical(&window, QObject::tr("Cannot restore the autosaved mesh"),
                          QObject::tr("%1\nThe files are kept in %2.").arg(read.error, info.folder));
    return RecoveryChoice::Failed;
  }
  Document* document = window.document();
  document->replaceWithMesh(DocumentCopy{}, read.documentPath);
  document->commitDomain(std::move(*read.snapshot), QObject::tr("Restore the autosaved mesh"));
  // The operations' settings as they were (after the mesh, whose curves set the refinement's per-curve
  // choices afresh).
  if (!read.settings.isEmpty()) window.operationSettings()->setFromJson(read.settings);
  window.view()->fitToView();
  // The running session's own autosave keeps it from here on.
  Autosave::discardRecovery(info);
  return RecoveryChoice::Restored;
}

}  // namespace harley::ui
