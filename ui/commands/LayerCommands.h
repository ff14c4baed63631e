#pragma once
/// \file LayerCommands.h
/// The boundary layer's commands (issue 19) on the window's CommandRegistry, behind the Boundary layer
/// panel, the console and commands files. Each setting takes the value harley's option of the same name
/// takes and is checked by the pipeline's own checks (pipeline/BoundaryLayers.h), so a refusal is the
/// engine's message naming the option and the curve, and the settings stay as they were: `layers WALLS`
/// (curve numbers from 1 or marker names, comma-separated; `none`), `first-height H`, `yplus Y [reynolds RE]
/// [ref-length L]` (the y+ calculator: it prints `First layer height: 4.465e-06` as harley does), `growth
/// R`, `max-layers N|none`, `layer-thickness T|none`, `fan N`, `clear-layers` (the defaults again); and
/// `grow-layers`, the pipeline's growBoundaryLayers on the document as a job (one undo step), which says
/// what harley prints after the layer: per wall the layers grown and where the fronts stopped, and the
/// statistics measured from the mesh.

#include <QString>
#include <cstddef>
#include <vector>

namespace harley {
struct Marker;
}

namespace harley::ui {

class CommandRegistry;
class MainWindow;

void registerLayerCommands(CommandRegistry& registry, MainWindow& window);

/// The curves (from 1, ascending, each once) `walls` names: comma-separated curve numbers or marker names
/// (a name names every curve it is the marker of), or `none`. An empty string is a success; else what is
/// wrong (a word that is neither, a name no curve has).
QString layerWallsOf(const QString& walls, const std::vector<Marker>& markers, std::vector<std::size_t>& out);

}  // namespace harley::ui
