#pragma once
/// \file HistoryCommands.h
/// The session's history as a commands file: every command that succeeded, whoever ran it (the console, a
/// menu, a button, an editing tool: they are all commands of the registry), recorded as its line, and
/// `save-history FILE` writing them one per line, so `harley-studio --commands FILE` runs them again. Left
/// out: `help`, `save-history` itself and `quit`; an `open` is written `open --discard`, since the person
/// already chose to drop what the file replaced. A command that takes what it is not given from a panel
/// (`refine` without a target) is written as it was run.

#include <QObject>
#include <QStringList>

namespace harley::ui {

class CommandRegistry;
struct CommandResult;

class CommandHistory : public QObject {
  Q_OBJECT
 public:
  /// Records the commands `registry` runs from now on (a child of the registry).
  explicit CommandHistory(CommandRegistry* registry);
  /// The lines recorded, oldest first.
  const QStringList& lines() const { return lines_; }
  /// The commands file: a comment line, then the lines.
  QString commandsFile() const;

 private:
  void record(const QString& text, const CommandResult& result);
  QStringList lines_;
};

/// Adds `save-history FILE` (and the history it saves) to `registry`.
void registerHistoryCommands(CommandRegistry& registry);

}  // namespace harley::ui
