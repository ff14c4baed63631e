#include "io/MarkerFile.h"

#include <charconv>
#include <set>
#include <stdexcept>

#include "io/AtomicFile.h"
#include "io/Lexer.h"
#include "io/TextLines.h"
#include "util/Errors.h"

namespace harley {

namespace {

// The marker of `name` and the optional kind word.
Marker markerOf(std::string_view name, std::string_view kind) {
  Marker m;
  m.name = std::string(name);
  if (!kind.empty()) {
    m.kind = markerKindOf(kind);
    if (m.kind == MarkerKind::Other) m.kindText = std::string(kind);
  }
  return m;
}

}  // namespace

std::string markerSidecarPath(const std::string& path) { return path + ".markers"; }

std::vector<MarkerAssignment> parseMarkerText(const std::string& text, const std::string& name) {
  TextLines lines(text, name, '#');
  std::vector<MarkerAssignment> out;
  std::set<std::size_t> seen;
  while (lines.next()) {
    if (lines.size() < 2 || lines.size() > 3)
      lines.fail("expected K NAME [KIND] (a curve number, its marker's name and optionally its kind)");
    const std::uint64_t k = lines.count(0, "the curve number", 1u << 30);
    if (k == 0) lines.fail("curve numbers start at 1");
    if (const auto problem = markerNameProblem(lines.word(1)))
      lines.fail(*problem + ": " + Lexer::quote(lines.word(1)));
    if (!seen.insert(k).second) lines.fail("curve " + std::to_string(k) + " is named twice");
    out.push_back({static_cast<std::size_t>(k - 1), markerOf(lines.word(1), lines.word(2)), lines.line()});
  }
  return out;
}

std::vector<MarkerAssignment> readMarkerFile(const std::string& path) {
  return parseMarkerText(readTextFile(path), path);
}

MarkerAssignment parseMarkerFlag(const std::string& value) {
  const std::size_t colon = value.find(':');
  if (colon == std::string::npos)
    throw std::invalid_argument("--marker takes K:NAME[:KIND], not \"" + value + "\"");
  std::size_t k = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + colon, k);
  if (ec != std::errc() || end != value.data() + colon || k == 0)
    throw std::invalid_argument("--marker takes K:NAME[:KIND] with a curve number K from 1, not \"" + value +
                                "\"");
  const std::string rest = value.substr(colon + 1);
  const std::size_t second = rest.find(':');
  const std::string name = rest.substr(0, second);
  const std::string kind = second == std::string::npos ? "" : rest.substr(second + 1);
  if (const auto problem = markerNameProblem(name))
    throw std::invalid_argument("--marker " + value + ": " + *problem);
  if (second != std::string::npos && (kind.empty() || markerNameProblem(kind)))
    throw std::invalid_argument("--marker " + value + ": the kind is one word (wall, farfield, inlet, " +
                                "outlet, symmetry or your own)");
  return {k - 1, markerOf(name, kind), 0};
}

void applyMarkers(std::vector<Marker>& markers, const std::vector<MarkerAssignment>& assignments,
                  const std::string& source) {
  for (const MarkerAssignment& a : assignments) {
    if (a.curve >= markers.size())
      throw InputError(source, a.line,
                       "there is no curve " + std::to_string(a.curve + 1) + " to name " + a.marker.name +
                           ": the domain has " + std::to_string(markers.size()) +
                           (markers.size() == 1 ? " curve" : " curves"));
    markers[a.curve] = a.marker;
  }
}

bool allDefaultMarkers(const std::vector<Marker>& markers) {
  for (std::size_t k = 0; k < markers.size(); ++k)
    if (!(markers[k] == defaultMarker(k))) return false;
  return true;
}

std::string formatMarkers(const std::vector<Marker>& markers) {
  std::string out = "# HARLEY boundary markers: curve name [kind]\n";
  for (std::size_t k = 0; k < markers.size(); ++k) {
    out += std::to_string(k + 1) + " " + markers[k].name;
    const std::string kind = markerKindName(markers[k]);
    if (!kind.empty()) out += " " + kind;
    out += "\n";
  }
  return out;
}

void writeMarkerFile(const std::string& path, const std::vector<Marker>& markers) {
  AtomicFileWriter out(path);
  out.write(formatMarkers(markers));
  out.commit();
}

}  // namespace harley
