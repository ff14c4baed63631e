// The studio's document model (ui/model/Document.h) on its own, without a window: one mutable domain whose
// history is core's EditHistory, with QUndoStack as its face. A random mix of every kind of change (whole-
// domain results entered by commitDomain, edits through the EditController, state changes by commitState:
// a solution opened, a partition) is made, each state captured by value (points, triangle slots, flags,
// curves, the solution's values, the partition); undoing every step gives each captured state back bit
// for bit, and redoing them gives them all again, with Mesh::isValid() after every step. Also: a worker's
// copy does not follow the document, nor does a deferred copy, made by its worker or, when the document
// changes first, before the change; the undo limit drops the oldest steps of both stacks, and a state
// change made over undone edits drops them from the engine's history as the undo stack drops its commands.
#include <QSignalSpy>
#include <QUndoStack>
#include <QtTest>
#include <random>
#include <thread>

#include "model/DeferredCopy.h"
#include "model/Document.h"
#include "model/EditController.h"
#include "model/PartitionState.h"
#include "pipeline/Refine.h"
#include "pipeline/Triangulate.h"
#include "support/SameMesh.h"
#include "support/StudioTestMain.h"

using namespace harley;
using namespace harley::ui;

namespace {

// What the document holds, taken by value.
struct Captured {
  Mesh mesh;
  std::vector<std::vector<VertexId>> curves;
  bool hasSolution = false;
  std::vector<Conserved> values;
  const PartitionState* partition = nullptr;
  SwapCriterion criterion = SwapCriterion::MaxMin;
};

Captured capture(const Domain& domain, const DocumentState& state) {
  Captured c;
  c.mesh = domain.mesh;
  c.curves = curveVertices(domain.curves);
  c.hasSolution = state.solution != nullptr;
  if (c.hasSolution) c.values = state.solution->values;
  c.partition = state.partition.get();
  c.criterion = state.criterion;
  return c;
}

Captured capture(const Document& d) { return capture(d.domain(), d.state()); }
Captured capture(DeferredCopy& c) { return capture(c.get().domain, c.get().state); }

bool same(const Captured& a, const Captured& b) {
  return test::sameMesh(a.mesh, b.mesh) && a.curves == b.curves && a.hasSolution == b.hasSolution &&
         a.values == b.values && a.partition == b.partition && a.criterion == b.criterion;
}

// The unit square with `n` random interior points.
PointInput squareInput(std::size_t n, std::mt19937_64& rng) {
  PointInput in;
  in.fileName = "generated";
  InputCurve square;
  square.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  square.lines = {1, 2, 3, 4};
  in.curves.push_back(square);
  std::uniform_real_distribution<double> u(0.02, 0.98);
  for (std::size_t k = 0; k < n; ++k) {
    in.interior.push_back({u(rng), u(rng)});
    in.interiorLines.push_back(5 + k);
  }
  return in;
}

// A solution on the document's mesh: a smooth field of the coordinates.
std::shared_ptr<SolutionState> fieldOn(const Mesh& mesh) {
  auto s = std::make_shared<SolutionState>();
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    const Point2 p = mesh.point(v);
    s->values.push_back({1.0 + p.x, 0.5 * p.y, 0.1 * p.x * p.y, 2.5 + p.x * p.x});
  }
  return s;
}

// The document made the unit square with `n` random points, triangulated, with a solution opened on it.
void triangulatedWithSolution(Document& d, std::size_t n, std::mt19937_64& rng) {
  PointInput input = squareInput(n, rng);
  d.replaceInput(input, "generated");
  DocumentCopy first;
  first.domain = pipeline::triangulateInput(input, {}).domain;
  d.commitDomain(std::move(first), "Triangulate");
  DocumentState withSolution = d.state();
  withSolution.solution = fieldOn(d.domain().mesh);
  d.commitState(std::move(withSolution), "Open solution");
}

}  // namespace

class DocumentTest : public QObject {
  Q_OBJECT

 private slots:
  void everyStateComesBackBitForBitThroughUndoAndRedo() {
    std::mt19937_64 rng(16);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Document d;
    EditController edits(&d);
    d.setUndoLimit(0);
    PointInput input = squareInput(300, rng);
    d.replaceInput(input, "generated");
    std::vector<Captured> states{capture(d)};
    std::vector<QString> kinds;
    const auto check = [&](const QString& what) {
      std::string why;
      QVERIFY2(d.domain().mesh.triangleSlotCount() == 0 || d.domain().mesh.isValid(&why),
               qPrintable(what + ": " + QString::fromStdString(why)));
      if (d.state().solution) QCOMPARE(d.state().solution->values.size(), d.domain().mesh.vertexCount());
    };
    // The first mesh.
    pipeline::TriangulateOutcome t = pipeline::triangulateInput(input, {});
    DocumentCopy first;
    first.domain = std::move(t.domain);
    d.commitDomain(std::move(first), "Triangulate");
    check("triangulate");
    states.push_back(capture(d));
    kinds.push_back("triangulate");

    int made = 0;
    for (int attempt = 0; attempt < 400 && made < 60; ++attempt) {
      const double pick = unit(rng);
      const Point2 p{unit(rng), unit(rng)};
      QString kind;
      if (pick < 0.25) {
        if (edits.insertVertex(p).ok()) kind = "insert";
      } else if (pick < 0.4) {
        if (edits.deleteVertexNear(p).ok()) kind = "delete";
      } else if (pick < 0.55) {
        if (edits.moveVertex(p, {p.x + 0.01 * (unit(rng) - 0.5), p.y + 0.01 * (unit(rng) - 0.5)}).ok())
          kind = "move";
      } else if (pick < 0.65) {
        if (edits.swapEdgeNear(p).ok()) kind = "swap";
      } else if (pick < 0.72) {
        // A whole-domain result, as a refinement job enters it (the solution's values carried along).
        DocumentCopy copy = d.copy();
        pipeline::RefineRequest r;
        r.options.measure = ShapeMeasure::MinAngle;
        r.options.target = 30.0;
        r.options.maxCells = copy.domain.mesh.cellCount() + 40;
        std::vector<Conserved> values;
        if (copy.state.solution) values = copy.state.solution->values;
        pipeline::refine(copy.domain, copy.state.solution ? &values : nullptr, r);
        if (copy.state.solution) {
          auto s = std::make_shared<SolutionState>(*copy.state.solution);
          s->values = std::move(values);
          copy.state.solution = std::move(s);
        }
        d.commitDomain(std::move(copy), "Refine");
        kind = "refine";
      } else if (pick < 0.8) {
        DocumentState after = d.state();
        after.solution = fieldOn(d.domain().mesh);
        d.commitState(std::move(after), "Open solution");
        kind = "solution";
      } else if (pick < 0.86) {
        PartitionRequest request;
        request.dimension = 2;
        DocumentState after = d.state();
        after.partition = std::make_shared<const PartitionState>(partitionMesh(d.domain(), request, nullptr));
        d.commitState(std::move(after), "Partition");
        kind = "partition";
      } else {
        DocumentState after = d.state();
        after.criterion =
            after.criterion == SwapCriterion::MaxMin ? SwapCriterion::MinMax : SwapCriterion::MaxMin;
        d.commitState(std::move(after), "Criterion");
        kind = "criterion";
      }
      if (kind.isEmpty()) continue;  // refused: nothing changed, no step
      ++made;
      check(kind);
      QVERIFY2(!same(capture(d), states.back()) || kind == "criterion" || kind == "partition",
               qPrintable(kind + " changed nothing"));
      states.push_back(capture(d));
      kinds.push_back(kind);
      // An edit drops the partition (its parts were of the cells before); undo brings it back.
      if (kind == "insert" || kind == "delete" || kind == "move" || kind == "swap" || kind == "refine")
        QVERIFY(!d.state().partition);
    }
    QVERIFY(made >= 40);
    const auto has = [&](const char* k) {
      return std::find(kinds.begin(), kinds.end(), QString(k)) != kinds.end();
    };
    QVERIFY(has("refine") && has("solution") && has("insert"));
    QUndoStack* stack = d.undoStack();
    QCOMPARE(stack->count(), int(states.size()) - 1);

    for (int k = int(states.size()) - 2; k >= 0; --k) {
      stack->undo();
      check("undo of " + kinds[std::size_t(k)]);
      QVERIFY2(same(capture(d), states[std::size_t(k)]),
               qPrintable(QString("after undoing step %1 (%2)").arg(k + 1).arg(kinds[std::size_t(k)])));
    }
    QVERIFY(!stack->canUndo());
    QVERIFY(!d.hasMesh());
    for (std::size_t k = 1; k < states.size(); ++k) {
      stack->redo();
      check("redo of " + kinds[k - 1]);
      QVERIFY2(same(capture(d), states[k]),
               qPrintable(QString("after redoing step %1 (%2)").arg(k).arg(kinds[k - 1])));
    }
  }

  void aWorkersCopyDoesNotFollowTheDocument() {
    std::mt19937_64 rng(7);
    Document d;
    EditController edits(&d);
    triangulatedWithSolution(d, 100, rng);

    const DocumentCopy copy = d.copy();
    const Mesh before = copy.domain.mesh;
    const std::vector<Conserved> valuesBefore = copy.state.solution->values;
    QVERIFY(edits.insertVertex({0.5, 0.5}).ok());
    QVERIFY(!test::sameMesh(d.domain().mesh, before));
    QVERIFY(test::sameMesh(copy.domain.mesh, before));
    QCOMPARE(copy.state.solution->values, valuesBefore);
    QVERIFY(copy.state.solution.get() != d.state().solution.get());
    QCOMPARE(d.state().solution->values.size(), valuesBefore.size() + 1);
  }

  // A job's start takes a deferred copy and copies nothing (issue 17 item 5: the copy of a large mesh
  // stalled the GUI thread); the copy is always of the document as it was then: made by the worker (here a
  // thread of the test's), or, when the document changes first, by the document before the change (an
  // edit, a state change, undo), whose later changes it does not follow. One dropped unread costs nothing.
  void aDeferredCopyIsOfTheDocumentAsItWasWhenTaken() {
    std::mt19937_64 rng(11);
    Document d;
    EditController edits(&d);
    triangulatedWithSolution(d, 200, rng);
    const Captured asTaken = capture(d);

    // Made by a worker while the document stays as it is.
    const std::shared_ptr<DeferredCopy> byWorker = d.deferredCopy();
    QVERIFY(!byWorker->made());
    std::thread worker([&byWorker] { (void)byWorker->get(); });
    worker.join();
    QVERIFY(byWorker->made());

    // Not read before the document changes: the change makes it first, of the document before it.
    const std::shared_ptr<DeferredCopy> beforeEdit = d.deferredCopy();
    const std::shared_ptr<DeferredCopy> beforeState = d.deferredCopy();
    std::weak_ptr<DeferredCopy> dropped = d.deferredCopy();  // no one holds it: it is never made
    QVERIFY(dropped.expired());
    QVERIFY(!beforeEdit->made());
    QVERIFY(edits.insertVertex({0.5, 0.5}).ok());
    QVERIFY(beforeEdit->made());
    QVERIFY(beforeState->made());
    const Captured afterEdit = capture(d);
    QVERIFY(!same(afterEdit, asTaken));
    DocumentState criterion = d.state();
    criterion.criterion = SwapCriterion::MinMax;
    const std::shared_ptr<DeferredCopy> beforeCriterion = d.deferredCopy();
    d.commitState(std::move(criterion), "Criterion");
    const std::shared_ptr<DeferredCopy> beforeUndo = d.deferredCopy();
    d.undoStack()->undo();
    d.undoStack()->undo();

    QVERIFY(same(capture(*byWorker), asTaken));
    QVERIFY(same(capture(*beforeEdit), asTaken));
    QVERIFY(same(capture(*beforeState), asTaken));
    QVERIFY(same(capture(*beforeCriterion), afterEdit));
    Captured minMax = afterEdit;
    minMax.criterion = SwapCriterion::MinMax;
    QVERIFY(same(capture(*beforeUndo), minMax));
    // The copies' values are their own: the document's are another array.
    QVERIFY(beforeEdit->get().state.solution.get() != d.state().solution.get());
    QVERIFY(same(capture(d), asTaken));  // both undone
  }

  void theUndoLimitDropsTheOldestStepsOfBothStacks() {
    std::mt19937_64 rng(3);
    Document d;
    EditController edits(&d);
    d.setUndoLimit(3);
    PointInput input = squareInput(100, rng);
    d.replaceInput(input, "generated");
    DocumentCopy first;
    first.domain = pipeline::triangulateInput(input, {}).domain;
    d.commitDomain(std::move(first), "Triangulate");
    for (double x : {0.21, 0.33, 0.47, 0.58, 0.69}) QVERIFY(edits.insertVertex({x, 0.512}).ok());
    QCOMPARE(d.undoStack()->count(), 3);
    QCOMPARE(d.history().undoCount(), std::size_t(3));
    const Captured last = capture(d);
    for (int k = 0; k < 3; ++k) d.undoStack()->undo();
    QVERIFY(!d.undoStack()->canUndo());
    QCOMPARE(d.domain().mesh.vertexCount(), last.mesh.vertexCount() - 3);  // two edits stay made
    for (int k = 0; k < 3; ++k) d.undoStack()->redo();
    QVERIFY(same(capture(d), last));
  }

  void aStateChangeOverUndoneEditsDropsThemFromBothStacks() {
    std::mt19937_64 rng(5);
    Document d;
    EditController edits(&d);
    PointInput input = squareInput(100, rng);
    d.replaceInput(input, "generated");
    DocumentCopy first;
    first.domain = pipeline::triangulateInput(input, {}).domain;
    d.commitDomain(std::move(first), "Triangulate");
    QVERIFY(edits.insertVertex({0.4, 0.4}).ok());
    QVERIFY(edits.insertVertex({0.6, 0.6}).ok());
    d.undoStack()->undo();
    QCOMPARE(d.history().redoCount(), std::size_t(1));
    DocumentState after = d.state();
    after.criterion = SwapCriterion::MinMax;
    d.commitState(std::move(after), "Criterion");
    QVERIFY(!d.undoStack()->canRedo());
    QCOMPARE(d.history().redoCount(), std::size_t(0));
    // Undo goes back through the state change, the first edit and the triangulation, in that order.
    d.undoStack()->undo();
    QCOMPARE(d.state().criterion, SwapCriterion::MaxMin);
    const std::size_t withOne = d.domain().mesh.vertexCount();
    d.undoStack()->undo();
    QCOMPARE(d.domain().mesh.vertexCount(), withOne - 1);
    d.undoStack()->undo();
    QVERIFY(!d.hasMesh());
  }

  // Every announced change ends: with changed() when it happens, with changeAbandoned() when it does not
  // (a refused edit, an edit that changes nothing, a prepared step redone on another mesh, which throws),
  // never both, before the call returns. A deferred copy the announcement made is of the document as it
  // still is, and the revision a job remembered is still the document's.
  void everyAnnouncedChangeEndsChangedOrAbandoned() {
    std::mt19937_64 rng(13);
    Document d;
    EditController edits(&d);
    triangulatedWithSolution(d, 100, rng);
    QSignalSpy announced(&d, &Document::aboutToChange), changed(&d, &Document::changed),
        abandoned(&d, &Document::changeAbandoned);
    const auto ends = [&](int changes, int abandons) {
      const bool ok = announced.count() == changes + abandons && changed.count() == changes &&
                      abandoned.count() == abandons;
      if (!ok)
        qWarning("announced %d, changed %d, abandoned %d; expected %d changes, %d abandoned",
                 int(announced.count()), int(changed.count()), int(abandoned.count()), changes, abandons);
      announced.clear(), changed.clear(), abandoned.clear();
      return ok;
    };
    const Captured before = capture(d);
    const quint64 revision = d.revision();
    const std::shared_ptr<DeferredCopy> copy = d.deferredCopy();
    QCOMPARE(edits.insertVertex({5.0, 5.0}).refusal, EditRefusal::OutsideDomain);
    QVERIFY(ends(0, 1));
    QVERIFY(copy->made());  // by the announcement, of the document as it was and still is
    QVERIFY(same(capture(*copy), before));
    QCOMPARE(d.revision(), revision);
    QVERIFY(same(capture(d), before));

    // A step prepared on a copy, then an edit: the step is of another mesh.
    DocumentCopy other = d.copy();
    DomainEditor editor(other.domain, other.state.criterion);
    EditResult prepared = editor.insertVertex({0.25, 0.75});
    QVERIFY(prepared.ok() && prepared.step);
    (void)editor.undo(*prepared.step);
    const EditResult inserted = edits.insertVertex({0.5, 0.5});
    QVERIFY(inserted.ok() && inserted.step);
    QVERIFY(ends(1, 0));
    const EditResult still = edits.moveVertexId(inserted.vertex, d.domain().mesh.point(inserted.vertex));
    QVERIFY(still.ok() && !still.step);
    QVERIFY(ends(0, 1));
    const Captured afterInsert = capture(d);
    QVERIFY_THROWS_EXCEPTION(std::logic_error, d.redoPrepared(std::move(prepared), "Insert"));
    QVERIFY(ends(0, 1));
    QVERIFY(same(capture(d), afterInsert));

    // Changes that happen end with changed() alone.
    DocumentState criterion = d.state();
    criterion.criterion = SwapCriterion::MinMax;
    d.commitState(std::move(criterion), "Criterion");
    QVERIFY(ends(1, 0));
    d.undoStack()->undo();
    d.undoStack()->undo();
    QVERIFY(ends(2, 0));
    d.undoStack()->redo();
    QVERIFY(ends(1, 0));
    Marker wall;
    wall.name = "wall";
    wall.kind = MarkerKind::Wall;
    d.setMarker(0, wall, "Marker");
    QVERIFY(ends(1, 0));
  }
};

int main(int argc, char** argv) { return test::runStudioTest<DocumentTest, QCoreApplication>(argc, argv); }
#include "DocumentTest.moc"
