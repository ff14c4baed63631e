#include "support/Shapes.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "domain/CurveValidation.h"
#include "support/Generators.h"
#include "util/Errors.h"

namespace harley::test {

namespace {

constexpr double kPi = std::numbers::pi;
using Curve = std::vector<Point2>;

/// Orients `c` counter-clockwise (ccw = true) or clockwise.
Curve oriented(Curve c, bool ccw) {
  if ((signedArea(c) > 0) != ccw) std::reverse(c.begin(), c.end());
  return c;
}

/// A closed polygon of `n` points on the ellipse centred at (cx, cy), rotated by `phase` radians.
Curve ellipse(double cx, double cy, double rx, double ry, int n, double phase = 0.0) {
  Curve c;
  c.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double t = phase + 2 * kPi * i / n;
    c.push_back({cx + rx * std::cos(t), cy + ry * std::sin(t)});
  }
  return c;
}

Curve box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

/// Puts the inner curves clockwise and the outer (last) one counter-clockwise.
Shape finish(std::string name, std::vector<Curve> curves) {
  Shape s;
  s.name = std::move(name);
  for (std::size_t k = 0; k < curves.size(); ++k)
    s.curves.push_back(oriented(std::move(curves[k]), k + 1 == curves.size()));
  return s;
}

bool isSimple(const Curve& c) {
  Shape s;
  s.curves.push_back(c);
  try {
    const std::vector<CurveSummary> v = validateCurves(toPointInput(s));
    return v.size() == 1 && v[0].points.size() == c.size();
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace

Shape spikyPolygon(std::size_t n, std::uint64_t seed) {
  if (n < 3) throw std::invalid_argument("spikyPolygon: n < 3");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(0.0, 2 * kPi);
  std::uniform_real_distribution<double> radius(0.05, 1.0);
  std::vector<double> a(n);
  for (;;) {
    for (double& t : a) t = angle(rng);
    std::sort(a.begin(), a.end());
    bool ok = std::adjacent_find(a.begin(), a.end()) == a.end();  // strictly increasing
    for (std::size_t i = 0; ok && i < n; ++i) {
      const double gap = i + 1 < n ? a[i + 1] - a[i] : a[0] + 2 * kPi - a[i];
      ok = gap < 0.9 * kPi;
    }
    if (ok) break;
  }
  Curve c(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = radius(rng);
    c[i] = {r * std::cos(a[i]), r * std::sin(a[i])};
  }
  return finish("spiky" + std::to_string(n) + "s" + std::to_string(seed), {std::move(c)});
}

Shape slitDomain(double width) {
  const double h = width / 2;
  Curve c = {{0, 0}, {0.5 - h, 0}, {0.5 - h, 0.5}, {0.5 + h, 0.5}, {0.5 + h, 0}, {1, 0}, {1, 1}, {0, 1}};
  return finish("slit", {std::move(c)});
}

Shape nestedHoles(int rings) {
  if (rings < 1 || rings > 3) throw std::invalid_argument("nestedHoles: rings must be 1..3");
  std::vector<Curve> curves;
  // Two square holes 1e-3 apart at the centre.
  curves.push_back(box(-0.1, -0.05, -0.0005, 0.05));
  curves.push_back(box(0.0005, -0.05, 0.1, 0.05));
  // Rings of polygonal holes at radii 0.25, 0.5, 0.75; hole radius 0.07 leaves gaps of about 0.1.
  int sides = 5;
  for (int k = 0; k < rings; ++k) {
    const double r = 0.25 * (k + 1);
    const int m = 6 * (k + 1);
    for (int j = 0; j < m; ++j) {
      const double t = 2 * kPi * (j + 0.5 * (k % 2)) / m;
      curves.push_back(ellipse(r * std::cos(t), r * std::sin(t), 0.07, 0.07, sides, 0.3 * j));
      sides = sides == 12 ? 5 : sides + 1;
    }
  }
  // A square hole 1e-3 from the outer corner (1, 1).
  curves.push_back(box(0.9, 0.9, 0.999, 0.999));
  curves.push_back(box(-1, -1, 1, 1));
  return finish("holes" + std::to_string(rings), std::move(curves));
}

Shape coastline(int levels, std::uint64_t seed, double roughness) {
  if (levels < 0 || levels > 16) throw std::invalid_argument("coastline: levels must be 0..16");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Curve c = ellipse(0, 0, 1, 1, 6);
  for (int level = 0; level < levels; ++level) {
    double rough = roughness;
    for (int attempt = 0;; ++attempt) {
      Curve next;
      next.reserve(2 * c.size());
      for (std::size_t i = 0; i < c.size(); ++i) {
        const Point2 p = c[i], q = c[(i + 1) % c.size()];
        const double dx = q.x - p.x, dy = q.y - p.y;
        const double d = rough * u(rng);  // along the left normal (-dy, dx), relative to the length
        next.push_back(p);
        next.push_back({(p.x + q.x) / 2 - d * dy, (p.y + q.y) / 2 + d * dx});
      }
      if (isSimple(next)) {
        c = std::move(next);
        break;
      }
      if (attempt % 4 == 3) rough *= 0.5;  // repeated failures: smoother
      if (attempt > 40) throw std::logic_error("coastline: no simple refinement found");
    }
  }
  return finish("coast" + std::to_string(levels) + "s" + std::to_string(seed), {std::move(c)});
}

Shape glyph(char letter) {
  switch (letter) {
    case 'A':
      return finish("glyphA",
                    {{{0.35, 0.4}, {0.65, 0.4}, {0.5, 0.8}},
                     {{0, 0}, {0.2, 0}, {0.28, 0.25}, {0.72, 0.25}, {0.8, 0}, {1, 0}, {0.6, 1}, {0.4, 1}}});
    case 'E':
      return finish("glyphE", {{{0, 0},
                                {0.8, 0},
                                {0.8, 0.2},
                                {0.25, 0.2},
                                {0.25, 0.4},
                                {0.65, 0.4},
                                {0.65, 0.6},
                                {0.25, 0.6},
                                {0.25, 0.8},
                                {0.8, 0.8},
                                {0.8, 1},
                                {0, 1}}});
    case 'O':
      return finish("glyphO", {ellipse(0.45, 0.5, 0.26, 0.34, 48), ellipse(0.45, 0.5, 0.45, 0.5, 48)});
    default:
      throw std::invalid_argument(std::string("glyph: no polygon for '") + letter + "'");
  }
}

std::vector<bool> orientations(const Shape& shape) {
  std::vector<bool> ccw;
  for (const Curve& c : shape.curves) ccw.push_back(signedArea(c) > 0);
  return ccw;
}

PointInput toPointInput(const Shape& shape) {
  PointInput input;
  input.fileName = shape.name + ".input";
  std::size_t line = 1;  // the curve count
  for (const Curve& c : shape.curves) {
    ++line;  // the curve's point count
    InputCurve& in = input.curves.emplace_back();
    for (const Point2& p : c) {
      in.points.push_back(p);
      in.lines.push_back(++line);
    }
  }
  if (!shape.interior.empty()) ++line;
  for (const Point2& p : shape.interior) {
    input.interior.push_back(p);
    input.interiorLines.push_back(++line);
  }
  return input;
}

}  // namespace harley::test
