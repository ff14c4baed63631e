#include "support/TestData.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace harley::test {

std::string sourcePath(const std::string& relative) {
  return std::string(HARLEY_SOURCE_DIR) + "/" + relative;
}

std::string testDataPath(const std::string& relative) {
  const std::string path = sourcePath("tests/data/" + relative);
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error("test data file " + path +
                             " is missing: the tests read their data from tests/data in the source tree (see "
                             "tests/data/README.md)");
  return path;
}

std::string scratchDirectory(const std::string& testName) {
  // CTest runs the cases of one executable as parallel processes; the process id keeps their files apart.
  std::filesystem::path dir = std::filesystem::path(HARLEY_BINARY_DIR) / "test-scratch" /
                              (testName + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::vector<Point2> readJsonPoints(const std::string& path) {
  // The fixtures are plain nested arrays of numbers; every number is a coordinate, taken in pairs.
  const std::string text = readFile(path);
  std::vector<double> numbers;
  const char* p = text.c_str();
  while (*p) {
    if ((*p >= '0' && *p <= '9') || *p == '-' || *p == '+' || *p == '.') {
      char* end = nullptr;
      numbers.push_back(std::strtod(p, &end));
      p = end;
    } else {
      ++p;
    }
  }
  if (numbers.size() % 2 != 0) throw std::runtime_error(path + ": odd number of coordinates");
  std::vector<Point2> points(numbers.size() / 2);
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = {numbers[2 * i], numbers[2 * i + 1]};
  return points;
}

std::vector<Point2> readAirfoil(const std::string& fileName) {
  const std::string path = testDataPath("nlr7301/" + fileName);
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  std::getline(in, line);  // the name line
  std::vector<Point2> c;
  double x, y;
  while (in >> x >> y) c.push_back({x, y});
  if (c.size() > 1 && c.front() == c.back()) c.pop_back();
  return c;
}

std::vector<std::string> delaunatorFixtures() {
  return {"issue13.json",     "issue43.json",     "issue44.json",     "robustness1.json",
          "robustness2.json", "robustness3.json", "robustness4.json", "ukraine.json"};
}

}  // namespace harley::test
