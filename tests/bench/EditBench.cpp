// Interactive editing at scale (issue 9): a 10^6-cell domain (the unit square with random interior points,
// MaxMin or MinMax) takes 1000 random successful edits (insert, delete, move, swap, and a few smoothings and
// refinements of small regions), each recorded in an EditHistory; then all are undone. Prints the mesh's
// memory, the journal's after the edits and after the undo, their ratio to the mesh, the process's resident
// set, the time per edit of each kind and per undo, and checks that the undone mesh is the first one bit for
// bit. Run by hand in Release (the figures are quoted in docs/dev/architecture.md, "Editing"); not a CTest
// test. Arguments: cells (10^6), edits (1000), criterion (maxmin or minmax).
#include <chrono>
#include <cstdio>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "BenchSupport.h"
#include "domain/DomainTriangulation.h"
#include "edit/DomainEditor.h"
#include "edit/EditHistory.h"

using namespace harley;

namespace {

// The cells (BenchSupport.h) and the vertices' triangles.
bool sameMesh(const Mesh& a, const Mesh& b) {
  if (!bench::samePointsAndSlots(a, b)) return false;
  for (VertexId v = 0; v < a.vertexCount(); ++v)
    if (a.vertexTriangle(v) != b.vertexTriangle(v)) return false;
  return a.vertexTriangle(kInfiniteVertex) == b.vertexTriangle(kInfiniteVertex);
}

using Clock = std::chrono::steady_clock;
using bench::residentMegabytes;

}  // namespace

int main(int argc, char** argv) {
  const std::size_t cells = argc > 1 ? std::stoul(argv[1]) : 1'000'000;
  const int edits = argc > 2 ? std::stoi(argv[2]) : 1000;
  const SwapCriterion criterion =
      argc > 3 && std::string(argv[3]) == "minmax" ? SwapCriterion::MinMax : SwapCriterion::MaxMin;

  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  DomainOptions options;
  options.criterion = criterion;
  double build = 0.0;
  Domain domain = bench::randomSquareDomain(cells, rng, options, &build);
  const Domain original = domain;
  const std::size_t meshBytes = domainMemoryBytes(domain);
  std::printf("domain (%s): %zu cells, %zu vertices, built in %.2f s; mesh memory %.1f MB\n",
              criterion == SwapCriterion::MaxMin ? "MaxMin" : "MinMax", domain.mesh.cellCount(),
              domain.mesh.vertexCount(), build, meshBytes / 1e6);
  const double rssBefore = residentMegabytes();

  DomainEditor editor(domain, criterion);
  EditHistory history(0);  // no limit: every step is kept
  struct Tally {
    std::size_t done = 0, refused = 0;
    double seconds = 0.0;
  };
  std::map<EditKind, Tally> tally;
  const double side = 1.0 / std::sqrt(double(domain.mesh.cellCount()));  // about a cell's size
  int made = 0;
  double pickSeconds = 0.0;
  std::size_t picks = 0;
  while (made < edits) {
    const double pick = unit(rng);
    const Point2 p{unit(rng), unit(rng)};
    // Picking (the walk to the point, as a studio's click or a command's X Y) is timed apart from the edit.
    const auto picking = Clock::now();
    const VertexId near = pick >= 0.35 && pick < 0.85 ? editor.nearestVertex(p) : kNoId;
    const auto edge = pick >= 0.85 && pick < 0.95 ? editor.nearestEdge(p) : std::nullopt;
    const auto start = Clock::now();
    pickSeconds += std::chrono::duration<double>(start - picking).count();
    picks += near != kNoId || edge;
    EditResult r;
    if (pick < 0.35) {
      r = editor.insertVertex(p);  // its walk to p is part of the edit
    } else if (pick < 0.65) {
      r = editor.deleteVertex(near);
    } else if (pick < 0.85) {
      r = editor.moveVertex(near, {p.x + 0.3 * side * (unit(rng) - 0.5), p.y});
    } else if (pick < 0.95) {
      r = editor.swapEdge(edge->first, edge->second);
    } else if (pick < 0.98) {
      RegionSmoothingOptions o;
      o.reoptimise = true;
      r = editor.smoothRegion(Region::box({p.x - 3 * side, p.y - 3 * side}, {p.x + 3 * side, p.y + 3 * side}),
                              o);
    } else {
      RegionRefinementOptions o;
      o.refinement.measure = ShapeMeasure::MinAngle;
      o.refinement.target = 30.0;
      o.maxNewCells = 60;
      r = editor.refineRegion(Region::box({p.x - 3 * side, p.y - 3 * side}, {p.x + 3 * side, p.y + 3 * side}),
                              o);
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    Tally& t = tally[r.kind];
    t.seconds += seconds;
    if (r.ok() && r.step) {
      ++t.done;
      history.push(r.step);
      ++made;
    } else {
      ++t.refused;
    }
  }
  std::string why;
  const bool valid = domain.mesh.isValid(&why);
  const std::size_t journal = history.memoryBytes();
  const double rssEdited = residentMegabytes();
  std::printf("\n%d edits (kind: made, refused, mean time per attempt):\n", made);
  for (const auto& [kind, t] : tally)
    std::printf("  %-14s %5zu %5zu  %9.1f us\n", editKindName(kind), t.done, t.refused,
                1e6 * t.seconds / double(t.done + t.refused));
  std::printf("  (picking the vertex or edge nearest to a random point: %.1f us each, not included)\n",
              1e6 * pickSeconds / double(std::max<std::size_t>(picks, 1)));
  std::printf("mesh after the edits: %zu cells, valid: %s %s\n", domain.mesh.cellCount(),
              valid ? "yes" : "NO", why.c_str());
  std::printf("journal after %d edits: %.3f MB = %.2f%% of the mesh's %.1f MB (%.0f bytes per edit)\n", made,
              journal / 1e6, 100.0 * double(journal) / double(meshBytes), meshBytes / 1e6,
              double(journal) / made);
  std::printf("mesh arrays now: %.1f MB (capacity grown by %.2f%%)\n", domainMemoryBytes(domain) / 1e6,
              100.0 * (double(domainMemoryBytes(domain)) - double(meshBytes)) / double(meshBytes));

  const auto u0 = Clock::now();
  int undone = 0;
  while (history.canUndo()) {
    history.undo(editor);
    ++undone;
  }
  const double undoSeconds = std::chrono::duration<double>(Clock::now() - u0).count();
  const std::size_t journalUndone = history.memoryBytes();
  const bool same = sameMesh(domain.mesh, original.mesh) && [&] {
    for (std::size_t k = 0; k < domain.curves.size(); ++k)
      if (domain.curves[k].vertices != original.curves[k].vertices) return false;
    return true;
  }();
  std::printf("\nundid %d steps in %.3f s (%.1f us each); the mesh is the first one bit for bit: %s\n",
              undone, undoSeconds, 1e6 * undoSeconds / undone, same ? "yes" : "NO");
  std::printf("journal after the undo (holding the redo images): %.3f MB = %.2f%% of the mesh\n",
              journalUndone / 1e6, 100.0 * double(journalUndone) / double(meshBytes));
  std::printf(
      "resident set: %.1f MB with the mesh (and its copy for the check), %.1f MB after the edits, "
      "%.1f MB after the undo\n",
      rssBefore, rssEdited, residentMegabytes());
  const double worst = 100.0 * double(std::max(journal, journalUndone)) / double(meshBytes);
  std::printf("\njournal within 10%% of the mesh: %s (%.2f%%)\n", worst <= 10.0 ? "yes" : "NO", worst);
  return valid && same && worst <= 10.0 ? 0 : 1;
}
