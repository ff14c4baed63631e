// pipeline::triangulateInput's two forms: the one that takes the input (harley's Case 1) gives what the one
// that reads it gives, for a point cloud (whose points it frees on the way) and for curves.
#include <gtest/gtest.h>

#include <utility>

#include "io/PointFile.h"
#include "pipeline/Triangulate.h"
#include "support/Generators.h"
#include "util/Parallel.h"

namespace harley {
namespace {

void expectSameMesh(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.triangleSlotCount(), b.triangleSlotCount());
  for (TriangleId t = 0; t < a.triangleSlotCount(); ++t) ASSERT_EQ(a.triangle(t).v, b.triangle(t).v);
  EXPECT_EQ(a.points(), b.points());
}

TEST(TriangulateInput, TakingAPointCloudGivesWhatReadingItGives) {
  PointInput cloud;
  cloud.interior = test::withDuplicates(110000, 4, 31);  // above the halves' threshold
  for (std::size_t k = 0; k < cloud.interior.size(); ++k) cloud.interiorLines.push_back(k + 2);
  for (unsigned threads : {1u, 2u}) {
    SCOPED_TRACE(threads);
    setThreadCount(threads);
    const pipeline::TriangulateOutcome read = pipeline::triangulateInput(cloud, {});
    PointInput given = cloud;
    const pipeline::TriangulateOutcome taken = pipeline::triangulateInput(std::move(given), {});
    EXPECT_EQ(taken.cloudDuplicates, read.cloudDuplicates);
    EXPECT_GT(taken.cloudDuplicates, 0u);
    EXPECT_TRUE(taken.pointCloud());
    expectSameMesh(taken.domain.mesh, read.domain.mesh);
    EXPECT_EQ(given.interior.capacity(), 0u);
    EXPECT_EQ(given.interiorLines.capacity(), 0u);
  }
  setThreadCount(0);
}

TEST(TriangulateInput, TakingCurvesGivesWhatReadingThemGives) {
  PointInput square;
  square.curves.push_back({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {2, 3, 4, 5}});
  square.interior = {{0.25, 0.5}, {0.75, 0.5}};
  square.interiorLines = {6, 7};
  const pipeline::TriangulateOutcome read = pipeline::triangulateInput(square, {});
  PointInput given = square;
  const pipeline::TriangulateOutcome taken = pipeline::triangulateInput(std::move(given), {});
  EXPECT_FALSE(taken.pointCloud());
  EXPECT_EQ(taken.curves.size(), read.curves.size());
  expectSameMesh(taken.domain.mesh, read.domain.mesh);
}

}  // namespace
}  // namespace harley
