// harley loads VTK and CGNS only when a run uses them (issue 20 item 5, start-up time): the formats live in
// modules (app/format-modules) that harley opens with dlopen on first use. Which shared objects a run maps
// is read from the dynamic loader's own record (LD_DEBUG=files, written to a file per process by
// LD_DEBUG_OUTPUT), and the files the modules write are read back by VTK and by libcgns. A missing or
// broken module is an error naming the module and the loader's reason, while the other formats still work.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "io/CgnsFile.h"
#include "io/GridFile.h"
#include "support/RunProgram.h"
#include "support/TestData.h"

#ifdef HARLEY_WITH_VTK
#include <vtkCellType.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#endif

namespace harley {
namespace {

namespace fs = std::filesystem;

struct LoggedRun {
  test::ProgramOutcome outcome;
  std::string loaderLog;  ///< every "file=" the loader reported mapping
};

// `harley args` in `dir` under LD_DEBUG=files, with `environment` ("NAME=value ...") set; the loader's log.
LoggedRun runLogged(const std::string& dir, const std::string& args, const std::string& environment = "") {
  const std::string logPrefix = dir + "/loader";
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().starts_with("loader.")) fs::remove(e.path());
  LoggedRun run;
  run.outcome = test::runProgram(
      dir, "env",
      "LD_DEBUG=files LD_DEBUG_OUTPUT=" + logPrefix + " " + environment + " " + HARLEY_EXE + " " + args);
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().starts_with("loader."))
      run.loaderLog += test::readFile(e.path().string());
  return run;
}

bool mapped(const LoggedRun& run, const std::string& name) {
  return run.loaderLog.find("file=" + name) != std::string::npos ||
         run.loaderLog.find("/" + name) != std::string::npos;
}

// The log is the loader's (libc is always mapped), and none of the named libraries is in it.
void expectNeitherVtkNorCgns(const LoggedRun& run) {
  ASSERT_TRUE(mapped(run, "libc.so.6")) << "no loader log:\n" << run.loaderLog;
  for (const char* name : {"libvtk", "libcgns", "libhdf5", "harley-formats-"})
    EXPECT_FALSE(mapped(run, name)) << name << " was loaded:\n" << run.loaderLog;
}

std::string case1() { return "-i '" + test::sourcePath("examples/case1.input") + "'"; }

TEST(HarleyFormatModulesCli, VersionAndAGridOutputMapNeitherVtkNorCgns) {
  const std::string dir = test::scratchDirectory("cli_modules_none");
  const LoggedRun version = runLogged(dir, "--version");
  ASSERT_EQ(version.outcome.exitCode, 0) << version.outcome.out;
  expectNeitherVtkNorCgns(version);
  const LoggedRun grid = runLogged(dir, case1() + " -o x.grd");
  ASSERT_EQ(grid.outcome.exitCode, 0) << grid.outcome.out;
  expectNeitherVtkNorCgns(grid);
  EXPECT_EQ(readGridFile(dir + "/x.grd").points.size(), 500u);
}

#ifdef HARLEY_WITH_VTK
TEST(HarleyFormatModulesCli, AVtuOutputLoadsTheVtkModuleAndVtkReadsTheFileBack) {
  const std::string dir = test::scratchDirectory("cli_modules_vtu");
  const LoggedRun run = runLogged(dir, case1() + " -o x.vtu -o x.grd");
  ASSERT_EQ(run.outcome.exitCode, 0) << run.outcome.out;
  EXPECT_TRUE(mapped(run, "harley-formats-vtk.so")) << run.loaderLog;
  EXPECT_TRUE(mapped(run, "libvtkIOXML")) << run.loaderLog;
  EXPECT_FALSE(mapped(run, "libcgns")) << run.loaderLog;  // the VTK module does not bring CGNS
  const Grid grid = readGridFile(dir + "/x.grd");
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((dir + "/x.vtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* ug = reader->GetOutput();
  ASSERT_EQ(ug->GetNumberOfPoints(), vtkIdType(grid.points.size()));
  vtkIdType triangles = 0;
  for (vtkIdType c = 0; c < ug->GetNumberOfCells(); ++c) triangles += ug->GetCellType(c) == VTK_TRIANGLE;
  EXPECT_EQ(triangles, vtkIdType(grid.cellCount));
}
#endif

TEST(HarleyFormatModulesCli, ACgnsOutputLoadsTheCgnsModuleAndCgnsReadsTheFileBack) {
  const std::string dir = test::scratchDirectory("cli_modules_cgns");
  const LoggedRun run = runLogged(dir, case1() + " -o x.cgns -o x.grd");
  ASSERT_EQ(run.outcome.exitCode, 0) << run.outcome.out;
  EXPECT_TRUE(mapped(run, "harley-formats-cgns.so")) << run.loaderLog;
  EXPECT_TRUE(mapped(run, "libcgns")) << run.loaderLog;
  EXPECT_FALSE(mapped(run, "libvtk")) << run.loaderLog;
  const Grid grid = readGridFile(dir + "/x.grd");
  const CgnsContents back = readCgnsFile(dir + "/x.cgns");
  EXPECT_EQ(back.mesh.points, grid.points);
  EXPECT_EQ(back.mesh.triangles.size(), grid.cellCount);
}

TEST(HarleyFormatModulesCli, AMissingModuleIsAnErrorNamingItBeforeTheRunAndAGridStillWrites) {
  const std::string dir = test::scratchDirectory("cli_modules_missing");
  const std::string empty = dir + "/no-modules";
  fs::create_directories(empty);
  const std::string env = "HARLEY_FORMAT_MODULE_DIR=" + empty;
  std::vector<std::tuple<std::string, std::string, std::string>> outputs = {
      {"x.cgns", "harley-formats-cgns.so", "CGNS format"}};
#ifdef HARLEY_WITH_VTK
  outputs.emplace_back("x.vtu", "harley-formats-vtk.so", "VTK formats");
  outputs.emplace_back("x.pvtu", "harley-formats-vtk.so", "VTK formats");  // a partitioned grid's
#endif
  for (const auto& [file, module, description] : outputs) {
    // With a grid written too: the module is loaded before the run, which then does nothing.
    const std::string outputs =
        file == "x.pvtu" ? " -p --partition-dim 2 -o x.pvtu -o first.grd" : " -o first.grd -o " + file;
    const std::string path = empty + "/" + module;
    const test::ProgramOutcome r =
        test::runProgram(dir, "env", env + " " + HARLEY_EXE + " " + case1() + outputs);
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("harley: cannot write " + file + ": the " + description + " module " + path +
                         " could not be loaded: " + path +
                         ": cannot open shared object file: No such file or directory\n"),
              std::string::npos)
        << r.out;
    EXPECT_FALSE(fs::exists(dir + "/" + file));
    EXPECT_FALSE(fs::exists(dir + "/first.grd"));
    EXPECT_EQ(r.out.find("Number of cells"), std::string::npos) << r.out;
  }
  const test::ProgramOutcome grid =
      test::runProgram(dir, "env", env + " " + HARLEY_EXE + " " + case1() + " -o x.grd");
  ASSERT_EQ(grid.exitCode, 0) << grid.out;
  EXPECT_EQ(readGridFile(dir + "/x.grd").points.size(), 500u);
}

#ifdef HARLEY_WITH_VTK
TEST(HarleyFormatModulesCli, AVtuSolutionToReadWithoutTheModuleIsAnInputErrorNamingIt) {
  const std::string dir = test::scratchDirectory("cli_modules_missing_input");
  const std::string empty = dir + "/no-modules";
  fs::create_directories(empty);
  ASSERT_EQ(test::runHarley(dir, case1() + " -o x.grd").exitCode, 0);
  const std::string path = empty + "/harley-formats-vtk.so";
  const test::ProgramOutcome r = test::runProgram(
      dir, "env",
      "HARLEY_FORMAT_MODULE_DIR=" + empty + " " + HARLEY_EXE + " -a -ig x.grd -is s.vtu -os s.dat");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("harley: s.vtu: the VTK formats module " + path + " could not be loaded: " + path +
                       ": cannot open shared object file: No such file or directory\n"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir + "/s.dat"));
}
#endif

TEST(HarleyFormatModulesCli, ABrokenModuleIsAnErrorNamingIt) {
  const std::string dir = test::scratchDirectory("cli_modules_broken");
  const std::string modules = dir + "/modules";
  fs::create_directories(modules);
  test::writeFile(modules + "/harley-formats-cgns.so", std::string(4096, 'x'));  // not an ELF file
  const test::ProgramOutcome r = test::runProgram(
      dir, "env", "HARLEY_FORMAT_MODULE_DIR=" + modules + " " + HARLEY_EXE + " " + case1() + " -o x.cgns");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("harley: cannot write x.cgns: the CGNS format module " + modules +
                       "/harley-formats-cgns.so could not be loaded: " + modules +
                       "/harley-formats-cgns.so: invalid ELF header\n"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir + "/x.cgns"));
}

}  // namespace
}  // namespace harley
