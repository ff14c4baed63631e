#include "commands/CommandScript.h"

#include <QCoreApplication>
#include <QFile>
#include <QTextStream>

#include "commands/CommandRegistry.h"

namespace harley::ui {

namespace {

QString failureText(const ScriptLine& line, const QString& command, const QString& message) {
  if (line.where.isEmpty()) return message;
  return line.where + ": " + command + ": " + message;
}

}  // namespace

std::vector<ScriptLine> readCommandsFile(const QString& path, QString& error) {
  std::vector<ScriptLine> lines;
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
    error = QObject::tr("%1: cannot read the commands file (%2)").arg(path, file.errorString());
    return lines;
  }
  QTextStream in(&file);
  int number = 0;
  while (!in.atEnd()) {
    const QString text = in.readLine();
    lines.push_back({text, path + ':' + QString::number(++number)});
  }
  return lines;
}

QString scriptEchoText(const ScriptLine& line, const CommandResult& result) {
  QString text = (line.where.isEmpty() ? line.text : line.where + ": " + line.text.trimmed()) + '\n';
  if (result.failedNow()) return text + "  error: " + result.message + '\n';
  if (!result.output.isEmpty())
    for (const QString& l : result.output.split('\n')) text += "  " + l + '\n';
  return text;
}

ScriptOutcome runCommandLines(CommandRegistry& registry, const std::vector<ScriptLine>& lines,
                              const ScriptOptions& options) {
  ScriptOutcome outcome;
  std::vector<ParsedCommand> parsed;
  parsed.reserve(lines.size());
  for (const ScriptLine& line : lines) {
    parsed.push_back(registry.parse(line.text));
    parsed.back().where = line.where;
    parsed.back().source = CommandSource::Script;
    const ParsedCommand& p = parsed.back();
    if (!p.error.isEmpty()) {
      outcome.ok = false;
      outcome.failedLine = std::size_t(&line - lines.data());
      outcome.failure = failureText(line, p.name, p.error);
      outcome.failurePlaced = !line.where.isEmpty();
      return outcome;
    }
  }
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (parsed[k].empty) continue;
    const CommandResult result = registry.runToEnd(parsed[k]);
    // Whatever the job queued for the panels (passes, progress) is taken before the next command.
    QCoreApplication::processEvents();
    if (options.echo) options.echo(lines[k], result);
    if (!result.output.isEmpty()) outcome.output << result.output;
    if (result.failedNow()) {
      outcome.ok = false;
      outcome.failedLine = k;
      outcome.failure = failureText(lines[k], parsed[k].name, result.message);
      outcome.failurePlaced = !lines[k].where.isEmpty();
      return outcome;
    }
    if (result.quit) {
      outcome.quit = true;
      return outcome;
    }
  }
  return outcome;
}

}  // namespace harley::ui
