#include "pipeline/SolverMeshInput.h"

#include <algorithm>
#include <unordered_map>

#include "geometry/Predicates.h"
#include "io/GmshFile.h"
#include "io/Su2File.h"
#include "pipeline/FormatRegistry.h"
#include "util/Errors.h"

namespace harley::pipeline {

namespace {

std::uint64_t directed(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; }

class GridBuilder {
 public:
  explicit GridBuilder(const SolverMeshRead& read) : read_(read), mesh_(read.mesh) {}

  GridRead build() {
    orientTriangles();
    indexEdges();
    assignMarkers();
    chainCurves();
    return assemble();
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& message) const {
    throw InputError(read_.fileName, line, message);
  }
  std::string edgeName(std::uint32_t a, std::uint32_t b) const {
    return std::to_string(a) + "-" + std::to_string(b);
  }
  std::size_t triangleLine(std::size_t t) const {
    return t < read_.triangleLines.size() ? read_.triangleLines[t] : 0;
  }
  std::size_t edgeLine(std::size_t e) const {
    return e < read_.boundaryLines.size() ? read_.boundaryLines[e] : 0;
  }

  void orientTriangles() {
    if (mesh_.triangles.empty()) fail(0, "the mesh has no triangles");
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) {
      auto& c = mesh_.triangles[t];
      const int o = orient2d(mesh_.points[c[0]], mesh_.points[c[1]], mesh_.points[c[2]]);
      if (o == 0)
        fail(triangleLine(t), "triangle " + std::to_string(t) + " has no area (its corners are collinear)");
      if (o < 0) std::swap(c[1], c[2]);
    }
  }

  void indexEdges() {
    cellOf_.reserve(3 * mesh_.triangles.size());
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) {
      const auto& c = mesh_.triangles[t];
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t a = c[i], b = c[(i + 1) % 3];
        if (!cellOf_.emplace(directed(a, b), static_cast<std::uint32_t>(t)).second)
          fail(triangleLine(t), "triangle " + std::to_string(t) + " overlaps triangle " +
                                    std::to_string(cellOf_[directed(a, b)]) + ": both run along " +
                                    edgeName(a, b) + " on the same side");
      }
    }
  }

  bool isBoundary(std::uint32_t a, std::uint32_t b) const {
    return cellOf_.count(directed(a, b)) && !cellOf_.count(directed(b, a));
  }

  // Each marker edge turned to have the domain on its left, and every boundary edge in exactly one marker.
  void assignMarkers() {
    edges_ = mesh_.boundary;
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      BoundaryEdge& edge = edges_[e];
      if (!isBoundary(edge.a, edge.b)) {
        if (!isBoundary(edge.b, edge.a))
          fail(edgeLine(e), "the edge " + edgeName(edge.a, edge.b) + " of marker " +
                                mesh_.markers[edge.marker].name +
                                " is not on the mesh's boundary (no triangle has it on one side only)");
        std::swap(edge.a, edge.b);
      }
      if (!markerEdge_.emplace(directed(edge.a, edge.b), static_cast<std::uint32_t>(e)).second)
        fail(edgeLine(e), "the edge " + edgeName(edge.a, edge.b) + " is in a marker twice");
      if (!leaving_.emplace(edge.a, static_cast<std::uint32_t>(e)).second)
        fail(edgeLine(e),
             "point " + std::to_string(edge.a) +
                 " is on the boundary twice (the boundary touches itself there): HARLEY's curves "
                 "are simple");
    }
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) {
      const auto& c = mesh_.triangles[t];
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t a = c[i], b = c[(i + 1) % 3];
        if (isBoundary(a, b) && !markerEdge_.count(directed(a, b)))
          fail(triangleLine(t), "the boundary edge " + edgeName(a, b) + " of triangle " + std::to_string(t) +
                                    " is in no marker (every boundary edge needs one)");
      }
    }
  }

  // Each marker's edges followed from its first one in file order: closed chains, or a failure.
  void chainCurves() {
    std::vector<bool> used(edges_.size(), false);
    std::vector<std::size_t> chainsOf(mesh_.markers.size(), 0);
    for (std::size_t first = 0; first < edges_.size(); ++first) {
      if (used[first]) continue;
      const std::uint32_t marker = edges_[first].marker;
      Chain chain;
      chain.marker = marker;
      chain.index = chainsOf[marker]++;
      std::size_t e = first;
      while (!used[e]) {
        used[e] = true;
        chain.edges.push_back(e);
        const std::size_t next = leaving_.at(edges_[e].b);
        if (edges_[next].marker != marker)
          fail(read_.markerLines.size() > marker ? read_.markerLines[marker] : edgeLine(e),
               "marker " + mesh_.markers[marker].name + ": its edges do not close: the edge " +
                   edgeName(edges_[e].a, edges_[e].b) + " (line " + std::to_string(edgeLine(e)) +
                   ") runs on into marker " + mesh_.markers[edges_[next].marker].name +
                   "; HARLEY's curves are closed, one marker each");
        e = next;
      }
      chains_.push_back(std::move(chain));
    }
    // The outer curve: the one counter-clockwise chain (exact: orient2d at its lowest vertex).
    std::vector<std::size_t> outer;
    for (std::size_t k = 0; k < chains_.size(); ++k)
      if (counterClockwise(chains_[k])) outer.push_back(k);
    if (outer.size() != 1)
      fail(0, "the mesh has " + std::to_string(outer.size()) +
                  " outer boundaries: HARLEY reads meshes of one connected domain");
    std::rotate(chains_.begin() + outer[0], chains_.begin() + outer[0] + 1, chains_.end());
    for (const Chain& c : chains_) {
      Marker m = mesh_.markers[c.marker];
      if (chainsOf[c.marker] > 1 && c.index > 0) m.name.append(1, '_').append(std::to_string(c.index + 1));
      markers_.push_back(m);
    }
  }

  struct Chain {
    std::uint32_t marker = 0;
    std::size_t index = 0;
    std::vector<std::size_t> edges;
  };

  bool counterClockwise(const Chain& c) const {
    std::size_t low = 0;
    for (std::size_t k = 1; k < c.edges.size(); ++k) {
      const Point2 &p = mesh_.points[edges_[c.edges[k]].a], &q = mesh_.points[edges_[c.edges[low]].a];
      if (p.x < q.x || (p.x == q.x && p.y < q.y)) low = k;
    }
    const std::size_t before = (low + c.edges.size() - 1) % c.edges.size();
    const BoundaryEdge &in = edges_[c.edges[before]], &out = edges_[c.edges[low]];
    return orient2d(mesh_.points[in.a], mesh_.points[out.a], mesh_.points[out.b]) > 0;
  }

  GridRead assemble() {
    GridRead result;
    Grid& g = result.grid;
    const std::size_t n = mesh_.points.size();
    std::vector<std::uint32_t> renumber(n, kNoId);
    std::vector<bool> used(n, false);
    for (const auto& c : mesh_.triangles)
      for (const std::uint32_t v : c) used[v] = true;
    g.curveStart.push_back(0);
    for (const Chain& c : chains_) {
      for (const std::size_t e : c.edges) {
        renumber[edges_[e].a] = static_cast<std::uint32_t>(g.points.size());
        g.points.push_back(mesh_.points[edges_[e].a]);
      }
      g.curveStart.push_back(static_cast<std::uint32_t>(g.points.size()));
    }
    for (std::uint32_t v = 0; v < n; ++v)
      if (used[v] && renumber[v] == kNoId) {
        renumber[v] = static_cast<std::uint32_t>(g.points.size());
        g.points.push_back(mesh_.points[v]);
      }
    g.cellCount = static_cast<std::uint32_t>(mesh_.triangles.size());
    for (std::size_t k = 0; k < chains_.size(); ++k)
      for (const std::size_t e : chains_[k].edges) {
        const BoundaryEdge& edge = edges_[e];
        g.boundaryEdges.push_back(static_cast<std::uint32_t>(g.edgeVertices.size()));
        g.boundaryCurve.push_back(static_cast<std::uint32_t>(k + 1));
        g.edgeVertices.push_back({renumber[edge.a], renumber[edge.b]});
        g.edgeCells.push_back({cellOf_.at(directed(edge.a, edge.b)), kNoId});
      }
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) {
      const auto& c = mesh_.triangles[t];
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t a = c[i], b = c[(i + 1) % 3];
        const auto across = cellOf_.find(directed(b, a));
        if (across == cellOf_.end() || across->second < t)
          continue;  // boundary, or listed from the other cell
        g.edgeVertices.push_back({renumber[a], renumber[b]});
        g.edgeCells.push_back({static_cast<std::uint32_t>(t), across->second});
      }
    }
    result.markers = std::move(markers_);
    return result;
  }

  const SolverMeshRead& read_;
  SolverMesh mesh_;
  std::unordered_map<std::uint64_t, std::uint32_t> cellOf_;      // directed edge -> the cell on its left
  std::unordered_map<std::uint64_t, std::uint32_t> markerEdge_;  // directed boundary edge -> its index
  std::unordered_map<std::uint32_t, std::uint32_t> leaving_;     // boundary point -> the edge leaving it
  std::vector<BoundaryEdge> edges_;
  std::vector<Chain> chains_;
  std::vector<Marker> markers_;
};

}  // namespace

GridRead gridFromSolverMesh(const SolverMeshRead& read) { return GridBuilder(read).build(); }

bool isSolverMeshPath(const std::string& path) {
  const std::string p = lowerCaseName(path);
  return endsInExtension(p, ".su2") || endsInExtension(p, ".msh");
}

GridRead readSolverMeshGrid(const std::string& path) {
  const std::string p = lowerCaseName(path);
  if (p.ends_with(".su2")) return gridFromSolverMesh(readSu2File(path));
  if (p.ends_with(".msh")) return gridFromSolverMesh(readMshFile(path));
  throw InputError(path, 0, "not a mesh HARLEY reads (.su2 or .msh)");
}

}  // namespace harley::pipeline
