#pragma once
/// \file OperationSettings.h
/// The settings of each operation of the studio, one plain struct per operation (triangulate, refine,
/// smooth, adapt, partition), held together by the window's OperationSettings. It is the one store of
/// these choices: the panels bind to it (an edit of a panel's control writes it; a change of it updates
/// the panel), the commands read their defaults from it and write the arguments they were given into it,
/// and the operations (MainWindow::start...) read their options from it. It travels as JSON: in the
/// settings file between sessions (model/Settings.h) and in the autosave's manifest (model/Autosave.h), so
/// a restored session goes on with the choices it had.

#include <QJsonObject>
#include <QObject>
#include <cstddef>
#include <optional>
#include <vector>

#include "model/LayerSettings.h"
#include "model/PartitionState.h"
#include "model/SizeSettings.h"
#include "refine/Refinement.h"
#include "refine/Smoothing.h"
#include "solution/Adaptation.h"
#include "triangulate/Triangulation.h"

namespace harley::ui {

struct TriangulateSettings {
  SwapCriterion criterion = SwapCriterion::MaxMin;
  InsertionOrder order = InsertionOrder::Spatial;
  bool operator==(const TriangulateSettings&) const = default;
};

struct RefineSettings {
  ShapeMeasure measure = ShapeMeasure::AspectRatio;
  double target = 1.6;          ///< 0: none (the cell limit only)
  std::size_t maxCells = 5000;  ///< 0: no limit
  /// The swapping after each insertion: the mesh's own (the window sets it whenever the mesh changes).
  SwapCriterion criterion = SwapCriterion::MaxMin;
  /// Where new boundary points go: every curve straight, or per curve (outer last), and the corner angle.
  bool straightBoundary = false;
  std::vector<CurveBoundary> curveBoundary;
  double cornerAngle = kDefaultCornerAngle;
  /// The engine's options (without observer and pass callback).
  RefinementOptions options() const;
  bool operator==(const RefineSettings&) const = default;
};

struct SmoothSettings {
  double coefficient = 0.5;  ///< in [0, 1]
  int iterations = 3;        ///< 1..1000
  SmoothingOptions options() const;
  bool operator==(const SmoothSettings&) const = default;
};

struct AdaptSettings {
  int measure = 6;  ///< the manual's IVAL, 1..10 (6: density divided difference, its default)
  double power = 0.0;
  double maxError = 0.0;  ///< 0: none (the cell limit only)
  std::size_t maxCells = 10'000;
  SwapCriterion criterion = SwapCriterion::MaxMin;
  bool smoothAfter = false;  ///< smoothing after each cycle, with the two below
  double smoothCoefficient = 0.9;
  int smoothIterations = 3;
  /// The measure and its power (gamma is the solution's, set by the caller).
  SolutionMeasureChoice measureChoice() const;
  /// The engine's options (gamma and the rest as the caller sets them).
  AdaptationOptions options() const;
  /// Smoothing after each cycle: nullopt when off.
  std::optional<SmoothingOptions> smoothing() const;
  bool operator==(const AdaptSettings&) const = default;
};

struct PartitionSettings {
  int dimension = 2;
  PartitionMethod method = PartitionMethod::CoordinateBisection;
  PartitionBalance balance = PartitionBalance::Cells;
  bool refineCut = false;
  /// Each method's own choice (harley's --coordinate-axis, --cm-split, --metis-scheme).
  CoordinateAxis axis = CoordinateAxis::Alternate;
  CuthillMcKeeSplit cuthillMcKeeSplit = CuthillMcKeeSplit::Median;
  MetisScheme metisScheme = MetisScheme::RecursiveBisection;
  SpectralSolver spectralSolver = SpectralSolver::Multilevel;  ///< harley's --spectral multilevel|exact
  /// The communication cost model: alpha per message, beta per shared vertex.
  double alpha = 1.0;
  double beta = 0.01;
  PartitionRequest request() const;
  void setRequest(const PartitionRequest& request);
  bool operator==(const PartitionSettings&) const = default;
};

/// Each operation's settings as JSON objects (unknown or missing keys keep the defaults; values outside
/// their range are clamped to it, an unknown word keeps the default).
/// The words of the partition methods' own choices, as harley's flags and the partition command take them
/// (alternate|longer, median|level-set, recursive|kway); nullopt for another word.
QString partitionChoiceWord(CoordinateAxis axis);
QString partitionChoiceWord(CuthillMcKeeSplit split);
QString partitionChoiceWord(MetisScheme scheme);
QString partitionChoiceWord(SpectralSolver solver);
std::optional<CoordinateAxis> coordinateAxisNamed(const QString& word);
std::optional<CuthillMcKeeSplit> cuthillMcKeeSplitNamed(const QString& word);
std::optional<MetisScheme> metisSchemeNamed(const QString& word);
std::optional<SpectralSolver> spectralSolverNamed(const QString& word);

QJsonObject toJson(const TriangulateSettings& s);
QJsonObject toJson(const RefineSettings& s);
QJsonObject toJson(const SmoothSettings& s);
QJsonObject toJson(const AdaptSettings& s);
QJsonObject toJson(const PartitionSettings& s);
TriangulateSettings triangulateSettingsFrom(const QJsonObject& o);
RefineSettings refineSettingsFrom(const QJsonObject& o);
SmoothSettings smoothSettingsFrom(const QJsonObject& o);
AdaptSettings adaptSettingsFrom(const QJsonObject& o);
PartitionSettings partitionSettingsFrom(const QJsonObject& o);

/// The window's one store of the operations' settings. A setter that changes something emits that
/// operation's signal and changed(); setting the same values again emits nothing.
class OperationSettings : public QObject {
  Q_OBJECT
 public:
  explicit OperationSettings(QObject* parent = nullptr) : QObject(parent) {}

  const TriangulateSettings& triangulate() const { return triangulate_; }
  const RefineSettings& refine() const { return refine_; }
  const SmoothSettings& smooth() const { return smooth_; }
  const AdaptSettings& adapt() const { return adapt_; }
  const PartitionSettings& partition() const { return partition_; }
  const SizeSettings& size() const { return size_; }
  const LayerSettings& layers() const { return layers_; }
  void setTriangulate(const TriangulateSettings& s);
  void setRefine(const RefineSettings& s);
  void setSmooth(const SmoothSettings& s);
  void setAdapt(const AdaptSettings& s);
  void setPartition(const PartitionSettings& s);
  void setSize(const SizeSettings& s);
  void setLayers(const LayerSettings& s);

  /// {"triangulate": {...}, "refine": {...}, "smooth": {...}, "adapt": {...}, "partition": {...},
  /// "size": {...}, "layers": {...}}.
  QJsonObject toJson() const;
  /// Sets every operation's settings from such an object (a missing operation gets its defaults).
  void setFromJson(const QJsonObject& o);

 signals:
  void triangulateChanged();
  void refineChanged();
  void smoothChanged();
  void adaptChanged();
  void partitionChanged();
  void sizeChanged();
  void layersChanged();
  void changed();

 private:
  TriangulateSettings triangulate_;
  RefineSettings refine_;
  SmoothSettings smooth_;
  AdaptSettings adapt_;
  PartitionSettings partition_;
  SizeSettings size_;
  LayerSettings layers_;
};

}  // namespace harley::ui
