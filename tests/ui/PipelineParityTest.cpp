// One request, two front ends: `harley` with its flags and `harley-studio --commands` with the same request
// in the command language run the same pipeline functions (core/pipeline), so they must write the same
// files byte for byte. Each case runs both real programs on the bundled examples and compares the grids,
// solutions and part files they wrote.
#include <QObject>
#include <QTest>
#include <string>

#include "support/StudioFixtures.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

namespace {

using harley::test::readFile;
using harley::test::shellOutput;
using harley::test::sourcePath;
using harley::test::writeFile;

std::string quoted(const std::string& path) { return "'" + path + "'"; }

// Runs harley in `dir` with `flags` (no questions: standard input is empty); its output, "exit N" last.
std::string runHarley(const std::string& dir, const std::string& flags) {
  return shellOutput("cd " + quoted(dir) + " && " + quoted(HARLEY_EXE) + " " + flags +
                     " < /dev/null; echo \"exit $?\"");
}

// Runs the studio on a commands file in `dir`; its output, "exit N" last.
std::string runStudio(const std::string& dir, const std::string& commands) {
  writeFile(dir + "/run.cmd", commands);
  return shellOutput("cd " + quoted(dir) + " && " + quoted(HARLEY_STUDIO_EXE) +
                     " --commands run.cmd < /dev/null; echo \"exit $?\"");
}

bool exitedZero(const std::string& output) { return output.ends_with("exit 0\n"); }

}  // namespace

class PipelineParityTest : public QObject {
  Q_OBJECT

 private:
  std::string dir_;

  // Both programs' runs succeed and their files named in `files` (pairs: harley's, the studio's) are equal
  // and not empty.
  void compare(const std::string& cli, const std::string& studio,
               const std::vector<std::pair<std::string, std::string>>& files) {
    const std::string c = runHarley(dir_, cli);
    QVERIFY2(exitedZero(c), c.c_str());
    const std::string s = runStudio(dir_, studio);
    QVERIFY2(exitedZero(s), s.c_str());
    for (const auto& [a, b] : files) {
      const std::string fa = readFile(dir_ + "/" + a), fb = readFile(dir_ + "/" + b);
      QVERIFY2(!fa.empty(), a.c_str());
      QVERIFY2(fa == fb, (a + " differs from " + b).c_str());
    }
  }

 private slots:
  void init() { dir_ = harley::test::scratchDirectory(QTest::currentTestFunction()); }

  void aPointCloudTriangulatedBothWays() {
    const std::string in = quoted(sourcePath("examples/case1.input"));
    compare("-i " + in + " -o cli.grid", "open " + in + "\ntriangulate maxmin\nexport-grid studio.grid\n",
            {{"cli.grid", "studio.grid"}});
    compare("-i " + in + " -o cli-minmax.grid -minmax",
            "open " + in + "\ntriangulate minmax\nexport-grid studio-minmax.grid\n",
            {{"cli-minmax.grid", "studio-minmax.grid"}});
  }

  // `export FILE` chooses the format by the name's extension from the registry `harley -o` uses.
  void theFormatChosenByTheFilesName() {
    const std::string in = quoted(sourcePath("examples/case2.input"));
    compare("-i " + in + " -o cli.vtu --smooth-iters 0",
            "open " + in + "\ntriangulate maxmin\nexport studio.vtu\nexport studio.grid.1\n",
            {{"cli.vtu", "studio.vtu"}});
    const std::string c = runHarley(dir_, "-i " + in + " -o cli.grid.1 --smooth-iters 0");
    QVERIFY2(exitedZero(c), c.c_str());
    QVERIFY(readFile(dir_ + "/cli.grid.1") == readFile(dir_ + "/studio.grid.1"));
    QVERIFY(readFile(dir_ + "/studio.vtu").find("<VTKFile type=\"UnstructuredGrid\"") != std::string::npos);
  }

  void curvesRefinedByAngleAndSmoothed() {
    const std::string in = quoted(sourcePath("examples/case3.input"));
    compare("-i " + in + " -o cli.grid --min-angle 25 --max-cells 3000 --smooth 0.5 --smooth-iters 2",
            "open " + in +
                "\ntriangulate maxmin\nrefine min-angle 25 max-cells 3000\nsmooth 0.5 2\n"
                "export-grid studio.grid\n",
            {{"cli.grid", "studio.grid"}});
  }

  void curvesRefinedByAspectRatioWithMinMax() {
    const std::string in = quoted(sourcePath("examples/case2.input"));
    compare("-i " + in + " -o cli.grid -minmax --max-ar 1.6 --max-cells 2500 --smooth-iters 0",
            "open " + in +
                "\ntriangulate minmax\nrefine aspect-ratio 1.6 max-cells 2500\nexport-grid studio.grid\n",
            {{"cli.grid", "studio.grid"}});
  }

  // A size field given as flags to harley and as commands to the studio; then the studio's size-field
  // file given back to harley: the same grids.
  void aSizeFieldRefinedBothWays() {
    const std::string in = quoted(sourcePath("examples/case3.input"));
    compare("-i " + in +
                " -o cli.grid --attractor curve:2:0.02:0.1:0.5:2 --size-disc 2,0,0.5:0.05:1 --grading 1.3 "
                "--min-angle 20 --max-cells 40000 --smooth-iters 0",
            "open " + in +
                "\ntriangulate maxmin\nattractor curve:2:0.02:0.1:0.5:2\nsize-disc 2,0,0.5:0.05:1\n"
                "grading 1.3\nrefine-size min-angle 20 max-cells 40000\nsave-size-field studio.size\n"
                "export-grid studio.grid\n",
            {{"cli.grid", "studio.grid"}});
    compare("-i " + in + " -o cli-file.grid --size-field studio.size --smooth-iters 0",
            "open " + in +
                "\ntriangulate maxmin\nsize-field studio.size\n"
                "refine-size aspect-ratio 0 max-cells 0\nexport-grid studio-file.grid\n",
            {{"cli-file.grid", "studio-file.grid"}});
    // A curve spacing resamples the curve before the triangulation, in both.
    compare("-i " + in +
                " -o cli-spaced.grid --curve-spacing 2:0.02 --attractor curve:2:0.02:0.1:0.5:2 "
                "--max-cells 40000 --smooth-iters 0",
            "open " + in +
                "\ncurve-spacing 2:0.02\nattractor curve:2:0.02:0.1:0.5:2\ntriangulate maxmin\n"
                "refine-size aspect-ratio 0 max-cells 40000\nexport-grid studio-spaced.grid\n",
            {{"cli-spaced.grid", "studio-spaced.grid"}});
  }

  // Boundary layers (issue 19) on the three elements of case 3, then refinement outside them: harley's
  // --layers flags and the studio's layer commands, with the first height given and from y+.
  void boundaryLayersThenRefinement() {
    const std::string in = quoted(sourcePath("examples/case3.input"));
    compare("-i " + in +
                " -o cli.grid --layers 1,2,3 --first-height 1e-4 --growth 1.2 --max-layers 8 --fan 6 "
                "--min-angle 20 --max-cells 30000 --smooth-iters 0",
            "open " + in +
                "\ntriangulate maxmin\nlayers 1,2,3\nfirst-height 1e-4\ngrowth 1.2\nmax-layers 8\nfan 6\n"
                "grow-layers\nrefine min-angle 20 max-cells 30000\nexport-grid studio.grid\n",
            {{"cli.grid", "studio.grid"}});
    compare("-i " + in +
                " -o cli-yplus.grid -minmax --layers 2 --yplus 1 --reynolds 6e6 --growth 1.3 "
                "--layer-thickness 0.01 --max-ar 2 --max-cells 20000 --smooth-iters 0",
            "open " + in +
                "\ntriangulate minmax\nlayers 2\nyplus 1 reynolds 6e6 ref-length 1\ngrowth 1.3\n"
                "layer-thickness 0.01\ngrow-layers\nrefine aspect-ratio 2 max-cells 20000\n"
                "export-grid studio-yplus.grid\n",
            {{"cli-yplus.grid", "studio-yplus.grid"}});
    // A size field gives the outer size the fronts stop at, and the refinement's target, in both.
    compare("-i " + in +
                " -o cli-size.grid --layers 2 --first-height 2e-4 --growth 1.2 --attractor "
                "curve:2:0.02:0.1:0.5:2 --max-cells 40000 --smooth-iters 0",
            "open " + in +
                "\ntriangulate maxmin\nattractor curve:2:0.02:0.1:0.5:2\nlayers 2\nfirst-height 2e-4\n"
                "growth 1.2\ngrow-layers\nrefine-size aspect-ratio 0 max-cells 40000\n"
                "export-grid studio-size.grid\n",
            {{"cli-size.grid", "studio-size.grid"}});
  }

  void anAdaptationCycleAndItsSolution() {
    const std::string grid = quoted(sourcePath("examples/case4/channel.grid"));
    const std::string soln = quoted(sourcePath("examples/case4/channel.soln"));
    compare("-ig " + grid + " -is " + soln +
                " -a -r 6 --power 0.2 --max-cells 6000 --smooth-iters 0 -og cli.grid -os cli.soln",
            "open " + grid + "\nopen-solution " + soln +
                "\nadapt 6 power 0.2 max-cells 6000\nexport-grid studio.grid\nexport-solution studio.soln\n",
            {{"cli.grid", "studio.grid"}, {"cli.soln", "studio.soln"}});
  }

  // Both partition the grid of the mesh they made. (A grid opened from a file is renumbered by the studio
  // as it exports any mesh, so its edges may come in another order than the file's: `-ig` partitions the
  // file's numbering, the studio its own.)
  void aPartitionOfTheSameMesh() {
    const std::string in = quoted(sourcePath("examples/case3.input"));
    for (const std::string type : {"1", "3", "4"}) {
      compare("-i " + in + " -o parts" + type +
                  ".grid --min-angle 25 --max-cells 3000 --smooth-iters 0 -p --partition-dim 3 "
                  "--partition-type " +
                  type,
              "open " + in + "\ntriangulate maxmin\nrefine min-angle 25 max-cells 3000\npartition 3 " + type +
                  "\nexport-grid studio" + type + ".grid\nexport-part studio" + type + ".part\n",
              {{"parts" + type + ".grid", "studio" + type + ".grid"},
               {"parts" + type + ".grid.part.8", "studio" + type + ".part"}});
    }
  }

  // harley's --coordinate-axis, --cm-split and --metis-scheme are the partition command's keywords of the
  // same names, and give the same part files (each choice also changes the parts here, so neither front
  // end can be ignoring it).
  void eachMethodsOwnChoice() {
    const std::string in = quoted(sourcePath("examples/case2.input"));
    const std::string mesh = " --min-angle 25 --max-cells 2000 --smooth-iters 0 -p --partition-dim 4 ";
    const std::string open = "open " + in + "\ntriangulate maxmin\nrefine min-angle 25 max-cells 2000\n";
    struct Case {
      std::string name, type, flag, word, byDefault;
    };
    const Case cases[] = {{"axis", "1", "coordinate-axis", "longer", "alternate"},
                          {"split", "2", "cm-split", "level-set", "median"},
                          {"scheme", "4", "metis-scheme", "kway", "recursive"}};
    for (const Case& c : cases) {
      for (const std::string& word : {c.word, c.byDefault}) {
        const std::string name = c.name + "-" + word;
        compare("-i " + in + " -o " + name + ".grid" + mesh + "--partition-type " + c.type + " --" + c.flag +
                    " " + word,
                open + "partition 4 " + c.type + " " + c.flag + " " + word + "\nexport-part studio-" + name +
                    ".part\n",
                {{name + ".grid.part.16", "studio-" + name + ".part"}});
      }
      QVERIFY2(readFile(dir_ + "/" + c.name + "-" + c.word + ".grid.part.16") !=
                   readFile(dir_ + "/" + c.name + "-" + c.byDefault + ".grid.part.16"),
               (c.flag + " " + c.word + " gives the default's parts").c_str());
    }
  }
};

int main(int argc, char** argv) { return harley::test::runStudioTest<PipelineParityTest>(argc, argv); }

#include "PipelineParityTest.moc"
