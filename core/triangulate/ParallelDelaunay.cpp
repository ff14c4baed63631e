#include "triangulate/ParallelDelaunay.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "geometry/Predicates.h"
#include "mesh/Connectivity.h"
#include "util/Errors.h"
#include "util/Parallel.h"
#include "util/Prefault.h"

namespace harley {

namespace {

enum class Side { Left, Right };

// Whether the circumcircle of the counter-clockwise triangle (a, b, c) lies strictly left (or right) of the
// line x = xm, decided conservatively. The centre u (relative to a) and the radius are computed in floating
// point; a nearly flat triangle (the determinant within 2^-20 of its terms' size) is "unsure", and
// otherwise the errors of u and r stay below 2^-27 of m + r, m bounding the centre's terms, so a margin of
// 2^-24 of everything that enters the sum covers them. Unsure, or too close to the line: not final.
bool circleStrictlyOnSide(const Point2& a, const Point2& b, const Point2& c, double xm, Side side) {
  const double bx = b.x - a.x, by = b.y - a.y, cx = c.x - a.x, cy = c.y - a.y;
  const double p = bx * cy, q = by * cx;
  const double d = p - q;
  if (!(std::abs(d) > 0x1p-20 * (std::abs(p) + std::abs(q)))) return false;
  const double lb = bx * bx + by * by, lc = cx * cx + cy * cy;
  const double ux = (cy * lb - by * lc) / (2.0 * d);
  const double uy = (bx * lc - cx * lb) / (2.0 * d);
  const double r = std::sqrt(ux * ux + uy * uy);
  const double m =
      (std::abs(cy) * lb + std::abs(by) * lc + std::abs(bx) * lc + std::abs(cx) * lb) / (2.0 * std::abs(d));
  const double margin = 0x1p-24 * (std::abs(a.x) + std::abs(xm) + m + r);
  if (side == Side::Left) return a.x + ux + r < xm - margin;
  return a.x + ux - r > xm + margin;
}

// The same test with the corners taken from the one with the smallest id, so that a triangle gets the same
// answer from DT(L) (or DT(R)) and from DT(S), whichever corner each lists first.
bool finalOnSide(const std::vector<Point2>& points, std::array<VertexId, 3> v, double xm, Side side) {
  const int first = v[0] < v[1] ? (v[0] < v[2] ? 0 : 2) : (v[1] < v[2] ? 1 : 2);
  return circleStrictlyOnSide(points[v[first]], points[v[next3(first)]], points[v[prev3(first)]], xm, side);
}

// The left half's progress told as the whole's: its thread is the caller's (runParts' part 0), so the
// observer is called from the working thread as always, and its Cancel stops the left half (the right one
// finishes, and the cancellation is thrown after it).
class WholeProgress : public ProgressObserver {
 public:
  WholeProgress(ProgressObserver* whole, std::size_t wholeTotal) : whole_(whole), wholeTotal_(wholeTotal) {}
  void progress(std::string_view stage, std::size_t done, std::size_t total) override {
    whole_->progress(stage,
                     done >= total ? wholeTotal_ : done * (wholeTotal_ / std::max<std::size_t>(1, total)),
                     wholeTotal_);
  }
  bool cancelRequested() const override { return whole_->cancelRequested(); }

 private:
  ProgressObserver* whole_;
  std::size_t wholeTotal_;
};

struct Half {
  Side side = Side::Left;
  std::vector<Point2> points;             // this side's input points, in input order
  std::vector<std::uint32_t> inputIndex;  // the input index of each
  PointCloudTriangulation dt;
  bool triangulated = false;
  std::vector<char> isFinal;  // per triangle slot of dt.mesh
  std::vector<char> inS;      // per vertex of dt.mesh: a corner of a non-final triangle
};

// The half's share of the input, in input order: `count` points.
void takeShare(std::span<const Point2> input, double xm, std::size_t count, Half& half) {
  half.points.reserve(count);
  half.inputIndex.reserve(count);
  for (std::size_t k = 0; k < input.size(); ++k) {
    if ((input[k].x < xm) != (half.side == Side::Left)) continue;
    half.points.push_back(input[k]);
    half.inputIndex.push_back(static_cast<std::uint32_t>(k));
  }
}

// Marks the half's triangles that are not final (isFinal 0, their corners in inS), every other one final,
// by a walk from the ghosts through the triangles the test finds not final, so that only they and their
// neighbours are tested, not the whole half. It finds every triangle that is not final exactly: for such a
// triangle t, take a point p of its closed circumdisk on the far side of the line (x >= xm for the left
// half, x <= xm for the right), strictly beyond it where the disk reaches past the line. Walking from inside
// t straight to p crosses triangles whose closed circumdisks all hold p (of two triangles on the two sides
// of a locally Delaunay edge, the second's circle holds the part of the first's beyond the edge), so none
// of them is final. The walk ends at the half's hull: crossing a hull edge into a ghost (p outside the hull,
// or on a hull edge along the line), or, where p is a point of the right half on the line (a hull vertex:
// none of the half lies further left), at that vertex, all of whose triangles hold p, a ghost among them.
// A triangle the test cannot decide but that no such walk reaches is final exactly (it is not among
// those), so the classification stays a sound one: every triangle marked final is.
void markNotFinal(const Mesh& mesh, double xm, Half& half) {
  half.isFinal.assign(mesh.triangleSlotCount(), 1);
  half.inS.assign(mesh.vertexCount(), 0);
  std::vector<TriangleId> pending;
  const auto mark = [&](TriangleId t) {
    half.isFinal[t] = 0;
    for (VertexId v : mesh.triangle(t).v)
      if (v != kInfiniteVertex) half.inS[v] = 1;
    pending.push_back(t);
  };
  // The ghosts: the triangles round the infinite vertex.
  forEachTriangleAround(mesh, kInfiniteVertex, [&](TriangleId g, int) { mark(g); });
  while (!pending.empty()) {
    const TriangleId t = pending.back();
    pending.pop_back();
    for (const TriangleId u : mesh.triangle(t).n) {
      if (!half.isFinal[u]) continue;  // marked already
      const Triangle& U = mesh.triangle(u);
      if (U.hasInfinite() || !finalOnSide(mesh.points(), U.v, xm, half.side)) mark(u);
    }
  }
}

// Triangulates the half's share; its points are freed once the insertion loop has its copy (and kept when
// the share spans no area, so that the input can be made whole again).
void triangulateHalf(std::size_t wholeSize, ProgressObserver* observer, double xm, Half& half) {
  TriangulationOptions options;
  options.observer = observer;
  options.threads = 1;
  // The merge assembles the whole in the left half's arrays: room for all of it, so they never move.
  if (half.side == Side::Left) options.reserveVertices = wholeSize;
  try {
    half.dt = triangulatePointCloud(std::move(half.points), options);
  } catch (const GeometryError&) {
    return;  // this side alone spans no area: the caller goes in order
  }
  markNotFinal(half.dt.mesh, xm, half);
  half.triangulated = true;
}

// The assembly under construction, in the left half's own arrays: L's final triangles where DT(L) left
// them, the merged ones in DT(L)'s other slots and after its last, R's final ones after those; edges to a
// triangle of another group are still open (kNoId) until matched.
struct Assembly {
  std::vector<Point2> points;
  std::vector<Triangle> triangles;
  std::vector<TriangleId> vertexTriangle;
  std::vector<std::uint8_t> flags;
  std::vector<std::pair<TriangleId, int>> open;  // edges whose neighbour is in another group
};

// L's final triangles stay in their slots: their links to slots that are not final are opened, their
// corners' hints set to them. Returns the open edges.
std::vector<std::pair<TriangleId, int>> keepLeftFinal(const Half& left, Assembly& out) {
  std::vector<std::pair<TriangleId, int>> open;
  for (TriangleId t = 0; t < left.isFinal.size(); ++t) {
    if (!left.isFinal[t]) continue;
    Triangle& T = out.triangles[t];
    for (int i = 0; i < 3; ++i) {
      if (!left.isFinal[T.n[i]]) {
        T.n[i] = kNoId;
        open.push_back({t, i});
      }
      out.vertexTriangle[T.v[i]] = t;
    }
  }
  return open;
}

// The slot of the j-th triangle placed after L's final ones (the merged ones first, then R's final ones):
// DT(L)'s slots that are not final, in order, then those after DT(L)'s last.
struct Places {
  std::vector<TriangleId> free;
  std::size_t leftSlots = 0;
  TriangleId operator()(std::size_t j) const {
    return static_cast<TriangleId>(j < free.size() ? free[j] : leftSlots + (j - free.size()));
  }
};

// Copies R's final triangles to places first, first + 1, ... (vertex ids shifted by `offset`), keeping the
// links between final triangles and listing the other edges as open. Returns the open edges.
std::vector<std::pair<TriangleId, int>> copyRightFinal(const Half& half, VertexId offset,
                                                       const Places& places, std::size_t first,
                                                       Assembly& out) {
  const Mesh& mesh = half.dt.mesh;
  std::vector<TriangleId> newId(mesh.triangleSlotCount(), kNoId);
  std::size_t next = first;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
    if (half.isFinal[t]) newId[t] = places(next++);
  std::vector<std::pair<TriangleId, int>> open;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!half.isFinal[t]) continue;
    const Triangle& T = mesh.triangle(t);
    Triangle& N = out.triangles[newId[t]];
    for (int i = 0; i < 3; ++i) {
      N.v[i] = T.v[i] + offset;
      N.n[i] = newId[T.n[i]];
      if (N.n[i] == kNoId) open.push_back({newId[t], i});
      out.vertexTriangle[N.v[i]] = newId[t];
    }
  }
  return open;
}

std::size_t finalCount(const Half& half) {
  return static_cast<std::size_t>(std::count(half.isFinal.begin(), half.isFinal.end(), 1));
}

std::uint64_t edgeKey(VertexId from, VertexId to) { return (std::uint64_t(from) << 32) | to; }

// Links every open edge to the one open edge running the other way; false when one has none or two.
bool matchOpenEdges(Assembly& out) {
  std::unordered_map<std::uint64_t, std::pair<TriangleId, int>> byEdge;
  byEdge.reserve(out.open.size() * 2);
  for (const auto& [t, i] : out.open) {
    const Triangle& T = out.triangles[t];
    if (!byEdge.emplace(edgeKey(T.v[next3(i)], T.v[prev3(i)]), std::pair{t, i}).second) return false;
  }
  for (const auto& [t, i] : out.open) {
    const Triangle& T = out.triangles[t];
    const auto partner = byEdge.find(edgeKey(T.v[prev3(i)], T.v[next3(i)]));
    if (partner == byEdge.end()) return false;
    out.triangles[t].n[i] = partner->second.first;
  }
  return true;
}

// The edge opposite corner i of t is locally Delaunay: the far corner of its neighbour is not strictly
// inside t's circumcircle (exactly; an edge on the hull is always).
bool locallyDelaunay(const Assembly& out, TriangleId t, int i) {
  const Triangle& T = out.triangles[t];
  const Triangle& U = out.triangles[T.n[i]];
  if (T.hasInfinite() || U.hasInfinite()) return true;
  const VertexId d = U.v[U.neighbourIndex(t)];
  return incircle(out.points[T.v[0]], out.points[T.v[1]], out.points[T.v[2]], out.points[d]) <= 0;
}

// The input made whole again from the halves, in input order: a half's share from its points where they are
// still there, else from the vertices its triangulation made of them (`leftVertices`: the left half's, which
// the assembly may have taken into its own arrays by then).
void restoreInput(const std::array<Half, 2>& halves, std::span<const Point2> leftVertices, std::size_t n,
                  std::vector<Point2>& input) {
  input.assign(n, Point2{});
  for (const Half& half : halves) {
    const std::span<const Point2> vertices =
        half.side == Side::Left ? leftVertices : std::span<const Point2>(half.dt.mesh.points());
    for (std::size_t j = 0; j < half.inputIndex.size(); ++j)
      input[half.inputIndex[j]] = half.points.empty() ? vertices[half.dt.vertexOfInput[j]] : half.points[j];
  }
}

}  // namespace

std::optional<PointCloudTriangulation> triangulateInHalves(std::span<const Point2> points,
                                                           const TriangulationOptions& options) {
  return triangulateInHalves(points, nullptr, options);
}

std::optional<PointCloudTriangulation> triangulateInHalves(std::span<const Point2> points,
                                                           std::vector<Point2>* owned,
                                                           const TriangulationOptions& options) {
  const std::size_t n = points.size();
  if (n < 3) return std::nullopt;  // nothing to halve (and the sample below draws from n points)
  // The cut at the median x of a sample of about kMedianSample points: any cut gives the exact result (the
  // halves only need points on both sides), and the sample's median splits within about 1% of the middle,
  // for a fraction of the time of the whole median, which the second thread would wait for. The sample's
  // positions are pseudo-random (a fixed sequence, so the cut repeats run to run): an even stride could
  // fall on one column of points stored row by row (4096 x 4096, say) and put every point on one side.
  // The sides are counted, and a cut that leaves either under a quarter takes the whole median instead.
  constexpr std::size_t kMedianSample = 4096;
  const std::size_t samples = std::min(n, kMedianSample);
  std::vector<double> xs;
  xs.reserve(samples);
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  for (std::size_t k = 0; k < samples; ++k) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    xs.push_back(points[static_cast<std::size_t>((state >> 33) % n)].x);
  }
  const auto medianOf = [](std::vector<double>& values) {
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2),
                     values.end());
    return values[values.size() / 2];
  };
  double xm = medianOf(xs);
  const auto countLeftOfCut = [&] {
    return static_cast<std::size_t>(
        std::count_if(points.begin(), points.end(), [xm](const Point2& p) { return p.x < xm; }));
  };
  std::size_t leftOfCut = countLeftOfCut();
  if (leftOfCut < n / 4 || n - leftOfCut < n / 4) {
    xs.resize(n);
    for (std::size_t k = 0; k < n; ++k) xs[k] = points[k].x;
    xm = medianOf(xs);
    leftOfCut = countLeftOfCut();
    // Every point on one side of the whole median (all on one vertical line): no halves to make.
    if (leftOfCut == 0) return std::nullopt;
  }
  std::vector<double>().swap(xs);

  std::array<Half, 2> halves;
  halves[1].side = Side::Right;
  std::optional<WholeProgress> progress;
  if (options.observer) progress.emplace(options.observer, n);
  runParts(2, [&](std::size_t k) { takeShare(points, xm, k == 0 ? leftOfCut : n - leftOfCut, halves[k]); });
  // The halves have their shares: an input the call may free is freed before their meshes' arrays are
  // reserved, which then reuse its memory. Every way out below without a result makes it whole again.
  if (owned != nullptr) {
    std::vector<Point2>().swap(*owned);  // (`*owned = {}` would only clear it, keeping its memory)
    points = {};
  }
  runParts(2, [&](std::size_t k) {
    triangulateHalf(n, k == 0 && progress ? &*progress : nullptr, xm, halves[k]);
  });
  const Half& left = halves[0];
  const Half& right = halves[1];
  std::span<const Point2> leftVertices = left.dt.mesh.points();
  const auto giveUp = [&]() -> std::optional<PointCloudTriangulation> {
    if (owned != nullptr) restoreInput(halves, leftVertices, n, *owned);
    return std::nullopt;
  };
  if (!left.triangulated || !right.triangulated) return giveUp();

  // Every vertex, L's then R's, in L's arrays; S, the corners of the non-final triangles, triangulated
  // again.
  const auto leftCount = static_cast<VertexId>(left.dt.mesh.vertexCount());
  const std::size_t leftSlots = left.dt.mesh.triangleSlotCount();
  Assembly out;
  halves[0].dt.mesh.releaseArrays(out.points, out.vertexTriangle, out.triangles, out.flags);
  // What the merge writes beyond the left half's own part (the right half's vertices, the merged and the
  // right half's triangles) is memory no one has touched yet: faulted in on both threads first, where the
  // merge's one thread would wait for every page of it.
  prefaultSpareCapacity(out.points, n, 2);
  prefaultSpareCapacity(out.vertexTriangle, n, 2);
  prefaultSpareCapacity(out.triangles, out.triangles.capacity(), 2);
  prefaultSpareCapacity(out.flags, out.flags.capacity(), 2);
  out.points.insert(out.points.end(), right.dt.mesh.points().begin(), right.dt.mesh.points().end());
  leftVertices = std::span<const Point2>(out.points).first(leftCount);
  std::vector<VertexId> sVertices;
  for (const Half* half : {&left, &right})
    for (VertexId v = 0; v < half->inS.size(); ++v)
      if (half->inS[v]) sVertices.push_back(v + (half == &right ? leftCount : 0));
  std::vector<Point2> sPoints(sVertices.size());
  for (std::size_t k = 0; k < sVertices.size(); ++k) sPoints[k] = out.points[sVertices[k]];
  TriangulationOptions sOptions;
  sOptions.threads = 1;
  PointCloudTriangulation sDt;
  try {
    sDt = triangulatePointCloud(sPoints, sOptions);
  } catch (const GeometryError&) {
    return giveUp();
  }
  if (sDt.duplicateCount != 0) return giveUp();  // S's points are distinct vertices: cannot happen
  const Mesh& sMesh = sDt.mesh;
  std::vector<VertexId> global(sMesh.vertexCount(), kNoId);
  for (std::size_t k = 0; k < sVertices.size(); ++k) global[sDt.vertexOfInput[k]] = sVertices[k];
  const auto toGlobal = [&](VertexId v) { return v == kInfiniteVertex ? v : global[v]; };

  // The merged triangles: DT(S)'s ghosts (its hull is the whole hull: every hull vertex of a side is in S)
  // and its real triangles that are not final on their own side, which the side's part already holds.
  // They and R's final triangles take DT(L)'s slots that are not final, then the slots after its last.
  Places places;
  places.leftSlots = leftSlots;
  for (TriangleId t = 0; t < leftSlots; ++t)
    if (!left.isFinal[t]) places.free.push_back(t);
  std::vector<TriangleId> sNewId(sMesh.triangleSlotCount(), kNoId);
  std::size_t merged = 0;
  bool spoil = options.spoilMergeForTesting;
  for (TriangleId t = 0; t < sMesh.triangleSlotCount(); ++t) {
    const Triangle& T = sMesh.triangle(t);
    if (!T.hasInfinite()) {
      const std::array<VertexId, 3> g{global[T.v[0]], global[T.v[1]], global[T.v[2]]};
      const bool allLeft = g[0] < leftCount && g[1] < leftCount && g[2] < leftCount;
      const bool allRight = g[0] >= leftCount && g[1] >= leftCount && g[2] >= leftCount;
      if ((allLeft && finalOnSide(out.points, g, xm, Side::Left)) ||
          (allRight && finalOnSide(out.points, g, xm, Side::Right)))
        continue;
      if (spoil) {  // the test's broken merge: one triangle missing
        spoil = false;
        continue;
      }
    }
    sNewId[t] = places(merged++);
  }
  const std::size_t placed = merged + finalCount(right);
  if (placed < places.free.size()) return giveUp();  // DT(L)'s spare slots outnumber the rest: never
  const std::size_t total = leftSlots + (placed - places.free.size());
  if (total >= kNoId) return giveUp();
  out.triangles.resize(total);
  out.flags.assign(total, 0);
  out.vertexTriangle.assign(out.points.size(), kNoId);

  std::array<std::vector<std::pair<TriangleId, int>>, 2> openOfSide;
  runParts(2, [&](std::size_t k) {
    openOfSide[k] = k == 0 ? keepLeftFinal(left, out) : copyRightFinal(right, leftCount, places, merged, out);
  });
  std::vector<std::pair<TriangleId, int>> mergedEdges;
  TriangleId ghost = kNoId;
  std::size_t ghosts = 0;
  for (TriangleId t = 0; t < sMesh.triangleSlotCount(); ++t) {
    if (sNewId[t] == kNoId) continue;
    const Triangle& T = sMesh.triangle(t);
    Triangle& N = out.triangles[sNewId[t]];
    for (int i = 0; i < 3; ++i) {
      N.v[i] = toGlobal(T.v[i]);
      N.n[i] = sNewId[T.n[i]];
      if (N.n[i] == kNoId) out.open.push_back({sNewId[t], i});
      mergedEdges.push_back({sNewId[t], i});
      if (N.v[i] != kInfiniteVertex) out.vertexTriangle[N.v[i]] = sNewId[t];
    }
    if (T.hasInfinite()) {
      ghost = sNewId[t];
      ++ghosts;
    }
  }
  for (const auto& open : openOfSide) out.open.insert(out.open.end(), open.begin(), open.end());
  if (!matchOpenEdges(out)) return giveUp();

  // The merge's own check: Euler's count, every vertex in a triangle, every seam locally Delaunay.
  const std::size_t cells = total - ghosts;
  if (ghost == kNoId || cells + ghosts + 2 != 2 * out.points.size()) return giveUp();
  if (std::find(out.vertexTriangle.begin(), out.vertexTriangle.end(), kNoId) != out.vertexTriangle.end())
    return giveUp();
  for (const auto& [t, i] : out.open)
    if (!locallyDelaunay(out, t, i)) return giveUp();
  for (const auto& [t, i] : mergedEdges)
    if (!locallyDelaunay(out, t, i)) return giveUp();

  PointCloudTriangulation result;
  result.vertexOfInput.assign(n, kNoId);
  for (const Half* half : {&left, &right}) {
    const VertexId offset = half == &right ? leftCount : 0;
    for (std::size_t k = 0; k < half->inputIndex.size(); ++k)
      result.vertexOfInput[half->inputIndex[k]] = half->dt.vertexOfInput[k] + offset;
  }
  result.duplicateCount = left.dt.duplicateCount + right.dt.duplicateCount;
  result.mergePoints = sVertices.size();
  result.path = TriangulationPath::Halves;
  result.mesh.assign(std::move(out.points), std::move(out.vertexTriangle), std::move(out.triangles),
                     std::move(out.flags), ghost);
  return result;
}

}  // namespace harley
