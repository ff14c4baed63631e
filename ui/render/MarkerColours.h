#pragma once
/// \file MarkerColours.h
/// The boundary markers' colours in the view (issue 18: View > Boundary markers, `show markers on`): one
/// categorical colour per marker (the curve's place, spread round the hue circle as the parts' colours
/// are), each boundary curve drawn in its marker's colour, and the legend's swatches with the names.

#include <array>
#include <cstddef>
#include <vector>

#include "io/Markers.h"
#include "render/ColourLegend.h"

class vtkPolyData;

namespace harley::ui {

/// The colour of marker `index` (0-based curve), RGB in 0..1.
std::array<double, 3> markerColour(std::size_t index);

/// Gives each line cell of `curves` (one per curve, in curve order: render/RenderData.h polylines) its
/// marker's colour as the cell array "marker colour" (RGB bytes), which the curves' mapper draws directly.
void colourCurvesByMarker(vtkPolyData& curves);

/// The legend's swatches: "NAME (kind)" in the marker's colour, one per curve.
std::vector<ColourLegend::Entry> markerLegendEntries(const std::vector<Marker>& markers);

}  // namespace harley::ui
