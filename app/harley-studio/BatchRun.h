#pragma once
// The studio's batch mode for scripts and documentation: the batch flags, each a shorthand for a command
// of the command language (commands/CommandRegistry.h), as a table (batchFlags()): a flag either runs a
// command (`--refine` runs `refine`) or gives an argument to the command another flag runs (`--min-angle
// 25` gives `refine` its `min-angle 25`, `--max-cells N` gives `refine` and `adapt` their `max-cells N`).
// So `--refine --min-angle 25 --max-cells 900` is `refine min-angle 25 max-cells 900`. The commands run in
// the table's order, whatever the order of the flags, and before the lines of a --commands file; the
// values are the commands' own arguments, checked by the registry's parser before anything runs (a bad
// value exits 2 as an unknown flag does). `--help` lists the table and every command of the registry.
//   harley-studio FILE [SOLN]      (opens FILE, and SOLN on it: --open FILE --open-solution SOLN)
//   harley-studio --commands FILE [--verbose]  (runs the commands file, then exits: 0, or 1 at the first
//                                  failure; --verbose prints each command and its result on stdout)
// It drives the real window on whatever X display it is given (Xvfb included).
#include <QString>
#include <QStringList>
#include <vector>

#include "commands/CommandScript.h"

namespace harley::ui {

class CommandRegistry;
class MainWindow;

/// One row of the alias table.
struct BatchFlag {
  QString flag;     ///< "--refine"
  QString value;    ///< what it takes ("DEG", "WxH"); empty: no value
  QString command;  ///< the command it runs or gives arguments to
  bool runs;        ///< true: the flag runs `command`; false: it adds `words` to that command's line
  /// The words it adds after the command's name: % is the value; for a WxH value %1 and %2 are W and H; %:
  /// is the value's parts between colons, a word each (`1:wall:wall` is `1 wall wall`).
  QStringList words;
  QStringList absent;  ///< an adding row's words when the flag is not given but its command runs
  QString before;      ///< a command run first (the screenshots' fit), or empty
  QString help;        ///< one line for --help
  /// How a flag given more than once counts: the last value (Last), a line of its command per value
  /// (EachLine: `--marker 1:wall --marker 2:farfield`), or every value a word of the one line (AllWords:
  /// `--import-airfoil A.dat --import-airfoil B.dat` is `import-airfoil A.dat B.dat`).
  enum class Repeats { Last, EachLine, AllWords };
  Repeats repeats = Repeats::Last;
};

/// The alias table, in the order the commands run. Synonyms (--colour, --color) are rows of their own.
const std::vector<BatchFlag>& batchFlags();

struct BatchRequest {
  QString commandsFile;  ///< --commands FILE: run after the flags' commands; the program then exits
  bool quit = false;     ///< --quit: exit when done
  bool verbose = false;  ///< --verbose: every command and its result on standard output
  /// The commands the flags stand for, in the table's order; `where` names the flags ("--refine
  /// --min-angle 25").
  std::vector<ScriptLine> lines;
  bool any() const { return !commandsFile.isEmpty() || quit || !lines.empty(); }
};

/// Reads the flags into the request; returns what is wrong (an unknown flag, a missing value, an argument
/// flag without the flag of its command), or an empty string.
QString parseBatchRequest(const QStringList& arguments, BatchRequest& request);
/// The flags' lines checked by the registry's parser: the first problem ("--adapt 11: adapt: IVAL takes
/// ..."), or an empty string.
QString checkBatchLines(const CommandRegistry& registry, const BatchRequest& request);

/// Runs the request on a shown window: the flags' commands, then the commands file's, each to its end; 2
/// (with the reason on standard error) when a flag's value is refused, 1 at the first failure (a file's line
/// as FILE:LINE: COMMAND: message), otherwise 0.
int runBatch(MainWindow& window, const BatchRequest& request);

/// The batch part of `--help`: the program's own options, the alias table, and every command of `registry`
/// with its syntax (the console's `help` list).
QString batchUsage(const CommandRegistry& registry);

}  // namespace harley::ui
