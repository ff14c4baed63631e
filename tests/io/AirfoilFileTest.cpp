// Airfoil files (io/AirfoilFile.h) as they are found: Selig, Lednicer and two surfaces without counts, told
// apart by content and giving the same closed curve; leading-edge duplicates merged, blunt trailing edges
// kept open for the closing segment; bad files refused with file and line. And the far field and element
// checks of pipeline/AirfoilInput.h.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "domain/CurveValidation.h"
#include "io/AirfoilFile.h"
#include "pipeline/AirfoilInput.h"
#include "support/InputErrors.h"
#include "support/TestData.h"

namespace harley {
namespace {

// A symmetric test section (a NACA 00xx-like thickness law, closed trailing edge when `blunt` is 0),
// upper and lower surfaces from the leading edge (x = 0) to the trailing edge (x = 1), n points each.
std::vector<Point2> surface(int n, double sign, double blunt) {
  std::vector<Point2> s;
  for (int i = 0; i < n; ++i) {
    const double x = 0.5 * (1 - std::cos(M_PI * i / (n - 1)));
    const double t = i == n - 1 ? blunt
                                : 0.6 * (0.2969 * std::sqrt(x) - 0.126 * x - 0.3516 * x * x +
                                         0.2843 * x * x * x - 0.1036 * x * x * x * x) +
                                      blunt * x;  // 0 at x = 1
    s.push_back({x, sign * t});
  }
  return s;
}

std::string line(const Point2& p) {
  std::ostringstream s;
  s.precision(17);
  s << "  " << p.x << "  " << p.y << "\n";
  return s.str();
}

std::string selig(const std::vector<Point2>& upper, const std::vector<Point2>& lower, bool name = true) {
  std::string text = name ? "TEST 0012\n" : "";
  for (auto it = upper.rbegin(); it != upper.rend(); ++it) text += line(*it);
  for (std::size_t i = 1; i < lower.size(); ++i) text += line(lower[i]);
  return text;
}

std::string lednicer(const std::vector<Point2>& upper, const std::vector<Point2>& lower, bool counts) {
  std::string text = "TEST 0012 LEDNICER\n";
  if (counts) text += std::to_string(upper.size()) + ".  " + std::to_string(lower.size()) + ".\n";
  text += "\n";
  for (const Point2& p : upper) text += line(p);
  text += "\n";
  for (const Point2& p : lower) text += line(p);
  return text;
}

// The curve every layout must give: trailing edge, upper surface to the leading edge, lower surface back.
std::vector<Point2> expectedLoop(const std::vector<Point2>& upper, const std::vector<Point2>& lower) {
  std::vector<Point2> loop(upper.rbegin(), upper.rend());
  loop.insert(loop.end(), lower.begin() + 1, lower.end());
  if (loop.back() == loop.front()) loop.pop_back();
  return loop;
}

TEST(AirfoilFile, TheThreeLayoutsAreToldApartAndGiveTheSameCurve) {
  const auto upper = surface(33, 1, 0), lower = surface(33, -1, 0);
  const std::vector<Point2> loop = expectedLoop(upper, lower);
  const AirfoilElement s = parseAirfoilText(selig(upper, lower), "s.dat");
  const AirfoilElement unnamed = parseAirfoilText(selig(upper, lower, false), "u.dat");
  const AirfoilElement l = parseAirfoilText(lednicer(upper, lower, true), "l.dat");
  const AirfoilElement t = parseAirfoilText(lednicer(upper, lower, false), "t.dat");
  EXPECT_EQ(s.layout, AirfoilLayout::Selig);
  EXPECT_EQ(unnamed.layout, AirfoilLayout::Selig);
  EXPECT_EQ(l.layout, AirfoilLayout::Lednicer);
  EXPECT_EQ(t.layout, AirfoilLayout::TwoSurfaces);
  EXPECT_EQ(s.name, "TEST 0012");
  EXPECT_EQ(unnamed.name, "");
  EXPECT_EQ(l.name, "TEST 0012 LEDNICER");
  for (const AirfoilElement* e : {&s, &unnamed, &l, &t}) {
    EXPECT_EQ(e->curve.points, loop) << e->fileName;
    EXPECT_FALSE(e->openTrailingEdge) << e->fileName;
    EXPECT_EQ(e->curve.lines.size(), loop.size());
  }
  // The leading edge is in both surfaces of a Lednicer file: merged, and the closing trailing edge too.
  EXPECT_EQ(l.mergedPoints, 2u);
  EXPECT_EQ(s.curve.lines.front(), 2u);  // the first point is on the line after the name
}

TEST(AirfoilFile, TwoSurfacesWithoutABlankLineSplitWhereXFallsBack) {
  const auto upper = surface(21, 1, 0), lower = surface(21, -1, 0);
  std::string text;
  for (const Point2& p : upper) text += line(p);
  for (const Point2& p : lower) text += line(p);
  const AirfoilElement e = parseAirfoilText(text, "t.dat");
  EXPECT_EQ(e.layout, AirfoilLayout::TwoSurfaces);
  EXPECT_EQ(e.curve.points, expectedLoop(upper, lower));
}

TEST(AirfoilFile, ABluntTrailingEdgeIsClosedBySegmentWithItsCornersKept) {
  const auto upper = surface(25, 1, 0.004), lower = surface(25, -1, 0.004);
  const AirfoilElement e = parseAirfoilText(selig(upper, lower), "blunt.dat");
  EXPECT_TRUE(e.openTrailingEdge);
  ASSERT_EQ(e.curve.points.size(), 2 * 25 - 1u);
  EXPECT_EQ(e.curve.points.front(), upper.back());  // both trailing-edge corners are points of the curve
  EXPECT_EQ(e.curve.points.back(), lower.back());
  PointInput alone;
  alone.fileName = "blunt.dat";
  alone.curves.push_back(e.curve);
  EXPECT_NO_THROW(validateCurves(alone));
}

TEST(AirfoilFile, TheNlr7301FilesAreSeligElements) {
  for (const char* f : {"nlr7301/NLR7301-main.dat", "nlr7301/NLR7301-flap.dat"}) {
    const AirfoilElement e = readAirfoilFile(test::testDataPath(f));
    EXPECT_EQ(e.layout, AirfoilLayout::Selig) << f;
    EXPECT_EQ(e.curve.points, test::readAirfoil(std::string(f).substr(8))) << f;
  }
}

TEST(AirfoilFile, BadFilesAreRefusedWithFileAndLine) {
  test::expectInputError([] { parseAirfoilText("NAME\n0.5 0.1\n", "one.dat"); }, "one.dat", 2,
                         {"at least 3 distinct points", "has 1"});
  test::expectInputError([] { parseAirfoilText("NAME\n1 0\n0.5 nan\n0 0\n0.5 -0.1\n", "nan.dat"); },
                         "nan.dat", 3, {"NaN"});
  test::expectInputError([] { parseAirfoilText("NAME\n1 0\n0.5 0.1\nhello world\n", "garbage.dat"); },
                         "garbage.dat", 4, {"expected two numbers", "hello world"});
  test::expectInputError([] { parseAirfoilText("NAME\n1 0\n0.5 0.1 7\n", "three.dat"); }, "three.dat", 3,
                         {"expected two numbers"});
  test::expectInputError([] { parseAirfoilText("NAME\n10. 10.\n0 0\n1 0\n", "counts.dat"); }, "counts.dat", 2,
                         {"counts line", "10 + 10"});
  test::expectInputError([] { parseAirfoilText("", "empty.dat"); }, "empty.dat", 0, {"no points"});
}

// Every file a byte's change away from a real one reads, with finite points, three or more distinct and one
// line each, or is an InputError; nothing else escapes the reader.
TEST(AirfoilFile, MangledFilesReadOrAreInputErrors) {
  const std::string good = selig(surface(12, 1, 0.002), surface(12, -1, 0.002)) + "\n" +
                           lednicer(surface(5, 1, 0), surface(5, -1, 0), true);
  const std::string alphabet = "0123456789.-+eE \t\n,xnai";
  std::mt19937 random(18);
  std::size_t read = 0, refused = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = good.substr(0, random() % (good.size() + 1));
    for (int k = 0, edits = 1 + int(random() % 4); k < edits && !text.empty(); ++k)
      text[random() % text.size()] = alphabet[random() % alphabet.size()];
    try {
      const AirfoilElement e = parseAirfoilText(text, "m.dat");
      ASSERT_GE(e.curve.points.size(), 3u) << text;
      ASSERT_EQ(e.curve.lines.size(), e.curve.points.size());
      for (const Point2& p : e.curve.points) ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << text;
      for (std::size_t i = 1; i < e.curve.points.size(); ++i)
        ASSERT_NE(e.curve.points[i], e.curve.points[i - 1]);
      ++read;
    } catch (const InputError& error) {
      ASSERT_EQ(error.file(), "m.dat");
      ++refused;
    }
  }
  EXPECT_GT(read, 100u);  // both outcomes are exercised
  EXPECT_GT(refused, 100u);
}

TEST(AirfoilInput, ASelfIntersectingElementIsNamedByItsFileAndLine) {
  // A bow tie: the segments from line 2 to 3 and from line 4 to 5 cross.
  const AirfoilElement bow = parseAirfoilText("BOW\n1 0.1\n0 -0.1\n0 0.1\n1 -0.1\n", "bow.dat");
  pipeline::FarField f;
  f.radius = 10;
  f.points = 32;
  try {
    pipeline::airfoilInput({bow}, f);
    ADD_FAILURE() << "no CurveError";
  } catch (const CurveError& e) {
    EXPECT_EQ(e.file(), "bow.dat");
    EXPECT_GE(e.line(), 2u);
    EXPECT_LE(e.line(), 5u);
  }
}

TEST(AirfoilInput, ElementsThatTouchAreNamedByTheFileOfTheFirst) {
  const auto upper = surface(21, 1, 0), lower = surface(21, -1, 0);
  const AirfoilElement a = parseAirfoilText(selig(upper, lower), "a.dat");
  AirfoilElement b = parseAirfoilText(selig(upper, lower), "b.dat");
  for (Point2& p : b.curve.points) p.x += 0.5;  // overlaps a
  pipeline::FarField f;
  f.radius = 10;
  f.points = 32;
  try {
    pipeline::airfoilInput({a, b}, f);
    ADD_FAILURE() << "no CurveError";
  } catch (const CurveError& e) {
    EXPECT_EQ(e.file(), "a.dat") << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("a.dat:", 0), 0u) << e.what();
  }
}

TEST(AirfoilInput, FarFieldsAreInChordsAboutTheFirstElementsBoxCentre) {
  AirfoilElement e =
      parseAirfoilText("E\n3 1\n2 1.5\n1 1\n2 0.5\n", "e.dat");  // box x 1..3: chord 2, centre (2, 1)
  pipeline::FarField circle;
  circle.radius = 5;
  circle.points = 40;
  const std::vector<Point2> c = pipeline::farFieldPoints(e, circle);
  ASSERT_EQ(c.size(), 40u);
  for (const Point2& p : c) EXPECT_NEAR(std::hypot(p.x - 2, p.y - 1), 10, 1e-12);
  pipeline::FarField rect;
  rect.shape = pipeline::FarField::Shape::Rectangle;
  rect.xmin = -2;
  rect.ymin = -1;
  rect.xmax = 4;
  rect.ymax = 1;
  rect.points = 5;
  const std::vector<Point2> r = pipeline::farFieldPoints(e, rect);
  ASSERT_EQ(r.size(), 16u);  // 4 sides of 5 points, corners shared
  EXPECT_EQ(r[0], (Point2{2 - 4, 1 - 2}));
  EXPECT_EQ(r[4], (Point2{2 + 8, 1 - 2}));
  EXPECT_EQ(r[8], (Point2{2 + 8, 1 + 2}));
  EXPECT_EQ(r[12], (Point2{2 - 4, 1 + 2}));
  const pipeline::AirfoilDomainInput in = pipeline::airfoilInput({e}, rect);
  ASSERT_EQ(in.input.curves.size(), 2u);
  EXPECT_EQ(in.input.curves[1].points, r);
  ASSERT_EQ(in.markers.size(), 2u);
  EXPECT_EQ(in.markers[0].name, "airfoil");
  EXPECT_EQ(in.markers[0].kind, MarkerKind::Wall);
  EXPECT_EQ(in.markers[1].name, "farfield");
  EXPECT_EQ(in.markers[1].kind, MarkerKind::Farfield);
  const pipeline::AirfoilDomainInput two =
      pipeline::airfoilInput({e, parseAirfoilText("F\n1.5 -2\n1 -1.8\n0.5 -2\n1 -2.2\n", "f.dat")}, circle);
  ASSERT_EQ(two.markers.size(), 3u);
  EXPECT_EQ(two.markers[0].name, "element_1");
  EXPECT_EQ(two.markers[1].name, "element_2");
  EXPECT_EQ(two.markers[2].name, "farfield");
}

}  // namespace
}  // namespace harley

namespace harley {
namespace {

// harley -i FILE.dat tells a HARLEY point file named .dat from an airfoil by its first line.
TEST(AirfoilFile, APointFileIsToldFromAnAirfoilByItsFirstLine) {
  const std::string dir = test::scratchDirectory("airfoil_sniff");
  const auto starts = [&](const std::string& name, const std::string& text) {
    test::writeFile(dir + "/" + name, text);
    return startsAsPointFile(dir + "/" + name);
  };
  EXPECT_TRUE(starts("points.dat", "1\n4\n0 0\n1 0\n1 1\n0 1\n"));
  EXPECT_TRUE(starts("commented.dat", "! case 1\n\n  0   ! a point cloud\n3\n0 0\n1 0\n0 1\n"));
  EXPECT_FALSE(starts("selig.dat", "NACA 0012\n1.0 0.0\n0.5 0.06\n0.0 0.0\n0.5 -0.06\n1.0 0.0\n"));
  EXPECT_FALSE(starts("bare.dat", "1.000000 0.001260\n0.5 0.06\n0.0 0.0\n0.5 -0.06\n"));
  EXPECT_FALSE(starts("lednicer.dat", "NACA 0012 AIRFOILS\n  3.  3.\n\n0. 0.\n0.5 0.06\n1. 0.\n"));
  EXPECT_FALSE(starts("empty.dat", ""));
  EXPECT_FALSE(startsAsPointFile(dir + "/missing.dat"));
}

}  // namespace
}  // namespace harley
