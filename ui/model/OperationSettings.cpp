#include "model/OperationSettings.h"

#include <QJsonArray>
#include <algorithm>
#include <cmath>

namespace harley::ui {

namespace {

// The value `word` names (words[k] names values[k]), or nullopt.
template <class E, std::size_t N>
std::optional<E> named(const QString& word, const char* const (&words)[N], const E (&values)[N]) {
  for (std::size_t k = 0; k < N; ++k)
    if (word == QLatin1String(words[k])) return values[k];
  return std::nullopt;
}

// The value `word` names, or the fallback for a missing or unknown word.
template <class E, std::size_t N>
E valueNamed(const QString& word, const char* const (&words)[N], const E (&values)[N], E fallback) {
  return named(word, words, values).value_or(fallback);
}

template <class E, std::size_t N>
E wordOf(const QJsonObject& o, const char* key, const char* const (&words)[N], const E (&values)[N],
         E fallback) {
  return valueNamed(o.value(key).toString(), words, values, fallback);
}

template <class E, std::size_t N>
QString wordFor(E value, const char* const (&words)[N], const E (&values)[N]) {
  for (std::size_t k = 0; k < N; ++k)
    if (values[k] == value) return QLatin1String(words[k]);
  return QLatin1String(words[0]);
}

double realOf(const QJsonObject& o, const char* key, double fallback, double low, double high) {
  const double v = o.value(key).toDouble(fallback);
  return std::isfinite(v) ? std::clamp(v, low, high) : fallback;
}

qint64 wholeOf(const QJsonObject& o, const char* key, qint64 fallback, qint64 low, qint64 high) {
  const QJsonValue v = o.value(key);
  return v.isDouble() ? std::clamp<qint64>(v.toInteger(fallback), low, high) : fallback;
}

constexpr const char* kCriterionWords[] = {"maxmin", "minmax"};
constexpr SwapCriterion kCriteria[] = {SwapCriterion::MaxMin, SwapCriterion::MinMax};
constexpr const char* kOrderWords[] = {"spatial", "file"};
constexpr InsertionOrder kOrders[] = {InsertionOrder::Spatial, InsertionOrder::File};
constexpr const char* kShapeWords[] = {"aspect-ratio", "min-angle"};
constexpr ShapeMeasure kShapes[] = {ShapeMeasure::AspectRatio, ShapeMeasure::MinAngle};
constexpr const char* kBoundaryWords[] = {"auto", "straight", "smooth"};
constexpr CurveBoundary kBoundaries[] = {CurveBoundary::Auto, CurveBoundary::Straight, CurveBoundary::Smooth};
constexpr const char* kMethodWords[] = {"coordinate", "cuthill-mckee", "spectral", "metis"};
constexpr PartitionMethod kMethods[] = {PartitionMethod::CoordinateBisection, PartitionMethod::CuthillMcKee,
                                        PartitionMethod::Spectral, PartitionMethod::Metis};
constexpr const char* kBalanceWords[] = {"cells", "edges"};
constexpr PartitionBalance kBalances[] = {PartitionBalance::Cells, PartitionBalance::Edges};

constexpr const char* kAxisWords[] = {"alternate", "longer"};
constexpr CoordinateAxis kAxes[] = {CoordinateAxis::Alternate, CoordinateAxis::LongerExtent};
constexpr const char* kSplitWords[] = {"median", "level-set"};
constexpr CuthillMcKeeSplit kSplits[] = {CuthillMcKeeSplit::Median, CuthillMcKeeSplit::LevelSet};
constexpr const char* kSchemeWords[] = {"recursive", "kway"};
constexpr MetisScheme kSchemes[] = {MetisScheme::RecursiveBisection, MetisScheme::KWay};
constexpr const char* kSolverWords[] = {"multilevel", "exact"};
constexpr SpectralSolver kSolvers[] = {SpectralSolver::Multilevel, SpectralSolver::Exact};

constexpr qint64 kMaxCells = 100'000'000;  // the panels' spin boxes' range

}  // namespace

QString partitionChoiceWord(CoordinateAxis axis) { return wordFor(axis, kAxisWords, kAxes); }
QString partitionChoiceWord(CuthillMcKeeSplit split) { return wordFor(split, kSplitWords, kSplits); }
QString partitionChoiceWord(MetisScheme scheme) { return wordFor(scheme, kSchemeWords, kSchemes); }
QString partitionChoiceWord(SpectralSolver solver) { return wordFor(solver, kSolverWords, kSolvers); }
std::optional<SpectralSolver> spectralSolverNamed(const QString& word) {
  return named(word, kSolverWords, kSolvers);
}
std::optional<CoordinateAxis> coordinateAxisNamed(const QString& word) {
  return named(word, kAxisWords, kAxes);
}
std::optional<CuthillMcKeeSplit> cuthillMcKeeSplitNamed(const QString& word) {
  return named(word, kSplitWords, kSplits);
}
std::optional<MetisScheme> metisSchemeNamed(const QString& word) {
  return named(word, kSchemeWords, kSchemes);
}

RefinementOptions RefineSettings::options() const {
  RefinementOptions o;
  o.measure = measure;
  o.target = target;
  o.maxCells = maxCells;
  o.criterion = criterion;
  o.straightBoundary = straightBoundary;
  o.curveBoundary = curveBoundary;
  o.cornerAngle = cornerAngle;
  return o;
}

SmoothingOptions SmoothSettings::options() const {
  SmoothingOptions o;
  o.coefficient = coefficient;
  o.iterations = iterations;
  return o;
}

SolutionMeasureChoice AdaptSettings::measureChoice() const {
  SolutionMeasureChoice m;
  m.ival = measure;
  m.power = power;
  return m;
}

AdaptationOptions AdaptSettings::options() const {
  AdaptationOptions o;
  o.measure = measureChoice();
  o.maxError = maxError;
  o.maxCells = maxCells;
  o.criterion = criterion;
  return o;
}

std::optional<SmoothingOptions> AdaptSettings::smoothing() const {
  if (!smoothAfter) return std::nullopt;
  SmoothingOptions o;
  o.coefficient = smoothCoefficient;
  o.iterations = smoothIterations;
  return o;
}

PartitionRequest PartitionSettings::request() const {
  PartitionRequest r;
  r.dimension = dimension;
  r.method = method;
  r.balance = balance;
  r.refineCut = refineCut;
  r.axis = axis;
  r.cuthillMcKeeSplit = cuthillMcKeeSplit;
  r.metisScheme = metisScheme;
  r.spectralSolver = spectralSolver;
  return r;
}

void PartitionSettings::setRequest(const PartitionRequest& r) {
  dimension = r.dimension;
  method = r.method;
  balance = r.balance;
  refineCut = r.refineCut;
  axis = r.axis;
  cuthillMcKeeSplit = r.cuthillMcKeeSplit;
  metisScheme = r.metisScheme;
  spectralSolver = r.spectralSolver;
}

QJsonObject toJson(const TriangulateSettings& s) {
  return {{"criterion", wordFor(s.criterion, kCriterionWords, kCriteria)},
          {"order", wordFor(s.order, kOrderWords, kOrders)}};
}

QJsonObject toJson(const RefineSettings& s) {
  QJsonArray curves;
  for (const CurveBoundary b : s.curveBoundary) curves.append(wordFor(b, kBoundaryWords, kBoundaries));
  return {{"measure", wordFor(s.measure, kShapeWords, kShapes)},
          {"target", s.target},
          {"maxCells", qint64(s.maxCells)},
          {"criterion", wordFor(s.criterion, kCriterionWords, kCriteria)},
          {"straightBoundary", s.straightBoundary},
          {"curveBoundary", curves},
          {"cornerAngle", s.cornerAngle}};
}

QJsonObject toJson(const SmoothSettings& s) {
  return {{"coefficient", s.coefficient}, {"iterations", s.iterations}};
}

QJsonObject toJson(const AdaptSettings& s) {
  return {{"measure", s.measure},
          {"power", s.power},
          {"maxError", s.maxError},
          {"maxCells", qint64(s.maxCells)},
          {"criterion", wordFor(s.criterion, kCriterionWords, kCriteria)},
          {"smoothAfter", s.smoothAfter},
          {"smoothCoefficient", s.smoothCoefficient},
          {"smoothIterations", s.smoothIterations}};
}

QJsonObject toJson(const PartitionSettings& s) {
  return {{"dimension", s.dimension},
          {"type", wordFor(s.method, kMethodWords, kMethods)},
          {"balance", wordFor(s.balance, kBalanceWords, kBalances)},
          {"refineCut", s.refineCut},
          {"coordinateAxis", partitionChoiceWord(s.axis)},
          {"cmSplit", partitionChoiceWord(s.cuthillMcKeeSplit)},
          {"metisScheme", partitionChoiceWord(s.metisScheme)},
          {"spectral", partitionChoiceWord(s.spectralSolver)},
          {"alpha", s.alpha},
          {"beta", s.beta}};
}

TriangulateSettings triangulateSettingsFrom(const QJsonObject& o) {
  TriangulateSettings s;
  s.criterion = wordOf(o, "criterion", kCriterionWords, kCriteria, s.criterion);
  s.order = wordOf(o, "order", kOrderWords, kOrders, s.order);
  return s;
}

RefineSettings refineSettingsFrom(const QJsonObject& o) {
  RefineSettings s;
  s.measure = wordOf(o, "measure", kShapeWords, kShapes, s.measure);
  s.target = realOf(o, "target", s.target, 0.0, 1e6);
  s.maxCells = std::size_t(wholeOf(o, "maxCells", qint64(s.maxCells), 0, kMaxCells));
  s.criterion = wordOf(o, "criterion", kCriterionWords, kCriteria, s.criterion);
  s.straightBoundary = o.value("straightBoundary").toBool(s.straightBoundary);
  for (const QJsonValue& v : o.value("curveBoundary").toArray())
    s.curveBoundary.push_back(valueNamed(v.toString(), kBoundaryWords, kBoundaries, CurveBoundary::Auto));
  s.cornerAngle = realOf(o, "cornerAngle", s.cornerAngle, 0.0, 180.0);
  return s;
}

SmoothSettings smoothSettingsFrom(const QJsonObject& o) {
  SmoothSettings s;
  s.coefficient = realOf(o, "coefficient", s.coefficient, 0.0, 1.0);
  s.iterations = int(wholeOf(o, "iterations", s.iterations, 1, 1000));
  return s;
}

AdaptSettings adaptSettingsFrom(const QJsonObject& o) {
  AdaptSettings s;
  s.measure = int(wholeOf(o, "measure", s.measure, 1, 10));
  s.power = realOf(o, "power", s.power, 0.0, 1.0);
  s.maxError = realOf(o, "maxError", s.maxError, 0.0, 1e12);
  s.maxCells = std::size_t(wholeOf(o, "maxCells", qint64(s.maxCells), 0, kMaxCells));
  s.criterion = wordOf(o, "criterion", kCriterionWords, kCriteria, s.criterion);
  s.smoothAfter = o.value("smoothAfter").toBool(s.smoothAfter);
  s.smoothCoefficient = realOf(o, "smoothCoefficient", s.smoothCoefficient, 0.0, 1.0);
  s.smoothIterations = int(wholeOf(o, "smoothIterations", s.smoothIterations, 1, 1000));
  return s;
}

PartitionSettings partitionSettingsFrom(const QJsonObject& o) {
  PartitionSettings s;
  s.dimension = int(wholeOf(o, "dimension", s.dimension, 0, kMaxPartitionDimension));
  s.method = wordOf(o, "type", kMethodWords, kMethods, s.method);
  s.balance = wordOf(o, "balance", kBalanceWords, kBalances, s.balance);
  s.refineCut = o.value("refineCut").toBool(s.refineCut);
  s.axis = wordOf(o, "coordinateAxis", kAxisWords, kAxes, s.axis);
  s.cuthillMcKeeSplit = wordOf(o, "cmSplit", kSplitWords, kSplits, s.cuthillMcKeeSplit);
  s.metisScheme = wordOf(o, "metisScheme", kSchemeWords, kSchemes, s.metisScheme);
  s.spectralSolver = wordOf(o, "spectral", kSolverWords, kSolvers, s.spectralSolver);
  s.alpha = realOf(o, "alpha", s.alpha, 0.0, 1e9);
  s.beta = realOf(o, "beta", s.beta, 0.0, 1e9);
  return s;
}

namespace {

// Sets `field` to `value` and emits `signal` and changed() when it differs.
template <class T>
void assign(OperationSettings* owner, T& field, const T& value, void (OperationSettings::*signal)()) {
  if (field == value) return;
  field = value;
  emit(owner->*signal)();
  emit owner->changed();
}

}  // namespace

void OperationSettings::setTriangulate(const TriangulateSettings& s) {
  assign(this, triangulate_, s, &OperationSettings::triangulateChanged);
}

void OperationSettings::setRefine(const RefineSettings& s) {
  assign(this, refine_, s, &OperationSettings::refineChanged);
}

void OperationSettings::setSmooth(const SmoothSettings& s) {
  assign(this, smooth_, s, &OperationSettings::smoothChanged);
}

void OperationSettings::setAdapt(const AdaptSettings& s) {
  assign(this, adapt_, s, &OperationSettings::adaptChanged);
}

void OperationSettings::setPartition(const PartitionSettings& s) {
  assign(this, partition_, s, &OperationSettings::partitionChanged);
}

void OperationSettings::setSize(const SizeSettings& s) {
  assign(this, size_, s, &OperationSettings::sizeChanged);
}

void OperationSettings::setLayers(const LayerSettings& s) {
  assign(this, layers_, s, &OperationSettings::layersChanged);
}

QJsonObject OperationSettings::toJson() const {
  return {{"triangulate", ui::toJson(triangulate_)},
          {"refine", ui::toJson(refine_)},
          {"smooth", ui::toJson(smooth_)},
          {"adapt", ui::toJson(adapt_)},
          {"partition", ui::toJson(partition_)},
          {"size", ui::toJson(size_)},
          {"layers", ui::toJson(layers_)}};
}

void OperationSettings::setFromJson(const QJsonObject& o) {
  setTriangulate(triangulateSettingsFrom(o.value("triangulate").toObject()));
  setRefine(refineSettingsFrom(o.value("refine").toObject()));
  setSmooth(smoothSettingsFrom(o.value("smooth").toObject()));
  setAdapt(adaptSettingsFrom(o.value("adapt").toObject()));
  setPartition(partitionSettingsFrom(o.value("partition").toObject()));
  setSize(sizeSettingsFrom(o.value("size").toObject()));
  setLayers(layerSettingsFrom(o.value("layers").toObject()));
}

}  // namespace harley::ui
