#pragma once
/// \file TriangleFile.h
/// Shewchuk's Triangle files (triangle.c's help text), numbered from 1:
///
///   `.node`  "n 2 0 1", then "i x y marker" (marker: the curve number of a boundary point, 0 inside)
///   `.ele`   "t 3 0", then "i a b c" (counter-clockwise)
///   `.poly`  "0 2 0 1" (the points are the .node file's), "b 1" then "i a b marker" for every boundary
///            edge (marker: its curve number), then the holes: "h", then "i x y", a point inside each
///            clockwise curve (a hole of the domain)
///
/// A `.poly` is read as an input (`-i FILE.poly`): its points (in the file, or in FILE.node beside it when
/// the count is 0; numbered from 0 or 1 as its first point is), its segments, holes and the optional region
/// list (x y attribute maximum-area), which is read and kept. The segments must form closed curves; the
/// curves are those chains in the order of their first segments, the one of largest area (the outer) last;
/// the points on no segment are interior points. Every curve inside the outer one must hold a hole point
/// (HARLEY meshes between curves: the inside of an inner curve is a hole) and every hole point must lie in
/// one.

#include <optional>
#include <string>
#include <vector>

#include "io/PointFile.h"
#include "io/SolverMesh.h"

namespace harley {

/// The three files `base.node`, `base.ele` and `base.poly`, each written atomically (none is renamed into
/// place before all three are complete). Throws OutputError.
void writeTriangleFiles(const std::string& base, const SolverMesh& mesh);
/// `path` without a `.node`, `.ele` or `.poly` extension: the base name of the three files.
std::string triangleBaseName(const std::string& path);

std::string formatTriangleNode(const SolverMesh& mesh);
std::string formatTriangleEle(const SolverMesh& mesh);
std::string formatTrianglePoly(const SolverMesh& mesh);

/// A region of a .poly file (Triangle's -A and -a): a point, its attribute and its maximum triangle area.
struct PolyRegion {
  Point2 at;
  double attribute = 0;
  std::optional<double> maxArea;  ///< none when the file gives none (or a negative one: unconstrained)
  std::size_t line = 0;
};

struct PolyInput {
  /// The curves (closed chains of segments) and interior points, with the .poly file's lines.
  PointInput input;
  /// The boundary marker of each curve's first segment (0 when the file gives none).
  std::vector<long long> curveMarkers;
  std::vector<Point2> holes;
  std::vector<std::size_t> holeLines;
  std::vector<PolyRegion> regions;
};

/// Reads a .poly file (and the .node beside it when its point count is 0). `nodeText` supplies that
/// file: when empty, `base.node` is read from disk. Throws InputError ("FILE:LINE: what") for counts the
/// file does not hold, point indices out of range or not consecutive, segments that do not form closed
/// chains (the message names the point and the segments' lines), a hole point in no inner curve or an
/// inner curve with no hole point, NaN or infinite coordinates.
PolyInput readPolyFile(const std::string& path);
PolyInput parsePolyText(const std::string& text, const std::string& name,
                        const std::string* nodeText = nullptr, const std::string& nodeName = "");

}  // namespace harley
