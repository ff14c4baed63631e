// Boundary markers (issue 18) travel with their curves: triangulation names them, refinement, smoothing,
// editing (a split boundary edge keeps its marker), a whole-domain replacement and its undo keep them, the
// grid and the solver mesh made from the domain carry them to every boundary edge of their curve.
#include <gtest/gtest.h>

#include "edit/DomainEditor.h"
#include "edit/EditStep.h"
#include "pipeline/GridOutput.h"
#include "pipeline/Refine.h"
#include "pipeline/SolverMeshOutput.h"
#include "pipeline/Triangulate.h"

namespace harley {
namespace {

// A square hole (curve 1) in a larger square (curve 2).
PointInput squareWithHole() {
  PointInput in;
  in.fileName = "hole.input";
  in.curves.push_back({{{1, 1}, {1, 2}, {2, 2}, {2, 1}}, {1, 2, 3, 4}});
  in.curves.push_back({{{0, 0}, {3, 0}, {3, 3}, {0, 3}}, {5, 6, 7, 8}});
  return in;
}

const std::vector<Marker> kNamed = {{"hole", MarkerKind::Wall, ""}, {"far", MarkerKind::Farfield, ""}};

// Every boundary edge of the domain's solver mesh has its curve's marker, and each curve's edges are
// exactly its segments.
void expectEdgesCarryTheirCurvesMarker(const Domain& domain) {
  const pipeline::GridOutcome grid = pipeline::gridOf(domain);
  ASSERT_EQ(grid.markers, kNamed);
  const SolverMesh mesh = pipeline::solverMeshOf(grid.grid, grid.markers);
  std::vector<std::size_t> edges(2, 0);
  for (const BoundaryEdge& e : mesh.boundary) {
    ++edges[e.marker];
    const std::uint32_t curve = e.marker;  // the points of curve k are curveStart[k] .. curveStart[k+1]-1
    EXPECT_TRUE(e.a >= grid.grid.curveStart[curve] && e.a < grid.grid.curveStart[curve + 1]) << e.a;
    EXPECT_TRUE(e.b >= grid.grid.curveStart[curve] && e.b < grid.grid.curveStart[curve + 1]) << e.b;
  }
  for (std::size_t k = 0; k < 2; ++k) EXPECT_EQ(edges[k], domain.curves[k].vertices.size()) << k;
}

TEST(MarkersTravel, TriangulationNamesTheCurvesAndFillsTheRestWithDefaults) {
  pipeline::TriangulateRequest request;
  request.markers = {kNamed[0]};
  const Domain d = pipeline::triangulateInput(squareWithHole(), request).domain;
  EXPECT_EQ(d.markers, (std::vector<Marker>{kNamed[0], defaultMarker(1)}));
  EXPECT_EQ(pipeline::triangulateInput(squareWithHole(), {}).domain.markers,
            (std::vector<Marker>{defaultMarker(0), defaultMarker(1)}));
}

TEST(MarkersTravel, RefinementAndEditingKeepThemOnEveryEdgeOfTheirCurve) {
  pipeline::TriangulateRequest request;
  request.markers = kNamed;
  Domain domain = pipeline::triangulateInput(squareWithHole(), request).domain;
  pipeline::RefineRequest refine;
  refine.options.target = 1.2;
  refine.options.maxCells = 400;
  pipeline::refine(domain, nullptr, refine);
  ASSERT_GT(domain.curves[1].vertices.size(), 4u);  // the outer segments were split
  expectEdgesCarryTheirCurvesMarker(domain);

  DomainEditor editor(domain);
  const std::size_t holePoints = domain.curves[0].vertices.size();
  const VertexId a = domain.curves[0].vertices[0], b = domain.curves[0].vertices[1];
  const EditResult split = editor.insertVertexOnEdge(a, b, 0.5);  // a boundary edge of the hole
  ASSERT_TRUE(split.ok()) << split.message;
  EXPECT_EQ(domain.curves[0].vertices.size(), holePoints + 1);
  expectEdgesCarryTheirCurvesMarker(domain);

  Domain replacement = pipeline::triangulateInput(squareWithHole(), request).domain;
  replacement.markers = {defaultMarker(0), defaultMarker(1)};
  EditResult replaced = editor.replaceDomain(std::move(replacement));
  EXPECT_EQ(domain.markers[0], defaultMarker(0));
  editor.undo(*replaced.step);  // undo brings the named domain back, markers and all
  expectEdgesCarryTheirCurvesMarker(domain);
}

}  // namespace
}  // namespace harley
