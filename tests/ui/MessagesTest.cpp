// What the studio says (issue 17): a running operation the user cancels is reported as cancelled, in the
// console's plain text and the log's, not as an error; undo says what it undid and the mesh it is back to,
// without the note of the step before (which belongs to that step, not to the one undone), and redo gives
// the redone step's own note. On a real window under Xvfb, driven by the console.
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextDocument>
#include <QtTest>

#include "MainWindow.h"
#include "panels/ConsolePanel.h"
#include "panels/LogPanel.h"
#include "support/Generators.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

namespace {

QString quotedSource(const char* path) {
  return "\"" + QString::fromStdString(test::sourcePath(path)) + "\"";
}

}  // namespace

class MessagesTest : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> window_;

  void typeOnly(const QString& line) {
    QLineEdit* input = window_->consolePanel()->input();
    input->setFocus();
    QTest::keyClicks(input, line);
    QTest::keyClick(input, Qt::Key_Return);
  }
  void type(const QString& line) {
    typeOnly(line);
    QTRY_VERIFY(!window_->job()->isRunning());
  }
  QString transcript() { return window_->consolePanel()->transcript(); }
  QString consoleHtml() {
    return window_->consolePanel()->findChild<QPlainTextEdit*>("consoleOutput")->document()->toHtml();
  }
  QString lastLine() { return transcript().section('\n', -1); }

 private slots:
  void init() {
    window_ = std::make_unique<MainWindow>();
    window_->setBatchMode(true);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanup() { window_.reset(); }

  void aCancelledOperationIsNoError() {
    // Far more points than one progress report's 16384: the cancel is seen before the end.
    const std::string dir = test::scratchDirectory("aCancelledOperationIsNoError");
    std::string points = "0\n400000\n";
    for (const Point2& p : test::uniformPoints(400'000, 3))
      points += std::to_string(p.x) + " " + std::to_string(p.y) + "\n";
    test::writeFile(dir + "/many.input", points);
    type("open \"" + QString::fromStdString(dir + "/many.input") + "\"");
    QVERIFY(window_->document()->hasInput());
    QVERIFY(!window_->document()->hasMesh());
    typeOnly("triangulate maxmin");
    QVERIFY(window_->job()->isRunning());
    typeOnly("cancel");
    QTRY_VERIFY(!window_->job()->isRunning());
    QVERIFY(!window_->document()->hasMesh());
    QTRY_VERIFY2(transcript().contains("cancelled; the mesh is as it was"), qPrintable(transcript()));
    QVERIFY2(!consoleHtml().contains("#b00020"), qPrintable(consoleHtml()));
    const QString log = window_->logPanel()->text();
    QVERIFY2(log.contains("cancelled; the mesh is as it was") && !log.contains("error: "), qPrintable(log));
  }

  void undoSaysWhatItUndid() {
    type("open " + quotedSource("examples/case2.input"));
    type("triangulate maxmin");
    type("refine aspect-ratio 1.6 max-cells 2000");
    const QString note = window_->document()->state().note;
    QVERIFY(!note.isEmpty());  // why the refinement stopped
    type("smooth 0.5 3");
    type("undo");
    const QString undid = lastLine();
    QVERIFY2(undid.startsWith("Undid Smooth"), qPrintable(undid));
    QVERIFY2(undid.contains(QString("back to %1 cells").arg(window_->document()->domain().mesh.cellCount())),
             qPrintable(undid));
    QVERIFY2(!undid.contains(note), qPrintable(undid + " has the refinement's note " + note));
    type("undo");
    type("redo");
    const QString redid = lastLine();
    QVERIFY2(redid.startsWith("Redid Refine") && redid.contains(note), qPrintable(redid));
  }
};

int main(int argc, char** argv) { return harley::test::runStudioTest<MessagesTest>(argc, argv); }
#include "MessagesTest.moc"
