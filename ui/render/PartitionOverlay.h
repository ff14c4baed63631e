#pragma once
/// \file PartitionOverlay.h
/// What the mesh view draws of a partition over the cells (the cells' colours by part and the Fiedler
/// vector go through the one field display, model/Fields.h): the part boundaries as thick lines, and the
/// communication graph (each part's centroid, centroids of parts that exchange joined, each exchange
/// coloured by its communication cycle). Each can be switched on and off.

#include <vtkSmartPointer.h>

#include <array>
#include <cstdint>
#include <vector>

#include "model/Document.h"

class vtkActor;
class vtkRenderer;

namespace harley::ui {

class PartitionOverlay {
 public:
  /// The part boundaries' colour, and the communication graph's centroid markers'.
  static constexpr double kBoundaryColour[3] = {0.0, 0.0, 0.0};
  static constexpr double kCentroidColour[3] = {1.0, 1.0, 1.0};

  explicit PartitionOverlay(vtkRenderer* renderer);
  ~PartitionOverlay();
  PartitionOverlay(const PartitionOverlay&) = delete;
  PartitionOverlay& operator=(const PartitionOverlay&) = delete;

  /// Rebuilds from the snapshot's partition (nothing is drawn without one). The caller renders.
  void show(const DocumentView& snapshot);
  void setBoundariesVisible(bool on);
  void setCommunicationVisible(bool on);
  bool boundariesVisible() const { return boundariesOn_; }
  bool communicationVisible() const { return communicationOn_; }

  /// Mesh edges drawn as part boundaries now (0 when hidden or without a partition).
  long long boundarySegmentCount() const;
  /// Exchanges drawn now, and the colour of each in the communication graph's order.
  long long communicationEdgeCount() const;
  const std::vector<std::array<double, 3>>& communicationColours() const { return exchangeColours_; }
  /// The colour of communication cycle `cycle` (0-based): distinct per cycle, darker than the parts'.
  static std::array<double, 3> cycleColour(std::uint32_t cycle);

 private:
  void applyVisibility();

  vtkRenderer* renderer_;
  vtkSmartPointer<vtkActor> boundaries_, communication_, centroids_;
  std::vector<std::array<double, 3>> exchangeColours_;
  long long boundarySegments_ = 0, exchanges_ = 0;
  bool boundariesOn_ = true;
  bool communicationOn_ = false;
};

}  // namespace harley::ui
