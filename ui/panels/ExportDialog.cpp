#include "panels/ExportDialog.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>

#include "model/Settings.h"

namespace harley::ui {

QString suggestedExportPath(const QString& inputPath, const QString& folder, const QString& extension) {
  const QFileInfo input(inputPath);
  QString base = inputPath.isEmpty() ? QString() : input.completeBaseName();
  if (base.isEmpty()) base = QStringLiteral("mesh");
  QString dir = folder;
  if (dir.isEmpty() && !inputPath.isEmpty()) dir = input.absolutePath();
  if (dir.isEmpty()) dir = QDir::currentPath();
  // A new name: never the input file itself, nor another file already there (NAME-2, NAME-3, ...).
  QString path = QDir(dir).filePath(base + "." + extension);
  for (int n = 2; QFileInfo::exists(path) && n < 10000; ++n)
    path = QDir(dir).filePath(QStringLiteral("%1-%2.%3").arg(base).arg(n).arg(extension));
  return path;
}

QString withExtension(const QString& path, const QString& extension) {
  if (path.isEmpty() || !QFileInfo(path).suffix().isEmpty()) return path;
  return path + "." + extension;
}

QString lastExportFolder() {
  return settings::hasFolder("export") ? settings::lastFolder("export") : QString();
}

QString askExportPath(QWidget* parent, const QString& title, const QString& filter, const QString& extension,
                      const QString& inputPath) {
  QFileDialog dialog(parent, title);
  dialog.setAcceptMode(QFileDialog::AcceptSave);
  dialog.setFileMode(QFileDialog::AnyFile);
  dialog.setNameFilter(filter);
  dialog.setDefaultSuffix(extension);
  const QString suggested = suggestedExportPath(inputPath, lastExportFolder(), extension);
  dialog.setDirectory(QFileInfo(suggested).absolutePath());
  dialog.selectFile(QFileInfo(suggested).fileName());
  if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return {};
  // The default suffix covers Qt's own dialog; a native one may not apply it.
  const QString path = withExtension(dialog.selectedFiles().constFirst(), extension);
  settings::rememberFolder("export", path);
  return path;
}

}  // namespace harley::ui
