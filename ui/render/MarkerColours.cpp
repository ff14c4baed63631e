#include "render/MarkerColours.h"

#include <vtkCellData.h>
#include <vtkMath.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>

namespace harley::ui {

std::array<double, 3> markerColour(std::size_t index) {
  // The golden-ratio walk round the hue circle: neighbouring markers far apart in hue.
  std::array<double, 3> rgb{};
  vtkMath::HSVToRGB(std::fmod(0.08 + double(index) * 0.618033988749895, 1.0), 0.85, 0.95, &rgb[0], &rgb[1],
                    &rgb[2]);
  return rgb;
}

void colourCurvesByMarker(vtkPolyData& curves) {
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("marker colour");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(curves.GetNumberOfLines());
  for (vtkIdType c = 0; c < curves.GetNumberOfLines(); ++c) {
    const std::array<double, 3> rgb = markerColour(std::size_t(c));
    for (int i = 0; i < 3; ++i) colours->SetComponent(c, i, std::lround(rgb[std::size_t(i)] * 255.0));
  }
  curves.GetCellData()->SetScalars(colours);
}

std::vector<ColourLegend::Entry> markerLegendEntries(const std::vector<Marker>& markers) {
  std::vector<ColourLegend::Entry> entries;
  for (std::size_t k = 0; k < markers.size(); ++k) {
    const std::string kind = markerKindName(markers[k]);
    entries.push_back(
        {QString::fromStdString(markers[k].name + (kind.empty() ? "" : " (" + kind + ")")), markerColour(k)});
  }
  return entries;
}

}  // namespace harley::ui
