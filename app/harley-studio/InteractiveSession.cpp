#include "InteractiveSession.h"

#include <QAction>
#include <QApplication>
#include <QInputDialog>
#include <QStatusBar>
#include <chrono>

#include "MainWindow.h"
#include "model/Settings.h"
#include "panels/RecoveryPrompt.h"

namespace harley::ui {

InteractiveSession::InteractiveSession(MainWindow& window) : window_(window), autosave_(window.document()) {
  settings::restoreWindow(window_);
  settings::restoreOperationSettings(*window_.operationSettings());
  autosave_.keepSettings(window_.operationSettings());
  autosave_.setInterval(std::chrono::minutes(settings::autosaveMinutes()));
  QObject::connect(&autosave_, &Autosave::failed, &window_, [this](const QString& message) {
    window_.statusBar()->showMessage(QObject::tr("Autosave failed: %1").arg(message));
  });
  auto* interval = new QAction(QObject::tr("A&utosave interval…"), &window_);
  interval->setObjectName("autosaveIntervalAction");
  interval->setToolTip(QObject::tr("How often an unexported mesh is saved for recovery after a crash"));
  QObject::connect(interval, &QAction::triggered, &window_, [this] { askInterval(); });
  window_.addFileMenuAction(interval);
}

void InteractiveSession::askInterval() {
  bool ok = false;
  const int minutes =
      QInputDialog::getInt(&window_, QObject::tr("Autosave interval"),
                           QObject::tr("Minutes between autosaves of an unexported mesh (0 = off):"),
                           settings::autosaveMinutes(), 0, 24 * 60, 1, &ok);
  if (!ok) return;
  settings::setAutosaveMinutes(minutes);
  autosave_.setInterval(std::chrono::minutes(minutes));
  window_.statusBar()->showMessage(minutes > 0 ? QObject::tr("Autosave every %1 minutes").arg(minutes)
                                               : QObject::tr("Autosave off"));
}

void InteractiveSession::offerRecovery() {
  // A restored mesh is written into this session's recovery at once, as the old one is gone.
  if (harley::ui::offerRecovery(window_) == RecoveryChoice::Restored) autosave_.saveNow();
}

int InteractiveSession::run() {
  const int code = QApplication::exec();
  settings::saveWindow(window_);
  settings::saveOperationSettings(*window_.operationSettings());
  autosave_.endSession();
  return code;
}

}  // namespace harley::ui
