#include "size/BuildSizeField.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "size/SegmentDistance.h"
#include "size/SizeExpression.h"
#include "triangulate/Locate.h"
#include "util/Errors.h"

namespace harley {

namespace {

constexpr double kMaxGridNodes = 1 << 20;

struct Box {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
};

Box boundingBox(const Domain& domain) {
  Box b;
  for (const DomainCurve& c : domain.curves)
    for (VertexId v : c.vertices) {
      const Point2& p = domain.mesh.point(v);
      b.x0 = std::min(b.x0, p.x);
      b.y0 = std::min(b.y0, p.y);
      b.x1 = std::max(b.x1, p.x);
      b.y1 = std::max(b.y1, p.y);
    }
  return b;
}

// One attractor with its distance index: Threshold's size at distance d.
struct Attractor {
  SizeAttractor spec;
  SegmentDistance distance;
  double sizeAt(double d) const {
    if (d <= spec.distMin) return spec.sizeMin;
    if (d >= spec.distMax) return spec.sizeMax;
    const double t = (d - spec.distMin) / (spec.distMax - spec.distMin);
    return spec.sizeMin + t * (spec.sizeMax - spec.sizeMin);
  }
};

Attractor makeAttractor(const SizeAttractor& a, const Domain& domain, double shortening) {
  std::vector<SegmentDistance::Segment> segments;
  if (a.kind == SizeAttractor::Kind::Point) {
    segments.push_back({a.point, a.point});
  } else {
    const std::vector<VertexId>& c = domain.curves[a.curve - 1].vertices;
    for (std::size_t k = 0; k < c.size(); ++k)
      segments.push_back({domain.mesh.point(c[k]), domain.mesh.point(c[(k + 1) % c.size()])});
  }
  return {a, SegmentDistance(std::move(segments), a.distMax + shortening)};
}

double distanceToBox(const SizeBox& b, const Point2& p) {
  const double dx = std::max({0.0, b.x0 - p.x, p.x - b.x1});
  const double dy = std::max({0.0, b.y0 - p.y, p.y - b.y1});
  return std::hypot(dx, dy);
}

double distanceToDisc(const SizeDisc& c, const Point2& p) {
  return std::max(0.0, std::hypot(p.x - c.x, p.y - c.y) - c.radius);
}

// A box's or disc's size at distance d (already shortened) outside it: `size` within, growing linearly to
// the maximum over `width`, the maximum beyond.
double regionSizeAt(double size, double width, double sizeMax, double d) {
  if (d <= 0.0) return size;
  if (d < width) return size + (sizeMax - size) * d / width;
  return sizeMax;
}

std::string pointText(const Point2& p) {
  std::ostringstream s;
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}

}  // namespace

std::shared_ptr<const GradedSizeField> buildSizeField(const SizeSpec& spec, const Domain& domain) {
  validateSizeSpec(spec);
  validateSizeSpecCurves(spec, domain.curves.size());
  const Box box = boundingBox(domain);
  if (!(box.x1 >= box.x0)) throw ImpossibleRequest("a size field needs a domain with curves");
  const double width = box.x1 - box.x0, height = box.y1 - box.y0;
  double sizeMax = spec.sizeMax.value_or(std::max(width, height));
  for (const SizeRegion& r : spec.areaRegions) {
    if (cellContaining(domain.mesh, r.at) == kNoId)
      throw InputError(r.file, r.line,
                       "the region point " + pointText(r.at) +
                           " is not inside the domain (it is in a hole or outside the outer curve)");
    sizeMax = std::min(sizeMax, sizeForArea(r.maxArea));  // the domain is the region (SizeSpec.h)
  }

  std::vector<SizeExpression> expressions;
  for (const std::string& e : spec.expressions) expressions.emplace_back(e);

  // The smallest size the parts ask for sets how fine the grid need be.
  double smallest = sizeMax;
  for (const SizeAttractor& a : spec.attractors) smallest = std::min({smallest, a.sizeMin, a.sizeMax});
  for (const SizeBox& b : spec.boxes) smallest = std::min(smallest, b.size);
  for (const SizeDisc& c : spec.discs) smallest = std::min(smallest, c.size);
  if (spec.sizeMin) smallest = std::max(smallest, *spec.sizeMin);
  if (!expressions.empty()) smallest = 0.0;  // an expression's sizes are unknown before it is sampled
  const double area = std::max(width, 1e-300) * std::max(height, 1e-300);
  // At most about 2^20 nodes, and at most 2^16 along either side (a long thin domain).
  const double spacing = std::max({std::sqrt(area / kMaxGridNodes), 0.5 * smallest,
                                   std::max(width, height) / 65536.0, std::numeric_limits<double>::min()});
  SizeGrid grid;
  grid.spacing = spacing;
  grid.x0 = box.x0 - spacing;
  grid.y0 = box.y0 - spacing;
  grid.nx = static_cast<int>(std::ceil(width / spacing)) + 3;
  grid.ny = static_cast<int>(std::ceil(height / spacing)) + 3;

  const double shortening = spacing * std::sqrt(2.0);
  std::vector<Attractor> attractors;
  for (const SizeAttractor& a : spec.attractors) attractors.push_back(makeAttractor(a, domain, shortening));
  std::vector<double> sizes(grid.nodeCount());
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      const Point2 p = grid.node(i, j);
      double h = sizeMax;
      for (const Attractor& a : attractors) {
        const double d = a.distance.distance(p, a.spec.distMax + shortening);
        h = std::min(h, a.sizeAt(std::max(0.0, d - shortening)));
      }
      for (const SizeBox& b : spec.boxes)
        h = std::min(h, regionSizeAt(b.size, b.width, sizeMax, distanceToBox(b, p) - shortening));
      for (const SizeDisc& c : spec.discs)
        h = std::min(h, regionSizeAt(c.size, c.width, sizeMax, distanceToDisc(c, p) - shortening));
      for (const SizeExpression& e : expressions) {
        const double v = e.at(p);
        if (!(v > 0.0) || !std::isfinite(v)) {
          std::ostringstream s;
          s << v;
          throw ImpossibleRequest("--size-expr \"" + e.text() + "\": the size is " + s.str() + " at " +
                                  pointText(p) + " (it must be positive over the domain's bounding box)");
        }
        h = std::min(h, v);
      }
      if (spec.sizeMin) h = std::max(h, *spec.sizeMin);
      sizes[std::size_t(j) * grid.nx + i] = h;
    }
  }
  return std::make_shared<GradedSizeField>(grid, std::move(sizes), spec.grading);
}

}  // namespace harley
