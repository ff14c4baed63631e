#pragma once
/// \file MeshOperations.h
/// The studio's side of the engine's pipeline (core/pipeline): each operation takes the document's copy
/// (Document::copy, or its input) on a worker, runs the same pipeline function `harley` runs, and returns
/// the new domain and state with a note for the status bar (Document::commitDomain enters it). MainWindow
/// only checks the request, starts the job and commits the outcome, so the CLI and the studio make the same
/// mesh from the same request.

#include <functional>
#include <optional>
#include <vector>

#include "io/PointFile.h"
#include "model/Document.h"
#include "model/EngineJob.h"
#include "pipeline/Triangulate.h"
#include "refine/Refinement.h"
#include "refine/Smoothing.h"
#include "size/SizeSpec.h"
#include "solution/Adaptation.h"
#include "util/Progress.h"

namespace harley::ui {

/// Receives the pass lines of a refinement or an adaptation, on the worker (PassRelay forwards them).
using PassSink = std::function<void(const RefinementPass&)>;

/// Triangulates the input (a point cloud or curves with interior points).
MeshOutcome triangulateSnapshot(const PointInput& input, pipeline::TriangulateRequest request);
/// Refines the snapshot's domain by a shape measure and, given `size`, to the size field it stands for
/// (built here, on the worker, over the snapshot's domain, as harley builds it: a bad part throws
/// ImpossibleRequest naming the option); a solution's new vertices take interpolated values. Cancel keeps
/// the mesh so far.
MeshOutcome refineSnapshot(const DocumentCopy& current, RefinementOptions options, ProgressObserver& observer,
                           PassSink onPass, const std::optional<SizeSpec>& size = std::nullopt);
/// Smooths the snapshot's mesh; a solution is interpolated again at the moved vertices.
MeshOutcome smoothSnapshot(const DocumentCopy& current, SmoothingOptions options, ProgressObserver& observer);
/// One adaptation cycle on the snapshot (which has a solution), with smoothing after it when asked.
AdaptOutcome adaptSnapshot(const DocumentCopy& current, AdaptationOptions options,
                           const std::optional<SmoothingOptions>& smoothing, ProgressObserver& observer,
                           PassSink onPass);

}  // namespace harley::ui
