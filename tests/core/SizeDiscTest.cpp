// A disc of the size field (--size-disc X,Y,R:H:W, issue 19): H within R of (X, Y), growing linearly to the
// field's maximum over W outside. The field is checked at sampled points against the test's own Threshold of
// the distance to the centre: never above it, and below it only by what the background grid's spacing
// allows (the build shortens distances by s * sqrt(2), and a point's grid triangle spans s * sqrt(2) more);
// so a disc that is ignored, mis-centred, of the wrong radius or growing at the wrong rate fails. Then the
// values through the flags' parser, and the messages of bad discs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "domain/DomainTriangulation.h"
#include "size/BuildSizeField.h"
#include "size/SizeSpecText.h"
#include "util/Errors.h"

namespace harley {
namespace {

Domain squareDomain(double side) {
  const std::vector<Point2> square{{0, 0}, {side, 0}, {side, side}, {0, side}};
  return triangulateDomain({square}, {true}, {}, DomainOptions{});
}

// The disc's size at distance r from its centre, in long double, from the option's own words.
long double discSize(long double r, long double radius, long double h, long double w, long double hmax) {
  const long double outside = r - radius;
  if (outside <= 0) return h;
  if (outside >= w) return hmax;
  return h + (hmax - h) * outside / w;
}

TEST(SizeDisc, TheFieldFollowsTheDiscAtSampledPoints) {
  const Domain d = squareDomain(2);
  SizeSpec spec;
  applySizeOption("size-max", "0.2", spec);
  applySizeOption("size-disc", "1.1,0.9,0.3:0.02:0.5", spec);
  // The disc grows by 0.36 per unit; the grading lets the field grow by (R - 1) / sqrt(2) = 0.42 per unit
  // along the grid's rows and columns, more in other directions: the disc is kept as given.
  applySizeOption("grading", "1.6", spec);
  ASSERT_EQ(spec.discs.size(), 1u);
  const auto field = buildSizeField(spec, d);
  const double slack = 2 * std::sqrt(2.0) * field->grid().spacing;
  ASSERT_LT(slack, 0.05) << "the grid is fine enough for the check to mean something";
  std::mt19937_64 rng(1917);
  std::uniform_real_distribution<double> u(0, 2);
  int inside = 0, ramp = 0, beyond = 0;
  for (int k = 0; k < 200000; ++k) {
    const Point2 p{u(rng), u(rng)};
    const long double r = std::hypot((long double)p.x - 1.1L, (long double)p.y - 0.9L);
    const long double above = discSize(r, 0.3L, 0.02L, 0.5L, 0.2L);
    const long double below = discSize(r - slack, 0.3L, 0.02L, 0.5L, 0.2L);
    const double h = field->sizeAt(p);
    ASSERT_LE(h, above * (1 + 1e-12)) << p.x << " " << p.y;
    ASSERT_GE(h, below * (1 - 1e-12)) << p.x << " " << p.y;
    inside += r < 0.3 - slack;
    ramp += r > 0.3 && r < 0.8;
    beyond += r > 0.8 + slack;
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(ramp, 1000);
  EXPECT_GT(beyond, 1000);
  EXPECT_DOUBLE_EQ(field->sizeAt({1.1, 0.9}), 0.02);
  EXPECT_DOUBLE_EQ(field->sizeAt({0.0, 2.0}), 0.2);
  // Halfway up the ramp, along a row of the grid: within the slack of 0.02 + 0.18 / 2.
  EXPECT_NEAR(field->sizeAt({1.1 + 0.55, 0.9}), 0.11, 0.18 * slack / 0.5 + 1e-12);
}

TEST(SizeDisc, ASteepDiscIsGraded) {
  // A disc with no transition: the grading alone makes the field grow, at most (R - 1) per unit.
  const Domain d = squareDomain(1);
  SizeSpec spec;
  applySizeOption("size-max", "0.3", spec);
  applySizeOption("size-disc", "0.5,0.5,0.1:0.01:0", spec);
  const auto field = buildSizeField(spec, d);
  const double g = field->ratio() - 1;
  EXPECT_DOUBLE_EQ(field->sizeAt({0.5, 0.5}), 0.01);
  for (double r : {0.15, 0.2, 0.3, 0.4}) {
    const double h = field->sizeAt({0.5 + r, 0.5});
    EXPECT_LE(h, 0.01 + g * (r - 0.1) + 1e-12) << r;
    EXPECT_LT(h, 0.3) << r;
  }
}

TEST(SizeDisc, TwoDiscsCombineByMinimum) {
  const Domain d = squareDomain(2);
  SizeSpec spec;
  applySizeOption("size-max", "0.25", spec);
  applySizeOption("size-disc", "0.5,0.5,0.2:0.05:0", spec);
  applySizeOption("size-disc", "1.5,1.5,0.2:0.02:0", spec);
  applySizeOption("grading", "100", spec);
  const auto field = buildSizeField(spec, d);
  EXPECT_DOUBLE_EQ(field->sizeAt({0.5, 0.5}), 0.05);
  EXPECT_DOUBLE_EQ(field->sizeAt({1.5, 1.5}), 0.02);
  EXPECT_DOUBLE_EQ(field->sizeAt({1.0, 1.0}), 0.25);
}

std::string messageOf(const SizeSpec& spec) {
  try {
    validateSizeSpec(spec);
  } catch (const ImpossibleRequest& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SizeDisc, BadDiscsNameTheOption) {
  const auto disc = [](const std::string& value) {
    SizeSpec s;
    applySizeOption("size-disc", value, s);
    return s;
  };
  EXPECT_EQ(messageOf(disc("0,0,1:0:0.5")),
            "--size-disc 0,0,1:0:0.5: a size must be a positive number, not 0");
  EXPECT_EQ(messageOf(disc("0,0,-1:0.1:0.5")), "--size-disc 0,0,-1:0.1:0.5: the radius R must be 0 or more");
  EXPECT_EQ(messageOf(disc("0,0,1:0.1:-2")),
            "--size-disc 0,0,1:0.1:-2: the transition width must be 0 or more");
  EXPECT_EQ(messageOf(disc("0,0,1:0.1:2")), "(no error)");
  SizeSpec s;
  EXPECT_THROW(applySizeOption("size-disc", "0,0,1:0.1", s), SizeTextError);
  EXPECT_THROW(applySizeOption("size-disc", "0,0:0.1:1", s), SizeTextError);
}

}  // namespace
}  // namespace harley
