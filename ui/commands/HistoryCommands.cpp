#include "commands/HistoryCommands.h"

#include <QDateTime>
#include <QSaveFile>

#include "commands/CommandLine.h"
#include "commands/CommandRegistry.h"

namespace harley::ui {

CommandHistory::CommandHistory(CommandRegistry* registry) : QObject(registry) {
  connect(registry, &CommandRegistry::commandFinished, this,
          [this](const QString& text, const QString&, const CommandResult& result) { record(text, result); });
}

void CommandHistory::record(const QString& text, const CommandResult& result) {
  if (result.failedNow() || result.quit) return;
  const LineWords split = splitCommandLine(text);
  if (!split.error.isEmpty() || split.words.isEmpty()) return;
  const QString name = split.words.first();
  if (name == "help" || name == "save-history") return;
  if (name == "open" && !split.words.contains("--discard")) {
    QStringList words{name, "--discard"};
    for (const QString& w : split.words.mid(1)) words << quoteCommandWord(w);
    lines_ << words.join(' ');
    return;
  }
  lines_ << text;
}

QString CommandHistory::commandsFile() const {
  QString file = QObject::tr("# HARLEY Studio session of %1 (harley-studio --commands FILE runs it)\n")
                     .arg(QDateTime::currentDateTime().toString(Qt::ISODate));
  for (const QString& line : lines_) file += line + '\n';
  return file;
}

void registerHistoryCommands(CommandRegistry& r) {
  auto* history = new CommandHistory(&r);
  Command save;
  save.name = "save-history";
  save.title = QObject::tr("Cannot write the file");
  save.params = {CommandParam::file()};
  save.help = QObject::tr(
      "Writes the commands that succeeded in this session (the menus', buttons' and tools' too) as a "
      "commands file, which harley-studio --commands FILE runs again.");
  save.run = [history](const CommandArgs& a) {
    const QString path = a.text("FILE");
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text) ||
        file.write(history->commandsFile().toUtf8()) < 0 || !file.commit())
      return CommandResult::failed(QObject::tr("cannot write %1: %2").arg(path, file.errorString()));
    return CommandResult::ok(QObject::tr("Wrote %1 commands to %2").arg(history->lines().size()).arg(path));
  };
  save.whileBusy = true;
  r.add(std::move(save));
}

}  // namespace harley::ui
