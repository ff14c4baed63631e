// The marker sidecar (io/MarkerFile.h) and the --marker flag's syntax: what is read, what is refused with
// file and line, and the text written.
#include <gtest/gtest.h>

#include <stdexcept>

#include "io/MarkerFile.h"
#include "support/InputErrors.h"
#include "util/Errors.h"

namespace harley {
namespace {

TEST(MarkerFile, LinesNameCurvesWithOptionalKinds) {
  const auto a =
      parseMarkerText("# markers\n2 wall Wall\n\n1 inflow my_inlet  # a comment\n3 far\n", "in.markers");
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].curve, 1u);
  EXPECT_EQ(a[0].marker, (Marker{"wall", MarkerKind::Wall, ""}));
  EXPECT_EQ(a[0].line, 2u);
  EXPECT_EQ(a[1].marker, (Marker{"inflow", MarkerKind::Other, "my_inlet"}));
  EXPECT_EQ(a[2].marker, (Marker{"far", MarkerKind::Other, ""}));

  std::vector<Marker> markers = markersForCurves({}, 3);
  applyMarkers(markers, a, "in.markers");
  EXPECT_EQ(markers[1].name, "wall");
  EXPECT_FALSE(allDefaultMarkers(markers));
  EXPECT_TRUE(allDefaultMarkers(markersForCurves({}, 3)));
  EXPECT_EQ(formatMarkers(markers),
            "# HARLEY boundary markers: curve name [kind]\n1 inflow my_inlet\n2 wall wall\n3 far\n");
  // What is written reads back to the same markers.
  std::vector<Marker> again = markersForCurves({}, 3);
  applyMarkers(again, parseMarkerText(formatMarkers(markers), "again"), "again");
  EXPECT_EQ(again, markers);
}

TEST(MarkerFile, BadLinesAreRefusedWithFileAndLine) {
  const auto bad = [](const std::string& text, std::size_t line, const std::vector<std::string>& words) {
    test::expectInputError([&] { (void)parseMarkerText(text, "x.markers"); }, "x.markers", line, words);
  };
  bad("1 wall\n2\n", 2, {"K NAME [KIND]"});
  bad("1 wall wall extra\n", 1, {"K NAME [KIND]"});
  bad("0 wall\n", 1, {"start at 1"});
  bad("# c\nx wall\n", 2, {"curve number"});
  bad("1 a\"b\n", 1, {"double quote"});
  bad("1 a\n1 b\n", 2, {"curve 1 is named twice"});
  std::vector<Marker> two = markersForCurves({}, 2);
  test::expectInputError(
      [&] { applyMarkers(two, parseMarkerText("\n\n3 wall\n", "y.markers"), "y.markers"); }, "y.markers", 3,
      {"no curve 3", "2 curves"});
}

TEST(MarkerFile, TheFlagIsKColonNameColonKind) {
  const MarkerAssignment a = parseMarkerFlag("2:wing:wall");
  EXPECT_EQ(a.curve, 1u);
  EXPECT_EQ(a.marker, (Marker{"wing", MarkerKind::Wall, ""}));
  EXPECT_EQ(parseMarkerFlag("1:far").marker, (Marker{"far", MarkerKind::Other, ""}));
  EXPECT_THROW((void)parseMarkerFlag("wall"), std::invalid_argument);
  EXPECT_THROW((void)parseMarkerFlag("0:wall"), std::invalid_argument);
  EXPECT_THROW((void)parseMarkerFlag("1:"), std::invalid_argument);
  EXPECT_THROW((void)parseMarkerFlag("1:a b"), std::invalid_argument);
  EXPECT_THROW((void)parseMarkerFlag("1:a:"), std::invalid_argument);
  EXPECT_EQ(markerSidecarPath("dir/in.dat"), "dir/in.dat.markers");
}

}  // namespace
}  // namespace harley
