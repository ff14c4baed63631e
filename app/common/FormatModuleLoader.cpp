#include "common/FormatModuleLoader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>
#include <system_error>

namespace harley::cli {

namespace {

namespace fs = std::filesystem;

struct ModuleFacts {
  const char* fileName;
  const char* description;  ///< for the messages
};

ModuleFacts factsOf(FormatModuleId id) {
  switch (id) {
    case FormatModuleId::Vtk:
      return {"harley-formats-vtk.so", "VTK formats"};
    case FormatModuleId::Cgns:
      return {"harley-formats-cgns.so", "CGNS format"};
  }
  throw std::logic_error("unknown format module");
}

// The folder of the running executable, or empty when /proc/self/exe cannot be read.
fs::path executableFolder() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

// A module's state: loaded, or the reason it is not, from its first request on.
struct ModuleState {
  std::once_flag once;
  std::unique_ptr<LoadedFormatModule> loaded;
  std::string failure;
};

ModuleState& stateOf(FormatModuleId id) {
  static ModuleState vtk, cgns;
  return id == FormatModuleId::Vtk ? vtk : cgns;
}

// Opens the module and runs its entry point; the failure's reason, or the tables filled.
void load(FormatModuleId id, ModuleState& state) {
  const ModuleFacts facts = factsOf(id);
  const std::string path = formatModulePath(id);
  const std::string prefix =
      std::string("the ") + facts.description + " module " + path + " could not be loaded: ";
  // Never closed: the formats it added, their code and VTK's static state live until the process ends.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    state.failure = prefix + (why ? why : "dlopen failed");
    return;
  }
  const auto entry = reinterpret_cast<formatmodule::Entry>(dlsym(handle, formatmodule::kFormatModuleEntry));
  if (!entry) {
    state.failure = prefix + "it has no entry point " + formatmodule::kFormatModuleEntry;
    return;
  }
  auto module = std::make_unique<LoadedFormatModule>();
  formatmodule::Tables tables;
  tables.meshFormats = &module->meshFormats;
  tables.solutionFormats = &module->solutionFormats;
  if (!entry(&tables)) {
    state.failure = prefix + "it was built for another version of harley";
    return;
  }
  module->writePartitionedVtu = tables.writePartitionedVtu;
  module->writePvtu = tables.writePvtu;
  state.loaded = std::move(module);
}

}  // namespace

std::string formatModulePath(FormatModuleId id) {
  const std::string file = factsOf(id).fileName;
  if (const char* dir = std::getenv("HARLEY_FORMAT_MODULE_DIR"); dir && *dir)
    return (fs::path(dir) / file).lexically_normal().string();
  const fs::path folder = executableFolder();
  std::error_code ec;
  if (fs::exists(folder / file, ec)) return (folder / file).string();  // the build tree
  return (folder / HARLEY_MODULE_DIR_FROM_BIN / file).lexically_normal().string();
}

const LoadedFormatModule& formatModule(FormatModuleId id) {
  ModuleState& state = stateOf(id);
  std::call_once(state.once, [&] { load(id, state); });
  if (!state.loaded) throw FormatModuleUnavailable(state.failure);
  return *state.loaded;
}

}  // namespace harley::cli
