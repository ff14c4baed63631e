#include "pipeline/AirfoilInput.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "domain/CurveValidation.h"
#include "util/Errors.h"

namespace harley::pipeline {

namespace {

struct Box {
  double xmin, ymin, xmax, ymax;
};

Box boundingBox(const std::vector<Point2>& points) {
  Box b{points[0].x, points[0].y, points[0].x, points[0].y};
  for (const Point2& p : points) {
    b.xmin = std::min(b.xmin, p.x);
    b.xmax = std::max(b.xmax, p.x);
    b.ymin = std::min(b.ymin, p.y);
    b.ymax = std::max(b.ymax, p.y);
  }
  return b;
}

Marker wallMarker(std::string name, MarkerKind kind) {
  Marker m;
  m.name = std::move(name);
  m.kind = kind;
  return m;
}

// A CurveError of the assembled input, about curve `e.curve()`, named by that element's own file.
[[noreturn]] void rethrowForElement(const CurveError& e, const PointInput& input,
                                    const std::vector<AirfoilElement>& elements) {
  std::string message = e.what();
  const std::string prefix =
      e.line() > 0 ? input.fileName + ":" + std::to_string(e.line()) + ": " : input.fileName + ": ";
  if (message.rfind(prefix, 0) == 0) message.erase(0, prefix.size());
  const std::string& file =
      e.curve() < elements.size() ? elements[e.curve()].fileName : elements.front().fileName;
  throw CurveError(file, e.curve() < elements.size() ? e.line() : 0, message, e.curve(), e.point());
}

}  // namespace

std::vector<Point2> farFieldPoints(const AirfoilElement& first, const FarField& f) {
  const Box box = boundingBox(first.curve.points);
  const double chord = box.xmax - box.xmin;
  if (!(chord > 0)) throw ImpossibleRequest(first.fileName + ": the element has no width in x (no chord)");
  const Point2 centre{(box.xmin + box.xmax) / 2, (box.ymin + box.ymax) / 2};
  std::vector<Point2> points;
  if (f.shape == FarField::Shape::Circle) {
    if (!(f.radius > 0) || f.points < 3)
      throw ImpossibleRequest("a far-field circle needs a radius above 0 and at least 3 points");
    const double r = f.radius * chord;
    for (std::size_t k = 0; k < f.points; ++k) {
      const double a = 2 * std::numbers::pi * double(k) / double(f.points);
      points.push_back({centre.x + r * std::cos(a), centre.y + r * std::sin(a)});
    }
    return points;
  }
  if (!(f.xmax > f.xmin) || !(f.ymax > f.ymin) || f.points < 2)
    throw ImpossibleRequest(
        "a far-field rectangle needs XMAX > XMIN, YMAX > YMIN and at least 2 points a side");
  const Point2 corners[4] = {{f.xmin, f.ymin}, {f.xmax, f.ymin}, {f.xmax, f.ymax}, {f.xmin, f.ymax}};
  for (int side = 0; side < 4; ++side) {
    const Point2 a = corners[side], b = corners[(side + 1) % 4];
    for (std::size_t k = 0; k + 1 < f.points; ++k) {
      const double t = double(k) / double(f.points - 1);
      points.push_back(
          {centre.x + chord * (a.x + t * (b.x - a.x)), centre.y + chord * (a.y + t * (b.y - a.y))});
    }
  }
  return points;
}

AirfoilDomainInput airfoilInput(const std::vector<AirfoilElement>& elements, const FarField& farField) {
  if (elements.empty()) throw ImpossibleRequest("no airfoil element given");
  AirfoilDomainInput out;
  for (const AirfoilElement& e : elements) {
    PointInput alone;
    alone.fileName = e.fileName;
    alone.curves.push_back(e.curve);
    validateCurves(alone);  // a self-intersecting element, named by its own file and line
    out.input.curves.push_back(e.curve);
  }
  InputCurve far;
  far.points = farFieldPoints(elements.front(), farField);
  far.lines.assign(far.points.size(), 0);
  out.input.curves.push_back(std::move(far));
  out.input.fileName = elements.front().fileName;
  try {
    validateCurves(out.input);
  } catch (const CurveError& e) {
    rethrowForElement(e, out.input, elements);
  }
  if (elements.size() == 1) {
    out.markers.push_back(wallMarker("airfoil", MarkerKind::Wall));
  } else {
    for (std::size_t k = 0; k < elements.size(); ++k)
      out.markers.push_back(wallMarker("element_" + std::to_string(k + 1), MarkerKind::Wall));
  }
  out.markers.push_back(wallMarker("farfield", MarkerKind::Farfield));
  return out;
}

}  // namespace harley::pipeline
