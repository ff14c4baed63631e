#include "solution/SolutionMeasures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "util/Errors.h"

namespace harley {

namespace {

constexpr FlowScalar kMeasureScalars[5] = {FlowScalar::Velocity, FlowScalar::Pressure, FlowScalar::Density,
                                           FlowScalar::Entropy, FlowScalar::StagnationEnthalpy};

}  // namespace

FlowScalar SolutionMeasureChoice::scalar() const { return kMeasureScalars[std::clamp((ival - 1) / 2, 0, 4)]; }

void SolutionMeasureChoice::validate() const {
  if (ival < 1 || ival > 10)
    throw ImpossibleRequest("the refinement measure number is 1..10, not " + std::to_string(ival));
  if (!(power >= 0.0 && power <= 1.0))
    throw ImpossibleRequest("the divided difference's power must be in [0,1], not " + std::to_string(power));
  if (!(gamma > 1.0) || !std::isfinite(gamma))
    throw ImpossibleRequest("gamma must be a number above 1, not " + std::to_string(gamma));
}

std::string solutionMeasureTitle(int ival) {
  static const char* const kScalarNames[5] = {"Velocity", "Pressure", "Density", "Entropy", "Stag Enthalpy"};
  if (ival < 1 || ival > 10) return "unknown measure";
  return std::string(kScalarNames[(ival - 1) / 2]) +
         (ival % 2 == 1 ? " Sobolev measure" : " Divided Difference");
}

double solutionMeasure(const SolutionMeasureChoice& choice, const Point2& a, const Point2& b, const Point2& c,
                       double fa, double fb, double fc) {
  const double bx = b.x - a.x, by = b.y - a.y, cx = c.x - a.x, cy = c.y - a.y;
  const double twiceArea = bx * cy - by * cx;
  if (!(twiceArea > 0.0)) return std::numeric_limits<double>::infinity();
  const double area = 0.5 * twiceArea;
  const double db = fb - fa, dc = fc - fa;
  if (choice.sobolev()) {
    // The gradient of the linear interpolant: solve [b-a; c-a] g = (db, dc).
    const double gx = (db * cy - dc * by) / twiceArea;
    const double gy = (dc * bx - db * cx) / twiceArea;
    return (gx * gx + gy * gy) * area;
  }
  const double jump = std::max({std::abs(db), std::abs(dc), std::abs(fc - fb)});
  if (choice.power == 0.0) return jump;
  if (choice.power == 1.0) return jump * std::sqrt(area);
  if (choice.power == 0.5) return jump * std::sqrt(std::sqrt(area));
  return jump * std::pow(area, 0.5 * choice.power);
}

std::vector<double> solutionCellMeasures(const Mesh& mesh, std::span<const Conserved> values,
                                         const SolutionMeasureChoice& choice) {
  std::vector<double> scalars(values.size());
  const FlowScalar f = choice.scalar();
  for (std::size_t v = 0; v < values.size(); ++v) scalars[v] = flowScalar(f, values[v], choice.gamma);
  std::vector<double> measures(mesh.triangleSlotCount(), 0.0);
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    const Triangle& T = mesh.triangle(t);
    measures[t] = solutionMeasure(choice, mesh.point(T.v[0]), mesh.point(T.v[1]), mesh.point(T.v[2]),
                                  scalars[T.v[0]], scalars[T.v[1]], scalars[T.v[2]]);
  }
  return measures;
}

double maximumSolutionMeasure(const Mesh& mesh, std::span<const Conserved> values,
                              const SolutionMeasureChoice& choice) {
  const std::vector<double> m = solutionCellMeasures(mesh, values, choice);
  return m.empty() ? 0.0 : *std::max_element(m.begin(), m.end());
}

bool solutionMeasureAtRoundingLevel(const Mesh& mesh, std::span<const Conserved> values,
                                    const SolutionMeasureChoice& choice, double relative) {
  const FlowScalar f = choice.scalar();
  double scale = 0.0, largestArea = 0.0, largest = 0.0;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    const Triangle& T = mesh.triangle(t);
    const Point2 &a = mesh.point(T.v[0]), &b = mesh.point(T.v[1]), &c = mesh.point(T.v[2]);
    const double fa = flowScalar(f, values[T.v[0]], choice.gamma),
                 fb = flowScalar(f, values[T.v[1]], choice.gamma),
                 fc = flowScalar(f, values[T.v[2]], choice.gamma);
    scale = std::max({scale, std::abs(fa), std::abs(fb), std::abs(fc)});
    largestArea = std::max(largestArea, 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)));
    largest = std::max(largest, solutionMeasure(choice, a, b, c, fa, fb, fc));
  }
  // The entropy is a logarithm: its rounding is absolute (relative rounding of p / rho^gamma), about 1e-16
  // however small s itself is, so its scale is at least 1.
  if (f == FlowScalar::Entropy) scale = std::max(scale, 1.0);
  const double jump = relative * (scale > 0.0 ? scale : 1.0);
  const double noise = choice.sobolev() ? jump * jump : jump * std::pow(std::sqrt(largestArea), choice.power);
  return largest <= noise;
}

double SolutionRefinementMeasure::badness(const Mesh& mesh, TriangleId t) const {
  const Triangle& T = mesh.triangle(t);
  return solutionMeasure(choice_, mesh.point(T.v[0]), mesh.point(T.v[1]), mesh.point(T.v[2]),
                         scalars_[T.v[0]], scalars_[T.v[1]], scalars_[T.v[2]]);
}

double SolutionRefinementMeasure::threshold() const {
  return maxError_ > 0.0 ? maxError_ : -std::numeric_limits<double>::infinity();
}

void SolutionRefinementMeasure::validate() const {
  choice_.validate();
  if (!(maxError_ >= 0.0) || !std::isfinite(maxError_))
    throw ImpossibleRequest("the maximum error must be a number >= 0");
}

}  // namespace harley
