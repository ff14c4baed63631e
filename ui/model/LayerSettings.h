#pragma once
/// \file LayerSettings.h
/// The boundary layer's settings (issue 19): the wall curves and the values harley's layer options take
/// (--first-height, or --yplus with --reynolds and --ref-length; --growth, --max-layers, --layer-thickness,
/// --fan), as the Boundary layer panel shows them and the layer commands write them
/// (commands/LayerCommands.h). They travel as JSON in the settings and the autosave, as every operation's.

#include <QJsonObject>
#include <cstddef>
#include <vector>

#include "pipeline/BoundaryLayers.h"

namespace harley::ui {

struct LayerSettings {
  std::vector<std::size_t> walls;  ///< the wall curves, numbered from 1, ascending
  bool fromYPlus = false;          ///< the first height from y+ (else firstHeight as given)
  double firstHeight = 1e-3;
  double yplus = 1.0;
  double reynolds = 1e6;
  double refLength = 1.0;
  double growth = 1.2;
  std::size_t maxLayers = 0;  ///< 0: not given (no limit of its own)
  double thickness = 0.0;     ///< 0: not given
  int fan = 12;
  /// The pipeline's request, as harley's flags make it, with `outer` the criterion of the mesh outside.
  pipeline::BoundaryLayerRequest request(SwapCriterion outer = SwapCriterion::MaxMin) const;
  bool operator==(const LayerSettings&) const = default;
};

QJsonObject toJson(const LayerSettings& s);
/// Missing keys keep the defaults; a wall below 1 is dropped.
LayerSettings layerSettingsFrom(const QJsonObject& o);

}  // namespace harley::ui
