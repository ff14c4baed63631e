// The size-field file (size/SizeSpecText.h, `harley --size-field FILE`): every kind of part written and read
// back to the same spec, bit for bit; comments and blank lines; errors naming the file and line; the values
// as the flags take them, through the one parser both use.
#include <gtest/gtest.h>

#include <cmath>

#include "size/SizeSpecText.h"
#include "support/InputErrors.h"
#include "support/TestData.h"

namespace harley {
namespace {

SizeSpec everyKindOfPart() {
  SizeSpec s;
  s.sizeMax = 0.1;  // not exactly representable: 17 digits must bring back the same double
  s.sizeMin = 1e-300;
  s.attractors.push_back({SizeAttractor::Kind::Curve, 3, {}, 0.01, 0.1, 0.5, 2});
  s.attractors.push_back({SizeAttractor::Kind::Point, 0, {-1.0 / 3, 2e10}, 1.0 / 7, 0, 3, 4.5});
  s.boxes.push_back({-1, -2.5, 3, 4, 0.02, 0.3});
  s.discs.push_back({0.1, -1.0 / 3, 0.25, 0.004, 0.7});
  s.expressions.push_back("0.01 + 0.1 * sqrt(x^2 + y^2)");
  s.curveSpacing.push_back({CurveSpacing::Kind::Uniform, 2, 0.005, 0});
  s.curveSpacing.push_back({CurveSpacing::Kind::Curvature, 4, 0, 12.5});
  s.grading = 1.15;
  s.gradingGiven = true;
  s.smoothingSweeps = 7;
  return s;
}

void expectSame(const SizeSpec& a, const SizeSpec& b) {
  EXPECT_EQ(a.sizeMax, b.sizeMax);
  EXPECT_EQ(a.sizeMin, b.sizeMin);
  ASSERT_EQ(a.attractors.size(), b.attractors.size());
  for (std::size_t k = 0; k < a.attractors.size(); ++k) {
    const SizeAttractor &p = a.attractors[k], &q = b.attractors[k];
    EXPECT_EQ(p.kind, q.kind);
    EXPECT_EQ(p.curve, q.curve);
    EXPECT_EQ(p.point, q.point);
    EXPECT_EQ(p.sizeMin, q.sizeMin);
    EXPECT_EQ(p.distMin, q.distMin);
    EXPECT_EQ(p.sizeMax, q.sizeMax);
    EXPECT_EQ(p.distMax, q.distMax);
  }
  ASSERT_EQ(a.boxes.size(), b.boxes.size());
  for (std::size_t k = 0; k < a.boxes.size(); ++k) {
    const SizeBox &p = a.boxes[k], &q = b.boxes[k];
    EXPECT_EQ(std::vector<double>({p.x0, p.y0, p.x1, p.y1, p.size, p.width}),
              std::vector<double>({q.x0, q.y0, q.x1, q.y1, q.size, q.width}));
  }
  ASSERT_EQ(a.discs.size(), b.discs.size());
  for (std::size_t k = 0; k < a.discs.size(); ++k) {
    const SizeDisc &p = a.discs[k], &q = b.discs[k];
    EXPECT_EQ(std::vector<double>({p.x, p.y, p.radius, p.size, p.width}),
              std::vector<double>({q.x, q.y, q.radius, q.size, q.width}));
  }
  EXPECT_EQ(a.expressions, b.expressions);
  ASSERT_EQ(a.curveSpacing.size(), b.curveSpacing.size());
  for (std::size_t k = 0; k < a.curveSpacing.size(); ++k) {
    EXPECT_EQ(a.curveSpacing[k].kind, b.curveSpacing[k].kind);
    EXPECT_EQ(a.curveSpacing[k].curve, b.curveSpacing[k].curve);
    EXPECT_EQ(a.curveSpacing[k].spacing, b.curveSpacing[k].spacing);
    EXPECT_EQ(a.curveSpacing[k].pointsPerRadian, b.curveSpacing[k].pointsPerRadian);
  }
  EXPECT_EQ(a.grading, b.grading);
  EXPECT_EQ(a.gradingGiven, b.gradingGiven);
  EXPECT_EQ(a.smoothingSweeps, b.smoothingSweeps);
}

TEST(SizeFieldFile, EveryPartReadsBackBitForBit) {
  const std::string path = test::scratchDirectory("size_field_file") + "/all.size";
  const SizeSpec spec = everyKindOfPart();
  writeSizeFieldFile(path, spec);
  expectSame(readSizeFieldFile(path), spec);
}

TEST(SizeFieldFile, ReadsAHandWrittenFileWithComments) {
  const std::string path = test::scratchDirectory("size_field_hand") + "/hand.size";
  test::writeFile(path,
                  "# the NLR 7301's threshold\n\n"
                  "harley-size-field 1\n"
                  "  attractor curve:2:0.01:0.1:0.5:2  \n"
                  "# a comment between parts\n"
                  "size-expr\t0.2 + 0.01 * x\n"
                  "grading 1.3\n");
  const SizeSpec s = readSizeFieldFile(path);
  ASSERT_EQ(s.attractors.size(), 1u);
  EXPECT_EQ(s.attractors[0].curve, 2u);
  EXPECT_EQ(s.attractors[0].distMax, 2.0);
  EXPECT_EQ(s.expressions, std::vector<std::string>{"0.2 + 0.01 * x"});
  EXPECT_EQ(s.grading, 1.3);
  EXPECT_TRUE(s.gradingGiven);
  EXPECT_FALSE(s.sizeMax);
}

TEST(SizeFieldFile, ErrorsNameTheFileAndLine) {
  const std::string dir = test::scratchDirectory("size_field_errors");
  const auto expect = [&](const std::string& text, std::size_t line, const std::vector<std::string>& words) {
    const std::string path = dir + "/bad.size";
    test::writeFile(path, text);
    test::expectInputError([&] { readSizeFieldFile(path); }, path, line, words);
  };
  expect("size-max 1\n", 1, {"a size-field file starts with \"harley-size-field 1\""});
  expect("# only a comment\n", 1, {"a size-field file starts with"});
  expect("harley-size-field 1\nsize-max 1\nsize-maximum 2\n", 3, {"unknown part \"size-maximum\""});
  expect("harley-size-field 1\n\nattractor curve:2:0.01\n", 3,
         {"--attractor takes curve:K:HMIN:D1:HMAX:D2 or point:X,Y:HMIN:D1:HMAX:D2, not \"curve:2:0.01\""});
  expect("harley-size-field 1\nsize-box 0,0,1,1:x:1\n", 2,
         {"--size-box takes X0,Y0,X1,Y1:H:W, and \"x\" is not a number"});
  expect("harley-size-field 1\nsize-disc 0,0:0.1:1\n", 2, {"--size-disc takes X,Y,R:H:W, not \"0,0:0.1:1\""});
  expect("harley-size-field 1\nsize-disc 0,0,1:0.1:w\n", 2,
         {"--size-disc takes X,Y,R:H:W, and \"w\" is not a number"});
  expect("harley-size-field 1\ncurve-spacing 0:0.1\n", 2, {"the curve is a whole number from 1"});
  expect("harley-size-field 1\ngrading\n", 2, {"grading needs a value after it"});
  expect("harley-size-field 1\nsize-smoothing two\n", 2, {"--size-smoothing takes a number of sweeps"});
  expect("harley-size-field 1\nsize-smoothing 2.5\n", 2, {"--size-smoothing takes a whole number of sweeps"});
  test::expectInputError([&] { readSizeFieldFile(dir + "/missing.size"); }, dir + "/missing.size", 0,
                         {"cannot open the size-field file"});
}

TEST(SizeFieldFile, MergingKeepsTheFileFirstAndLetsTheFlagsScalarsWin) {
  SizeSpec file = everyKindOfPart();
  SizeSpec flags;
  applySizeOption("size-max", "0.7", flags);
  applySizeOption("attractor", "point:1,2:0.1:0:1:1", flags);
  mergeSizeSpec(file, flags);
  EXPECT_EQ(file.sizeMax, 0.7);
  EXPECT_EQ(file.sizeMin, 1e-300);
  ASSERT_EQ(file.attractors.size(), 3u);
  EXPECT_EQ(file.attractors[2].point, (Point2{1, 2}));
  EXPECT_EQ(file.grading, 1.15);
}

}  // namespace
}  // namespace harley
