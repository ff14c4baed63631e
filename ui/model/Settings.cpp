#include "model/Settings.h"

#include <QDir>
#include <QFileInfo>
#include <QMainWindow>
#include <QSettings>
#include <algorithm>

namespace harley::ui::settings {

namespace {

// The layout of the docks changes when docks are added; a layout saved by another version is not applied.
constexpr int kStateVersion = 1;
constexpr int kDefaultAutosaveMinutes = 3;

QString folderKey(const QString& dialog) { return QStringLiteral("folders/") + dialog; }

}  // namespace

QString lastFolder(const QString& dialog) {
  const QString folder = QSettings().value(folderKey(dialog)).toString();
  if (!folder.isEmpty() && QFileInfo(folder).isDir()) return folder;
  return QDir::homePath();
}

bool hasFolder(const QString& dialog) {
  const QString folder = QSettings().value(folderKey(dialog)).toString();
  return !folder.isEmpty() && QFileInfo(folder).isDir();
}

void rememberFolder(const QString& dialog, const QString& chosenPath) {
  if (chosenPath.isEmpty()) return;
  QSettings().setValue(folderKey(dialog), QFileInfo(chosenPath).absolutePath());
}

void saveWindow(const QMainWindow& window) {
  QSettings s;
  s.setValue("window/geometry", window.saveGeometry());
  s.setValue("window/state", window.saveState(kStateVersion));
}

bool restoreWindow(QMainWindow& window) {
  QSettings s;
  const QByteArray geometry = s.value("window/geometry").toByteArray();
  const QByteArray state = s.value("window/state").toByteArray();
  bool restored = false;
  if (!geometry.isEmpty()) restored = window.restoreGeometry(geometry);
  if (!state.isEmpty()) restored = window.restoreState(state, kStateVersion) && restored;
  return restored;
}

int autosaveMinutes() {
  bool ok = false;
  const int minutes = QSettings().value("autosave/minutes", kDefaultAutosaveMinutes).toInt(&ok);
  return ok && minutes >= 0 ? minutes : kDefaultAutosaveMinutes;
}

void setAutosaveMinutes(int minutes) { QSettings().setValue("autosave/minutes", std::max(0, minutes)); }

}  // namespace harley::ui::settings
