// The keyboard's rules (issue 17, item 6), with real key and mouse events on a real window under Xvfb,
// each key sent to the widget that has the focus, as the window system does: after typing in the console,
// Ctrl+Z undoes the mesh, Ctrl+Y and Ctrl+Shift+Z redo it, and Esc gives the focus back to the view, where
// F fits and the tool keys choose tools; letters typed in the console stay text; a word typed on the view
// goes to the console and leaves the tool as it was.
#include <QApplication>
#include <QDockWidget>
#include <QLineEdit>
#include <QUndoStack>
#include <QtTest>

#include "MainWindow.h"
#include "model/EngineJob.h"
#include "panels/ConsolePanel.h"
#include "render/MeshView.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"
#include "tools/EditToolbar.h"

using namespace harley;
using namespace harley::ui;

namespace {

// Longer than KeyboardRules::kWordGapMs: keys this far apart are not typing.
constexpr int kAloneMs = 600;

QWidget* focus() { return QApplication::focusWidget(); }

// One key, pressed and released on the widget with the focus.
void press(Qt::Key key, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  QWidget* target = focus();
  QVERIFY(target);
  QTest::keyClick(target, key, modifiers);
}

// Text typed key by key, each key to the widget that has the focus when it is pressed.
void type(const QString& text) {
  for (const QChar c : text) {
    QWidget* target = focus();
    QVERIFY(target);
    QTest::keyClick(target, c.toLatin1());
  }
}

}  // namespace

class KeyboardFocusTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;
  MeshView* view() { return window_->view(); }
  QLineEdit* line() { return window_->consolePanel()->input(); }
  QUndoStack* stack() { return window_->document()->undoStack(); }
  EditToolbar::Tool tool() { return window_->editing()->tool(); }

  // A command typed into the console after a click in its line, then Enter; waits for its job.
  void typeCommand(const QString& command) {
    QTest::mouseClick(line(), Qt::LeftButton);
    QTRY_COMPARE(focus(), line());
    type(command);
    press(Qt::Key_Return);
    if (window_->job()->isRunning()) window_->job()->waitForOutcome();
    QTest::qWait(10);
  }

  // A key alone: long enough after the one before not to be typing.
  void pressAlone(Qt::Key key) {
    QTest::qWait(kAloneMs);
    press(key);
  }

 private slots:
  void init() {
    window_ = std::make_unique<MainWindow>();
    window_->findChild<QDockWidget*>("consoleDock")->show();
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QCOMPARE(window_->openFile(QString::fromStdString(test::sourcePath("examples/case1.input"))), QString());
    typeCommand("triangulate maxmin");
    typeCommand("smooth 0.5 3");
    QCOMPARE(stack()->index(), 2);  // triangulated, then smoothed
  }
  void cleanup() { window_.reset(); }

  void undoAndRedoAreTheWindowsWhateverHasTheFocus() {
    QCOMPARE(focus(), line());  // the console still has the focus after its command
    press(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(stack()->index(), 1);
    press(Qt::Key_Y, Qt::ControlModifier);
    QCOMPARE(stack()->index(), 2);
    press(Qt::Key_Z, Qt::ControlModifier);
    press(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(stack()->index(), 2);
    QCOMPARE(focus(), line());  // and the focus stays where it was
  }

  void lettersInTheConsoleAreText() {
    QCOMPARE(focus(), line());
    const EditToolbar::Tool before = tool();
    type("f sidmwblz");
    QCOMPARE(line()->text(), QString("f sidmwblz"));
    QCOMPARE(tool(), before);
    QVERIFY(!view()->boxZoomArmed());
  }

  void escInTheConsoleGivesTheViewTheFocus() {
    QCOMPARE(focus(), line());
    press(Qt::Key_Escape);
    QCOMPARE(focus(), static_cast<QWidget*>(view()));

    // There F fits (after a pan moved the view) and the tool keys choose tools.
    const QPointF centre = QRectF(view()->rect()).center();
    view()->fitToView();
    const Point2 fitted = view()->worldAt(centre);
    QTest::mousePress(view(), Qt::LeftButton, {}, centre.toPoint());
    QTest::mouseMove(view(), centre.toPoint() + QPoint(60, 40));
    QTest::mouseRelease(view(), Qt::LeftButton, {}, centre.toPoint() + QPoint(60, 40));
    QVERIFY(view()->worldAt(centre).x != fitted.x);
    pressAlone(Qt::Key_F);
    QCOMPARE(view()->worldAt(centre).x, fitted.x);
    QCOMPARE(view()->worldAt(centre).y, fitted.y);
    pressAlone(Qt::Key_M);
    QCOMPARE(tool(), EditToolbar::Tool::Move);
    pressAlone(Qt::Key_I);
    QCOMPARE(tool(), EditToolbar::Tool::Insert);
    // Undo is the window's here too.
    press(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(stack()->index(), 1);
  }

  void aWordTypedOnTheViewGoesToTheConsole() {
    QTest::mouseClick(view(), Qt::LeftButton, {}, view()->rect().center());  // the view takes the focus
    QCOMPARE(focus(), static_cast<QWidget*>(view()));
    pressAlone(Qt::Key_I);
    QCOMPARE(tool(), EditToolbar::Tool::Insert);
    QTest::qWait(kAloneMs);
    // "swap" letter by letter would be Select, then Swap: typed as a word it is text.
    type("swap 1 2");
    QCOMPARE(tool(), EditToolbar::Tool::Insert);
    QVERIFY(!view()->boxZoomArmed());
    QCOMPARE(focus(), line());
    QCOMPARE(line()->text(), QString("swap 1 2"));
  }
};

int main(int argc, char** argv) { return test::runStudioTest<KeyboardFocusTest>(argc, argv); }

#include "KeyboardFocusTest.moc"
