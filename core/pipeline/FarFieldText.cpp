#include "pipeline/FarFieldText.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace harley::pipeline {

namespace {

// The comma-separated reals of `sizes`, or nothing when one is not a finite real.
bool parseReals(const std::string& sizes, std::vector<double>& numbers) {
  for (std::size_t from = 0;;) {
    const std::size_t comma = sizes.find(',', from);
    const std::string text =
        sizes.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    char* end = nullptr;
    const double x = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(x)) return false;
    numbers.push_back(x);
    if (comma == std::string::npos) return true;
    from = comma + 1;
  }
}

std::string shortest(double x) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, end);
}

}  // namespace

FarField parseFarField(const std::string& v, const std::string& what) {
  const std::string usage = what + " takes circle:R:N or rect:XMIN,YMIN,XMAX,YMAX:N, not \"" + v + "\"";
  const std::size_t first = v.find(':'), last = v.rfind(':');
  if (first == std::string::npos || first == last) throw std::invalid_argument(usage);
  const std::string shape = v.substr(0, first), sizes = v.substr(first + 1, last - first - 1);
  const std::string count = v.substr(last + 1);
  std::vector<double> numbers;
  if (!parseReals(sizes, numbers)) throw std::invalid_argument(usage);
  std::size_t n = 0;
  const auto [end, ec] = std::from_chars(count.data(), count.data() + count.size(), n);
  if (ec != std::errc() || end != count.data() + count.size()) throw std::invalid_argument(usage);
  FarField f;
  f.points = n;
  if (shape == "circle" && numbers.size() == 1) {
    f.radius = numbers[0];
    if (!(f.radius > 0) || n < 3) throw std::invalid_argument(what + " circle:R:N needs R > 0 and N >= 3");
  } else if (shape == "rect" && numbers.size() == 4) {
    f.shape = FarField::Shape::Rectangle;
    f.xmin = numbers[0];
    f.ymin = numbers[1];
    f.xmax = numbers[2];
    f.ymax = numbers[3];
    if (!(f.xmax > f.xmin && f.ymax > f.ymin) || n < 2)
      throw std::invalid_argument(what +
                                  " rect:XMIN,YMIN,XMAX,YMAX:N needs XMAX > XMIN, YMAX > YMIN and N >= 2");
  } else {
    throw std::invalid_argument(usage);
  }
  return f;
}

std::string farFieldText(const FarField& f) {
  if (f.shape == FarField::Shape::Circle)
    return "circle:" + shortest(f.radius) + ":" + std::to_string(f.points);
  return "rect:" + shortest(f.xmin) + "," + shortest(f.ymin) + "," + shortest(f.xmax) + "," +
         shortest(f.ymax) + ":" + std::to_string(f.points);
}

}  // namespace harley::pipeline
