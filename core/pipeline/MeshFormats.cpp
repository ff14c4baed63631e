#include "pipeline/MeshFormats.h"

#include <algorithm>
#include <cctype>

#include "io/GridFile.h"
#include "io/MarkerFile.h"
#include "pipeline/CgnsFoamFormats.h"
#include "pipeline/SolverFormats.h"
#include "util/Errors.h"

namespace harley::pipeline {

namespace {

std::string lowerCase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

class HarleyGridFormat : public MeshFormat {
 public:
  std::string name() const override { return "HARLEY grid"; }
  std::vector<std::string> extensions() const override { return {".grid", ".dat"}; }
  bool opensAsDocument() const override { return true; }
  bool needsGrid() const override { return true; }
  void write(const std::string& path, const MeshOutput& output) const override {
    if (!output.grid) throw OutputError("cannot write " + path + ": there is no grid");
    writeGridFile(path, *output.grid);
    const std::vector<Marker> markers =
        markersForCurves({output.markers.begin(), output.markers.end()}, output.grid->curveCount());
    if (!allDefaultMarkers(markers)) writeMarkerFile(markerSidecarPath(path), markers);
  }
};

}  // namespace

void MeshFormatRegistry::add(std::shared_ptr<const MeshFormat> format, bool fallback) {
  if (fallback) fallback_ = format;
  formats_.push_back(std::move(format));
}

const MeshFormat* MeshFormatRegistry::byExtension(const std::string& path) const {
  const std::string name = lowerCase(path);
  for (auto it = formats_.rbegin(); it != formats_.rend(); ++it)
    for (const std::string& e : (*it)->extensions())
      // ".vtu" alone is no VTK file, but "constant/polyMesh" alone is an OpenFOAM mesh
      if ((name.size() > e.size() || e[0] != '.') && name.ends_with(lowerCase(e))) return it->get();
  return nullptr;
}

const MeshFormat* MeshFormatRegistry::withExtension(const std::string& extension) const {
  const std::string wanted = lowerCase(extension);
  for (auto it = formats_.rbegin(); it != formats_.rend(); ++it)
    for (const std::string& e : (*it)->extensions())
      if (lowerCase(e) == wanted) return it->get();
  return nullptr;
}

const MeshFormat& MeshFormatRegistry::forPath(const std::string& path) const {
  if (const MeshFormat* f = byExtension(path)) return *f;
  if (!fallback_) throw OutputError("cannot write " + path + ": no format writes files of that name");
  return *fallback_;
}

std::vector<const MeshFormat*> MeshFormatRegistry::formats() const {
  std::vector<const MeshFormat*> out;
  for (const auto& f : formats_) out.push_back(f.get());
  return out;
}

MeshFormatRegistry coreMeshFormats() {
  MeshFormatRegistry r;
  r.add(std::make_shared<HarleyGridFormat>(), true);
  addCgnsAndFoamFormats(r);
  addSolverMeshFormats(r);
  return r;
}

}  // namespace harley::pipeline
