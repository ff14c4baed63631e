#pragma once
/// \file Fields.h
/// The studio's one field-display mechanism, on the model side (no VTK, no widgets): what the user chose to
/// colour the mesh by (ColourBy), and the field that choice gives on a snapshot (MeshField: a value per cell
/// or per vertex, with its title and range), which the view draws as colours, a colour bar and contour
/// lines. Cell-quality measures, the flow solution's scalars and the refinement measures all go through it;
/// categorical per-cell labels (the partitions of a later issue) are a MeshField too.

#include <QString>
#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "model/Document.h"
#include "quality/CellQuality.h"
#include "size/SizeField.h"
#include "solution/FlowState.h"
#include "solution/SolutionMeasures.h"

namespace harley::ui {

/// What colours the mesh.
struct ColourBy {
  enum class Kind {
    Uniform,  ///< one colour
    Quality,  ///< a cell-quality measure (per cell)
    Flow,     ///< a scalar of the flow solution (per vertex, colours interpolated across cells)
    Measure,  ///< a solution refinement measure (per cell)
    Part,     ///< the partition's parts (per cell, categorical; model/PartitionState.h)
    Fiedler,  ///< the Fiedler vector of one spectral bisection (per vertex, with its median dashed)
    Size,     ///< the size field h (issue 19) at the mesh's vertices, before refining to it
  };
  Kind kind = Kind::Uniform;
  CellMeasure quality = CellMeasure::MinAngle;
  FlowScalar flow = FlowScalar::Density;
  /// For Measure: which of the ten and its power (gamma is the solution's own).
  SolutionMeasureChoice measure;
  /// For Fiedler: the bisection, breadth-first (0 splits the whole mesh; see BisectionRecord).
  int bisection = 0;
  /// For Size: the field built from the size settings over the document's domain (DisplaySettings holds
  /// it, the window keeps it current: MainWindowSize.cpp); null until it is built, and then nothing is
  /// drawn.
  std::shared_ptr<const SizeField> sizeField;

  static ColourBy uniform() { return {}; }
  static ColourBy byQuality(CellMeasure m) {
    ColourBy c;
    c.kind = Kind::Quality;
    c.quality = m;
    return c;
  }
  static ColourBy byFlow(FlowScalar f) {
    ColourBy c;
    c.kind = Kind::Flow;
    c.flow = f;
    return c;
  }
  static ColourBy byMeasure(SolutionMeasureChoice m) {
    ColourBy c;
    c.kind = Kind::Measure;
    c.measure = m;
    return c;
  }
  static ColourBy byPart() {
    ColourBy c;
    c.kind = Kind::Part;
    return c;
  }
  static ColourBy bySize() {
    ColourBy c;
    c.kind = Kind::Size;
    return c;
  }
  static ColourBy byFiedler(int bisection) {
    ColourBy c;
    c.kind = Kind::Fiedler;
    c.bisection = bisection;
    return c;
  }
  /// Whether it needs a flow solution.
  bool needsSolution() const { return kind == Kind::Flow || kind == Kind::Measure; }
};

/// One field over a mesh, as the view draws it.
struct MeshField {
  enum class Location {
    Cell,   ///< one value per triangle SLOT (entries of slots that are not cells are ignored)
    Point,  ///< one value per mesh vertex id
  };
  Location location = Location::Cell;
  std::vector<double> values;
  /// The data array's name (also the .vtu's), and the quantity's name for the colour bar and the pick text.
  std::string name;
  QString title;
  /// The values' range over the cells (for a point field: over the cells' corners only, so vertices of no
  /// cell never stretch it).
  double min = 0.0, max = 0.0;
  /// The colour map's range: the values' range, clipped where a measure runs away (aspect ratios of slivers
  /// reach millions), and widened to a unit interval when the field is constant.
  double colourMin = 0.0, colourMax = 1.0;
  /// Values are labels 0..n-1 shown in distinct colours (for partitions), not a colour ramp.
  bool categorical = false;
  /// For a categorical field: the colour (RGB in 0..1) of each label; empty: distinct hues chosen by the
  /// view.
  std::vector<std::array<double, 3>> categoryColours;
  /// Contour lines at levels below this value are drawn dashed (the Fiedler vector's median split, manual
  /// figure 2.2.4(c)); nullopt: all solid. Contours are drawn only in cells whose corners all have finite
  /// values.
  std::optional<double> dashBelow;
};

/// The field `choice` gives on `snapshot`: nullopt for Uniform, without a mesh, or when the choice needs a
/// solution the snapshot has not got.
std::optional<MeshField> evaluateField(const DocumentView& snapshot, const ColourBy& choice);

/// The per-vertex field contour lines are drawn of when the mesh is coloured by `choice`: the flow scalar
/// itself, the scalar a refinement measure is taken of, the Fiedler vector, or the size field; nullopt for
/// the others.
std::optional<MeshField> contourFieldFor(const DocumentView& snapshot, const ColourBy& choice);

/// `levels` contour values spread evenly inside (min, max): the middles of `levels` equal bands, so no
/// level sits on an extreme, where the contour would be a point.
std::vector<double> contourLevels(double min, double max, int levels);

/// U per mesh vertex for a grid opened with domainFromGrid (mesh vertex i is grid point i, the box corners
/// follow): the grid's values, then a copy of the first for each vertex beyond the grid's.
std::vector<Conserved> valuesPerMeshVertex(std::span<const Conserved> gridValues, std::size_t meshVertices);

/// The barycentric coordinates of p in the triangle (a, b, c): weights of a, b and c summing to 1.
std::array<double, 3> barycentric(const Point2& a, const Point2& b, const Point2& c, const Point2& p);

}  // namespace harley::ui
