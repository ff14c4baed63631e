#include "io/PointSolution.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "util/Errors.h"

namespace harley {

namespace {

double extentOf(const std::vector<Point2>& points) {
  if (points.empty()) return 0;
  double xmin = points[0].x, xmax = xmin, ymin = points[0].y, ymax = ymin;
  for (const Point2& p : points) {
    xmin = std::min(xmin, p.x);
    xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y);
    ymax = std::max(ymax, p.y);
  }
  return std::max(xmax - xmin, ymax - ymin);
}

}  // namespace

Solution matchToGrid(const PointSolution& file, const std::vector<Point2>& gridPoints) {
  const double tolerance = kPointMatchTolerance * extentOf(gridPoints);
  std::vector<std::size_t> byX(file.points.size());
  std::iota(byX.begin(), byX.end(), 0);
  std::stable_sort(byX.begin(), byX.end(),
                   [&](std::size_t a, std::size_t b) { return file.points[a].x < file.points[b].x; });
  Solution out;
  out.values.reserve(gridPoints.size());
  for (std::size_t g = 0; g < gridPoints.size(); ++g) {
    const Point2 p = gridPoints[g];
    auto it = std::lower_bound(byX.begin(), byX.end(), p.x - tolerance,
                               [&](std::size_t i, double x) { return file.points[i].x < x; });
    std::size_t best = file.points.size();
    double bestDistance = 0;
    for (; it != byX.end() && file.points[*it].x <= p.x + tolerance; ++it) {
      const Point2 q = file.points[*it];
      const double d = std::hypot(q.x - p.x, q.y - p.y);
      if (d <= tolerance && (best == file.points.size() || d < bestDistance)) {
        best = *it;
        bestDistance = d;
      }
    }
    if (best == file.points.size()) {
      std::ostringstream what;
      what.precision(17);
      what << "grid point " << g + 1 << " (" << p.x << ", " << p.y << ") is not a point of the solution ("
           << file.points.size() << " points; nearer than " << tolerance << " is the same point)";
      throw InputError(file.fileName, 0, what.str());
    }
    out.values.push_back(file.values[best]);
  }
  out.encoding.kind = SolutionEncoding::Kind::Binary;
  return out;
}

}  // namespace harley
