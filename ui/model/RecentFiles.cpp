#include "model/RecentFiles.h"

#include <QDir>
#include <QFileInfo>

namespace harley::ui {

QString recentFileKey(const QString& path) {
  const QFileInfo info(path);
  const QString canonical = info.canonicalFilePath();
  return canonical.isEmpty() ? QDir::cleanPath(info.absoluteFilePath()) : canonical;
}

QStringList distinctRecentFiles(const QStringList& files) {
  QStringList out, keys;
  for (const QString& f : files) {
    const QString key = recentFileKey(f);
    if (keys.contains(key)) continue;
    keys << key;
    out << key;
  }
  return out;
}

QStringList withRecentFile(const QStringList& files, const QString& path, int max) {
  QStringList out = distinctRecentFiles(QStringList{path} + files);
  while (out.size() > max) out.removeLast();
  return out;
}

QString recentFileLabel(const QString& path) {
  const QFileInfo info(path);
  QString folder = QDir::cleanPath(info.absolutePath());
  const QString home = QDir::homePath();
  if (folder == home)
    folder = QStringLiteral("~");
  else if (folder.startsWith(home + '/'))
    folder = QStringLiteral("~") + folder.mid(home.size());
  return QStringLiteral("%1 \u2014 %2").arg(info.fileName(), folder);
}

}  // namespace harley::ui
