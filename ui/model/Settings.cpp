#include "model/Settings.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMainWindow>
#include <QSettings>
#include <algorithm>

#include "model/OperationSettings.h"

namespace harley::ui::settings {

namespace {

// The layout of the docks changes when docks are added; a layout saved by another version is not applied.
constexpr int kStateVersion = 1;
constexpr int kDefaultAutosaveMinutes = 3;

QString folderKey(const QString& dialog) { return QStringLiteral("folders/") + dialog; }

constexpr const char* kOperations[] = {"triangulate", "refine", "smooth", "adapt", "partition"};

}  // namespace

QString lastFolder(const QString& dialog) {
  const QString folder = QSettings().value(folderKey(dialog)).toString();
  if (!folder.isEmpty() && QFileInfo(folder).isDir()) return folder;
  return QDir::homePath();
}

QString startFolder(const QString& dialog, const QString& openFile) {
  const QFileInfo file(openFile);
  if (!openFile.isEmpty() && file.absoluteDir().exists()) return file.absolutePath();
  return lastFolder(dialog);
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

namespace harley::ui::settings {

void saveOperationSettings(const OperationSettings& settings) {
  QSettings s;
  const QJsonObject all = settings.toJson();
  for (const char* operation : kOperations)
    s.setValue(
        QStringLiteral("operations/") + operation,
        QString::fromUtf8(QJsonDocument(all.value(operation).toObject()).toJson(QJsonDocument::Compact)));
}

bool restoreOperationSettings(OperationSettings& settings) {
  QSettings s;
  QJsonObject all;
  for (const char* operation : kOperations) {
    const QJsonDocument json =
        QJsonDocument::fromJson(s.value(QStringLiteral("operations/") + operation).toString().toUtf8());
    if (json.isObject()) all[operation] = json.object();
  }
  settings.setFromJson(all);
  return !all.isEmpty();
}

}  // namespace harley::ui::settings
