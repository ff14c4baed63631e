#pragma once
/// \file SizeField.h
/// What refinement reads of a size field: the wanted edge length h(x, y), and the length of an edge measured
/// in it. The isotropic field answers with a metric h^-2 I; an anisotropic metric (m11, m12, m22 per point)
/// can take its place by answering metricAt with its own tensor: the size measure (refine/SizeMeasure.h)
/// measures edges only through metricAt, so the loop and the measure stay as they are.

#include <cmath>

#include "geometry/Point.h"

namespace harley {

/// A symmetric positive definite 2x2 tensor: the length of a vector d in it is sqrt(d^T M d).
struct LocalMetric {
  double m11 = 1.0, m12 = 0.0, m22 = 1.0;
  double length(double dx, double dy) const {
    return std::sqrt(m11 * dx * dx + 2.0 * m12 * dx * dy + m22 * dy * dy);
  }
};

class SizeField {
 public:
  virtual ~SizeField() = default;
  /// The wanted edge length at p (> 0 everywhere).
  virtual double sizeAt(const Point2& p) const = 0;
  /// The metric at p in which a wanted edge has length 1: h(p)^-2 I for an isotropic field.
  virtual LocalMetric metricAt(const Point2& p) const {
    const double h = sizeAt(p);
    const double m = 1.0 / (h * h);
    return {m, 0.0, m};
  }
};

}  // namespace harley
