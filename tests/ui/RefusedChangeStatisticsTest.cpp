// A change the document announces (Document::aboutToChange) and then does not make leaves the Size and
// Quality panels showing the document's statistics, not "Computing the statistics…" for ever: an edit the
// editor refuses (a point outside the domain), an edit that changes nothing (a vertex moved to where it
// is), and a region edit prepared on the mesh before another edit (its step is of another mesh). Each is
// made while both panels compute the statistics of an edit just made, on their workers, which the
// announcement stops; the panels must end up with the statistics of the mesh as it is, which the test
// computes itself. A refused edit once the statistics are shown keeps them, computing nothing again.
#include <QLabel>
#include <QUndoStack>
#include <QtTest>

#include "MainWindow.h"
#include "edit/Region.h"
#include "model/EditController.h"
#include "model/OperationSettings.h"
#include "model/SizeFieldTask.h"
#include "model/SizeStatisticsTask.h"
#include "panels/HistogramWidget.h"
#include "panels/QualityPanel.h"
#include "panels/SizePanel.h"
#include "size/BuildSizeField.h"
#include "size/EdgeSizeRatios.h"
#include "support/StudioFixtures.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"
#include "tools/EditToolbar.h"

using namespace harley;
using namespace harley::ui;

namespace {

// A region edit's observer that never reports anything and never cancels.
class Silent : public ProgressObserver {
 public:
  void progress(std::string_view, std::size_t, std::size_t) override {}
};

enum class NoChange { RefusedInsert, MoveToWhereItIs, RegionEditOfAnOlderMesh };

}  // namespace

Q_DECLARE_METATYPE(NoChange)

class RefusedChangeStatisticsTest : public QObject, test::StudioWindowFixture {
  Q_OBJECT

  QualityPanel* quality() { return window_->qualityPanel(); }
  SizePanel* sizePanel() { return window_->findChild<SizePanel*>(); }
  SizeStatisticsTask* sizeStatistics() { return window_->sizeStatisticsTask(); }
  EditController* edits() { return window_->editing()->controller(); }
  QString qualitySummary() { return quality()->findChild<QLabel*>("summary")->text(); }

  // The Quality panel's summary for the document's mesh as it is now: a new panel's, computed at once.
  QString documentsSummary() {
    QualityPanel fresh(window_->document());
    return fresh.findChild<QLabel*>("summary")->text();
  }
  // The Size panel's share line for the document's mesh as it is now, against the field of the settings.
  EdgeSizeRatios documentsRatios() {
    const Domain& domain = window_->document()->domain();
    return edgeSizeRatios(domain.mesh, *buildSizeField(window_->operationSettings()->size().spec, domain));
  }

  // Case 3 triangulated with an attractor to its second curve: both panels show their statistics, and
  // the Quality panel computes them on its worker as the Size panel does.
  void openWithStatistics() {
    quality()->setBackgroundCells(1);
    QVERIFY(
        window_->runCommandToEnd("open", {QString::fromStdString(test::sourcePath("examples/case3.input"))}));
    QVERIFY(window_->runCommandToEnd("triangulate", {"maxmin"}));
    QVERIFY(window_->runCommandToEnd("attractor", {"curve:2:0.02:0.1:0.5:2"}));
    window_->sizeFieldTask()->waitForField();
    sizeStatistics()->waitForStatistics();
    quality()->waitForStatistics();
    QCOMPARE(sizePanel()->shareText(), sizeShareText(documentsRatios()));
    QCOMPARE(qualitySummary(), documentsSummary());
  }

  // Both panels show the statistics of the document's mesh, and nothing is being computed.
  void checkStatisticsAreTheDocuments() {
    QVERIFY(!sizeStatistics()->isBusy());
    QVERIFY(!quality()->statisticsPending());
    const EdgeSizeRatios own = documentsRatios();
    QCOMPARE(sizePanel()->shareText(), sizeShareText(own));
    QVERIFY(sizePanel()->histogram()->isVisibleTo(sizePanel()));
    QVERIFY(sizeStatistics()->ratios());
    QCOMPARE(sizeStatistics()->ratios()->ratios.size(), own.ratios.size());
    QCOMPARE(sizeStatistics()->ratios()->within, own.within);
    QCOMPARE(qualitySummary(), documentsSummary());
    QCOMPARE(quality()->quality().cells, window_->document()->domain().mesh.cellCount());
  }

 private slots:
  void init() { QVERIFY(openWindow()); }
  void cleanup() { closeWindow(); }

  void theStatisticsComeBackAfterAChangeThatDidNotHappen_data() {
    QTest::addColumn<NoChange>("noChange");
    QTest::newRow("an insertion outside the domain") << NoChange::RefusedInsert;
    QTest::newRow("a vertex moved to where it is") << NoChange::MoveToWhereItIs;
    QTest::newRow("a region edit of the mesh before an edit") << NoChange::RegionEditOfAnOlderMesh;
  }
  void theStatisticsComeBackAfterAChangeThatDidNotHappen() {
    QFETCH(NoChange, noChange);
    openWithStatistics();
    const Mesh& mesh = window_->document()->domain().mesh;
    // Refining the whole domain by 20 cells at most, prepared (and run) on a copy of the mesh as it is now.
    RegionEditOutcome older;
    if (noChange == NoChange::RegionEditOfAnOlderMesh) {
      RegionRefinementOptions options;
      options.maxNewCells = 20;
      const auto prepared = edits()->prepareRegionEdit(Region::box({-100, -100}, {100, 100}), options);
      QVERIFY(prepared);
      Silent silent;
      older = prepared(silent);
      QVERIFY2(older.result.ok() && older.result.step, older.result.message.c_str());
    }
    const QString shareBefore = sizePanel()->shareText(), summaryBefore = qualitySummary();

    // An edit the document makes: both panels compute its statistics, and say so.
    const EditResult inserted = edits()->insertVertex(test::largestCellCentroid(mesh));
    QVERIFY(inserted.ok() && inserted.step);
    QVERIFY(sizeStatistics()->isBusy());
    QCOMPARE(sizePanel()->shareText(), QString("Computing the statistics…"));
    QVERIFY(quality()->statisticsPending());
    QVERIFY2(qualitySummary().endsWith("Computing the statistics…"), qPrintable(qualitySummary()));

    // Meanwhile, a change announced and not made.
    const quint64 revision = window_->document()->revision();
    const int steps = window_->document()->undoStack()->count();
    switch (noChange) {
      case NoChange::RefusedInsert: {
        const EditResult r = edits()->insertVertex({-50.0, -50.0});
        QCOMPARE(r.refusal, EditRefusal::OutsideDomain);
        break;
      }
      case NoChange::MoveToWhereItIs: {
        const EditResult r = edits()->moveVertexId(inserted.vertex, mesh.point(inserted.vertex));
        QVERIFY(r.ok() && !r.step);
        break;
      }
      case NoChange::RegionEditOfAnOlderMesh: {
        const EditResult r = edits()->applyRegionEdit(older);
        QVERIFY(!r.ok());
        QVERIFY2(QString::fromStdString(r.message).contains("the mesh changed"), r.message.c_str());
        break;
      }
    }
    QCOMPARE(window_->document()->revision(), revision);
    QCOMPARE(window_->document()->undoStack()->count(), steps);

    // The panels end up with the statistics of the mesh with the vertex inserted.
    sizeStatistics()->waitForStatistics();
    quality()->waitForStatistics();
    checkStatisticsAreTheDocuments();
    QVERIFY(sizePanel()->shareText() != shareBefore);  // the insertion's three edges are counted
    QVERIFY(qualitySummary() != summaryBefore);        // and its two cells
  }

  // Once the statistics are shown, a refused edit keeps them (the mesh is the one they are of) and starts
  // no computation.
  void aRefusedEditKeepsTheStatisticsShown() {
    openWithStatistics();
    const QString share = sizePanel()->shareText(), summary = qualitySummary();
    const EdgeSizeRatios* ratios = sizeStatistics()->ratios();
    QVERIFY(ratios);
    QCOMPARE(edits()->insertVertex({-50.0, -50.0}).refusal, EditRefusal::OutsideDomain);
    QCOMPARE(sizeStatistics()->ratios(), ratios);
    QCOMPARE(sizePanel()->shareText(), share);
    QCOMPARE(qualitySummary(), summary);
    checkStatisticsAreTheDocuments();
  }
};

int main(int argc, char** argv) { return test::runStudioTest<RefusedChangeStatisticsTest>(argc, argv); }

#include "RefusedChangeStatisticsTest.moc"
