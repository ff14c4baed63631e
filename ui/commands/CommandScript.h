#pragma once
/// \file CommandScript.h
/// A list of command lines run one after the other, each to its end (a command that starts an engine job
/// is waited for): batch mode's `harley-studio --commands FILE`, and the older batch flags, which are
/// shorthands building such a list. Every line is parsed before any runs, so a mistake on line 40 is told
/// before a long refinement on line 3. The list stops at `quit` or at its first failure.

#include <QString>
#include <QStringList>
#include <functional>
#include <vector>

namespace harley::ui {

class CommandRegistry;
struct CommandResult;

struct ScriptLine {
  QString text;   ///< the command line
  QString where;  ///< for messages: "FILE:LINE"; empty: the message alone (the batch flags)
};

/// The lines of a commands file, each with `FILE:LINE`; `error` says why the file cannot be read.
std::vector<ScriptLine> readCommandsFile(const QString& path, QString& error);

struct ScriptOutcome {
  bool ok = true;
  std::size_t failedLine = 0;  ///< for a failure: the index of its line in the list
  bool quit = false;           ///< it stopped at `quit`
  QString failure;             ///< `FILE:LINE: COMMAND: message` (or the message alone without a place)
  bool failurePlaced = false;  ///< the failure names its place (a line of a file)
  QStringList output;          ///< what the commands said, in order
};

struct ScriptOptions {
  /// Called after each command with its final result (`harley-studio --commands FILE --verbose`).
  std::function<void(const ScriptLine& line, const CommandResult& result)> echo;
};

/// Runs the lines on the registry.
ScriptOutcome runCommandLines(CommandRegistry& registry, const std::vector<ScriptLine>& lines,
                              const ScriptOptions& options = {});

/// What --verbose prints for one command: `WHERE: LINE` (the line alone without a place), then each line
/// of its output indented by two spaces, or `  error: MESSAGE` for a failure.
QString scriptEchoText(const ScriptLine& line, const CommandResult& result);

}  // namespace harley::ui
