#pragma once
/// \file CommandRegistry.h
/// The studio's one command language. Every action of the studio is a named Command registered here; the
/// menu items, toolbar and panel buttons, the console and batch mode (`harley-studio --commands FILE`, and
/// the older batch flags, which build a command list) all run commands through this registry, so there is one
/// implementation of each action.
///
/// A line is parsed (CommandLine.h) into a ParsedCommand, whose arguments are already checked; running it
/// calls the handler, which answers with a CommandResult. A result that started an engine job is completed
/// when the job ends: `run` (for the GUI) calls back then, `runToEnd` (for batch mode) waits for it. Either
/// way `finished` is emitted once per command with its final result, whoever ran it, and the console shows
/// it.
///
/// Other parts of the studio add their own commands with `add` (a command of the same name is replaced); a
/// name whose capability has not landed yet is registered with `addUnavailable`, which parses its arguments
/// and answers that it is not available, until `add` replaces it.

#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>
#include <map>
#include <memory>

#include "commands/Command.h"

namespace harley::ui {

class EngineJob;

/// One line, parsed. `error` non-empty: what is wrong (the line is not run); `empty`: a blank or comment
/// line.
struct ParsedCommand {
  QString text;   ///< the line as written (for the console and messages)
  QString where;  ///< where it was written, for messages ("line 3", "run.txt:3"); empty for menus and buttons
  QString name;   ///< the command's name as written (the first word)
  CommandSource source = CommandSource::Window;  ///< who runs it (the console and scripts set theirs)
  std::shared_ptr<const Command> command;
  CommandArgs args;
  QString error;
  bool empty = false;
};

class CommandRegistry : public QObject {
  Q_OBJECT
 public:
  /// `job` is the window's engine job, whose end completes a command that started it.
  explicit CommandRegistry(EngineJob* job, QObject* parent = nullptr);

  /// Adds `command`, replacing one of the same name (an unavailable one included).
  void add(Command command);
  /// A command that is known (its arguments are parsed) but whose capability is not there yet: running it
  /// fails with "not available yet: `why`". `add` with the same name replaces it.
  void addUnavailable(const QString& name, std::vector<CommandParam> params, const QString& help,
                      const QString& why);
  std::shared_ptr<const Command> find(const QString& name) const;
  /// The names, in alphabetical order.
  QStringList names() const;
  bool isAvailable(const QString& name) const;
  /// The one answer to "may this command run now?": refused (CommandRefusal::Busy) while an engine job runs,
  /// unless the command runs whileBusy; Ok otherwise. Every command is run through it, and the actions that
  /// follow a command's state ask it too.
  CommandResult refusalNow(const Command& command) const;
  bool mayRunNow(const QString& name) const;
  /// The busy refusal's words.
  static QString busyMessage();

  ParsedCommand parse(const QString& line) const;
  /// The same from words already split (a file name from a dialog needs no quoting).
  ParsedCommand parse(const QString& name, const QStringList& arguments) const;

  /// Runs the command; `done` (optional) receives its final result: at once, or when the job it started
  /// ends. A parse error is a failed result.
  void run(const ParsedCommand& command, std::function<void(const CommandResult&)> done = {});
  /// Runs the command and, when it starts a job, waits for the job's end (the event loop runs meanwhile).
  CommandResult runToEnd(const ParsedCommand& command);

  /// `help` and `help COMMAND`: the list of commands, or one command's syntax and help.
  QString helpText(const QString& name = {}) const;

  EngineJob* job() const { return job_; }

 signals:
  /// A command began (before its handler runs).
  void commandStarted(const QString& text, const QString& where);
  /// A command's final result (once per command).
  void commandFinished(const QString& text, const QString& where, const harley::ui::CommandResult& result);

 private:
  CommandResult execute(const ParsedCommand& command);

  EngineJob* job_;
  std::map<QString, std::shared_ptr<const Command>> commands_;
};

}  // namespace harley::ui
