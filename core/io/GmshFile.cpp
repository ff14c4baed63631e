#include "io/GmshFile.h"

#include <algorithm>
#include <limits>
#include <map>
#include <unordered_map>

#include "io/AtomicFile.h"
#include "io/Lexer.h"
#include "io/SolverMeshText.h"
#include "io/TextLines.h"
#include "util/Errors.h"

namespace harley {

namespace {

constexpr int kMshLine = 1, kMshTriangle = 2, kMshPoint = 15;
constexpr std::uint32_t kNone = 0xFFFFFFFFu;
constexpr const char* kSurfaceName = "domain";

// ---- writing ----

// Which entity each point belongs to: the curve (marker) of its first boundary edge, else the surface.
std::vector<std::uint32_t> entityOfPoints(const SolverMesh& mesh) {
  std::vector<std::uint32_t> curve(mesh.points.size(), kNone);
  for (const BoundaryEdge& e : mesh.boundary)
    for (const std::uint32_t v : {e.a, e.b})
      if (curve[v] == kNone) curve[v] = e.marker;
  return curve;
}

struct Box {
  double lo[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  double hi[2] = {std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  void add(const Point2& p) {
    lo[0] = std::min(lo[0], p.x), lo[1] = std::min(lo[1], p.y);
    hi[0] = std::max(hi[0], p.x), hi[1] = std::max(hi[1], p.y);
  }
  void write(TextWriter& out) const {
    const bool empty = lo[0] > hi[0];
    for (int k = 0; k < 2; ++k) {
      writeShortestReal(out, empty ? 0.0 : lo[k]);
      out.write(' ');
    }
    out.write("0 ");
    for (int k = 0; k < 2; ++k) {
      writeShortestReal(out, empty ? 0.0 : hi[k]);
      out.write(' ');
    }
    out.write("0 ");
  }
};

void writeInts(TextWriter& out, std::initializer_list<long long> values) {
  bool first = true;
  for (const long long v : values) {
    if (!first) out.write(' ');
    out.writeInt(v);
    first = false;
  }
  out.write('\n');
}

void writePoint(TextWriter& out, const Point2& p) {
  writeShortestReal(out, p.x);
  out.write(' ');
  writeShortestReal(out, p.y);
  out.write(" 0\n");
}

void writeHeader(TextWriter& out, const SolverMesh& mesh, const char* version) {
  out.write("$MeshFormat\n");
  out.write(version);
  out.write(" 0 8\n$EndMeshFormat\n$PhysicalNames\n");
  out.writeInt(static_cast<long long>(mesh.markers.size() + 1));
  out.write('\n');
  for (std::size_t m = 0; m < mesh.markers.size(); ++m) {
    out.write("1 ");
    out.writeInt(static_cast<long long>(m + 1));
    out.write(" \"");
    out.write(mesh.markers[m].name);
    out.write("\"\n");
  }
  out.write("2 1 \"");
  out.write(kSurfaceName);
  out.write("\"\n$EndPhysicalNames\n");
}

void writeMsh41(TextWriter& out, const SolverMesh& mesh) {
  writeHeader(out, mesh, "4.1");
  const std::size_t markers = mesh.markers.size();
  const std::vector<std::uint32_t> entity = entityOfPoints(mesh);
  // Entity e < markers is curve e + 1; e == markers is the surface.
  std::vector<std::vector<std::uint32_t>> nodesOf(markers + 1);
  for (std::uint32_t v = 0; v < mesh.points.size(); ++v)
    nodesOf[entity[v] == kNone ? markers : entity[v]].push_back(v);
  std::vector<Box> boxes(markers + 1);
  for (const BoundaryEdge& e : mesh.boundary) {
    boxes[e.marker].add(mesh.points[e.a]);
    boxes[e.marker].add(mesh.points[e.b]);
  }
  for (const Point2& p : mesh.points) boxes[markers].add(p);

  out.write("$Entities\n");
  writeInts(out, {0, static_cast<long long>(markers), 1, 0});
  for (std::size_t m = 0; m < markers; ++m) {
    out.writeInt(static_cast<long long>(m + 1));
    out.write(' ');
    boxes[m].write(out);
    out.write("1 ");
    out.writeInt(static_cast<long long>(m + 1));
    out.write(" 0\n");  // physical tag m + 1; a closed curve: no bounding points
  }
  out.write("1 ");
  boxes[markers].write(out);
  out.write("1 1 ");
  out.writeInt(static_cast<long long>(markers));
  for (std::size_t m = 0; m < markers; ++m) {
    out.write(' ');
    out.writeInt(static_cast<long long>(m + 1));  // every curve has the domain on its left: positive
  }
  out.write("\n$EndEntities\n");

  std::size_t blocks = 0;
  for (const auto& nodes : nodesOf) blocks += !nodes.empty();
  out.write("$Nodes\n");
  writeInts(out, {static_cast<long long>(blocks), static_cast<long long>(mesh.points.size()),
                  mesh.points.empty() ? 0 : 1, static_cast<long long>(mesh.points.size())});
  for (std::size_t e = 0; e <= markers; ++e) {
    if (nodesOf[e].empty()) continue;
    writeInts(out, {e == markers ? 2 : 1, static_cast<long long>(e == markers ? 1 : e + 1), 0,
                    static_cast<long long>(nodesOf[e].size())});
    for (const std::uint32_t v : nodesOf[e]) writeInts(out, {static_cast<long long>(v) + 1});
    for (const std::uint32_t v : nodesOf[e]) writePoint(out, mesh.points[v]);
  }
  out.write("$EndNodes\n");

  std::vector<std::size_t> edgesOf(markers, 0);
  for (const BoundaryEdge& e : mesh.boundary) ++edgesOf[e.marker];
  std::size_t elementBlocks = !mesh.triangles.empty();
  for (const std::size_t n : edgesOf) elementBlocks += n > 0;
  const std::size_t elements = mesh.boundary.size() + mesh.triangles.size();
  out.write("$Elements\n");
  writeInts(out, {static_cast<long long>(elementBlocks), static_cast<long long>(elements), elements ? 1 : 0,
                  static_cast<long long>(elements)});
  long long tag = 1;
  for (std::size_t m = 0; m < markers; ++m) {
    if (edgesOf[m] == 0) continue;
    writeInts(out, {1, static_cast<long long>(m + 1), kMshLine, static_cast<long long>(edgesOf[m])});
    for (const BoundaryEdge& e : mesh.boundary)
      if (e.marker == m) writeInts(out, {tag++, e.a + 1LL, e.b + 1LL});
  }
  if (!mesh.triangles.empty()) {
    writeInts(out, {2, 1, kMshTriangle, static_cast<long long>(mesh.triangles.size())});
    for (const auto& t : mesh.triangles) writeInts(out, {tag++, t[0] + 1LL, t[1] + 1LL, t[2] + 1LL});
  }
  out.write("$EndElements\n");
}

void writeMsh22(TextWriter& out, const SolverMesh& mesh) {
  writeHeader(out, mesh, "2.2");
  out.write("$Nodes\n");
  writeInts(out, {static_cast<long long>(mesh.points.size())});
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    out.writeInt(static_cast<long long>(v + 1));
    out.write(' ');
    writePoint(out, mesh.points[v]);
  }
  out.write("$EndNodes\n$Elements\n");
  writeInts(out, {static_cast<long long>(mesh.boundary.size() + mesh.triangles.size())});
  long long tag = 1;
  for (std::size_t m = 0; m < mesh.markers.size(); ++m)
    for (const BoundaryEdge& e : mesh.boundary)
      if (e.marker == m) {
        const long long k = static_cast<long long>(m + 1);
        writeInts(out, {tag++, kMshLine, 2, k, k, e.a + 1LL, e.b + 1LL});
      }
  for (const auto& t : mesh.triangles)
    writeInts(out, {tag++, kMshTriangle, 2, 1, 1, t[0] + 1LL, t[1] + 1LL, t[2] + 1LL});
  out.write("$EndElements\n");
}

void writeMsh(TextWriter& out, const SolverMesh& mesh, MshVersion version) {
  checkSolverMesh(mesh);
  if (version == MshVersion::V41)
    writeMsh41(out, mesh);
  else
    writeMsh22(out, mesh);
}

// ---- reading ----

std::string elementTypeName(long long type) {
  switch (type) {
    case 1:
      return "1 (a 2-node line)";
    case 2:
      return "2 (a 3-node triangle)";
    case 3:
      return "3 (a 4-node quadrangle)";
    case 4:
      return "4 (a tetrahedron)";
    case 5:
      return "5 (a hexahedron)";
    case 6:
      return "6 (a prism)";
    case 7:
      return "7 (a pyramid)";
    case 8:
      return "8 (a 3-node line)";
    case 9:
      return "9 (a 6-node triangle)";
    case 10:
      return "10 (a 9-node quadrangle)";
    case 15:
      return "15 (a point)";
    default:
      return std::to_string(type);
  }
}

class MshParser {
 public:
  MshParser(const std::string& text, const std::string& name) : lines_(text, name) { out_.fileName = name; }

  SolverMeshRead parse() {
    lines_.expectNext("$MeshFormat");
    if (lines_.word(0) != "$MeshFormat") lines_.fail("a Gmsh mesh starts with $MeshFormat");
    readFormat();
    bool nodes = false, elements = false;
    while (lines_.next()) {
      const std::string_view section = lines_.word(0);
      if (section == "$PhysicalNames") {
        readPhysicalNames();
      } else if (section == "$Entities" && version41_) {
        readEntities();
      } else if (section == "$Nodes") {
        if (nodes) lines_.fail("a second $Nodes section");
        nodes = true;
        version41_ ? readNodes41() : readNodes22();
      } else if (section == "$Elements") {
        if (!nodes) lines_.fail("$Elements before $Nodes");
        if (elements) lines_.fail("a second $Elements section");
        elements = true;
        version41_ ? readElements41() : readElements22();
      } else if (section.starts_with("$") && !section.starts_with("$End")) {
        skipSection(section);
      } else {
        lines_.fail("expected a section ($Nodes, $Elements, ...), found " + Lexer::quote(lines_.text()));
      }
    }
    if (!nodes) lines_.failAt(std::max<std::size_t>(lines_.line(), 1), "the file has no $Nodes section");
    if (!elements)
      lines_.failAt(std::max<std::size_t>(lines_.line(), 1), "the file has no $Elements section");
    orderByTag();
    buildMarkers();
    return std::move(out_);
  }

 private:
  void readFormat() {
    lines_.expectNext("the format line");
    lines_.expectWords(3, "version file-type data-size");
    const std::string_view v = lines_.word(0);
    if (v == "4.1")
      version41_ = true;
    else if (!v.starts_with("2."))
      lines_.fail("MSH version " + std::string(v) + ": HARLEY reads versions 4.1 and 2.2");
    if (lines_.word(1) != "0") lines_.fail("a binary MSH file: HARLEY reads ASCII ones (file-type 0)");
    endSection("$EndMeshFormat");
  }

  void endSection(std::string_view end) {
    lines_.expectNext(std::string(end));
    if (lines_.word(0) != end)
      lines_.fail("expected " + std::string(end) + ", found " + Lexer::quote(lines_.text()));
  }

  void skipSection(std::string_view section) {
    const std::string end = "$End" + std::string(section.substr(1));
    const std::size_t start = lines_.line();
    while (lines_.next())
      if (lines_.word(0) == end) return;
    lines_.failAt(start, std::string(section) + " has no " + end);
  }

  std::uint64_t countLine(const char* what) {
    lines_.expectNext(what);
    return lines_.count(0, what, lines_.maxLinesLeft());
  }

  void readPhysicalNames() {
    const std::uint64_t n = countLine("the number of physical names");
    for (std::uint64_t k = 0; k < n; ++k) {
      lines_.expectNext("a physical name");
      if (lines_.word(0).starts_with("$"))
        lines_.fail("$PhysicalNames announces " + std::to_string(n) + " names but has " + std::to_string(k));
      lines_.expectWords(3, "dimension tag \"name\"");
      const long long dim = lines_.integer(0, "the dimension");
      const long long tag = lines_.integer(1, "the physical tag");
      std::string_view text = lines_.text();
      const std::size_t q = text.find('"');
      const std::size_t r = text.rfind('"');
      if (q == std::string_view::npos || r == q) lines_.fail("a physical name is written in double quotes");
      std::string name(text.substr(q + 1, r - q - 1));
      for (char& c : name)
        if (c == ' ' || c == '\t') c = '_';
      if (dim == 1) {
        if (const auto problem = markerNameProblem(name)) lines_.fail(*problem + ": " + Lexer::quote(name));
        names_[tag] = {name, lines_.line()};
      }
    }
    endSection("$EndPhysicalNames");
  }

  void readEntities() {
    lines_.expectNext("the entity counts");
    lines_.expectWords(4, "numPoints numCurves numSurfaces numVolumes");
    const std::uint64_t points = lines_.count(0, "numPoints", lines_.maxLinesLeft());
    const std::uint64_t curves = lines_.count(1, "numCurves", lines_.maxLinesLeft());
    const std::uint64_t surfaces = lines_.count(2, "numSurfaces", lines_.maxLinesLeft());
    if (lines_.count(3, "numVolumes", lines_.maxLinesLeft()) != 0)
      lines_.fail("a 3-D model: HARLEY reads 2-D meshes");
    for (std::uint64_t k = 0; k < points; ++k) lines_.expectNext("a point entity");
    for (std::uint64_t k = 0; k < curves; ++k) {
      lines_.expectNext("a curve entity");
      lines_.expectWords(9, "tag, its bounding box and its physical tags");
      const long long tag = lines_.integer(0, "the curve tag");
      const std::uint64_t physicals = lines_.count(7, "numPhysicalTags", 1u << 20);
      if (physicals > 0) {
        lines_.expectWords(9 + physicals, "the curve's physical tags");
        curvePhysical_[tag] = lines_.integer(8, "a physical tag");
      }
    }
    for (std::uint64_t k = 0; k < surfaces; ++k) lines_.expectNext("a surface entity");
    endSection("$EndEntities");
  }

  std::uint32_t addNode(long long tag, double x, double y, double z) {
    if (z != 0)
      lines_.fail("node " + std::to_string(tag) + " has z = " + std::to_string(z) +
                  ": a 2-D mesh lies in z = 0");
    if (!nodeIndex_.emplace(tag, static_cast<std::uint32_t>(out_.mesh.points.size())).second)
      lines_.fail("node " + std::to_string(tag) + " is defined twice");
    out_.mesh.points.push_back({x, y});
    return 0;
  }

  void readNodes22() {
    const std::uint64_t n = countLine("the number of nodes");
    for (std::uint64_t k = 0; k < n; ++k) {
      expectRecord("$Nodes", n, k);
      lines_.expectWords(4, "tag x y z");
      addNode(lines_.integer(0, "the node tag"), lines_.coordinate(1, "x"), lines_.coordinate(2, "y"),
              lines_.real(3, "z"));
    }
    endSection("$EndNodes");
  }

  void readNodes41() {
    lines_.expectNext("the node counts");
    lines_.expectWords(4, "numEntityBlocks numNodes minNodeTag maxNodeTag");
    const std::uint64_t blocks = lines_.count(0, "numEntityBlocks", lines_.maxLinesLeft());
    const std::uint64_t total = lines_.count(1, "numNodes", lines_.maxLinesLeft());
    for (std::uint64_t b = 0; b < blocks; ++b) {
      lines_.expectNext("a node block");
      lines_.expectWords(4, "entityDim entityTag parametric numNodesInBlock");
      const long long dim = lines_.integer(0, "entityDim");
      const bool parametric = lines_.integer(2, "parametric") != 0;
      const std::uint64_t n = lines_.count(3, "numNodesInBlock", lines_.maxLinesLeft());
      std::vector<long long> tags;
      std::vector<std::size_t> tagLines;
      for (std::uint64_t k = 0; k < n; ++k) {
        expectRecord("the node block", n, k);
        tags.push_back(lines_.integer(0, "a node tag"));
      }
      const std::size_t words = 3 + (parametric ? static_cast<std::size_t>(std::max(0LL, dim)) : 0);
      for (std::uint64_t k = 0; k < n; ++k) {
        expectRecord("the node block", n, k);
        lines_.expectWords(words, "x y z");
        addNode(tags[k], lines_.coordinate(0, "x"), lines_.coordinate(1, "y"), lines_.real(2, "z"));
      }
    }
    if (out_.mesh.points.size() != total)
      lines_.fail("$Nodes announces " + std::to_string(total) + " nodes but its blocks hold " +
                  std::to_string(out_.mesh.points.size()));
    endSection("$EndNodes");
  }

  void expectRecord(const std::string& section, std::uint64_t count, std::uint64_t k) {
    lines_.expectNext("a record of " + section);
    if (lines_.word(0).starts_with("$"))
      lines_.fail(section + " announces " + std::to_string(count) + " records but holds " +
                  std::to_string(k));
  }

  std::uint32_t node(std::size_t word) {
    const long long tag = lines_.integer(word, "a node tag");
    const auto it = nodeIndex_.find(tag);
    if (it == nodeIndex_.end()) lines_.fail("node " + std::to_string(tag) + " is not in $Nodes");
    return it->second;
  }

  // An element of `type` whose nodes start at word `first`, on the curve group `group`.
  void addElement(long long type, std::size_t first, long long group) {
    if (type == kMshPoint) return;
    if (type == kMshTriangle) {
      lines_.expectWords(first + 3, "a triangle's 3 nodes");
      out_.mesh.triangles.push_back({node(first), node(first + 1), node(first + 2)});
      out_.triangleLines.push_back(lines_.line());
    } else if (type == kMshLine) {
      lines_.expectWords(first + 2, "a line's 2 nodes");
      out_.mesh.boundary.push_back({node(first), node(first + 1), 0});
      out_.boundaryLines.push_back(lines_.line());
      lineGroup_.push_back(group);
    } else {
      lines_.fail("an element of type " + elementTypeName(type) +
                  ": HARLEY reads triangles (2), lines (1) and points (15)");
    }
  }

  void readElements22() {
    const std::uint64_t m = countLine("the number of elements");
    for (std::uint64_t k = 0; k < m; ++k) {
      expectRecord("$Elements", m, k);
      lines_.expectWords(3, "tag type number-of-tags");
      const long long type = lines_.integer(1, "the element type");
      const std::uint64_t ntags = lines_.count(2, "the number of tags", 64);
      lines_.expectWords(3 + ntags, "the element's tags");
      const long long physical = ntags > 0 ? lines_.integer(3, "the physical tag") : 0;
      const long long elementary = ntags > 1 ? lines_.integer(4, "the elementary tag") : 0;
      // A group key: the physical curve, or (negative) the elementary one when it has none.
      addElement(type, 3 + ntags, physical > 0 ? physical : -elementary - 1);
    }
    endSection("$EndElements");
  }

  void readElements41() {
    lines_.expectNext("the element counts");
    lines_.expectWords(4, "numEntityBlocks numElements minElementTag maxElementTag");
    const std::uint64_t blocks = lines_.count(0, "numEntityBlocks", lines_.maxLinesLeft());
    for (std::uint64_t b = 0; b < blocks; ++b) {
      lines_.expectNext("an element block");
      lines_.expectWords(4, "entityDim entityTag elementType numElementsInBlock");
      const long long entity = lines_.integer(1, "entityTag");
      const long long type = lines_.integer(2, "elementType");
      const std::uint64_t n = lines_.count(3, "numElementsInBlock", lines_.maxLinesLeft());
      const auto physical = curvePhysical_.find(entity);
      const long long group = physical != curvePhysical_.end() ? physical->second : -entity - 1;
      for (std::uint64_t k = 0; k < n; ++k) {
        expectRecord("the element block", n, k);
        addElement(type, 1, group);
      }
    }
    endSection("$EndElements");
  }

  // The points in increasing node-tag order (a 4.1 file lists them entity by entity; their tags are the
  // mesh's numbering), the elements renumbered to match.
  void orderByTag() {
    std::vector<std::pair<long long, std::uint32_t>> byTag(nodeIndex_.begin(), nodeIndex_.end());
    std::sort(byTag.begin(), byTag.end());
    std::vector<std::uint32_t> renumber(byTag.size());
    std::vector<Point2> points(byTag.size());
    for (std::size_t k = 0; k < byTag.size(); ++k) {
      renumber[byTag[k].second] = static_cast<std::uint32_t>(k);
      points[k] = out_.mesh.points[byTag[k].second];
    }
    out_.mesh.points = std::move(points);
    for (auto& t : out_.mesh.triangles)
      for (std::uint32_t& v : t) v = renumber[v];
    for (BoundaryEdge& e : out_.mesh.boundary) e.a = renumber[e.a], e.b = renumber[e.b];
  }

  // Markers in increasing group order: physical curves first (by tag), then unnamed elementary ones.
  void buildMarkers() {
    std::vector<long long> groups(lineGroup_.begin(), lineGroup_.end());
    std::sort(groups.begin(), groups.end(), [](long long a, long long b) {
      if ((a > 0) != (b > 0)) return a > 0;
      return a > 0 ? a < b : a > b;
    });
    groups.erase(std::unique(groups.begin(), groups.end()), groups.end());
    std::map<long long, std::uint32_t> index;
    for (const long long g : groups) {
      index[g] = static_cast<std::uint32_t>(out_.mesh.markers.size());
      Marker m = defaultMarker(out_.mesh.markers.size());
      std::size_t line = 0;
      if (const auto it = names_.find(g); g > 0 && it != names_.end()) {
        m.name = it->second.first;
        line = it->second.second;
      }
      out_.mesh.markers.push_back(m);
      out_.markerLines.push_back(line);
    }
    for (std::size_t e = 0; e < out_.mesh.boundary.size(); ++e)
      out_.mesh.boundary[e].marker = index[lineGroup_[e]];
    // Grouped by marker, file order within each (a stable sort).
    std::vector<std::size_t> order(out_.mesh.boundary.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return out_.mesh.boundary[a].marker < out_.mesh.boundary[b].marker;
    });
    std::vector<BoundaryEdge> edges;
    std::vector<std::size_t> lines;
    for (const std::size_t k : order) {
      edges.push_back(out_.mesh.boundary[k]);
      lines.push_back(out_.boundaryLines[k]);
    }
    out_.mesh.boundary = std::move(edges);
    out_.boundaryLines = std::move(lines);
  }

  TextLines lines_;
  SolverMeshRead out_;
  bool version41_ = false;
  std::map<long long, std::pair<std::string, std::size_t>> names_;  // physical curve tag -> name, line
  std::map<long long, long long> curvePhysical_;                    // curve entity -> physical tag
  std::unordered_map<long long, std::uint32_t> nodeIndex_;
  std::vector<long long> lineGroup_;
};

}  // namespace

std::string formatMsh(const SolverMesh& mesh, MshVersion version) {
  StringWriter out(64 * (mesh.points.size() + mesh.triangles.size()));
  writeMsh(out, mesh, version);
  return out.take();
}

void writeMshFile(const std::string& path, const SolverMesh& mesh, MshVersion version) {
  AtomicFileWriter out(path);
  writeMsh(out, mesh, version);
  out.commit();
}

SolverMeshRead parseMshText(const std::string& text, const std::string& name) {
  return MshParser(text, name).parse();
}

SolverMeshRead readMshFile(const std::string& path) { return parseMshText(readTextFile(path), path); }

}  // namespace harley
