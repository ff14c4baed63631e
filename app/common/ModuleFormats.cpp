#include "common/ModuleFormats.h"

#include <stdexcept>

#include "common/FormatModuleLoader.h"
#include "util/Errors.h"

namespace harley::cli {

namespace {

// The module's part of a run's output: OutputError naming the file when the module cannot be loaded.
const LoadedFormatModule& moduleForWriting(FormatModuleId id, const std::string& path) {
  try {
    return formatModule(id);
  } catch (const FormatModuleUnavailable& e) {
    throw OutputError("cannot write " + path + ": " + e.what());
  }
}

const LoadedFormatModule& moduleForReading(FormatModuleId id, const std::string& path) {
  try {
    return formatModule(id);
  } catch (const FormatModuleUnavailable& e) {
    throw InputError(path, 0, e.what());
  }
}

// The module's own format of `name` with the stand-in's first extension; a module that lacks it is a build
// whose stand-ins and modules disagree.
template <class Format, class Registry>
const Format& realFormat(const Registry& registry, const std::string& name, const std::string& extension) {
  const Format* f = registry.withExtension(extension);
  if (!f || f->name() != name) throw std::logic_error("the format module has no format " + name);
  return *f;
}

struct MeshFormatFacts {
  FormatModuleId module;
  std::string name;
  std::vector<std::string> extensions;
  bool opensAsDocument;
  bool needsGrid;
};

class ModuleMeshFormat : public pipeline::MeshFormat {
 public:
  explicit ModuleMeshFormat(MeshFormatFacts facts) : facts_(std::move(facts)) {}
  FormatModuleId module() const { return facts_.module; }
  std::string name() const override { return facts_.name; }
  std::vector<std::string> extensions() const override { return facts_.extensions; }
  bool opensAsDocument() const override { return facts_.opensAsDocument; }
  bool needsGrid() const override { return facts_.needsGrid; }
  void write(const std::string& path, const pipeline::MeshOutput& output) const override {
    const LoadedFormatModule& module = moduleForWriting(facts_.module, path);
    realFormat<pipeline::MeshFormat>(module.meshFormats, facts_.name, facts_.extensions.front())
        .write(path, output);
  }

 private:
  MeshFormatFacts facts_;
};

struct SolutionFormatFacts {
  FormatModuleId module;
  std::string name;
  std::vector<std::string> extensions;
  std::vector<std::string> writtenExtensions;
  bool atItsOwnPoints;
};

class ModuleSolutionFormat : public pipeline::SolutionFormat {
 public:
  explicit ModuleSolutionFormat(SolutionFormatFacts facts) : facts_(std::move(facts)) {}
  FormatModuleId module() const { return facts_.module; }
  std::string name() const override { return facts_.name; }
  std::vector<std::string> extensions() const override { return facts_.extensions; }
  std::vector<std::string> writtenExtensions() const override { return facts_.writtenExtensions; }
  bool atItsOwnPoints() const override { return facts_.atItsOwnPoints; }
  pipeline::SolutionInput read(const std::string& path, const std::vector<Point2>& gridPoints, double gamma,
                               ProgressObserver* observer) const override {
    const LoadedFormatModule& module = moduleForReading(facts_.module, path);
    return real(module).read(path, gridPoints, gamma, observer);
  }
  void write(const std::string& path, const pipeline::SolutionOutput& output) const override {
    const LoadedFormatModule& module = moduleForWriting(facts_.module, path);
    real(module).write(path, output);
  }

 private:
  const pipeline::SolutionFormat& real(const LoadedFormatModule& module) const {
    return realFormat<pipeline::SolutionFormat>(module.solutionFormats, facts_.name,
                                                facts_.extensions.front());
  }
  SolutionFormatFacts facts_;
};

}  // namespace

pipeline::MeshFormatRegistry moduleMeshFormats() {
  pipeline::MeshFormatRegistry r = pipeline::coreMeshFormats();
  // In the order vtkio::allMeshFormats adds them (pipeline::coreMeshFormatsWithCgns, then VTK's).
  r.add(std::make_shared<ModuleMeshFormat>(
      MeshFormatFacts{FormatModuleId::Cgns, "CGNS", {".cgns"}, false, true}));
#ifdef HARLEY_WITH_VTK
  r.add(std::make_shared<ModuleMeshFormat>(
      MeshFormatFacts{FormatModuleId::Vtk, "VTK unstructured grid", {".vtu"}, false, true}));
#endif
  return r;
}

pipeline::SolutionFormatRegistry moduleSolutionFormats() {
  pipeline::SolutionFormatRegistry r = pipeline::coreSolutionFormats();
#ifdef HARLEY_WITH_VTK
  r.add(std::make_shared<ModuleSolutionFormat>(
      SolutionFormatFacts{FormatModuleId::Vtk, "VTK point data", {".vtu", ".vtk"}, {".vtu"}, true}));
#endif
  return r;
}

void loadModuleToWrite(const pipeline::MeshFormat& format, const std::string& path) {
  if (const auto* standIn = dynamic_cast<const ModuleMeshFormat*>(&format))
    moduleForWriting(standIn->module(), path);
}

void loadModuleToWrite(const pipeline::SolutionFormat& format, const std::string& path) {
  if (const auto* standIn = dynamic_cast<const ModuleSolutionFormat*>(&format))
    moduleForWriting(standIn->module(), path);
}

void loadModuleToRead(const pipeline::SolutionFormat& format, const std::string& path) {
  if (const auto* standIn = dynamic_cast<const ModuleSolutionFormat*>(&format))
    moduleForReading(standIn->module(), path);
}

void loadVtkModuleToWrite(const std::string& path) { moduleForWriting(FormatModuleId::Vtk, path); }

void writePartitionedVtk(const std::string& path, const vtkio::PartitionedGrid& grid, bool pvtu) {
  const LoadedFormatModule& module = moduleForWriting(FormatModuleId::Vtk, path);
  const formatmodule::PartitionedGridWriter write = pvtu ? module.writePvtu : module.writePartitionedVtu;
  if (!write) throw std::logic_error("the VTK formats module has no partition writer");
  write(path, grid);
}

}  // namespace harley::cli
