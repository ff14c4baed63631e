#pragma once
// The boundary layer's options (issue 19): --layers, --first-height, --yplus, --reynolds, --ref-length,
// --growth, --max-layers, --layer-thickness, --fan; parsed here into CommandLine, turned into a
// pipeline::BoundaryLayerRequest, and the outcome printed by the Case 2/3 run.
#include <functional>
#include <iosfwd>
#include <string>

#include "CommandLine.h"
#include "pipeline/BoundaryLayers.h"

namespace harley::cli {

/// Parses one layer option at `arg` (its value through `value`); false when `arg` is none. Throws
/// UsageError for a value that is not a number (or for --layers, not a list of curve numbers); the values
/// themselves (a height <= 0, a ratio below 1, a curve the input lacks) are checked by the run, which exits
/// 1 naming the option.
bool parseLayerOption(const std::string& arg, const std::function<std::string(const char*)>& value,
                      CommandLine& cl);

/// A usage problem with the layer options (empty when there is none): one given without --layers, or
/// --layers on a run that meshes no domain.
std::string layerMisuse(const CommandLine& cl);

/// The request the options make. Throws ImpossibleRequest naming the option for a value that is not a
/// whole number where one is needed, or --yplus without --reynolds.
pipeline::BoundaryLayerRequest layerRequestOf(const CommandLine& cl, SwapCriterion outerCriterion);

/// Prints "First layer height: %.3e", per wall curve its layers and where its fronts stopped, and the
/// layer's measured statistics (cells, first height, growth, largest angle).
void printLayers(const pipeline::BoundaryLayerOutcome& outcome, std::ostream& out);

/// The options' lines of the usage text.
const char* layerUsageText();

}  // namespace harley::cli
