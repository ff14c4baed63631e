// harley's registries (app/common/ModuleFormats.h) against the studio's (vtk/VtkFormats.h,
// vtk/VtkSolutionFormats.h): the same formats in the same order, with the same names, extensions and
// properties, so every lookup and listing is the same; and making and listing them loads no module.
#include <gtest/gtest.h>

#include <string>

#include "common/ModuleFormats.h"
#include "pipeline/CgnsFormat.h"
#include "support/TestData.h"
#ifdef HARLEY_WITH_VTK
#include "vtk/VtkFormats.h"
#include "vtk/VtkSolutionFormats.h"
#endif

namespace harley {
namespace {

pipeline::MeshFormatRegistry directMeshFormats() {
#ifdef HARLEY_WITH_VTK
  return vtkio::allMeshFormats();
#else
  return pipeline::coreMeshFormatsWithCgns();
#endif
}

pipeline::SolutionFormatRegistry directSolutionFormats() {
#ifdef HARLEY_WITH_VTK
  return vtkio::allSolutionFormats();
#else
  return pipeline::coreSolutionFormats();
#endif
}

bool anyModuleMapped() {
  return test::readFile("/proc/self/maps").find("harley-formats-") != std::string::npos;
}

TEST(ModuleFormats, TheMeshFormatsAreTheStudiosWithoutLoadingAModule) {
  const pipeline::MeshFormatRegistry direct = directMeshFormats();
  const pipeline::MeshFormatRegistry modules = cli::moduleMeshFormats();
  const auto a = direct.formats(), b = modules.formats();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k]->name(), b[k]->name()) << k;
    EXPECT_EQ(a[k]->extensions(), b[k]->extensions()) << a[k]->name();
    EXPECT_EQ(a[k]->opensAsDocument(), b[k]->opensAsDocument()) << a[k]->name();
    EXPECT_EQ(a[k]->needsGrid(), b[k]->needsGrid()) << a[k]->name();
  }
  for (const char* path : {"a.cgns", "b.VTU", "c.grid", "d.su2", "e"})
    EXPECT_EQ(direct.forPath(path).name(), modules.forPath(path).name()) << path;
  EXPECT_FALSE(anyModuleMapped());
}

TEST(ModuleFormats, TheSolutionFormatsAreTheStudiosWithoutLoadingAModule) {
  const pipeline::SolutionFormatRegistry direct = directSolutionFormats();
  const pipeline::SolutionFormatRegistry modules = cli::moduleSolutionFormats();
  const auto a = direct.formats(), b = modules.formats();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k]->name(), b[k]->name()) << k;
    EXPECT_EQ(a[k]->extensions(), b[k]->extensions()) << a[k]->name();
    EXPECT_EQ(a[k]->writtenExtensions(), b[k]->writtenExtensions()) << a[k]->name();
    EXPECT_EQ(a[k]->atItsOwnPoints(), b[k]->atItsOwnPoints()) << a[k]->name();
  }
  for (const char* path : {"a.vtu", "b.VTK", "c.csv", "d"}) {
    EXPECT_EQ(direct.forReading(path).name(), modules.forReading(path).name()) << path;
    EXPECT_EQ(direct.forWriting(path).name(), modules.forWriting(path).name()) << path;
  }
  EXPECT_FALSE(anyModuleMapped());
}

}  // namespace
}  // namespace harley
