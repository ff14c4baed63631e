#include "BatchRun.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QRegularExpression>
#include <QThread>
#include <cstdio>
#include <map>

#include "MainWindow.h"
#include "commands/CommandLine.h"
#include "commands/CommandRegistry.h"

namespace harley::ui {

namespace {

void say(const QString& message) {
  std::fprintf(stderr, "harley-studio: %s\n", message.toLocal8Bit().constData());
}

// Lets the window lay itself out and paint a few frames.
void settle(int milliseconds) {
  QElapsedTimer timer;
  timer.start();
  while (timer.elapsed() < milliseconds) {
    QApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(5);
  }
}

BatchFlag runs(const char* flag, const char* value, const char* command, QStringList words, const char* help,
               const char* before = "") {
  return {flag, value, command, true, std::move(words), {}, before, QObject::tr(help)};
}

BatchFlag repeating(BatchFlag row, BatchFlag::Repeats repeats) {
  row.repeats = repeats;
  return row;
}

BatchFlag adds(const char* flag, const char* value, const char* command, QStringList words, const char* help,
               QStringList absent = {}) {
  return {flag, value, command, false, std::move(words), std::move(absent), {}, QObject::tr(help)};
}

// The row's words with the flag's value put in (every value given, for a row whose values are all words).
QStringList expand(const BatchFlag& row, const QString& value, const QStringList& values = {}) {
  QStringList out;
  const QStringList parts = value.split('x');
  for (const QString& w : row.words) {
    if (w == "%" && row.repeats == BatchFlag::Repeats::AllWords)
      out << values;
    else if (w == "%")
      out << value;
    else if (w == "%:")
      out << value.split(':');
    else if (w == "%1" || w == "%2")
      out << parts.value(w == "%1" ? 0 : 1);
    else
      out << w;
  }
  return out;
}

QString flagWithValue(const BatchFlag& row) {
  return row.value.isEmpty() ? row.flag : row.flag + ' ' + row.value;
}

// The program's own options (not commands), for the unknown-option message and --help.
const char* const kProgramOptions[] = {"--commands", "--verbose", "--quit", "--help", "-h", "--version"};

}  // namespace

const std::vector<BatchFlag>& batchFlags() {
  static const std::vector<BatchFlag> table = {
      runs("--open", "FILE", "open", {"%"}, "a point file or a grid (told by content)"),
      runs("--open-grid", "GRID", "open", {"%"}, "a grid"),
      runs("--far-field", "SPEC", "far-field", {"%"},
           "circle:R:N or rect:XMIN,YMIN,XMAX,YMAX:N round the airfoil"),
      repeating(runs("--import-airfoil", "FILE.dat", "import-airfoil", {"%"},
                     "an airfoil element (once per element, in order; needs --far-field)"),
                BatchFlag::Repeats::AllWords),
      runs("--open-solution", "SOLN", "open-solution", {"%"},
           "a solution for the grid opened (HARLEY, .vtu, .vtk or SU2 .csv)"),
      repeating(runs("--marker", "K:NAME[:KIND]", "marker", {"%:"},
                     "names curve K (repeatable), as harley --marker"),
                BatchFlag::Repeats::EachLine),
      runs("--triangulate", "maxmin|minmax", "triangulate", {"%"}, "triangulate the input"),
      runs("--refine", "", "refine", {}, "refine (what is not given: the Refinement panel's settings)"),
      adds("--min-angle", "DEG", "refine", {"min-angle", "%"}, "... to a smallest angle of DEG degrees"),
      adds("--max-cells", "N", "refine", {"max-cells", "%"}, "the cell limit of --refine and --adapt"),
      runs("--size-field", "FILE", "size-field", {"%"}, "the size field's parts from a size-field file"),
      runs("--size-max", "H", "size-max", {"%"}, "size field: no size above H"),
      runs("--size-min", "H", "size-min", {"%"}, "size field: no size below H"),
      runs("--attractor", "VALUE", "attractor", {"%"}, "size field: an attractor, as harley's"),
      runs("--size-box", "VALUE", "size-box", {"%"}, "size field: a box, as harley's"),
      runs("--size-disc", "VALUE", "size-disc", {"%"}, "size field: a disc, as harley's"),
      runs("--size-expr", "EXPR", "size-expr", {"%"}, "size field: an expression of x and y"),
      runs("--grading", "R", "grading", {"%"}, "size field: the gradation ratio"),
      runs("--size-smoothing", "N", "size-smoothing", {"%"},
           "size field: the smoothing's sweeps after refinement (0: none; 3)"),
      runs("--refine-size", "", "refine-size", {},
           "refine to the size field (with --min-angle, --max-cells)"),
      adds("--min-angle", "DEG", "refine-size", {"min-angle", "%"}, ""),
      adds("--max-cells", "N", "refine-size", {"max-cells", "%"}, ""),
      runs("--save-size-field", "FILE", "save-size-field", {"%"}, "the size field as a size-field file"),
      runs("--adapt", "IVAL", "adapt", {"%"}, "one adaptation cycle by measure IVAL (1..10)"),
      adds("--power", "P", "adapt", {"power", "%"}, "... with the divided difference's power P"),
      adds("--max-error", "E", "adapt", {"max-error", "%"}, "... until the worst measure is at most E"),
      adds("--max-cells", "N", "adapt", {"max-cells", "%"}, ""),
      runs("--partition", "DIM", "partition", {"%"}, "2^DIM parts, after any adaptation"),
      adds("--partition-type", "TYPE", "partition", {"%"},
           "1|coordinate (the default), 2|cuthill-mckee, 3|spectral, 4|metis", {"coordinate"}),
      adds("--refine-cut", "", "partition", {"refine-cut", "yes"}, "refine each cut (Fiduccia-Mattheyses)"),
      runs("--colour-by", "FIELD", "colour-by", {"%"}, "colour the cells (after the partition: part works)"),
      runs("--colour", "FIELD", "colour-by", {"%"}, "the same"),
      runs("--color", "FIELD", "colour-by", {"%"}, "the same"),
      runs("--contours", "N", "contours", {"%"}, "N contour levels (0 = off)"),
      runs("--show-markers", "", "show", {"markers", "on"},
           "the boundary coloured by marker, with its legend"),
      runs("--export-part", "FILE", "export-part", {"%"}, "the partition's part file"),
      runs("--export-pvtu", "FILE.pvtu", "export-pvtu", {"%"}, "the partition's .pvtu"),
      runs("--export-grid", "FILE", "export-grid", {"%"}, "the mesh as a HARLEY grid"),
      runs("--export-solution", "FILE", "export-solution", {"%"}, "the solution"),
      runs("--export-vtu", "FILE", "export-vtu", {"%"}, "the mesh as a .vtu"),
      runs("--export-su2", "FILE.su2", "export-su2", {"%"}, "the mesh as SU2"),
      runs("--export-msh", "FILE.msh", "export-msh", {"%"}, "the mesh as Gmsh MSH 4.1"),
      adds("--msh-version", "4.1|2.2", "export-msh", {"--msh-version", "%"}, "... or the legacy MSH 2.2"),
      runs("--export-cgns", "FILE.cgns", "export-cgns", {"%"}, "the mesh (and solution) as CGNS"),
      runs("--export-foam", "DIR", "export-foam", {"%"},
           "the mesh as an OpenFOAM polyMesh in DIR/constant/polyMesh"),
      runs("--export-medit", "FILE.mesh", "export-medit", {"%"}, "the mesh as Medit (.sol with a solution)"),
      runs("--export-triangle", "FILE.node", "export-triangle", {"%"},
           "the mesh as Triangle .node/.ele/.poly"),
      runs("--screenshot", "OUT.png", "screenshot", {"%"}, "the mesh view, fitted", "fit"),
      adds("--screenshot-size", "WxH", "screenshot", {"%1", "%2"}, "... W by H pixels (640x480)"),
      runs("--window-screenshot", "OUT.png", "window-screenshot", {"%"}, "the whole window, fitted", "fit"),
  };
  return table;
}

QString parseBatchRequest(const QStringList& arguments, BatchRequest& request) {
  const std::vector<BatchFlag>& table = batchFlags();
  std::map<QString, QString> given;      // flag -> value (the last one given)
  std::map<QString, QStringList> every;  // flag -> every value, in order
  int positional = 0;
  for (int k = 1; k < arguments.size(); ++k) {
    QString a = arguments[k];
    if (a == "--quit") {
      request.quit = true;
      continue;
    }
    if (a == "--verbose") {
      request.verbose = true;
      continue;
    }
    if (a == "--commands") {
      if (k + 1 >= arguments.size()) return "--commands needs a file name";
      request.commandsFile = arguments[++k];
      continue;
    }
    if (!a.startsWith('-') && positional < 2) {  // harley-studio FILE [SOLN]
      given[positional++ == 0 ? "--open" : "--open-solution"] = a;
      continue;
    }
    const auto row =
        std::find_if(table.begin(), table.end(), [&a](const BatchFlag& f) { return f.flag == a; });
    if (row == table.end()) {
      QStringList known;
      for (const char* o : kProgramOptions) known << o;
      for (const BatchFlag& f : table)
        if (!known.contains(f.flag)) known << f.flag;
      return "unknown option " + a + " (options: " + known.join(", ") + "; --help tells more)";
    }
    QString value;
    if (!row->value.isEmpty()) {
      if (k + 1 >= arguments.size()) return a + " needs " + row->value;
      value = arguments[++k];
      if (row->value == "WxH" && !QRegularExpression("^\\d+x\\d+$").match(value).hasMatch())
        return a + " takes WxH, two whole numbers of pixels (640x480), not '" + value + "'";
    }
    given[a] = value;
    every[a] << value;
  }
  // Each argument flag needs a flag that runs its command.
  for (const auto& [flag, value] : given) {
    QStringList commands;
    bool ran = false;
    for (const BatchFlag& f : table) {
      if (f.flag != flag || f.runs) continue;
      commands << f.command;
      for (const BatchFlag& r : table)
        if (r.runs && r.command == f.command && given.count(r.flag)) ran = true;
    }
    if (!commands.isEmpty() && !ran) {
      QStringList need;
      for (const BatchFlag& r : table)
        if (r.runs && commands.contains(r.command) && !need.contains(r.flag)) need << flagWithValue(r);
      return flag + " is an argument of " + commands.join(" or ") + ": give " + need.join(" or ");
    }
  }
  // The lines, in the table's order.
  for (const BatchFlag& row : table) {
    if (!row.runs || !given.count(row.flag)) continue;
    if (row.repeats == BatchFlag::Repeats::EachLine) {  // a line per value, with no argument flags
      for (const QString& value : every[row.flag]) {
        QStringList quoted;
        for (const QString& w : QStringList{row.command} + expand(row, value)) quoted << quoteCommandWord(w);
        request.lines.push_back({quoted.join(' '), row.flag + ' ' + value});
      }
      continue;
    }
    if (!row.before.isEmpty()) request.lines.push_back({row.before, row.flag});
    QStringList words{row.command};
    const QStringList shown =
        row.repeats == BatchFlag::Repeats::AllWords ? every[row.flag] : QStringList{given[row.flag]};
    QStringList flags{row.value.isEmpty() ? row.flag : row.flag + ' ' + shown.join(' ' + row.flag + ' ')};
    words << expand(row, given[row.flag], every[row.flag]);
    for (const BatchFlag& arg : table) {
      if (arg.runs || arg.command != row.command) continue;
      if (given.count(arg.flag)) {
        words << expand(arg, given[arg.flag]);
        flags << (arg.value.isEmpty() ? arg.flag : arg.flag + ' ' + given[arg.flag]);
      } else {
        words << arg.absent;
      }
    }
    QStringList quoted;
    for (const QString& w : words) quoted << quoteCommandWord(w);
    request.lines.push_back({quoted.join(' '), flags.join(' ')});
  }
  return {};
}

QString checkBatchLines(const CommandRegistry& registry, const BatchRequest& request) {
  for (const ScriptLine& line : request.lines) {
    const ParsedCommand p = registry.parse(line.text);
    if (!p.error.isEmpty()) return line.where + ": " + p.name + ": " + p.error;
  }
  return {};
}

int runBatch(MainWindow& window, const BatchRequest& request) {
  if (const QString error = checkBatchLines(*window.commands(), request); !error.isEmpty()) {
    say(error);
    return 2;
  }
  settle(300);
  // The flags are shorthands: the commands they stand for run first, in their fixed order, then the file's.
  std::vector<ScriptLine> lines = request.lines;
  const std::size_t flagLines = lines.size();
  if (!request.commandsFile.isEmpty()) {
    QString error;
    const std::vector<ScriptLine> file = readCommandsFile(request.commandsFile, error);
    if (!error.isEmpty()) {
      std::fprintf(stderr, "%s\n", error.toLocal8Bit().constData());
      return 1;
    }
    lines.insert(lines.end(), file.begin(), file.end());
  }
  ScriptOptions options;
  if (request.verbose)
    options.echo = [](const ScriptLine& line, const CommandResult& result) {
      std::fputs(scriptEchoText(line, result).toLocal8Bit().constData(), stdout);
      std::fflush(stdout);
    };
  const ScriptOutcome outcome = runCommandLines(*window.commands(), lines, options);
  if (!outcome.ok) {
    // A flag's failure is told as "harley-studio: FLAGS: COMMAND: message"; a file's as FILE:LINE: COMMAND:.
    if (outcome.failedLine < flagLines)
      say(outcome.failure);
    else
      std::fprintf(stderr, "%s\n", outcome.failure.toLocal8Bit().constData());
    return 1;
  }
  return 0;
}

QString batchUsage(const CommandRegistry& registry) {
  QStringList out;
  const auto row = [&out](const QString& left, const QString& right) {
    out << QStringLiteral("  %1 %2").arg(left, -28).arg(right);
  };
  out << QObject::tr(
      "Batch flags: each is a command (or an argument of one); they run in this order, whatever");
  out << QObject::tr("their order here, then the lines of --commands FILE:");
  for (const BatchFlag& f : batchFlags()) {
    QString command = f.runs ? f.command : f.command + " ...";
    for (const QString& w : f.words)
      command += ' ' + (w == "%:"   ? QString(f.value).replace("[:", " [").replace(':', ' ')
                        : w == "%"  ? f.value
                        : w == "%1" ? QStringLiteral("W")
                        : w == "%2" ? QStringLiteral("H")
                                    : w);
    const QString line =
        QStringLiteral("  %1 %2  %3").arg(flagWithValue(f), -28).arg(command, -28).arg(f.help);
    if (line.trimmed().size() + 2 <= 110 || f.help.isEmpty()) {
      out << line.trimmed().prepend("  ");
    } else {  // the help below, where it fits
      row(flagWithValue(f), command);
      out << QString(33, ' ') + f.help;
    }
  }
  out << QString() << QObject::tr("Commands (the console's help; in a --commands file, one a line):");
  for (const QString& name : registry.names()) out << "  " + registry.find(name)->syntax();
  return out.join('\n') + '\n';
}

}  // namespace harley::ui
