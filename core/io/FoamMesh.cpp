#include "io/FoamMesh.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include "geometry/Predicates.h"
#include "io/AtomicFile.h"
#include "util/Errors.h"

namespace harley {

namespace {

namespace fs = std::filesystem;

// A face's corners: four for a prism's side, three (the last kNoCorner) for its ends.
using Face = std::array<std::uint32_t, 4>;
constexpr std::uint32_t kNoCorner = 0xFFFFFFFF;

struct Patch {
  std::string name;
  std::string type;
  std::size_t start = 0;
  std::size_t count = 0;
};

// The prism mesh's faces in file order with their owners and (internal faces only) neighbours.
struct FoamFaces {
  std::vector<Face> faces;
  std::vector<std::uint32_t> owner;
  std::vector<std::uint32_t> neighbour;
  std::vector<Patch> patches;
};

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; }

// True when every edge of `marker` lies on one straight line (exact orient2d): its faces are one plane.
bool isStraight(const SolverMesh& mesh, std::uint32_t marker) {
  std::optional<std::pair<Point2, Point2>> line;
  for (const BoundaryEdge& e : mesh.boundary) {
    if (e.marker != marker) continue;
    const Point2 a = mesh.points[e.a], b = mesh.points[e.b];
    if (!line) {
      line = std::pair{a, b};
      continue;
    }
    if (orient2d(line->first, line->second, a) != 0 || orient2d(line->first, line->second, b) != 0)
      return false;
  }
  return true;
}

// OpenFOAM refuses a symmetryPlane patch that is not planar ("split the patch into planar parts or use the
// symmetry patch type"), and a marker is often a whole closed curve: so a symmetry marker is a
// symmetryPlane when its edges lie on one line, and a symmetry patch otherwise.
const char* patchType(const SolverMesh& mesh, std::uint32_t marker) {
  switch (mesh.markers[marker].kind) {
    case MarkerKind::Wall:
      return "wall";
    case MarkerKind::Symmetry:
      return isStraight(mesh, marker) ? "symmetryPlane" : "symmetry";
    default:
      return "patch";
  }
}

class FoamFaceBuilder {
 public:
  explicit FoamFaceBuilder(const SolverMesh& mesh) : mesh_(mesh), n_(std::uint32_t(mesh.points.size())) {
    cellOfEdge_.reserve(3 * mesh.triangles.size());
    for (std::uint32_t c = 0; c < mesh.triangles.size(); ++c)
      for (int i = 0; i < 3; ++i) cellOfEdge_.emplace_back(edgeKey(corner(c, i), corner(c, i + 1)), c);
    std::sort(cellOfEdge_.begin(), cellOfEdge_.end());
  }

  FoamFaces build() {
    internalFaces();
    boundaryFaces();
    frontAndBack();
    return std::move(out_);
  }

 private:
  std::uint32_t corner(std::uint32_t c, int i) const { return mesh_.triangles[c][i % 3]; }
  // The side face over edge a -> b of a counter-clockwise triangle: its normal points out of that triangle.
  Face sideFace(std::uint32_t a, std::uint32_t b) const { return {a, b, b + n_, a + n_}; }
  std::optional<std::uint32_t> cellLeftOf(std::uint32_t a, std::uint32_t b) const {
    const std::uint64_t key = edgeKey(a, b);
    const auto it =
        std::lower_bound(cellOfEdge_.begin(), cellOfEdge_.end(), std::pair{key, std::uint32_t(0)});
    if (it == cellOfEdge_.end() || it->first != key) return std::nullopt;
    return it->second;
  }

  void internalFaces() {
    std::vector<std::pair<std::uint32_t, Face>> faces;  // per cell: neighbour and face
    for (std::uint32_t c = 0; c < mesh_.triangles.size(); ++c) {
      faces.clear();
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t a = corner(c, i), b = corner(c, i + 1);
        const std::optional<std::uint32_t> other = cellLeftOf(b, a);
        if (other && *other > c) faces.emplace_back(*other, sideFace(a, b));
      }
      std::sort(faces.begin(), faces.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      for (const auto& [other, face] : faces) {
        out_.faces.push_back(face);
        out_.owner.push_back(c);
        out_.neighbour.push_back(other);
      }
    }
  }

  void boundaryFaces() {
    for (std::uint32_t m = 0; m < mesh_.markers.size(); ++m) {
      Patch patch{mesh_.markers[m].name, patchType(mesh_, m), out_.faces.size(), 0};
      for (const BoundaryEdge& e : mesh_.boundary) {
        if (e.marker != m) continue;
        const std::optional<std::uint32_t> cell = cellLeftOf(e.a, e.b);
        if (!cell) throw std::logic_error("a boundary edge with no triangle on its left");
        out_.faces.push_back(sideFace(e.a, e.b));
        out_.owner.push_back(*cell);
        ++patch.count;
      }
      if (patch.count > 0) out_.patches.push_back(patch);
    }
  }

  void frontAndBack() {
    Patch patch{kFoamFrontAndBack, "empty", out_.faces.size(), 0};
    for (std::uint32_t c = 0; c < mesh_.triangles.size(); ++c) {
      const auto& t = mesh_.triangles[c];
      out_.faces.push_back({t[0], t[2], t[1], kNoCorner});  // z = 0: clockwise seen from above, normal -z
      out_.owner.push_back(c);
      out_.faces.push_back({t[0] + n_, t[1] + n_, t[2] + n_, kNoCorner});
      out_.owner.push_back(c);
      patch.count += 2;
    }
    out_.patches.push_back(patch);
  }

  const SolverMesh& mesh_;
  const std::uint32_t n_;
  /// Every triangle's directed edges (a << 32 | b, counter-clockwise) with the triangle, sorted.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> cellOfEdge_;
  FoamFaces out_;
};

void header(StringWriter& w, const char* cls, const char* object, const std::string& note = {}) {
  w.write(
      "/*--------------------------------*- C++ -*----------------------------------*\\\n"
      "  Written by HARLEY Studio (one cell thick, front and back empty)\n"
      "\\*---------------------------------------------------------------------------*/\n"
      "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       ");
  w.write(cls);
  w.write(";\n");
  if (!note.empty()) {
    w.write("    note        \"");
    w.write(note);
    w.write("\";\n");
  }
  w.write("    location    \"constant/polyMesh\";\n    object      ");
  w.write(object);
  w.write(";\n}\n// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n");
}

std::string pointsText(const SolverMesh& mesh, double thickness) {
  StringWriter w(64 * mesh.points.size());
  header(w, "vectorField", "points");
  w.writeInt(2 * static_cast<long long>(mesh.points.size()));
  w.write("\n(\n");
  for (double z : {0.0, thickness})
    for (const Point2& p : mesh.points) {
      w.write('(');
      w.writeReal(p.x);
      w.write(' ');
      w.writeReal(p.y);
      w.write(' ');
      w.writeReal(z);
      w.write(")\n");
    }
  w.write(")\n");
  return w.take();
}

std::string facesText(const FoamFaces& f) {
  StringWriter w(32 * f.faces.size());
  header(w, "faceList", "faces");
  w.writeInt(static_cast<long long>(f.faces.size()));
  w.write("\n(\n");
  for (const Face& face : f.faces) {
    const std::size_t corners = face[3] == kNoCorner ? 3 : 4;
    w.writeInt(static_cast<long long>(corners));
    w.write('(');
    for (std::size_t i = 0; i < corners; ++i) {
      if (i > 0) w.write(' ');
      w.writeInt(face[i]);
    }
    w.write(")\n");
  }
  w.write(")\n");
  return w.take();
}

std::string labelsText(const std::vector<std::uint32_t>& labels, const char* object,
                       const std::string& note) {
  StringWriter w(12 * labels.size());
  header(w, "labelList", object, note);
  w.writeInt(static_cast<long long>(labels.size()));
  w.write("\n(\n");
  for (std::uint32_t l : labels) {
    w.writeInt(l);
    w.write('\n');
  }
  w.write(")\n");
  return w.take();
}

std::string boundaryText(const FoamFaces& f) {
  StringWriter w;
  header(w, "polyBoundaryMesh", "boundary");
  w.writeInt(static_cast<long long>(f.patches.size()));
  w.write("\n(\n");
  for (const Patch& p : f.patches) {
    w.write("    " + p.name + "\n    {\n        type            " + p.type + ";\n");
    if (p.type != "patch") w.write("        inGroups        List<word> 1(" + p.type + ");\n");
    w.write("        nFaces          " + std::to_string(p.count) + ";\n        startFace       " +
            std::to_string(p.start) + ";\n    }\n");
  }
  w.write(")\n");
  return w.take();
}

void checkPatchNames(const std::string& directory, const SolverMesh& mesh) {
  for (std::size_t k = 0; k < mesh.markers.size(); ++k) {
    const Marker& m = mesh.markers[k];
    for (std::size_t j = 0; j < k; ++j)
      if (mesh.markers[j].name == m.name)
        throw OutputError("cannot write " + directory + ": two markers are named \"" + m.name +
                          "\" (curves " + std::to_string(j + 1) + " and " + std::to_string(k + 1) + ")");
    const bool reserved = m.name == kFoamFrontAndBack;
    if (reserved || m.name.find_first_of(";{}()/\\") != std::string::npos)
      throw OutputError("cannot write " + directory + ": marker \"" + m.name + "\" " +
                        (reserved ? "has the name of the front and back patch"
                                  : "is not an OpenFOAM patch name (no ; { } ( ) / or \\)"));
  }
}

// The folders create_directories would make for `directory`, outermost first, so a failure can take them
// away again.
std::vector<fs::path> missingFolders(const fs::path& directory) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = directory; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    missing.insert(missing.begin(), p);
    if (p == p.parent_path()) break;
  }
  return missing;
}

}  // namespace

double foamThickness(const SolverMesh& mesh) {
  double shortest = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles)
    for (int i = 0; i < 3; ++i) {
      const Point2 a = mesh.points[t[i]], b = mesh.points[t[(i + 1) % 3]];
      shortest = std::min(shortest, std::hypot(b.x - a.x, b.y - a.y));
    }
  return std::isfinite(shortest) && shortest > 0 ? shortest : 1.0;
}

void writeFoamPolyMesh(const std::string& directory, const SolverMesh& mesh) {
  checkPatchNames(directory, mesh);
  const FoamFaces faces = FoamFaceBuilder(mesh).build();
  const std::string note = "nPoints:" + std::to_string(2 * mesh.points.size()) +
                           " nCells:" + std::to_string(mesh.triangles.size()) +
                           " nFaces:" + std::to_string(faces.faces.size()) +
                           " nInternalFaces:" + std::to_string(faces.neighbour.size());
  // Each file's text is made when it is written, so only one is held at a time.
  const std::pair<const char*, std::function<std::string()>> files[] = {
      {"points", [&] { return pointsText(mesh, foamThickness(mesh)); }},
      {"faces", [&] { return facesText(faces); }},
      {"owner", [&] { return labelsText(faces.owner, "owner", note); }},
      {"neighbour", [&] { return labelsText(faces.neighbour, "neighbour", note); }},
      {"boundary", [&] { return boundaryText(faces); }},
  };

  fs::path folder(directory);
  while (!folder.empty() && !folder.has_filename() && folder != folder.root_path())
    folder = folder.parent_path();  // "case/constant/polyMesh/" names the folder too
  const std::vector<fs::path> made = missingFolders(folder);
  try {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) throw OutputError("cannot write " + directory + ": " + ec.message());
    std::vector<std::unique_ptr<AtomicPath>> written;
    for (const auto& [name, text] : files) {
      written.push_back(std::make_unique<AtomicPath>((folder / name).string()));
      written.back()->writeText(text());
    }
    for (auto& file : written) file->commit();
  } catch (...) {
    std::error_code ec;
    for (auto it = made.rbegin(); it != made.rend(); ++it) fs::remove(*it, ec);  // only if empty
    throw;
  }
}

}  // namespace harley
