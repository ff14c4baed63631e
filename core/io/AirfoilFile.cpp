#include "io/AirfoilFile.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>

#include "geometry/CoordinateRange.h"
#include "util/Errors.h"

namespace harley {

namespace {

struct DataLine {
  Point2 p;
  std::size_t line = 0;
  bool afterBlank = false;  ///< a blank line came between this point and the one before
};

std::string_view trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> tokensOf(std::string_view line) {
  std::vector<std::string> tokens;
  std::string token;
  for (char c : line) {
    if (c == ' ' || c == '\t' || c == ',' || c == '\r') {
      if (!token.empty()) tokens.push_back(std::move(token));
      token.clear();
    } else {
      token.push_back(c);
    }
  }
  if (!token.empty()) tokens.push_back(std::move(token));
  return tokens;
}

// The whole token as a real (strtod's forms), or nothing.
bool parseReal(const std::string& token, double& value) {
  char* end = nullptr;
  errno = 0;
  value = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size() && !token.empty();
}

bool isPair(const std::vector<std::string>& tokens, Point2& p) {
  return tokens.size() == 2 && parseReal(tokens[0], p.x) && parseReal(tokens[1], p.y);
}

bool isCount(double v) { return v >= 1 && v <= 1e9 && v == std::floor(v); }

class AirfoilParser {
 public:
  AirfoilParser(const std::string& text, const std::string& name) : text_(text) { out_.fileName = name; }

  AirfoilElement parse() {
    readLines();
    std::vector<DataLine> points = surfacesInSeligOrder();
    closeCurve(points);
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw InputError(out_.fileName, line, what);
  }

  void readLines() {
    std::istringstream in(text_);
    std::string raw;
    std::size_t lineNo = 0;
    bool blank = false;
    while (std::getline(in, raw)) {
      ++lineNo;
      const std::string_view line = trimmed(raw);
      if (line.empty()) {
        blank = !data_.empty();
        continue;
      }
      Point2 p;
      const std::vector<std::string> tokens = tokensOf(line);
      if (!isPair(tokens, p)) {
        if (data_.empty() && !named_) {  // the name line
          out_.name = std::string(line);
          named_ = true;
          continue;
        }
        fail(lineNo, "expected two numbers \"x y\", found \"" + std::string(line) + "\"");
      }
      for (double v : {p.x, p.y})
        if (!isDecidableCoordinate(v))
          fail(lineNo, std::isnan(v) ? "a coordinate is NaN"
                                     : "a coordinate must be 0 or between 1e-40 and 1e40 in magnitude");
      data_.push_back({p, lineNo, blank});
      blank = false;
    }
    if (data_.empty()) fail(lineNo, "no points: an airfoil file holds x y per line");
  }

  // Lednicer's counts line: two whole numbers >= 1 as the first data line, and the rest is that many points
  // (or two whole numbers of 2 and more, which no airfoil's first point is: then the rest must match).
  bool hasCountsLine() const {
    const Point2 c = data_[0].p;
    if (!isCount(c.x) || !isCount(c.y)) return false;
    const double rest = double(data_.size() - 1);
    if (c.x + c.y == rest) return true;
    if (c.x >= 2 && c.y >= 2)
      fail(data_[0].line, "the counts line says " + std::to_string(std::size_t(c.x)) + " + " +
                              std::to_string(std::size_t(c.y)) + " points, the file has " +
                              std::to_string(data_.size() - 1));
    return false;
  }

  std::vector<DataLine> surfacesInSeligOrder() {
    if (hasCountsLine()) {
      out_.layout = AirfoilLayout::Lednicer;
      const std::size_t upper = std::size_t(data_[0].p.x);
      data_.erase(data_.begin());
      return joined(upper);
    }
    double xmin = data_[0].p.x, xmax = data_[0].p.x;
    for (const DataLine& d : data_) {
      xmin = std::min(xmin, d.p.x);
      xmax = std::max(xmax, d.p.x);
    }
    const double x0 = data_[0].p.x;
    if (data_.size() < 3 || x0 - xmin >= xmax - x0) return data_;  // from the trailing edge: Selig
    out_.layout = AirfoilLayout::TwoSurfaces;
    return joined(secondSurfaceStart());
  }

  // Where the second surface starts: after the one blank line inside the data, else at the largest step back
  // in x (from the first surface's trailing edge to the second's leading edge).
  std::size_t secondSurfaceStart() const {
    std::size_t blankAt = 0, blanks = 0;
    for (std::size_t i = 1; i < data_.size(); ++i)
      if (data_[i].afterBlank) {
        blankAt = i;
        ++blanks;
      }
    if (blanks == 1) return blankAt;
    std::size_t best = 1;
    for (std::size_t i = 1; i < data_.size(); ++i)
      if (data_[i - 1].p.x - data_[i].p.x > data_[best - 1].p.x - data_[best].p.x) best = i;
    return best;
  }

  // Upper surface (data_[0, split)) reversed, then the lower surface: trailing edge, upper, leading edge,
  // lower, trailing edge.
  std::vector<DataLine> joined(std::size_t split) const {
    if (split < 1 || split >= data_.size())
      fail(data_.empty() ? 0 : data_[0].line,
           "an airfoil file needs two surfaces of at least one point each");
    std::vector<DataLine> loop(data_.begin(), data_.begin() + std::ptrdiff_t(split));
    std::reverse(loop.begin(), loop.end());
    loop.insert(loop.end(), data_.begin() + std::ptrdiff_t(split), data_.end());
    return loop;
  }

  void closeCurve(const std::vector<DataLine>& points) {
    for (const DataLine& d : points) {
      if (!out_.curve.points.empty() && out_.curve.points.back() == d.p) {
        ++out_.mergedPoints;
        continue;
      }
      out_.curve.points.push_back(d.p);
      out_.curve.lines.push_back(d.line);
    }
    if (out_.curve.points.size() > 1 && out_.curve.points.back() == out_.curve.points.front()) {
      out_.curve.points.pop_back();
      out_.curve.lines.pop_back();
      ++out_.mergedPoints;
    } else {
      out_.openTrailingEdge = true;
    }
    if (out_.curve.points.size() < 3)
      fail(points.front().line, "an airfoil needs at least 3 distinct points, the file has " +
                                    std::to_string(out_.curve.points.size()));
  }

  const std::string& text_;
  bool named_ = false;
  std::vector<DataLine> data_;
  AirfoilElement out_;
};

}  // namespace

const char* airfoilLayoutName(AirfoilLayout layout) {
  switch (layout) {
    case AirfoilLayout::Selig:
      return "Selig";
    case AirfoilLayout::Lednicer:
      return "Lednicer";
    case AirfoilLayout::TwoSurfaces:
      break;
  }
  return "two surfaces";
}

AirfoilElement parseAirfoilText(const std::string& text, const std::string& name) {
  return AirfoilParser(text, name).parse();
}

AirfoilElement readAirfoilFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseAirfoilText(text.str(), path);
}

bool startsAsPointFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return false;
  std::string head(4096, '\0');
  file.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(file.gcount()));
  std::size_t start = 0;
  while (start < head.size()) {
    std::size_t end = head.find('\n', start);
    if (end == std::string::npos) end = head.size();
    std::string line = head.substr(start, end - start);
    start = end + 1;
    if (const std::size_t bang = line.find('!'); bang != std::string::npos) line.resize(bang);
    std::size_t a = line.find_first_not_of(" \t\r,");
    if (a == std::string::npos) continue;  // blank or a comment
    std::size_t b = line.find_last_not_of(" \t\r,");
    const std::string token = line.substr(a, b - a + 1);
    return !token.empty() && token.find_first_not_of("0123456789") == std::string::npos;
  }
  return false;
}

}  // namespace harley
