// Opening a solution is a job (issue 17 item 5): the file is read and checked on a worker, with its
// progress in the Input panel and Cancel, while the GUI thread's event loop keeps turning. The proof is a
// solution "file" that is a named pipe the test writes only when it has seen the window answer: a QTimer
// ticks and the document is unchanged while the worker waits for the bytes. (Read on the GUI thread, as
// before, the command would not return until the bytes came, and the solution would be in the document
// when it did.) Then the solution is the one the file holds, one undo step; a cancelled open leaves the
// document without one.
#include <sys/stat.h>

#include <QLineEdit>
#include <QTimer>
#include <QtTest>
#include <chrono>
#include <cstdio>
#include <future>
#include <thread>

#include "MainWindow.h"
#include "model/GridSnapshot.h"
#include "panels/ConsolePanel.h"
#include "panels/InputPanel.h"
#include "panels/JobProgress.h"
#include "panels/LogPanel.h"
#include "support/StudioFixtures.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

namespace {

// A named pipe at `path` whose writer, on a thread of its own, opens it (which waits for the reader),
// then writes `bytes` when released (or, so that a reader on the GUI thread does not hang the test for
// ever, after a minute) and closes it. Once the reader has it open, a plain file with the same bytes takes
// the pipe's name, so whoever opens the path later (the recent files' menu tells files apart by their
// content) reads that instead of waiting at a pipe no one writes.
class PipedFile {
 public:
  PipedFile(const std::string& path, std::string bytes) : path_(path) {
    ::unlink(path.c_str());
    ok_ = ::mkfifo(path.c_str(), 0600) == 0;
    if (!ok_) return;
    writer_ = std::thread([this, bytes = std::move(bytes), released = release_.get_future()]() mutable {
      std::FILE* f = std::fopen(path_.c_str(), "wb");
      if (!f) return;
      const std::string plain = path_ + ".plain";
      if (std::FILE* p = std::fopen(plain.c_str(), "wb")) {
        std::fwrite(bytes.data(), 1, bytes.size(), p);
        std::fclose(p);
        std::rename(plain.c_str(), path_.c_str());
      }
      (void)released.wait_for(std::chrono::minutes(1));
      std::fwrite(bytes.data(), 1, bytes.size(), f);
      std::fclose(f);
    });
  }
  ~PipedFile() {
    release();
    if (writer_.joinable()) writer_.join();
    ::unlink(path_.c_str());
  }
  bool ok() const { return ok_; }
  void release() {
    if (!released_) release_.set_value();
    released_ = true;
  }

 private:
  std::string path_;
  bool ok_ = false, released_ = false;
  std::promise<void> release_;
  std::thread writer_;
};

}  // namespace

class OpenSolutionJobTest : public QObject, test::StudioWindowFixture {
  Q_OBJECT

  QString grid_ = QString::fromStdString(test::sourcePath("examples/case4/channel.grid"));
  std::string soln_ = test::sourcePath("examples/case4/channel.soln");

  void typeLine(const QString& line) {
    QLineEdit* input = window_->consolePanel()->input();
    input->setFocus();
    QTest::keyClicks(input, line);
    QTest::keyClick(input, Qt::Key_Return);
  }

 private slots:
  void init() {
    QVERIFY(openWindow());
    QCOMPARE(window_->openFile(grid_), QString());
  }
  void cleanup() { closeWindow(); }

  void theWindowAnswersWhileASolutionIsRead() {
    const std::string fifo = dir_ + "/channel.soln";
    PipedFile pipe(fifo, test::readFile(soln_));
    QVERIFY(pipe.ok());
    int ticks = 0;
    QTimer timer;
    timer.setInterval(5);
    connect(&timer, &QTimer::timeout, [&ticks] { ++ticks; });
    timer.start();
    const int stepsBefore = window_->document()->undoStack()->count();

    typeLine("open-solution \"" + QString::fromStdString(fifo) + "\"");
    QVERIFY(window_->job()->isRunning());
    QVERIFY(!window_->document()->state().solution);
    QVERIFY(window_->inputPanel()->progress()->isRunning());
    // The worker waits for the bytes: the event loop turns meanwhile, the document unchanged.
    const int ticksAtStart = ticks;
    QTRY_VERIFY(ticks >= ticksAtStart + 5);
    QVERIFY(window_->job()->isRunning());
    QVERIFY(!window_->document()->state().solution);

    pipe.release();
    QTRY_VERIFY_WITH_TIMEOUT(!window_->job()->isRunning(), 60000);
    const auto& solution = window_->document()->state().solution;
    QVERIFY(solution);
    const auto expected = readSolutionFor(window_->document()->view(), soln_);
    QCOMPARE(solution->values.size(), expected->values.size());
    for (std::size_t v = 0; v < expected->values.size(); ++v) {
      QCOMPARE(solution->values[v].rho, expected->values[v].rho);
      QCOMPARE(solution->values[v].E, expected->values[v].E);
    }
    QCOMPARE(solution->header.fsmach, expected->header.fsmach);
    QCOMPARE(window_->document()->undoStack()->count(), stepsBefore + 1);
    QVERIFY(!window_->inputPanel()->progress()->isRunning());
    QVERIFY2(
        window_->consolePanel()->transcript().contains("Opened the solution " + QString::fromStdString(fifo)),
        qPrintable(window_->consolePanel()->transcript()));
  }

  void aCancelledSolutionLeavesTheDocument() {
    const std::string fifo = dir_ + "/channel.soln";
    PipedFile pipe(fifo, test::readFile(soln_));
    QVERIFY(pipe.ok());
    typeLine("open-solution \"" + QString::fromStdString(fifo) + "\"");
    QVERIFY(window_->job()->isRunning());
    window_->job()->cancel();
    pipe.release();
    QTRY_VERIFY_WITH_TIMEOUT(!window_->job()->isRunning(), 60000);
    QVERIFY(!window_->document()->state().solution);
    QVERIFY(window_->logPanel()->text().contains("cancelled"));
    // A plain file opens with the progress it reports: every value read is counted.
    std::vector<qulonglong> totals;
    connect(window_->job(), &EngineJob::progress, this,
            [&totals](const QString& stage, qulonglong, qulonglong total) {
              if (stage == "Reading the solution") totals.push_back(total);
            });
    typeLine("open-solution \"" + QString::fromStdString(soln_) + "\"");
    QTRY_VERIFY_WITH_TIMEOUT(!window_->job()->isRunning(), 60000);
    QVERIFY(window_->document()->state().solution);
    QVERIFY(!totals.empty());
    QCOMPARE(totals.back(), qulonglong(4 * window_->document()->state().gridPointCount));
  }
};

int main(int argc, char** argv) { return test::runStudioTest<OpenSolutionJobTest>(argc, argv); }
#include "OpenSolutionJobTest.moc"
