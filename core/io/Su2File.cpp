#include "io/Su2File.h"

#include <algorithm>
#include <charconv>
#include <optional>
#include <set>

#include "io/AtomicFile.h"
#include "io/Lexer.h"
#include "io/SolverMeshText.h"
#include "io/TextLines.h"
#include "util/Errors.h"

namespace harley {

namespace {

constexpr int kSu2Line = 3, kSu2Triangle = 5;

void writeSu2(TextWriter& out, const SolverMesh& mesh) {
  checkSolverMesh(mesh);
  out.write("NDIME= 2\nNELEM= ");
  out.writeInt(static_cast<long long>(mesh.triangles.size()));
  out.write('\n');
  for (const auto& t : mesh.triangles) {
    out.write("5");
    for (const std::uint32_t v : t) {
      out.write(' ');
      out.writeInt(v);
    }
    out.write('\n');
  }
  out.write("NPOIN= ");
  out.writeInt(static_cast<long long>(mesh.points.size()));
  out.write('\n');
  for (const Point2& p : mesh.points) {
    writeShortestReal(out, p.x);
    out.write(' ');
    writeShortestReal(out, p.y);
    out.write('\n');
  }
  out.write("NMARK= ");
  out.writeInt(static_cast<long long>(mesh.markers.size()));
  out.write('\n');
  for (std::size_t m = 0; m < mesh.markers.size(); ++m) {
    std::size_t count = 0;
    for (const BoundaryEdge& e : mesh.boundary) count += e.marker == m;
    out.write("MARKER_TAG= ");
    out.write(mesh.markers[m].name);
    out.write("\nMARKER_ELEMS= ");
    out.writeInt(static_cast<long long>(count));
    out.write('\n');
    for (const BoundaryEdge& e : mesh.boundary) {
      if (e.marker != m) continue;
      out.write("3 ");
      out.writeInt(e.a);
      out.write(' ');
      out.writeInt(e.b);
      out.write('\n');
    }
  }
}

// "NELEM= 8" or "NELEM=8": the keyword, and what follows the '=' (trimmed); nullopt for a line that is no
// keyword.
struct Keyword {
  std::string key;
  std::string value;
};
std::optional<Keyword> keywordOf(std::string_view line) {
  const std::size_t eq = line.find('=');
  if (eq == std::string_view::npos || eq == 0) return std::nullopt;
  for (std::size_t k = 0; k < eq; ++k) {
    const char c = line[k];
    if (!((c >= 'A' && c <= 'Z') || c == '_')) return std::nullopt;
  }
  std::string_view v = line.substr(eq + 1);
  while (!v.empty() && (v.front() == ' ' || v.front() == '\t')) v.remove_prefix(1);
  return Keyword{std::string(line.substr(0, eq)), std::string(v)};
}

std::string elementTypeName(std::uint64_t type) {
  switch (type) {
    case 3:
      return "3 (a line)";
    case 5:
      return "5 (a triangle)";
    case 9:
      return "9 (a quadrilateral)";
    case 10:
      return "10 (a tetrahedron)";
    case 12:
      return "12 (a hexahedron)";
    case 13:
      return "13 (a prism)";
    case 14:
      return "14 (a pyramid)";
    default:
      return std::to_string(type) + " (not an SU2 element type)";
  }
}

class Su2Parser {
 public:
  Su2Parser(const std::string& text, const std::string& name) : lines_(text, name, '%') {
    out_.fileName = name;
  }

  SolverMeshRead parse() {
    while (lines_.next()) {
      const std::optional<Keyword> k = keywordOf(lines_.text());
      if (!k) lines_.fail("expected a keyword (NDIME=, NELEM=, NPOIN= or NMARK=), found " + quoted());
      if (k->key == "NDIME") {
        once(seenDime_, "NDIME=");
        if (countOf(*k, "the dimension", 1u << 20) != 2)
          lines_.fail("NDIME= " + k->value + ": HARLEY reads 2-D meshes (NDIME= 2)");
      } else if (k->key == "NELEM") {
        once(seenElem_, "NELEM=");
        readElements(*k);
      } else if (k->key == "NPOIN") {
        once(seenPoin_, "NPOIN=");
        readPoints(*k);
      } else if (k->key == "NMARK") {
        once(seenMark_, "NMARK=");
        readMarkers(*k);
      } else if (k->key == "NZONE") {
        if (countOf(*k, "the number of zones", 1u << 20) != 1)
          lines_.fail("NZONE= " + k->value + ": HARLEY reads single-zone meshes");
      } else {
        lines_.fail("unexpected keyword " + k->key + "= (HARLEY reads NDIME=, NELEM=, NPOIN= and NMARK=)");
      }
    }
    const std::size_t end = lines_.line() > 0 ? lines_.line() : 1;
    if (!seenDime_) lines_.failAt(end, "the file has no NDIME= line");
    if (!seenElem_) lines_.failAt(end, "the file has no NELEM= section");
    if (!seenPoin_) lines_.failAt(end, "the file has no NPOIN= section");
    if (!seenMark_) lines_.failAt(end, "the file has no NMARK= section (a mesh needs its boundary markers)");
    checkIndices();
    return std::move(out_);
  }

 private:
  std::string quoted() const { return Lexer::quote(lines_.text()); }

  void once(bool& seen, const char* what) {
    if (seen) lines_.fail(std::string("a second ") + what + " section");
    seen = true;
  }

  // The first number after the '=' ("NPOIN= 9 9" has a second, ignored), at most `maxValue`.
  std::uint64_t countOf(const Keyword& k, const char* what, std::uint64_t maxValue) {
    std::string_view v = k.value;
    v = v.substr(0, std::min(v.find_first_of(" \t"), v.size()));
    std::uint64_t value = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), value);
    if (v.empty() || ec != std::errc() || end != v.data() + v.size())
      lines_.fail(k.key + "= takes " + what + ", a whole number >= 0, not " + Lexer::quote(k.value));
    if (value > maxValue)
      lines_.fail(k.key + "= " + std::string(v) + ": the file is too short to hold that many records");
    return value;
  }
  std::uint64_t countOf(const Keyword& k, const char* what) {
    return countOf(k, what, lines_.maxLinesLeft());
  }

  void expectRecord(const std::string& section, std::uint64_t count, std::uint64_t k) {
    if (!lines_.next() || keywordOf(lines_.text()))
      lines_.failAt(lines_.line() > 0 ? lines_.line() : 1,
                    section + " " + std::to_string(count) + " announces " + std::to_string(count) +
                        " records but the section has " + std::to_string(k));
  }

  void readElements(const Keyword& k) {
    const std::uint64_t m = countOf(k, "the element count NELEM");
    out_.mesh.triangles.reserve(m);
    for (std::uint64_t e = 0; e < m; ++e) {
      expectRecord("NELEM=", m, e);
      const std::uint64_t type = lines_.count(0, "the element type", 1u << 20);
      if (type != kSu2Triangle)
        lines_.fail("element " + std::to_string(e) + " has type " + elementTypeName(type) +
                    ": HARLEY reads triangle meshes (type 5)");
      lines_.expectWords(4, "5 i j k");
      if (lines_.size() > 5) lines_.fail("a triangle has 3 points (and an optional index)");
      std::array<std::uint32_t, 3> t{};
      for (int c = 0; c < 3; ++c)
        t[c] = static_cast<std::uint32_t>(lines_.count(1 + c, "a point index", 0xFFFFFFFEu));
      out_.mesh.triangles.push_back(t);
      out_.triangleLines.push_back(lines_.line());
    }
  }

  void readPoints(const Keyword& k) {
    const std::uint64_t n = countOf(k, "the point count NPOIN");
    out_.mesh.points.reserve(n);
    for (std::uint64_t p = 0; p < n; ++p) {
      expectRecord("NPOIN=", n, p);
      lines_.expectWords(2, "x y");
      if (lines_.size() > 3) lines_.fail("a 2-D point has x and y (and an optional index)");
      out_.mesh.points.push_back({lines_.coordinate(0, "x"), lines_.coordinate(1, "y")});
      pointLines_.push_back(lines_.line());
    }
  }

  void readMarkers(const Keyword& k) {
    const std::uint64_t b = countOf(k, "the marker count NMARK");
    std::set<std::string> names;
    for (std::uint64_t m = 0; m < b; ++m) {
      if (!lines_.next())
        lines_.failAt(lines_.line(), "NMARK= " + std::to_string(b) + " announces " + std::to_string(b) +
                                         " markers but the file has " + std::to_string(m));
      const std::optional<Keyword> tag = keywordOf(lines_.text());
      if (!tag || tag->key != "MARKER_TAG")
        lines_.fail("expected MARKER_TAG= for marker " + std::to_string(m + 1));
      if (const auto problem = markerNameProblem(tag->value))
        lines_.fail("marker " + Lexer::quote(tag->value) + ": " + *problem);
      if (!names.insert(tag->value).second) lines_.fail("a second marker named " + tag->value);
      Marker marker;
      marker.name = tag->value;
      out_.mesh.markers.push_back(marker);
      out_.markerLines.push_back(lines_.line());
      if (!lines_.next()) lines_.failAt(lines_.line(), "the file ends before MARKER_ELEMS= of " + tag->value);
      const std::optional<Keyword> elems = keywordOf(lines_.text());
      if (!elems || elems->key != "MARKER_ELEMS")
        lines_.fail("expected MARKER_ELEMS= for marker " + tag->value);
      const std::uint64_t e = countOf(*elems, "the edge count MARKER_ELEMS");
      for (std::uint64_t i = 0; i < e; ++i) {
        expectRecord("MARKER_ELEMS=", e, i);
        const std::uint64_t type = lines_.count(0, "the element type", 1u << 20);
        if (type != kSu2Line)
          lines_.fail("marker " + tag->value + " has an element of type " + elementTypeName(type) +
                      ": a 2-D marker holds lines (type 3)");
        lines_.expectWords(3, "3 i j");
        if (lines_.size() > 3) lines_.fail("a line has 2 points");
        BoundaryEdge edge;
        edge.a = static_cast<std::uint32_t>(lines_.count(1, "a point index", 0xFFFFFFFEu));
        edge.b = static_cast<std::uint32_t>(lines_.count(2, "a point index", 0xFFFFFFFEu));
        edge.marker = static_cast<std::uint32_t>(m);
        out_.mesh.boundary.push_back(edge);
        out_.boundaryLines.push_back(lines_.line());
      }
    }
  }

  void checkIndices() const {
    const std::size_t n = out_.mesh.points.size();
    const auto fail = [&](std::size_t line, std::uint32_t v) {
      lines_.failAt(line, "point index " + std::to_string(v) +
                              " is out of range (NPOIN= " + std::to_string(n) + ", indices 0 to " +
                              std::to_string(n == 0 ? 0 : n - 1) + ")");
    };
    for (std::size_t t = 0; t < out_.mesh.triangles.size(); ++t)
      for (const std::uint32_t v : out_.mesh.triangles[t])
        if (v >= n) fail(out_.triangleLines[t], v);
    for (std::size_t e = 0; e < out_.mesh.boundary.size(); ++e)
      for (const std::uint32_t v : {out_.mesh.boundary[e].a, out_.mesh.boundary[e].b})
        if (v >= n) fail(out_.boundaryLines[e], v);
  }

  TextLines lines_;
  SolverMeshRead out_;
  std::vector<std::size_t> pointLines_;
  bool seenDime_ = false, seenElem_ = false, seenPoin_ = false, seenMark_ = false;
};

}  // namespace

std::string formatSu2(const SolverMesh& mesh) {
  StringWriter out(64 * (mesh.points.size() + mesh.triangles.size()));
  writeSu2(out, mesh);
  return out.take();
}

void writeSu2File(const std::string& path, const SolverMesh& mesh) {
  AtomicFileWriter out(path);
  writeSu2(out, mesh);
  out.commit();
}

SolverMeshRead parseSu2Text(const std::string& text, const std::string& name) {
  return Su2Parser(text, name).parse();
}

SolverMeshRead readSu2File(const std::string& path) { return parseSu2Text(readTextFile(path), path); }

}  // namespace harley
