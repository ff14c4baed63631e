#include "io/CgnsFile.h"

#include <cgnslib.h>

#include <array>
#include <cstring>
#include <map>

#include "io/AtomicFile.h"
#include "util/Errors.h"

namespace harley {

namespace {

constexpr const char* kTriangleSection = "Triangles";
constexpr const char* kSolutionNames[4] = {"Density", "MomentumX", "MomentumY", "EnergyStagnationDensity"};
// Mass, length, time, temperature, angle: density M/L^3, momentum M/(L^2 T), energy M/(L T^2).
constexpr std::array<float, 5> kSolutionExponents[4] = {
    {1, -3, 0, 0, 0}, {1, -2, -1, 0, 0}, {1, -2, -1, 0, 0}, {1, -1, -2, 0, 0}};

CGNS_ENUMT(BCType_t) bcTypeOf(MarkerKind kind) {
  switch (kind) {
    case MarkerKind::Wall:
      return CGNS_ENUMV(BCWall);
    case MarkerKind::Farfield:
      return CGNS_ENUMV(BCFarfield);
    case MarkerKind::Inlet:
      return CGNS_ENUMV(BCInflow);
    case MarkerKind::Outlet:
      return CGNS_ENUMV(BCOutflow);
    case MarkerKind::Symmetry:
      return CGNS_ENUMV(BCSymmetryPlane);
    case MarkerKind::Other:
      break;
  }
  return CGNS_ENUMV(BCTypeUserDefined);
}

MarkerKind kindOf(CGNS_ENUMT(BCType_t) type) {
  switch (type) {
    case CGNS_ENUMV(BCWall):
      return MarkerKind::Wall;
    case CGNS_ENUMV(BCFarfield):
      return MarkerKind::Farfield;
    case CGNS_ENUMV(BCInflow):
      return MarkerKind::Inlet;
    case CGNS_ENUMV(BCOutflow):
      return MarkerKind::Outlet;
    case CGNS_ENUMV(BCSymmetryPlane):
      return MarkerKind::Symmetry;
    default:
      return MarkerKind::Other;
  }
}

// An open CGNS file, closed on every path out.
class CgnsHandle {
 public:
  CgnsHandle(const std::string& path, int mode) {
    if (cg_open(path.c_str(), mode, &fn_) != CG_OK) fn_ = -1;
  }
  ~CgnsHandle() { close(); }
  CgnsHandle(const CgnsHandle&) = delete;
  CgnsHandle& operator=(const CgnsHandle&) = delete;
  bool open() const { return fn_ >= 0; }
  int id() const { return fn_; }
  /// Closes the file; false when the library reports a failure (a write it could not finish).
  bool close() {
    if (fn_ < 0) return true;
    const bool ok = cg_close(fn_) == CG_OK;
    fn_ = -1;
    return ok;
  }

 private:
  int fn_ = -1;
};

class CgnsWriter {
 public:
  CgnsWriter(const std::string& path, const SolverMesh& mesh, std::span<const Conserved> solution)
      : path_(path), mesh_(mesh), solution_(solution) {}

  void write() {
    checkNames();
    AtomicPath target(path_);
    {
      CgnsHandle file(target.temporaryPath(), CG_MODE_WRITE);
      if (!file.open()) fail();
      fn_ = file.id();
      writeZone();
      writeSections();
      writeBoundaryConditions();
      if (!solution_.empty()) writeSolution();
      if (!file.close()) fail();
    }
    target.commit();
  }

 private:
  [[noreturn]] void fail() const { throw OutputError("cannot write " + path_ + ": CGNS: " + cg_get_error()); }
  void check(int status) const {
    if (status != CG_OK) fail();
  }

  void checkNames() const {
    for (std::size_t k = 0; k < mesh_.markers.size(); ++k) {
      const Marker& m = mesh_.markers[k];
      for (std::size_t j = 0; j < k; ++j)
        if (mesh_.markers[j].name == m.name)
          throw OutputError("cannot write " + path_ + ": two markers are named \"" + m.name + "\" (curves " +
                            std::to_string(j + 1) + " and " + std::to_string(k + 1) + ")");
      if (m.name.find('/') != std::string::npos)
        throw OutputError("cannot write " + path_ + ": marker \"" + m.name + "\": a CGNS name has no /");
      if (m.name.size() > kCgnsNameLength)
        throw OutputError("cannot write " + path_ + ": marker \"" + m.name +
                          "\": a CGNS name has at most 32 characters");
      if (m.name == kTriangleSection)
        throw OutputError("cannot write " + path_ + ": marker \"" + m.name +
                          "\": the triangle section has that name in a CGNS file");
    }
    if (!solution_.empty() && solution_.size() != mesh_.points.size())
      throw OutputError("cannot write " + path_ + ": the solution has " + std::to_string(solution_.size()) +
                        " values for " + std::to_string(mesh_.points.size()) + " points");
  }

  void writeZone() {
    check(cg_base_write(fn_, "Base", 2, 2, &base_));
    // HARLEY's coordinates and solutions carry no units, only dimensions (each array's exponents below):
    // say so once, for everything in the base.
    check(cg_goto(fn_, base_, "end"));
    check(cg_dataclass_write(CGNS_ENUMV(NormalizedByUnknownDimensional)));
    const cgsize_t size[3] = {cgsize_t(mesh_.points.size()), cgsize_t(mesh_.triangles.size()), 0};
    check(cg_zone_write(fn_, base_, "Zone", size, CGNS_ENUMV(Unstructured), &zone_));
    std::vector<double> x, y;
    x.reserve(mesh_.points.size());
    y.reserve(mesh_.points.size());
    for (const Point2& p : mesh_.points) {
      x.push_back(p.x);
      y.push_back(p.y);
    }
    for (const auto& [name, values] : {std::pair{"CoordinateX", &x}, std::pair{"CoordinateY", &y}}) {
      int c = 0;
      check(cg_coord_write(fn_, base_, zone_, CGNS_ENUMV(RealDouble), name, values->data(), &c));
      check(cg_goto(fn_, base_, "Zone_t", zone_, "GridCoordinates_t", 1, "DataArray_t", c, "end"));
      writeExponents({0, 1, 0, 0, 0});  // a length
    }
  }

  // The triangles, then each marker's edges as one BAR_2 section; element numbers run on from one section
  // to the next (1-based), and markerRange_ keeps each marker's first and last.
  void writeSections() {
    std::vector<cgsize_t> corners;
    corners.reserve(3 * mesh_.triangles.size());
    for (const auto& t : mesh_.triangles)
      for (std::uint32_t v : t) corners.push_back(cgsize_t(v) + 1);
    int s = 0;
    const cgsize_t cells = cgsize_t(mesh_.triangles.size());
    check(cg_section_write(fn_, base_, zone_, kTriangleSection, CGNS_ENUMV(TRI_3), 1, cells, 0,
                           corners.data(), &s));
    cgsize_t next = cells + 1;
    markerRange_.assign(mesh_.markers.size(), {0, -1});
    for (std::size_t m = 0; m < mesh_.markers.size(); ++m) {
      std::vector<cgsize_t> ends;
      for (const BoundaryEdge& e : mesh_.boundary)
        if (e.marker == m) ends.insert(ends.end(), {cgsize_t(e.a) + 1, cgsize_t(e.b) + 1});
      if (ends.empty()) continue;  // a marker with no edges has no section (CGNS has no empty one)
      const cgsize_t count = cgsize_t(ends.size() / 2);
      check(cg_section_write(fn_, base_, zone_, mesh_.markers[m].name.c_str(), CGNS_ENUMV(BAR_2), next,
                             next + count - 1, 0, ends.data(), &s));
      markerRange_[m] = {next, next + count - 1};
      next += count;
    }
  }

  void writeBoundaryConditions() {
    for (std::size_t m = 0; m < mesh_.markers.size(); ++m) {
      const auto [first, last] = markerRange_[m];
      if (last < first) continue;
      std::vector<cgsize_t> elements;
      for (cgsize_t e = first; e <= last; ++e) elements.push_back(e);
      int bc = 0;
      check(cg_boco_write(fn_, base_, zone_, mesh_.markers[m].name.c_str(), bcTypeOf(mesh_.markers[m].kind),
                          CGNS_ENUMV(PointList), cgsize_t(elements.size()), elements.data(), &bc));
      check(cg_boco_gridlocation_write(fn_, base_, zone_, bc, CGNS_ENUMV(EdgeCenter)));
    }
  }

  void writeSolution() {
    int s = 0;
    check(cg_sol_write(fn_, base_, zone_, "FlowSolution", CGNS_ENUMV(Vertex), &s));
    std::vector<double> field(solution_.size());
    for (int k = 0; k < 4; ++k) {
      for (std::size_t i = 0; i < solution_.size(); ++i) {
        const Conserved& u = solution_[i];
        field[i] = k == 0 ? u.rho : k == 1 ? u.rhoU : k == 2 ? u.rhoV : u.E;
      }
      int f = 0;
      check(
          cg_field_write(fn_, base_, zone_, s, CGNS_ENUMV(RealDouble), kSolutionNames[k], field.data(), &f));
      check(cg_goto(fn_, base_, "Zone_t", zone_, "FlowSolution_t", s, "DataArray_t", f, "end"));
      writeExponents(kSolutionExponents[k]);
    }
  }

  // The dimensions of the array cg_goto went to: powers of mass, length, time, temperature and angle.
  void writeExponents(const std::array<float, 5>& powers) {
    check(cg_exponents_write(CGNS_ENUMV(RealSingle), powers.data()));
  }

  const std::string& path_;
  const SolverMesh& mesh_;
  std::span<const Conserved> solution_;
  int fn_ = -1, base_ = 0, zone_ = 0;
  std::vector<std::array<cgsize_t, 2>> markerRange_;
};

class CgnsReader {
 public:
  explicit CgnsReader(const std::string& path) : path_(path) {}

  CgnsContents read() {
    CgnsHandle file(path_, CG_MODE_READ);
    if (!file.open()) fail(cg_get_error());
    fn_ = file.id();
    readZone();
    readSections();
    readBoundaryConditions();
    readSolution();
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError(path_, 0, what); }
  void check(int status) const {
    if (status != CG_OK) fail(std::string("CGNS: ") + cg_get_error());
  }

  void readZone() {
    int bases = 0, zones = 0, cellDim = 0, physDim = 0;
    check(cg_nbases(fn_, &bases));
    if (bases != 1) fail("expected one CGNS base, found " + std::to_string(bases));
    char name[33] = {};
    check(cg_base_read(fn_, 1, name, &cellDim, &physDim));
    if (cellDim != 2 || physDim != 2) fail("the base is not two-dimensional");
    check(cg_nzones(fn_, 1, &zones));
    if (zones != 1) fail("expected one zone, found " + std::to_string(zones));
    CGNS_ENUMT(ZoneType_t) type;
    check(cg_zone_type(fn_, 1, 1, &type));
    if (type != CGNS_ENUMV(Unstructured)) fail("the zone is not unstructured");
    cgsize_t size[3] = {};
    check(cg_zone_read(fn_, 1, 1, name, size));
    points_ = size[0];
    cells_ = size[1];
    std::vector<double> x(points_), y(points_);
    const cgsize_t one = 1;
    check(cg_coord_read(fn_, 1, 1, "CoordinateX", CGNS_ENUMV(RealDouble), &one, &points_, x.data()));
    check(cg_coord_read(fn_, 1, 1, "CoordinateY", CGNS_ENUMV(RealDouble), &one, &points_, y.data()));
    for (cgsize_t i = 0; i < points_; ++i) out_.mesh.points.push_back({x[i], y[i]});
  }

  std::uint32_t vertex(cgsize_t v) const {
    if (v < 1 || v > points_)
      fail("an element names point " + std::to_string(v) + " of " + std::to_string(points_));
    return std::uint32_t(v - 1);
  }

  void readSections() {
    int sections = 0;
    check(cg_nsections(fn_, 1, 1, &sections));
    for (int s = 1; s <= sections; ++s) {
      char name[33] = {};
      CGNS_ENUMT(ElementType_t) type;
      cgsize_t start = 0, end = 0;
      int boundary = 0, parent = 0;
      check(cg_section_read(fn_, 1, 1, s, name, &type, &start, &end, &boundary, &parent));
      const int perElement = type == CGNS_ENUMV(TRI_3) ? 3 : type == CGNS_ENUMV(BAR_2) ? 2 : 0;
      if (perElement == 0) fail(std::string("section ") + name + " is neither TRI_3 nor BAR_2");
      std::vector<cgsize_t> corners(std::size_t(end - start + 1) * perElement);
      check(cg_elements_read(fn_, 1, 1, s, corners.data(), nullptr));
      if (perElement == 3) {
        for (std::size_t i = 0; i < corners.size(); i += 3)
          out_.mesh.triangles.push_back({vertex(corners[i]), vertex(corners[i + 1]), vertex(corners[i + 2])});
        continue;
      }
      const std::uint32_t marker = std::uint32_t(out_.mesh.markers.size());
      Marker m;
      m.name = name;
      out_.mesh.markers.push_back(m);
      markerOfSection_[m.name] = marker;
      sectionRange_.push_back({start, end});
      for (std::size_t i = 0; i < corners.size(); i += 2)
        out_.mesh.boundary.push_back({vertex(corners[i]), vertex(corners[i + 1]), marker});
    }
    if (cgsize_t(out_.mesh.triangles.size()) != cells_)
      fail("the zone has " + std::to_string(cells_) + " cells and its TRI_3 sections " +
           std::to_string(out_.mesh.triangles.size()));
  }

  void readBoundaryConditions() {
    int bocos = 0;
    check(cg_nbocos(fn_, 1, 1, &bocos));
    for (int bc = 1; bc <= bocos; ++bc) {
      char name[33] = {};
      CGNS_ENUMT(BCType_t) type;
      CGNS_ENUMT(PointSetType_t) set;
      cgsize_t count = 0, normalSize = 0;
      int normalIndex[3] = {}, datasets = 0;
      CGNS_ENUMT(DataType_t) normalType;
      check(cg_boco_info(fn_, 1, 1, bc, name, &type, &set, &count, normalIndex, &normalSize, &normalType,
                         &datasets));
      const auto it = markerOfSection_.find(name);
      if (it == markerOfSection_.end())
        fail(std::string("boundary condition ") + name + " has no BAR_2 section");
      // Its edges: EdgeCenter and the point list of exactly its section's element numbers.
      CGNS_ENUMT(GridLocation_t) location;
      check(cg_boco_gridlocation_read(fn_, 1, 1, bc, &location));
      const auto [first, last] = sectionRange_[it->second];
      if (location != CGNS_ENUMV(EdgeCenter) || set != CGNS_ENUMV(PointList) || count != last - first + 1)
        fail(std::string("boundary condition ") + name + " is not the EdgeCenter point list of its section");
      std::vector<cgsize_t> elements(static_cast<std::size_t>(count));
      check(cg_boco_read(fn_, 1, 1, bc, elements.data(), nullptr));
      for (cgsize_t k = 0; k < count; ++k)
        if (elements[std::size_t(k)] != first + k)
          fail(std::string("boundary condition ") + name + " lists element " +
               std::to_string(elements[std::size_t(k)]) + ", not its section's " + std::to_string(first + k));
      out_.mesh.markers[it->second].kind = kindOf(type);
    }
  }

  void readSolution() {
    int sols = 0;
    check(cg_nsols(fn_, 1, 1, &sols));
    if (sols == 0) return;
    std::vector<double> field[4];
    const cgsize_t one = 1;
    for (int k = 0; k < 4; ++k) {
      field[k].resize(points_);
      check(cg_field_read(fn_, 1, 1, 1, kSolutionNames[k], CGNS_ENUMV(RealDouble), &one, &points_,
                          field[k].data()));
    }
    for (cgsize_t i = 0; i < points_; ++i)
      out_.solution.push_back({field[0][i], field[1][i], field[2][i], field[3][i]});
  }

  const std::string& path_;
  int fn_ = -1;
  cgsize_t points_ = 0, cells_ = 0;
  std::map<std::string, std::uint32_t> markerOfSection_;
  std::vector<std::array<cgsize_t, 2>> sectionRange_;  ///< per marker, its BAR_2 section's elements
  CgnsContents out_;
};

}  // namespace

void writeCgnsFile(const std::string& path, const SolverMesh& mesh, std::span<const Conserved> solution) {
  CgnsWriter(path, mesh, solution).write();
}

CgnsContents readCgnsFile(const std::string& path) { return CgnsReader(path).read(); }

}  // namespace harley
