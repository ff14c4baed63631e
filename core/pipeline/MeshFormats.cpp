#include "pipeline/MeshFormats.h"

#include "io/GridFile.h"
#include "io/MarkerFile.h"
#include "mesh/MeshGridFile.h"
#include "pipeline/FoamFormat.h"
#include "pipeline/SolverFormats.h"
#include "util/Errors.h"

namespace harley::pipeline {

namespace {

class HarleyGridFormat : public MeshFormat {
 public:
  std::string name() const override { return "HARLEY grid"; }
  std::vector<std::string> extensions() const override { return {".grid", ".dat"}; }
  bool opensAsDocument() const override { return true; }
  bool needsGrid() const override { return true; }
  bool writesFromNumbering() const override { return true; }
  void write(const std::string& path, const MeshOutput& output) const override {
    std::size_t curves = 0;
    if (output.grid) {
      writeGridFile(path, *output.grid);
      curves = output.grid->curveCount();
    } else if (output.numbering && output.mesh) {
      writeGridFileOfMesh(path, *output.mesh, *output.numbering);
      curves = output.numbering->curveCount();
    } else {
      throw OutputError("cannot write " + path + ": there is no grid");
    }
    const std::vector<Marker> markers =
        markersForCurves({output.markers.begin(), output.markers.end()}, curves);
    if (!allDefaultMarkers(markers)) writeMarkerFile(markerSidecarPath(path), markers);
  }
};

}  // namespace

const MeshFormat& MeshFormatRegistry::forPath(const std::string& path) const {
  const MeshFormat* f = byExtensionOrFallback(path);
  if (!f) throw OutputError("cannot write " + path + ": no format writes files of that name");
  return *f;
}

MeshFormatRegistry coreMeshFormats() {
  MeshFormatRegistry r;
  r.add(std::make_shared<HarleyGridFormat>(), true);
  addFoamFormat(r);
  addSolverMeshFormats(r);
  return r;
}

}  // namespace harley::pipeline
