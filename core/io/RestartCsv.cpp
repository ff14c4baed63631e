#include "io/RestartCsv.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/AtomicFile.h"
#include "util/Errors.h"

namespace harley {

namespace {

// The fields of a line: split at `separator`, each trimmed of blanks and tabs and of one pair of quotes.
std::vector<std::string> fieldsOf(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::string field;
  const auto finish = [&] {
    const auto first = field.find_first_not_of(" \t\r");
    const auto last = field.find_last_not_of(" \t\r");
    std::string f = first == std::string::npos ? "" : field.substr(first, last - first + 1);
    if (f.size() >= 2 && f.front() == '"' && f.back() == '"') f = f.substr(1, f.size() - 2);
    fields.push_back(f);
    field.clear();
  };
  for (char c : line) {
    if (c == separator)
      finish();
    else
      field.push_back(c);
  }
  finish();
  return fields;
}

}  // namespace

PointSolution parseRestartCsv(const std::string& text, const std::string& name) {
  PointSolution out;
  out.fileName = name;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw InputError(name, 0, "the file is empty (expected a header line)");
  // SU2 7 and later separate by commas, earlier versions by tabs: the header tells which.
  const char separator = line.find(',') != std::string::npos ? ',' : '\t';
  const std::vector<std::string> header = fieldsOf(line, separator);
  const char* wanted[6] = {"x", "y", "Density", "Momentum_x", "Momentum_y", "Energy"};
  std::size_t column[6];
  std::size_t needed = 0;
  for (int k = 0; k < 6; ++k) {
    std::size_t c = 0;
    while (c < header.size() && header[c] != wanted[k]) ++c;
    if (c == header.size())
      throw InputError(name, 1,
                       std::string("no column \"") + wanted[k] +
                           "\" (an SU2 restart_flow.csv has x, y, Density, Momentum_x, "
                           "Momentum_y and Energy)");
    column[k] = c;
    needed = std::max(needed, c + 1);
  }
  std::size_t lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> fields = fieldsOf(line, separator);
    if (fields.size() < needed)
      throw InputError(
          name, lineNo,
          "expected " + std::to_string(header.size()) + " fields, found " + std::to_string(fields.size()));
    double v[6];
    for (int k = 0; k < 6; ++k) {
      const std::string& f = fields[column[k]];
      char* end = nullptr;
      v[k] = std::strtod(f.c_str(), &end);
      if (f.empty() || *end != '\0' || !std::isfinite(v[k]))
        throw InputError(name, lineNo, std::string(wanted[k]) + " is not a finite number: \"" + f + "\"");
    }
    out.points.push_back({v[0], v[1]});
    out.values.push_back({v[2], v[3], v[4], v[5]});
  }
  if (out.points.empty()) throw InputError(name, lineNo, "no points after the header line");
  return out;
}

PointSolution readRestartCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseRestartCsv(text.str(), path);
}

std::string formatRestartCsv(std::span<const Point2> points, std::span<const Conserved> values) {
  if (points.size() != values.size())
    throw std::invalid_argument("a restart_flow.csv needs one value per point");
  std::string out = "\"PointID\",\"x\",\"y\",\"Density\",\"Momentum_x\",\"Momentum_y\",\"Energy\"\n";
  for (std::size_t k = 0; k < points.size(); ++k) {
    appendInt(out, static_cast<long long>(k));
    for (const double v :
         {points[k].x, points[k].y, values[k].rho, values[k].rhoU, values[k].rhoV, values[k].E}) {
      out += ',';
      appendReal(out, v);
    }
    out += '\n';
  }
  return out;
}

void writeRestartCsv(const std::string& path, std::span<const Point2> points,
                     std::span<const Conserved> values) {
  const std::string text = formatRestartCsv(points, values);
  AtomicPath file(path);
  file.writeText(text);
  file.commit();
}

}  // namespace harley
