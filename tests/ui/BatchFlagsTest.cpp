// harley-studio's batch flags are a thin alias table over the command registry (issue 16, item 3): every
// flag names a registered command, `--help`, the console's `help` and the user guide list the same
// commands. And issue 17's low items on batch mode: `--commands FILE --verbose` prints each command and its
// result; `colour-by part` without a partition fails with the reason, and `--partition ... --colour-by
// part` works (the partition runs first); `--screenshot-size WxH` and `screenshot FILE W H`; the user
// guide's own refine.cmd example refines, and a refine that refines nothing says why.
#include <QImage>
#include <QRegularExpression>
#include <QtTest>
#include <filesystem>

#include "BatchRun.h"
#include "MainWindow.h"
#include "commands/CommandRegistry.h"
#include "render/MeshView.h"
#include "support/StudioFixtures.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

namespace {

std::string inQuotes(const std::string& s) { return "'" + s + "'"; }

// A value of the kind a flag takes, for parsing every flag at once.
QString sampleValue(const QString& kind) {
  if (kind == "maxmin|minmax") return "maxmin";
  if (kind == "WxH") return "320x200";
  if (kind == "TYPE") return "spectral";
  if (kind == "FIELD") return "density";
  if (kind == "IVAL") return "6";
  if (kind == "DIM") return "2";
  if (kind == "P") return "0.5";
  if (kind == "E") return "0.01";
  if (kind == "DEG") return "25";
  if (kind == "N") return "100";
  if (kind == "K:NAME[:KIND]") return "1:wall:wall";
  if (kind == "SPEC") return "circle:10:32";
  if (kind == "4.1|2.2") return "2.2";
  return "out.file";  // FILE, GRID, SOLN, OUT.png, FILE.pvtu
}

// The commands of a user guide's command table: each row's `name ...` cells.
QStringList guideCommands(const QString& guide) {
  QStringList names;
  const QRegularExpression cell("`([a-z][a-z0-9-]*)[ `]");  // digits: export-su2
  for (const QString& line : guide.split('\n')) {
    if (!line.startsWith("| `")) continue;
    const QString first = line.section('|', 1, 1);
    for (auto m = cell.globalMatch(first); m.hasNext();) names << m.next().captured(1);
  }
  return names;
}

std::string caseGrid() { return test::sourcePath("examples/case4/channel.grid"); }

}  // namespace

class BatchFlagsTest : public QObject, test::StudioWindowFixture {
  Q_OBJECT

  CommandRegistry& registry() { return *window_->commands(); }

 private slots:
  void init() { QVERIFY(openWindow()); }
  void cleanup() { closeWindow(); }

  // Every row names a registered command; an argument row's command is run by some row; every flag given
  // at once makes lines the registry parses.
  void everyFlagIsARegisteredCommand() {
    QStringList arguments{"harley-studio"};
    QStringList flags;
    for (const BatchFlag& f : batchFlags()) {
      QVERIFY2(registry().isAvailable(f.command), qPrintable(f.flag + ": " + f.command));
      if (!f.runs) {
        const bool ran = std::any_of(batchFlags().begin(), batchFlags().end(),
                                     [&f](const BatchFlag& r) { return r.runs && r.command == f.command; });
        QVERIFY2(ran, qPrintable(f.flag));
      }
      if (flags.contains(f.flag) || f.flag == "--colour" || f.flag == "--color") continue;
      flags << f.flag;
      arguments << f.flag;
      if (!f.value.isEmpty()) arguments << sampleValue(f.value);
    }
    BatchRequest request;
    QCOMPARE(parseBatchRequest(arguments, request), QString());
    QCOMPARE(checkBatchLines(registry(), request), QString());
    // In the table's order: the partition before the colouring, the cell limit given to both operations.
    QStringList lines;
    for (const ScriptLine& l : request.lines) lines << l.text;
    QVERIFY2(lines.contains("refine min-angle 25 max-cells 100"), qPrintable(lines.join(" | ")));
    QVERIFY2(lines.contains("adapt 6 power 0.5 max-error 0.01 max-cells 100"), qPrintable(lines.join(" | ")));
    QVERIFY2(lines.contains("screenshot out.file 320 200"), qPrintable(lines.join(" | ")));
    QVERIFY(lines.indexOf("partition 2 spectral refine-cut yes") < lines.indexOf("colour-by density"));
    // A flag the table does not have, or an argument without its command, is a usage error.
    BatchRequest bad;
    QVERIFY(parseBatchRequest({"harley-studio", "--sideways"}, bad).contains("unknown option --sideways"));
    QVERIFY(
        parseBatchRequest({"harley-studio", "--screenshot-size", "320x200"}, bad).contains("--screenshot"));
    QVERIFY(parseBatchRequest({"harley-studio", "--screenshot", "a.png", "--screenshot-size", "big"}, bad)
                .contains("WxH"));
  }

  // `harley-studio --help` lists every command of the registry (its syntax, as the console's help does)
  // and every batch flag.
  void helpListsEveryCommandAndFlag() {
    const std::string out = test::shellOutput(inQuotes(HARLEY_STUDIO_EXE) + " --help; echo exit=$?");
    QVERIFY2(out.find("exit=0") != std::string::npos, out.c_str());
    const QString help = QString::fromStdString(out);
    const QString console = registry().helpText();
    for (const QString& name : registry().names()) {
      const QString syntax = registry().find(name)->syntax();
      QVERIFY2(help.contains("\n  " + syntax + "\n"), qPrintable(syntax));
      QVERIFY2(console.contains("  " + syntax), qPrintable(syntax));
    }
    for (const BatchFlag& f : batchFlags()) QVERIFY2(help.contains("  " + f.flag + ' '), qPrintable(f.flag));
    for (const char* own : {"--commands FILE", "--verbose", "--quit", "--version"})
      QVERIFY2(help.contains(own), own);
  }

  // The user guide's command table has a row for every registered command, and no row for a command that
  // does not exist; its batch section names every flag.
  void theUserGuideListsTheSameCommands() {
    const QString guide = QString::fromStdString(test::readFile(test::sourcePath("docs/user-guide.md")));
    const QStringList listed = guideCommands(guide);
    for (const QString& name : registry().names()) QVERIFY2(listed.contains(name), qPrintable(name));
    for (const QString& name : listed) QVERIFY2(registry().find(name), qPrintable("not a command: " + name));
    for (const BatchFlag& f : batchFlags()) QVERIFY2(guide.contains("`" + f.flag), qPrintable(f.flag));
  }

  // --size-smoothing N is the size-smoothing command, run before --refine-size whatever the flags' order,
  // and it reaches the refinement: the studio's grid with 0 sweeps is harley's with --size-smoothing 0,
  // which differs from the default's (so the flag, not the default, made it).
  void sizeSmoothingFlagReachesTheRefinement() {
    BatchRequest request;
    QCOMPARE(parseBatchRequest({"harley-studio", "--refine-size", "--size-smoothing", "0", "--attractor",
                                "curve:2:0.02:0.1:0.5:2"},
                               request),
             QString());
    QStringList lines;
    for (const ScriptLine& l : request.lines) lines << l.text;
    QVERIFY2(lines.contains("size-smoothing 0"), qPrintable(lines.join(" | ")));
    QVERIFY(lines.indexOf("size-smoothing 0") < lines.indexOf("refine-size"));
    QVERIFY(!parseBatchRequest({"harley-studio", "--size-smoothing"}, request).isEmpty());

    const std::string in = inQuotes(test::sourcePath("examples/case3.input"));
    const std::string size = " --attractor curve:2:0.02:0.1:0.5:2 --min-angle 20 --max-cells 20000";
    const std::string cd = "cd " + inQuotes(dir_) + " && ";
    const std::string harley = cd + inQuotes(HARLEY_EXE) + " -i " + in + size + " --smooth-iters 0";
    QVERIFY(test::shellOutput(harley + " -o cli0.grid --size-smoothing 0 </dev/null; echo exit=$?")
                .ends_with("exit=0\n"));
    QVERIFY(test::shellOutput(harley + " -o cli.grid </dev/null; echo exit=$?").ends_with("exit=0\n"));
    const std::string studio = test::shellOutput(
        cd + inQuotes(HARLEY_STUDIO_EXE) + " --open " + in + " --triangulate maxmin" + size +
        " --size-smoothing 0 --refine-size --export-grid studio0.grid --quit; echo exit=$?");
    QVERIFY2(studio.ends_with("exit=0\n"), studio.c_str());
    const std::string cli0 = test::readFile(dir_ + "/cli0.grid");
    QVERIFY(!cli0.empty());
    QVERIFY(cli0 == test::readFile(dir_ + "/studio0.grid"));
    QVERIFY(cli0 != test::readFile(dir_ + "/cli.grid"));
  }

  // --verbose prints each command with its place and its result on standard output; without it, a
  // successful file prints nothing there.
  void verbosePrintsEachCommandAndItsResult() {
    const std::string script = dir_ + "/two.cmd";
    test::writeFile(script,
                    "open " + inQuotes(test::sourcePath("examples/case1.input")) + "\ntriangulate maxmin\n");
    const std::string exe = inQuotes(HARLEY_STUDIO_EXE);
    const std::string quiet = test::shellOutput(exe + " --commands " + inQuotes(script) + " 2>/dev/null");
    QCOMPARE(QString::fromStdString(quiet), QString());
    const QString out = QString::fromStdString(
        test::shellOutput(exe + " --commands " + inQuotes(script) + " --verbose 2>/dev/null"));
    const QStringList lines = out.split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 4);
    QCOMPARE(lines[0], QString::fromStdString(script) + ":1: open " +
                           QString::fromStdString(inQuotes(test::sourcePath("examples/case1.input"))));
    QVERIFY2(lines[1].startsWith("  Opened "), qPrintable(lines[1]));
    QCOMPARE(lines[2], QString::fromStdString(script) + ":2: triangulate maxmin");
    QVERIFY2(QRegularExpression("^  Triangulate \\(MaxMin\\): \\d+ cells, \\d+ vertices")
                 .match(lines[3])
                 .hasMatch(),
             qPrintable(lines[3]));
    // A failure is printed too, then the program exits 1 with the reason on standard error.
    test::writeFile(script, "colour-by part\n");
    const QString failed = QString::fromStdString(
        test::shellOutput(exe + " --commands " + inQuotes(script) + " --verbose 2>/dev/null; echo exit=$?"));
    QVERIFY2(
        failed.contains(":1: colour-by part\n  error: there is no partition") && failed.contains("exit=1"),
        qPrintable(failed));
  }

  // colour-by part (and fiedler) without a partition fails with the reason, exit 1; after --partition the
  // same flag works, as the partition runs first whatever the order of the flags.
  void colourByPartNeedsAndFollowsThePartition() {
    QVERIFY(window_->runCommandToEnd("open", {QString::fromStdString(caseGrid())}));
    const ParsedCommand part = registry().parse("colour-by part");
    const CommandResult r = registry().runToEnd(part);
    QVERIFY(r.failedNow());
    QCOMPARE(r.refusal, CommandRefusal::NotApplicable);
    QVERIFY(r.message.contains("partition the mesh first"));
    const std::string exe = inQuotes(HARLEY_STUDIO_EXE);
    const std::string without = test::shellOutput(exe + " --open-grid " + inQuotes(caseGrid()) +
                                                  " --colour-by part --quit; echo exit=$?");
    QVERIFY2(without.find("exit=1") != std::string::npos &&
                 without.find("there is no partition") != std::string::npos,
             without.c_str());
    const std::string shot = dir_ + "/parts.png";
    const std::string with =
        test::shellOutput(exe + " --colour-by part --open-grid " + inQuotes(caseGrid()) +
                          " --partition 2 --screenshot " + inQuotes(shot) + " --quit; echo exit=$?");
    QVERIFY2(with.find("exit=0") != std::string::npos, with.c_str());
    QVERIFY(test::distinctColours(QImage(QString::fromStdString(shot))) >= 4);
  }

  // A screenshot of a given size: the command's W H and the flag's WxH; the view keeps its own size.
  void screenshotsTakeASize() {
    QVERIFY(window_->runCommandToEnd("open", {QString::fromStdString(caseGrid())}));
    const QSize viewSize = window_->view()->size();
    const QString path = QString::fromStdString(dir_ + "/small.png");
    QVERIFY(window_->runCommandToEnd("screenshot", {path, "300", "150"}));
    QCOMPARE(QImage(path).size(), QSize(300, 150));
    QCOMPARE(window_->view()->size(), viewSize);
    QVERIFY(test::distinctColours(QImage(path)) > 2);                    // the mesh is in the picture
    QVERIFY(!registry().parse("screenshot x.png 300").error.isEmpty());  // H goes with W
    const std::string shot = dir_ + "/flag.png";
    const std::string out = test::shellOutput(inQuotes(HARLEY_STUDIO_EXE) + " --open-grid " +
                                              inQuotes(caseGrid()) + " --screenshot " + inQuotes(shot) +
                                              " --screenshot-size 320x200 --quit; echo exit=$?");
    QVERIFY2(out.find("exit=0") != std::string::npos, out.c_str());
    QCOMPARE(QImage(QString::fromStdString(shot)).size(), QSize(320, 200));
  }

  // The guide's refine.cmd, run as written (beside a copy of the examples), refines: the refined grid has
  // more cells than the triangulation. And a refinement that adds nothing says why.
  void theGuidesRefineExampleRefines() {
    const QString guide = QString::fromStdString(test::readFile(test::sourcePath("docs/user-guide.md")));
    const qsizetype at = guide.indexOf("(`refine.cmd`):");
    QVERIFY(at > 0);
    QStringList example;
    for (const QString& line : guide.mid(at).split('\n').mid(2)) {
      if (!line.startsWith("    ")) break;
      example << line.mid(4);
    }
    QVERIFY(example.size() >= 4);
    std::filesystem::create_directory_symlink(test::sourcePath("examples"), dir_ + "/examples");
    test::writeFile(dir_ + "/refine.cmd", example.join('\n').toStdString() + "\n");
    const QString out = QString::fromStdString(
        test::shellOutput("cd " + inQuotes(dir_) + " && " + inQuotes(HARLEY_STUDIO_EXE) +
                          " --commands refine.cmd --verbose; echo exit=$?"));
    QVERIFY2(out.contains("exit=0"), qPrintable(out));
    const auto cells = [&out](const char* title) {
      const auto m = QRegularExpression(QString("  %1[^:]*: (\\d+) cells").arg(title)).match(out);
      return m.hasMatch() ? m.captured(1).toLongLong() : -1;
    };
    QVERIFY2(cells("Triangulate") > 0 && cells("Refine") > cells("Triangulate"), qPrintable(out));
    QVERIFY2(!out.contains("nothing was refined"), qPrintable(out));

    QVERIFY(
        window_->runCommandToEnd("open", {QString::fromStdString(test::sourcePath("examples/case2.input"))}));
    QVERIFY(window_->runCommandToEnd("triangulate", {"maxmin"}));
    const CommandResult none = registry().runToEnd(registry().parse("refine min-angle 25 max-cells 100"));
    QVERIFY2(
        none.output.contains("nothing was refined: the mesh has") && none.output.contains("max-cells is 100"),
        qPrintable(none.output));
  }
};

int main(int argc, char** argv) { return test::runStudioTest<BatchFlagsTest>(argc, argv); }

#include "BatchFlagsTest.moc"
