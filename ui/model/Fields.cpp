#include "model/Fields.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/PartitionState.h"

namespace harley::ui {

namespace {

// The colour bar is narrow: short titles.
const char* shortQualityTitle(CellMeasure m) {
  switch (m) {
    case CellMeasure::MinAngle:
      return "Min angle";
    case CellMeasure::MaxAngle:
      return "Max angle";
    case CellMeasure::AspectRatio:
      return "Aspect ratio";
    case CellMeasure::Area:
      return "Area";
  }
  return "";
}

const char* qualityKey(CellMeasure m) {
  switch (m) {
    case CellMeasure::MinAngle:
      return "min-angle";
    case CellMeasure::MaxAngle:
      return "max-angle";
    case CellMeasure::AspectRatio:
      return "aspect-ratio";
    case CellMeasure::Area:
      return "area";
  }
  return "";
}

// The range over the cells (a point field: over their corners), then the colour range from it.
void setRanges(const Mesh& mesh, MeshField& field, double clipAbove) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const auto take = [&](double x) {
    if (!std::isfinite(x)) return;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  };
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    if (field.location == MeshField::Location::Cell) {
      if (t < field.values.size()) take(field.values[t]);
    } else {
      for (VertexId v : mesh.triangle(t).v)
        if (v < field.values.size()) take(field.values[v]);
    }
  }
  if (lo > hi) lo = hi = 0.0;  // no cells, or nothing finite
  field.min = lo;
  field.max = hi;
  field.colourMin = lo;
  field.colourMax = std::min(hi, std::max(clipAbove, lo));
  if (!(field.colourMax > field.colourMin)) field.colourMax = field.colourMin + 1.0;
}

std::optional<MeshField> flowField(const DocumentView& snapshot, FlowScalar f) {
  const SolutionState& s = *snapshot.solution;
  if (s.values.size() != snapshot.mesh->vertexCount()) return std::nullopt;  // never made so; never shown so
  MeshField field;
  field.location = MeshField::Location::Point;
  field.name = flowScalarKey(f);
  field.title = QString::fromUtf8(flowScalarTitle(f));
  field.values.reserve(s.values.size());
  for (const Conserved& u : s.values) field.values.push_back(flowScalar(f, u, s.gamma));
  setRanges(*snapshot.mesh, field, std::numeric_limits<double>::infinity());
  return field;
}

// The parts, coloured so that neighbouring parts differ.
std::optional<MeshField> partField(const DocumentView& snapshot) {
  const PartitionState& p = *snapshot.partition;
  MeshField field;
  field.name = "part";
  field.title = QStringLiteral("Part");
  field.categorical = true;
  field.values.assign(snapshot.mesh->triangleSlotCount(), 0.0);
  for (TriangleId t = 0; t < field.values.size() && t < p.partOfSlot.size(); ++t)
    if (p.partOfSlot[t] != kNoId) field.values[t] = p.partOfSlot[t];
  const std::vector<std::array<double, 3>> palette = categoricalPalette(p.paletteSize);
  for (const std::uint32_t c : p.colourOfPart) field.categoryColours.push_back(palette[c]);
  setRanges(*snapshot.mesh, field, std::numeric_limits<double>::infinity());
  return field;
}

std::optional<MeshField> fiedlerField(const DocumentView& snapshot, int bisection) {
  const PartitionState& p = *snapshot.partition;
  if (bisection < 0) return std::nullopt;
  MeshField field;
  field.location = MeshField::Location::Point;
  field.values = fiedlerAtVertices(*snapshot.mesh, p, std::size_t(bisection));
  if (field.values.empty()) return std::nullopt;
  field.name = "fiedler";
  field.title = QStringLiteral("Fiedler %1").arg(bisection);
  field.dashBelow = p.result.bisections[std::size_t(bisection)].fiedlerSplit;
  setRanges(*snapshot.mesh, field, std::numeric_limits<double>::infinity());
  return field;
}

}  // namespace

// h at every mesh vertex (the box corners' too: a point field's range is over the cells' corners).
static std::optional<MeshField> sizeFieldOn(const DocumentView& snapshot, const SizeField* size) {
  if (!size) return std::nullopt;
  const Mesh& mesh = *snapshot.mesh;
  MeshField field;
  field.location = MeshField::Location::Point;
  field.name = "size";
  field.title = QStringLiteral("Size h");
  field.values.resize(mesh.vertexCount());
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) field.values[v] = size->sizeAt(mesh.point(v));
  setRanges(mesh, field, std::numeric_limits<double>::infinity());
  return field;
}

std::optional<MeshField> evaluateField(const DocumentView& snapshot, const ColourBy& choice) {
  if (!snapshot.mesh || choice.kind == ColourBy::Kind::Uniform) return std::nullopt;
  if (choice.needsSolution() && !snapshot.solution) return std::nullopt;
  if ((choice.kind == ColourBy::Kind::Part || choice.kind == ColourBy::Kind::Fiedler) && !snapshot.partition)
    return std::nullopt;
  const Mesh& mesh = *snapshot.mesh;
  switch (choice.kind) {
    case ColourBy::Kind::Uniform:
      return std::nullopt;
    case ColourBy::Kind::Quality: {
      MeshField field;
      field.name = qualityKey(choice.quality);
      field.title = QString::fromUtf8(shortQualityTitle(choice.quality));
      const std::vector<double> perCell = cellMeasure(mesh, choice.quality);
      field.values.assign(mesh.triangleSlotCount(), 0.0);
      std::size_t k = 0;
      for (TriangleId t = 0; t < mesh.triangleSlotCount() && k < perCell.size(); ++t)
        if (mesh.isCell(t)) field.values[t] = perCell[k++];
      // Aspect ratios of slivers run to millions; clip the colours at 10 so ordinary cells differ.
      setRanges(mesh, field,
                choice.quality == CellMeasure::AspectRatio ? 10.0 : std::numeric_limits<double>::infinity());
      return field;
    }
    case ColourBy::Kind::Flow:
      return flowField(snapshot, choice.flow);
    case ColourBy::Kind::Measure: {
      SolutionMeasureChoice m = choice.measure;
      m.gamma = snapshot.solution->gamma;
      MeshField field;
      field.name = "measure";
      field.title = QString::fromStdString(solutionMeasureTitle(m.ival));
      if (snapshot.solution->values.size() != mesh.vertexCount()) return std::nullopt;
      field.values = solutionCellMeasures(mesh, snapshot.solution->values, m);
      setRanges(mesh, field, std::numeric_limits<double>::infinity());
      return field;
    }
    case ColourBy::Kind::Part:
      return partField(snapshot);
    case ColourBy::Kind::Fiedler:
      return fiedlerField(snapshot, choice.bisection);
    case ColourBy::Kind::Size:
      return sizeFieldOn(snapshot, choice.sizeField.get());
  }
  return std::nullopt;
}

std::optional<MeshField> contourFieldFor(const DocumentView& snapshot, const ColourBy& choice) {
  if (choice.kind == ColourBy::Kind::Fiedler || choice.kind == ColourBy::Kind::Size)
    return evaluateField(snapshot, choice);
  if (!snapshot.mesh || !snapshot.solution) return std::nullopt;
  if (choice.kind == ColourBy::Kind::Flow) return flowField(snapshot, choice.flow);
  if (choice.kind == ColourBy::Kind::Measure) return flowField(snapshot, choice.measure.scalar());
  return std::nullopt;
}

std::vector<double> contourLevels(double min, double max, int levels) {
  std::vector<double> out;
  if (levels <= 0 || !(max > min)) return out;
  const double step = (max - min) / levels;
  for (int k = 0; k < levels; ++k) out.push_back(min + (k + 0.5) * step);
  return out;
}

std::vector<Conserved> valuesPerMeshVertex(std::span<const Conserved> gridValues, std::size_t meshVertices) {
  std::vector<Conserved> values(gridValues.begin(), gridValues.end());
  if (values.size() < meshVertices) values.resize(meshVertices, values.empty() ? Conserved{} : values[0]);
  return values;
}

std::array<double, 3> barycentric(const Point2& a, const Point2& b, const Point2& c, const Point2& p) {
  // Signed areas relative to p's corner triangles, over the whole (counter-clockwise, so positive).
  const auto cross = [](const Point2& o, const Point2& u, const Point2& w) {
    return (u.x - o.x) * (w.y - o.y) - (u.y - o.y) * (w.x - o.x);
  };
  const double whole = cross(a, b, c);
  if (whole == 0.0) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
  const double wa = cross(p, b, c) / whole;
  const double wb = cross(a, p, c) / whole;
  return {wa, wb, 1.0 - wa - wb};
}

}  // namespace harley::ui
