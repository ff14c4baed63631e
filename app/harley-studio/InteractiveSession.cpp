#include "InteractiveSession.h"

#include <QApplication>
#include <QStatusBar>
#include <chrono>

#include "MainWindow.h"
#include "model/Settings.h"
#include "panels/RecoveryPrompt.h"

namespace harley::ui {

InteractiveSession::InteractiveSession(MainWindow& window) : window_(window), autosave_(window.document()) {
  settings::restoreWindow(window_);
  autosave_.setInterval(std::chrono::minutes(settings::autosaveMinutes()));
  QObject::connect(&autosave_, &Autosave::failed, &window_, [this](const QString& message) {
    window_.statusBar()->showMessage(QObject::tr("Autosave failed: %1").arg(message));
  });
}

void InteractiveSession::offerRecovery() {
  // A restored mesh is written into this session's recovery at once, as the old one is gone.
  if (harley::ui::offerRecovery(window_) == RecoveryChoice::Restored) autosave_.saveNow();
}

int InteractiveSession::run() {
  const int code = QApplication::exec();
  settings::saveWindow(window_);
  autosave_.endSession();
  return code;
}

}  // namespace harley::ui
