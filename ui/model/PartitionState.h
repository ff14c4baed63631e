#pragma once
/// \file PartitionState.h
/// A partition of a snapshot's mesh (manual Case 5) as the studio holds it: what was asked, the engine's
/// PartitionResult (parts per cell, per-bisection Fiedler vectors), the communication graph with its
/// schedule, and what the views and the Partition panel need from them (parts per triangle slot, a colour
/// per part such that neighbouring parts differ, per-part rows). Immutable once made and shared by the
/// snapshots, like SolutionState: partitioning is one undo step, and a snapshot whose mesh is not the one
/// the partition was made on never keeps it (Document::setMesh drops it).

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "domain/DomainTriangulation.h"
#include "io/Grid.h"
#include "mesh/Mesh.h"
#include "partition/CommunicationGraph.h"
#include "partition/Partition.h"
#include "util/Progress.h"

namespace harley::ui {

/// What the user asks of a partitioning (the Partition panel, batch mode and console commands).
struct PartitionRequest {
  int dimension = 2;  ///< 2^dimension parts, 0..kMaxPartitionDimension
  PartitionMethod method = PartitionMethod::CoordinateBisection;
  PartitionBalance balance = PartitionBalance::Cells;
  bool refineCut = false;  ///< ignored by METIS, which refines its own cuts
  /// The method's own choices (harley's --coordinate-axis, --cm-split, --metis-scheme): each is used by its
  /// method only.
  CoordinateAxis axis = CoordinateAxis::Alternate;
  CuthillMcKeeSplit cuthillMcKeeSplit = CuthillMcKeeSplit::Median;
  MetisScheme metisScheme = MetisScheme::RecursiveBisection;
  SpectralSolver spectralSolver = SpectralSolver::Multilevel;  ///< harley's --spectral
  bool operator==(const PartitionRequest&) const = default;
};

/// The method named as the CLI names it: 1|coordinate, 2|cuthill-mckee, 3|spectral, 4|metis.
std::optional<PartitionMethod> partitionMethodNamed(const std::string& name);
/// The method's name for titles and the status bar ("Spectral").
const char* partitionMethodTitle(PartitionMethod method);

/// One row of the Partition panel's table.
struct PartRow {
  std::uint32_t cells = 0;
  /// Vertices of the part's cells that cells of another part share too.
  std::uint32_t interfaceVertices = 0;
  /// The parts it exchanges with, ascending, and the message length (shared vertices) of each.
  std::vector<std::uint32_t> neighbours;
  std::vector<std::uint32_t> messageLengths;
};

struct PartitionState {
  PartitionRequest request;
  /// Parts in grid cell order, bisections with their Fiedler vectors (spectral), cut and balance.
  PartitionResult result;
  CommunicationGraph communication;
  /// The grid that was partitioned (gridFromDomain of the snapshot, or gridFromMesh of a point cloud), for
  /// the part file, the .vtu and the .pvtu; its cells are the mesh's cells in slot order.
  Grid grid;
  /// For a domain: the mesh vertex of each grid point (empty for a point cloud).
  std::vector<VertexId> meshVertexOfGridPoint;
  /// Grid cell -> triangle slot, and triangle slot -> part (kNoId for slots that are no cell).
  std::vector<TriangleId> slotOfCell;
  std::vector<std::uint32_t> partOfSlot;
  /// A palette index per part: parts sharing a mesh vertex (an edge included) never share one.
  std::vector<std::uint32_t> colourOfPart;
  std::uint32_t paletteSize = 0;
  std::vector<PartRow> rows;
};

/// Partitions the snapshot's mesh (its cells in slot order, as its grid file numbers them), keeping every
/// spectral bisection's Fiedler vector. Throws std::invalid_argument for an impossible request (more parts
/// than cells, a dimension outside 0..12), OperationCancelled when the observer asks.
PartitionState partitionMesh(const Domain& domain, const PartitionRequest& request,
                             ProgressObserver* observer);

/// A greedy colouring of the parts' adjacency (`exchanges`: pairs sharing a vertex), parts taken by falling
/// degree: a colour per part, no two adjacent parts alike, at most max degree + 1 colours. Returns the count.
std::uint32_t colourParts(std::uint32_t partCount, std::span<const Exchange> exchanges,
                          std::vector<std::uint32_t>& colourOfPart);

/// `count` clearly distinct colours (RGB in 0..1): a fixed set of well-separated ones first, then hues
/// spread by the golden ratio at alternating saturation and value.
std::vector<std::array<double, 3>> categoricalPalette(std::uint32_t count);

/// The Fiedler vector of bisection `node` at the mesh's vertices: each vertex takes the mean of the entries
/// of the bisection's cells round it; NaN for a vertex of none of them. Empty when the bisection kept no
/// vector (not spectral, or split by its components alone).
std::vector<double> fiedlerAtVertices(const Mesh& mesh, const PartitionState& state, std::size_t node);

}  // namespace harley::ui
