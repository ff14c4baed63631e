#pragma once
/// \file Markers.h
/// Boundary markers (issue 18): each boundary curve of a domain has a name and a kind, so a flow solver can
/// tell the wall from the far field. They are kept in curve order (marker k belongs to curve k, 0-based);
/// a curve without a name given is `curve_K` (K 1-based, the input's order) of kind Other. Plain data of the
/// file layer: the domain keeps one per curve, every solver format writes them, the readers of meshes made
/// elsewhere turn their groups into curves with these names.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace harley {

/// What a boundary is for a solver. Other carries free text (Marker::kindText).
enum class MarkerKind { Wall, Farfield, Inlet, Outlet, Symmetry, Other };

struct Marker {
  std::string name;
  MarkerKind kind = MarkerKind::Other;
  /// For kind Other: the user's own word for it (may be empty).
  std::string kindText;

  bool operator==(const Marker&) const = default;
};

/// "wall", "farfield", "inlet", "outlet", "symmetry"; for Other, the marker's kindText.
std::string markerKindName(const Marker& marker);
/// The kind a word names (case-insensitive; "far-field" and "far_field" are farfield); any other non-empty
/// word is Other with that text.
MarkerKind markerKindOf(std::string_view word);

/// The default marker of curve `index` (0-based): `curve_<index+1>`, kind Other.
Marker defaultMarker(std::size_t index);
/// True when the marker still has its curve's default name (the studio warns before a solver export).
bool hasDefaultName(const Marker& marker, std::size_t index);

/// `markers` grown with default markers, or cut, to `curveCount` entries.
std::vector<Marker> markersForCurves(std::vector<Marker> markers, std::size_t curveCount);

/// A valid marker name: 1 to 127 characters (Gmsh's limit on physical names), none of them white space,
/// a double quote or a control character. Returns why not, or nullopt.
std::optional<std::string> markerNameProblem(std::string_view name);

}  // namespace harley
