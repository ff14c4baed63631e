#include "model/LayerOperation.h"

#include <QObject>

#include "layers/LayerPlan.h"
#include "model/LayerState.h"
#include "size/BuildSizeField.h"
#include "util/Errors.h"

namespace harley::ui {

MeshOutcome growLayersSnapshot(const DocumentCopy& current, const pipeline::BoundaryLayerRequest& request,
                               const std::optional<SizeSpec>& size, ProgressObserver& observer) {
  Domain domain = current.domain;
  observer.progress(kLayerPlanStage, 0, 0);
  std::shared_ptr<const GradedSizeField> field;
  if (size && !size->empty()) field = buildSizeField(*size, domain);
  if (observer.cancelRequested()) throw OperationCancelled();
  // The growth reports its planning's rounds and its points and cells, and stops at a Cancel.
  const pipeline::BoundaryLayerOutcome grown =
      pipeline::growBoundaryLayers(domain, request, field.get(), &observer);
  auto layers = std::make_shared<LayerState>();
  layers->cells = grown.cells;
  layers->firstHeight = grown.firstHeight;
  layers->walls = grown.walls;
  layers->statistics = grown.statistics;
  DocumentCopy snapshot;
  snapshot.domain = std::move(domain);
  snapshot.state = current.state;
  snapshot.state.gridPointCount = 0;  // no longer the grid file as read
  snapshot.state.partition.reset();
  snapshot.state.criterion = request.outerCriterion;
  snapshot.state.layers = std::move(layers);
  std::size_t points = 0;
  for (const pipeline::WallLayerSummary& w : grown.walls) points += w.points;
  snapshot.state.note = QObject::tr("%1 layer points on %2 walls, first height %3")
                            .arg(points)
                            .arg(grown.walls.size())
                            .arg(grown.firstHeight, 0, 'e', 3);
  return MeshOutcome{std::move(snapshot)};
}

}  // namespace harley::ui
