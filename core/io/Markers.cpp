#include "io/Markers.h"

#include <algorithm>
#include <cctype>

namespace harley {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

}  // namespace

std::string markerKindName(const Marker& marker) {
  switch (marker.kind) {
    case MarkerKind::Wall:
      return "wall";
    case MarkerKind::Farfield:
      return "farfield";
    case MarkerKind::Inlet:
      return "inlet";
    case MarkerKind::Outlet:
      return "outlet";
    case MarkerKind::Symmetry:
      return "symmetry";
    case MarkerKind::Other:
      break;
  }
  return marker.kindText;
}

MarkerKind markerKindOf(std::string_view word) {
  const std::string w = lower(word);
  if (w == "wall") return MarkerKind::Wall;
  if (w == "farfield" || w == "far-field" || w == "far_field") return MarkerKind::Farfield;
  if (w == "inlet") return MarkerKind::Inlet;
  if (w == "outlet") return MarkerKind::Outlet;
  if (w == "symmetry") return MarkerKind::Symmetry;
  return MarkerKind::Other;
}

Marker defaultMarker(std::size_t index) {
  Marker m;
  m.name = "curve_" + std::to_string(index + 1);
  return m;
}

bool hasDefaultName(const Marker& marker, std::size_t index) {
  return marker.name == defaultMarker(index).name;
}

std::vector<Marker> markersForCurves(std::vector<Marker> markers, std::size_t curveCount) {
  const std::size_t given = std::min(markers.size(), curveCount);
  markers.resize(given);
  for (std::size_t k = given; k < curveCount; ++k) markers.push_back(defaultMarker(k));
  return markers;
}

std::optional<std::string> markerNameProblem(std::string_view name) {
  if (name.empty()) return "a marker name cannot be empty";
  if (name.size() > 127) return "a marker name has at most 127 characters";
  for (unsigned char c : name) {
    if (std::isspace(c) || std::iscntrl(c)) return "a marker name cannot contain white space";
    if (c == '"') return "a marker name cannot contain a double quote";
  }
  return std::nullopt;
}

}  // namespace harley
