// InputSolution::at without a hint (the first point a caller asks for): the walk starts from a cell, even
// when the mesh's first vertices are the box round a domain's curves and lie in no cell, so a linear field
// is interpolated exactly at points all over the domain (before, such a point went to the nearest-cell
// search by edge distance, which may take a neighbour of the cell holding it, and got a clamped value).
#include <gtest/gtest.h>

#include <random>

#include "domain/DomainTriangulation.h"
#include "pipeline/Refine.h"
#include "size/BuildSizeField.h"
#include "solution/InputSolution.h"
#include "support/Generators.h"

namespace harley {
namespace {

TEST(InputSolutionStart, ALinearFieldIsExactAtEveryPointAskedWithoutAHint) {
  const std::vector<Point2> outer{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<Point2> hole{{0.4, 0.4}, {0.4, 0.6}, {0.6, 0.6}, {0.6, 0.4}};
  Domain d = triangulateDomain({outer, hole}, {true, false}, {}, DomainOptions{});
  SizeSpec spec;
  spec.sizeMax = 0.08;
  pipeline::RefineRequest request;
  request.sizeField = buildSizeField(spec, d);
  pipeline::refine(d, nullptr, request);
  const auto linear = [](const Point2& p) { return 1.0 + 0.5 * p.x - 0.25 * p.y; };
  std::vector<Conserved> values;
  for (const Point2& p : d.mesh.points()) values.push_back({linear(p), 0, 0, 1});
  const InputSolution field(d.mesh, values);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(0.01, 0.99);
  for (int k = 0; k < 2000; ++k) {
    const Point2 p{coordinate(random), coordinate(random)};
    if (p.x > 0.39 && p.x < 0.61 && p.y > 0.39 && p.y < 0.61) continue;  // in or next to the hole
    TriangleId hint = kNoId;
    ASSERT_NEAR(field.at(p, hint).rho, linear(p), 1e-12) << "at " << p.x << ", " << p.y;
  }
}

}  // namespace
}  // namespace harley
