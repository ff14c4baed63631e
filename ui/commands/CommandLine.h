#pragma once
/// \file CommandLine.h
/// The words of one command line and their checking against a command's arguments. A line is
/// whitespace-separated words; a word in double or single quotes may hold spaces (in double quotes, a
/// backslash before a double quote or a backslash stands for that character); `#` outside quotes starts a
/// comment to the end of the line.

#include <QString>
#include <QStringList>
#include <optional>

#include "commands/Command.h"

namespace harley::ui {

/// The words of a line, or what is wrong with it (an unterminated quote).
struct LineWords {
  QStringList words;
  QString error;
};

LineWords splitCommandLine(const QString& line);

/// Checks `words` (the arguments, without the command's name) against the command's params; fills `args` and
/// returns an empty string, or returns what is wrong ("TARGET takes a number in [1, 60], not 'x'").
QString parseCommandArguments(const Command& command, const QStringList& words, CommandArgs& args);

/// A word quoted for a command line when it needs it (a file name with spaces).
QString quoteCommandWord(const QString& word);

}  // namespace harley::ui
