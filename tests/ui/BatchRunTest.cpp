// The studio's batch mode (app/harley-studio/BatchRun) on a real window under Xvfb, as `harley-studio
// --open FILE --triangulate maxmin --refine` without --quit leaves it: the window goes on running, and a
// job that fails later must find no handler of the finished batch still connected. Issue 10, defect 5: the
// batch connected lambdas writing to a local bool of runBatch and never disconnected them, so a later
// failure wrote to a dead stack frame (ASan's stack-use-after-return catches the write in the sanitizer
// build; the handler count below catches the leftover connection in any build).
#include <QApplication>
#include <QSignalSpy>
#include <QtTest>

#include "BatchRun.h"
#include "MainWindow.h"
#include "commands/StudioCommands.h"
#include "model/EngineJob.h"
#include "render/VtkRenderWidget.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

namespace {

// QObject::receivers is protected; a member pointer formed through a class that makes it public reads it
// on the job itself (no cast of the job to a type it does not have).
struct ReceiverCount : QObject {
  using QObject::receivers;
};

int failureHandlers(EngineJob* job) {
  int (QObject::*count)(const char*) const = &ReceiverCount::receivers;
  return (job->*count)(SIGNAL(failed(QString, QString)));
}

}  // namespace

class BatchRunTest : public QObject {
  Q_OBJECT

 private slots:
  void aFailureAfterTheBatchFindsNoBatchHandler() {
    const std::string dir = test::scratchDirectory("batch_run");
    const std::string square = dir + "/square.input";
    test::writeFile(square, "1\n4\n0 0\n1 0\n1 1\n0 1\n");
    const std::string bowtie = dir + "/bowtie.input";  // reads, but its curve crosses itself
    test::writeFile(bowtie, "1\n4\n0 0\n1 1\n1 0\n0 1\n");

    MainWindow window;
    window.setBatchMode(true);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const int before = failureHandlers(window.job());

    BatchRequest request;
    QCOMPARE(parseBatchRequest({"harley-studio", "--open", QString::fromStdString(square), "--triangulate",
                                "maxmin", "--refine", "--max-cells", "200"},
                               request),
             QString());
    QCOMPARE(runBatch(window, request), 0);  // no --quit: the window stays up
    const int after = failureHandlers(window.job());

    // A later job fails. A handler left by the batch would write to runBatch's dead frame here, which the
    // sanitizer build reports (stack-use-after-return) before the count below is even compared.
    QCOMPARE(window.openFile(QString::fromStdString(bowtie)), QString());
    QSignalSpy failures(window.job(), &EngineJob::failed);
    QVERIFY(window.startTriangulation(SwapCriterion::MaxMin));
    window.job()->waitForOutcome();
    QCOMPARE(failures.count(), 1);
    QCOMPARE(after, before);  // only the window's own handler is left
  }

  // Every name colour-by takes is a --colour-by value, the flag a shorthand for the command line.
  void theColourByFlagIsTheColourByCommand() {
    for (const QString& name : colourByNames()) {
      BatchRequest request;
      QCOMPARE(parseBatchRequest({"harley-studio", "--colour-by", name}, request), QString());
      QCOMPARE(request.lines.size(), std::size_t(1));
      QCOMPARE(request.lines[0].text, "colour-by " + name);
    }
  }

  void aFailedBatchJobIsReportedAndLeavesNoHandler() {
    const std::string dir = test::scratchDirectory("batch_run_fail");
    const std::string bowtie = dir + "/bowtie.input";
    test::writeFile(bowtie, "1\n4\n0 0\n1 1\n1 0\n0 1\n");
    MainWindow window;
    window.setBatchMode(true);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const int before = failureHandlers(window.job());
    BatchRequest request;
    QCOMPARE(
        parseBatchRequest(
            {"harley-studio", "--open", QString::fromStdString(bowtie), "--triangulate", "minmax"}, request),
        QString());
    QCOMPARE(runBatch(window, request), 1);  // the batch still sees its own job fail
    QCOMPARE(failureHandlers(window.job()), before);
  }
};

int main(int argc, char** argv) { return test::runStudioTest<BatchRunTest>(argc, argv); }

#include "BatchRunTest.moc"
