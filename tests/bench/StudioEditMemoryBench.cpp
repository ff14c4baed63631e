// Editing in the studio at scale (issue 9): a 10^6-cell domain (the unit square with random interior points)
// is opened in a Document and takes 1000 successful random edits through the studio's EditController
// (insert at a point, delete the vertex nearest to a point, move the vertex nearest to a point a little,
// swap the edge nearest to a point), each one step of the document's history (its QUndoStack's commands
// hold no mesh data; no limit); then all are undone. Prints the mesh's memory, the resident set before the
// edits, after them and after the undo, the bytes the history's steps hold, their ratios to the mesh, the
// time per edit and per undo, and checks that the undone mesh is the first one bit for bit. Run by hand in
// Release; not a CTest test. Arguments: cells (10^6), edits (1000).
#include <QCoreApplication>
#include <QUndoStack>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "BenchSupport.h"
#include "domain/DomainTriangulation.h"
#include "edit/EditStep.h"
#include "model/Document.h"
#include "model/EditController.h"

using namespace harley;
using namespace harley::ui;

namespace {

using Clock = std::chrono::steady_clock;
using bench::residentMegabytes;

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCoreApplication::setOrganizationName("harley-bench");
  const std::size_t cells = argc > 1 ? std::stoul(argv[1]) : 1'000'000;
  const int edits = argc > 2 ? std::stoi(argv[2]) : 1000;

  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Domain domain = bench::randomSquareDomain(cells, rng);
  const Mesh original = domain.mesh;
  const std::size_t meshBytes = domainMemoryBytes(domain);

  Document document;
  EditController controller(&document);
  document.setUndoLimit(0);  // every step kept (the stack is empty: it applies now)
  DocumentCopy snapshot;
  snapshot.domain = std::move(domain);
  document.replaceWithMesh(std::move(snapshot), "generated");
  std::printf("domain: %zu cells, %zu vertices; mesh memory %.1f MB\n", document.domain().mesh.cellCount(),
              document.domain().mesh.vertexCount(), meshBytes / 1e6);
  const double rssBefore = residentMegabytes();

  const double side = 1.0 / std::sqrt(double(cells));
  int made = 0, attempts = 0;
  double rssFirst = 0.0;  // after the first edit: the editor's curve index (one entry per vertex) is built
  const auto t0 = Clock::now();
  while (made < edits && attempts < 20 * edits) {
    ++attempts;
    const Point2 p{unit(rng), unit(rng)};
    const double pick = unit(rng);
    EditResult r;
    if (pick < 0.3)
      r = controller.insertVertex(p);
    else if (pick < 0.55)
      r = controller.deleteVertexNear(p);
    else if (pick < 0.8)
      r = controller.moveVertex(p,
                                {p.x + 0.2 * side * (unit(rng) - 0.5), p.y + 0.2 * side * (unit(rng) - 0.5)});
    else
      r = controller.swapEdgeNear(p);
    if (r.ok() && r.step && ++made == 1) rssFirst = residentMegabytes();
  }
  const double editSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
  QUndoStack* stack = document.undoStack();
  const std::size_t stepBytes =
      document.history().memoryBytes() + std::size_t(stack->count()) * sizeof(DocumentCommand);
  const double rssEdited = residentMegabytes();
  std::printf("%d edits made (%d attempts) in %.2f s (%.1f us per attempt); %d commands\n", made, attempts,
              editSeconds, 1e6 * editSeconds / attempts, stack->count());
  std::printf("history's steps and commands: %.2f MB = %.2f%% of the mesh\n", stepBytes / 1e6,
              100.0 * stepBytes / meshBytes);
  std::printf("resident: %.1f MB before, %.1f MB after the edits (+%.1f MB = %.2f%% of the mesh)\n",
              rssBefore, rssEdited, rssEdited - rssBefore, 100.0 * (rssEdited - rssBefore) * 1e6 / meshBytes);
  std::printf(
      "resident after the first edit %.1f MB (the document's editor and its curve index, kept for the "
      "next edits: +%.1f MB); the other 999 edits: +%.1f MB = %.2f%% of the mesh\n",
      rssFirst, rssFirst - rssBefore, rssEdited - rssFirst, 100.0 * (rssEdited - rssFirst) * 1e6 / meshBytes);

  const auto t1 = Clock::now();
  while (stack->canUndo()) stack->undo();
  const double undoSeconds = std::chrono::duration<double>(Clock::now() - t1).count();
  const double rssUndone = residentMegabytes();
  std::printf("undo of all: %.3f s (%.1f us each); resident %.1f MB (+%.1f MB = %.2f%% of the mesh)\n",
              undoSeconds, 1e6 * undoSeconds / std::max(1, stack->count()), rssUndone, rssUndone - rssBefore,
              100.0 * (rssUndone - rssBefore) * 1e6 / meshBytes);
  const bool same = bench::samePointsAndSlots(document.domain().mesh, original);
  std::printf("undone mesh %s the first one\n", same ? "is bit for bit" : "DIFFERS FROM");
  return same ? 0 : 1;
}
