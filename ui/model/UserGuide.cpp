#include "model/UserGuide.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include "DocPaths.h"
#include "commands/CommandRegistry.h"

namespace harley::ui {

QString userGuidePath() {
  const QString installed = QDir(QCoreApplication::applicationDirPath())
                                .filePath(QStringLiteral(HARLEY_DOC_DIR_FROM_BIN "/user-guide.md"));
  for (const QString& path : {installed, QStringLiteral(HARLEY_SOURCE_DOC_DIR "/user-guide.md")})
    if (QFileInfo(path).isFile()) return QFileInfo(path).canonicalFilePath();
  return {};
}

QString commandReferenceMarkdown(const CommandRegistry& registry) {
  QString md = QObject::tr(
      "# Commands\n\nEvery command the studio runs, as typed in the console or written in a `--commands` "
      "file (one per line).\n\n");
  for (const QString& name : registry.names()) {
    const auto command = registry.find(name);
    md += QStringLiteral("## %1\n\n`%2`\n\n%3\n\n").arg(name, command->syntax(), command->help);
    if (!command->unavailable.isEmpty())
      md += QObject::tr("(not available yet: %1)\n\n").arg(command->unavailable);
  }
  return md;
}

}  // namespace harley::ui
