#pragma once
/// \file LayerOperation.h
/// The studio's boundary layer operation (issue 19): on a worker, the document's copy gets the layer
/// grown by the pipeline's growBoundaryLayers, exactly as `harley --layers` grows it (the outer size the
/// size settings' field when they have parts, as harley's --size-* flags give it), and the result keeps
/// the layer (model/LayerState.h) so that later refinements mesh only the region outside it.

#include <optional>

#include "model/EngineJob.h"
#include "pipeline/BoundaryLayers.h"
#include "size/SizeSpec.h"
#include "util/Progress.h"

namespace harley::ui {

/// Grows the layer `request` asks for in the snapshot's domain. Throws ImpossibleRequest (the engine's
/// message, naming the option and the curve) for a request the domain cannot take; OperationCancelled
/// when Cancel was asked before the layer was complete (the document then keeps its mesh). `observer`
/// follows the growth: its planning's rounds, then its points and cells (layers/LayerPlan.h's stages).
MeshOutcome growLayersSnapshot(const DocumentCopy& current, const pipeline::BoundaryLayerRequest& request,
                               const std::optional<SizeSpec>& size, ProgressObserver& observer);

}  // namespace harley::ui
