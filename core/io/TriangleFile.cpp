#include "io/TriangleFile.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "geometry/Predicates.h"
#include "io/AtomicFile.h"
#include "io/Lexer.h"
#include "io/SolverMeshText.h"
#include "io/TextLines.h"
#include "util/Errors.h"

namespace harley {

namespace {

// ---- writing ----

std::vector<std::uint32_t> curveOfPoints(const SolverMesh& mesh) {
  std::vector<std::uint32_t> curve(mesh.points.size(), 0);
  for (const BoundaryEdge& e : mesh.boundary)
    for (const std::uint32_t v : {e.a, e.b})
      if (curve[v] == 0) curve[v] = e.marker + 1;
  return curve;
}

void writeNode(TextWriter& out, const SolverMesh& mesh) {
  const std::vector<std::uint32_t> curve = curveOfPoints(mesh);
  out.writeInt(static_cast<long long>(mesh.points.size()));
  out.write(" 2 0 1\n");
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    out.writeInt(static_cast<long long>(v + 1));
    out.write(' ');
    writeShortestReal(out, mesh.points[v].x);
    out.write(' ');
    writeShortestReal(out, mesh.points[v].y);
    out.write(' ');
    out.writeInt(curve[v]);
    out.write('\n');
  }
}

void writeEle(TextWriter& out, const SolverMesh& mesh) {
  out.writeInt(static_cast<long long>(mesh.triangles.size()));
  out.write(" 3 0\n");
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    out.writeInt(static_cast<long long>(t + 1));
    for (const std::uint32_t v : mesh.triangles[t]) {
      out.write(' ');
      out.writeInt(v + 1LL);
    }
    out.write('\n');
  }
}

// A point strictly inside the simple polygon `p`: beside its leftmost (convex) vertex v, the centroid of
// the ear (a, v, c) when no other vertex lies in it, else the midpoint of v and the vertex in the ear
// nearest v (seen from the line a-c), which is a diagonal's.
Point2 pointInside(const std::vector<Point2>& p) {
  const std::size_t n = p.size();
  std::size_t i = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (p[k].x < p[i].x || (p[k].x == p[i].x && p[k].y < p[i].y)) i = k;
  const Point2 a = p[(i + n - 1) % n], v = p[i], c = p[(i + 1) % n];
  const int side = orient2d(a, v, c);
  std::optional<std::size_t> nearest;
  double best = -1;
  for (std::size_t k = 0; k < n; ++k) {
    if (k == i || k == (i + 1) % n || k == (i + n - 1) % n) continue;
    const Point2 q = p[k];
    if (orient2d(a, v, q) * side < 0 || orient2d(v, c, q) * side < 0 || orient2d(c, a, q) * side < 0)
      continue;
    const double d = std::abs(orient2dApprox(a, c, q));
    if (d > best) best = d, nearest = k;
  }
  if (!nearest) return {(a.x + v.x + c.x) / 3, (a.y + v.y + c.y) / 3};
  return {(v.x + p[*nearest].x) / 2, (v.y + p[*nearest].y) / 2};
}

// The hole points: one inside each marker whose edges chain into a clockwise polygon.
std::vector<Point2> holePoints(const SolverMesh& mesh) {
  std::vector<Point2> holes;
  for (std::uint32_t m = 0; m < mesh.markers.size(); ++m) {
    std::vector<Point2> polygon;
    double twiceArea = 0;
    for (const BoundaryEdge& e : mesh.boundary) {
      if (e.marker != m) continue;
      polygon.push_back(mesh.points[e.a]);
      const Point2 &p = mesh.points[e.a], &q = mesh.points[e.b];
      twiceArea += p.x * q.y - q.x * p.y;
    }
    if (polygon.size() >= 3 && twiceArea < 0) holes.push_back(pointInside(polygon));
  }
  return holes;
}

void writePoly(TextWriter& out, const SolverMesh& mesh) {
  out.write("0 2 0 1\n");
  out.writeInt(static_cast<long long>(mesh.boundary.size()));
  out.write(" 1\n");
  for (std::size_t s = 0; s < mesh.boundary.size(); ++s) {
    const BoundaryEdge& e = mesh.boundary[s];
    out.writeInt(static_cast<long long>(s + 1));
    out.write(' ');
    out.writeInt(e.a + 1LL);
    out.write(' ');
    out.writeInt(e.b + 1LL);
    out.write(' ');
    out.writeInt(e.marker + 1LL);
    out.write('\n');
  }
  const std::vector<Point2> holes = holePoints(mesh);
  out.writeInt(static_cast<long long>(holes.size()));
  out.write('\n');
  for (std::size_t h = 0; h < holes.size(); ++h) {
    out.writeInt(static_cast<long long>(h + 1));
    out.write(' ');
    writeShortestReal(out, holes[h].x);
    out.write(' ');
    writeShortestReal(out, holes[h].y);
    out.write('\n');
  }
}

template <class Write>
std::string formatted(const SolverMesh& mesh, Write write) {
  checkSolverMesh(mesh);
  StringWriter out;
  write(out, mesh);
  return out.take();
}

// ---- reading ----

struct PolyNode {
  Point2 at;
  std::size_t line = 0;
};

// Reads a node list: the header's count (already read as `count`, with `attributes` and `markers` per
// line) and the records after it. Returns the nodes and the first index (0 or 1).
std::vector<PolyNode> readNodes(TextLines& lines, std::uint64_t count, std::uint64_t attributes,
                                std::uint64_t markers, long long& base) {
  std::vector<PolyNode> nodes;
  for (std::uint64_t k = 0; k < count; ++k) {
    lines.expectNext("point " + std::to_string(k + 1) + " of " + std::to_string(count));
    lines.expectWords(3 + attributes + markers, "i x y" + std::string(attributes ? " attributes" : "") +
                                                    std::string(markers ? " marker" : ""));
    const long long i = lines.integer(0, "the point number");
    if (k == 0) {
      if (i != 0 && i != 1) lines.fail("the first point is numbered 0 or 1, not " + std::to_string(i));
      base = i;
    } else if (i != base + static_cast<long long>(k)) {
      lines.fail("point numbers are consecutive: expected " +
                 std::to_string(base + static_cast<long long>(k)) + ", found " + std::to_string(i));
    }
    for (std::uint64_t a = 0; a < attributes; ++a) (void)lines.real(3 + a, "an attribute");
    nodes.push_back({{lines.coordinate(1, "x"), lines.coordinate(2, "y")}, lines.line()});
  }
  return nodes;
}

struct NodeHeader {
  std::uint64_t count = 0, attributes = 0, markers = 0;
};

NodeHeader readNodeHeader(TextLines& lines) {
  lines.expectNext("the point count line");
  lines.expectWords(2, "points dimension [attributes] [markers]");
  NodeHeader h;
  h.count = lines.count(0, "the point count", lines.maxLinesLeft());
  if (lines.count(1, "the dimension", 1u << 20) != 2 && h.count > 0) lines.fail("a 2-D file has dimension 2");
  h.attributes = lines.size() > 2 ? lines.count(2, "the attribute count", 64) : 0;
  h.markers = lines.size() > 3 ? lines.count(3, "the boundary marker count", 1) : 0;
  return h;
}

bool insidePolygon(const std::vector<Point2>& polygon, const Point2& p) {
  int winding = 0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Point2 &a = polygon[k], &b = polygon[(k + 1) % polygon.size()];
    if (a.y <= p.y) {
      if (b.y > p.y && orient2d(a, b, p) > 0) ++winding;
    } else if (b.y <= p.y && orient2d(a, b, p) < 0) {
      --winding;
    }
  }
  return winding != 0;
}

double signedArea(const std::vector<Point2>& p) {
  double s = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Point2 &a = p[k], &b = p[(k + 1) % p.size()];
    s += a.x * b.y - b.x * a.y;
  }
  return s / 2;
}

class PolyParser {
 public:
  PolyParser(const std::string& text, const std::string& name, const std::string* nodeText,
             std::string nodeName)
      : lines_(text, name, '#'), nodeText_(nodeText), nodeName_(std::move(nodeName)) {
    out_.input.fileName = name;
  }

  PolyInput parse() {
    readPoints();
    readSegments();
    readHoles();
    readRegions();
    if (lines_.next()) lines_.fail("unexpected data after the region list: " + Lexer::quote(lines_.text()));
    buildCurves();
    checkHoles();
    return std::move(out_);
  }

 private:
  void readPoints() {
    const NodeHeader h = readNodeHeader(lines_);
    if (h.count > 0) {
      nodes_ = readNodes(lines_, h.count, h.attributes, h.markers, base_);
      return;
    }
    // The points are in the .node file beside it.
    std::string text;
    if (nodeText_) {
      text = *nodeText_;
    } else {
      text = readTextFile(nodeName_);
    }
    TextLines nodeLines(text, nodeName_, '#');
    const NodeHeader nh = readNodeHeader(nodeLines);
    if (nh.count == 0) nodeLines.fail("the .node file has no points");
    nodes_ = readNodes(nodeLines, nh.count, nh.attributes, nh.markers, base_);
    // Its lines are the .node file's: messages about a point then name the .poly's segment instead.
    for (PolyNode& n : nodes_) n.line = 0;
  }

  std::uint32_t nodeIndex(std::size_t word) {
    const long long i = lines_.integer(word, "a point number");
    if (i < base_ || i >= base_ + static_cast<long long>(nodes_.size()))
      lines_.fail("point " + std::to_string(i) + " is out of range (points " + std::to_string(base_) +
                  " to " + std::to_string(base_ + static_cast<long long>(nodes_.size()) - 1) + ")");
    return static_cast<std::uint32_t>(i - base_);
  }

  void readSegments() {
    lines_.expectNext("the segment count line");
    const std::uint64_t count = lines_.count(0, "the segment count", lines_.maxLinesLeft());
    const std::uint64_t markers = lines_.size() > 1 ? lines_.count(1, "the boundary marker count", 1) : 0;
    for (std::uint64_t k = 0; k < count; ++k) {
      lines_.expectNext("segment " + std::to_string(k + 1) + " of " + std::to_string(count));
      lines_.expectWords(3 + markers, markers ? "i a b marker" : "i a b");
      Segment s{nodeIndex(1), nodeIndex(2), markers ? lines_.integer(3, "the boundary marker") : 0,
                lines_.line()};
      if (s.a == s.b) lines_.fail("a segment joins point " + std::string(lines_.word(1)) + " to itself");
      segments_.push_back(s);
    }
  }

  void readHoles() {
    lines_.expectNext("the hole count line");
    const std::uint64_t count = lines_.count(0, "the hole count", lines_.maxLinesLeft());
    for (std::uint64_t k = 0; k < count; ++k) {
      lines_.expectNext("hole " + std::to_string(k + 1) + " of " + std::to_string(count));
      lines_.expectWords(3, "i x y");
      out_.holes.push_back({lines_.coordinate(1, "x"), lines_.coordinate(2, "y")});
      out_.holeLines.push_back(lines_.line());
    }
  }

  void readRegions() {
    if (!lines_.next()) return;  // the region list is optional
    const std::uint64_t count = lines_.count(0, "the region count", lines_.maxLinesLeft());
    for (std::uint64_t k = 0; k < count; ++k) {
      lines_.expectNext("region " + std::to_string(k + 1) + " of " + std::to_string(count));
      lines_.expectWords(4, "i x y attribute [maximum-area]");
      PolyRegion r;
      r.at = {lines_.coordinate(1, "x"), lines_.coordinate(2, "y")};
      r.attribute = lines_.real(3, "the regional attribute");
      if (lines_.size() > 4) {
        const double a = lines_.real(4, "the maximum area");
        if (a > 0) r.maxArea = a;
      }
      r.line = lines_.line();
      out_.regions.push_back(r);
    }
  }

  // The segments chained into closed curves.
  void buildCurves() {
    std::vector<std::vector<std::size_t>> at(nodes_.size());
    for (std::size_t s = 0; s < segments_.size(); ++s) {
      at[segments_[s].a].push_back(s);
      at[segments_[s].b].push_back(s);
    }
    for (std::size_t v = 0; v < nodes_.size(); ++v) {
      if (at[v].empty() || at[v].size() == 2) continue;
      std::string where;
      for (const std::size_t s : at[v])
        where += (where.empty() ? "" : ", ") + std::to_string(segments_[s].line);
      lines_.failAt(segments_[at[v].front()].line,
                    "point " + std::to_string(v + base_) + " ends " + std::to_string(at[v].size()) +
                        (at[v].size() == 1 ? " segment" : " segments") + " (lines " + where +
                        "): the segments must form closed curves, two at every point");
    }
    std::vector<bool> used(segments_.size(), false);
    std::vector<InputCurve> curves;
    for (std::size_t first = 0; first < segments_.size(); ++first) {
      if (used[first]) continue;
      InputCurve curve;
      std::size_t s = first;
      std::uint32_t v = segments_[first].a;
      out_.curveMarkers.push_back(segments_[first].marker);
      while (!used[s]) {
        used[s] = true;
        curve.points.push_back(nodes_[v].at);
        curve.lines.push_back(segments_[s].line);
        v = segments_[s].a == v ? segments_[s].b : segments_[s].a;
        s = at[v][0] == s ? at[v][1] : at[v][0];
      }
      curves.push_back(std::move(curve));
    }
    if (curves.empty())
      lines_.failAt(std::max<std::size_t>(lines_.line(), 1),
                    "the file has no segments: no curve bounds the domain");
    // The outer curve (largest area) last, the others in order.
    std::size_t outer = 0;
    for (std::size_t k = 1; k < curves.size(); ++k)
      if (std::abs(signedArea(curves[k].points)) > std::abs(signedArea(curves[outer].points))) outer = k;
    std::rotate(curves.begin() + outer, curves.begin() + outer + 1, curves.end());
    std::rotate(out_.curveMarkers.begin() + outer, out_.curveMarkers.begin() + outer + 1,
                out_.curveMarkers.end());
    out_.input.curves = std::move(curves);
    for (std::size_t v = 0; v < nodes_.size(); ++v)
      if (at[v].empty()) {
        out_.input.interior.push_back(nodes_[v].at);
        out_.input.interiorLines.push_back(nodes_[v].line);
      }
  }

  void checkHoles() {
    const std::vector<InputCurve>& curves = out_.input.curves;
    std::vector<bool> holed(curves.size(), false);
    for (std::size_t h = 0; h < out_.holes.size(); ++h) {
      bool found = false;
      for (std::size_t k = 0; k + 1 < curves.size(); ++k)
        if (insidePolygon(curves[k].points, out_.holes[h])) holed[k] = found = true;
      if (!found)
        lines_.failAt(out_.holeLines[h],
                      "the hole point is inside no inner curve (HARLEY's holes are the insides of the curves "
                      "within the outer one)");
    }
    for (std::size_t k = 0; k + 1 < curves.size(); ++k)
      if (!holed[k])
        lines_.failAt(
            curves[k].lines.front(),
            "curve " + std::to_string(k + 1) +
                " (from this segment) holds no hole point: HARLEY meshes between the curves, so the "
                "inside of an inner curve must be a hole");
  }

  struct Segment {
    std::uint32_t a, b;
    long long marker;
    std::size_t line;
  };

  TextLines lines_;
  const std::string* nodeText_;
  std::string nodeName_;
  PolyInput out_;
  std::vector<PolyNode> nodes_;
  std::vector<Segment> segments_;
  long long base_ = 1;
};

}  // namespace

std::string triangleBaseName(const std::string& path) {
  for (const char* ext : {".node", ".ele", ".poly"}) {
    const std::string e = ext;
    if (path.size() > e.size() && path.ends_with(e)) return path.substr(0, path.size() - e.size());
  }
  return path;
}

std::string formatTriangleNode(const SolverMesh& mesh) { return formatted(mesh, writeNode); }
std::string formatTriangleEle(const SolverMesh& mesh) { return formatted(mesh, writeEle); }
std::string formatTrianglePoly(const SolverMesh& mesh) { return formatted(mesh, writePoly); }

void writeTriangleFiles(const std::string& base, const SolverMesh& mesh) {
  checkSolverMesh(mesh);
  AtomicFileWriter node(base + ".node"), ele(base + ".ele"), poly(base + ".poly");
  writeNode(node, mesh);
  writeEle(ele, mesh);
  writePoly(poly, mesh);
  node.commit();
  ele.commit();
  poly.commit();
}

PolyInput parsePolyText(const std::string& text, const std::string& name, const std::string* nodeText,
                        const std::string& nodeName) {
  return PolyParser(text, name, nodeText, nodeName.empty() ? triangleBaseName(name) + ".node" : nodeName)
      .parse();
}

PolyInput readPolyFile(const std::string& path) { return parsePolyText(readTextFile(path), path); }

}  // namespace harley
