#pragma once
// Locating the project's examples and the public data sets under tests/data (see tests/data/README.md), and
// reading the delaunator fixtures (JSON arrays of [x, y]) and the NLR 7301 airfoils.
#include <string>
#include <vector>

#include "geometry/Point.h"

namespace harley::test {

/// Absolute path of a file in the source tree (e.g. "examples/case1.input").
std::string sourcePath(const std::string& relative);
/// Absolute path of a file in the repository's tests/data (e.g. "delaunator-fixtures/ukraine.json"). Throws
/// std::runtime_error naming the path and tests/data/README.md if the file is not there, so a missing data
/// file fails the test that wants it with that message. Call it from a test body, never while tests are
/// being registered (a throw there aborts the executable, and with it CTest's test discovery).
std::string testDataPath(const std::string& relative);
/// A fresh, empty directory under the build tree for one test's files (unique to this process).
std::string scratchDirectory(const std::string& testName);

/// Reads a JSON array of [x, y] pairs; the numbers are parsed with strtod, so they are the exact doubles.
std::vector<Point2> readJsonPoints(const std::string& path);
/// An airfoil from tests/data/nlr7301 (a name line, then "x y" per line), closing point dropped.
std::vector<Point2> readAirfoil(const std::string& fileName);
/// The names of the delaunator fixtures.
std::vector<std::string> delaunatorFixtures();

std::string readFile(const std::string& path);
void writeFile(const std::string& path, const std::string& text);

}  // namespace harley::test
