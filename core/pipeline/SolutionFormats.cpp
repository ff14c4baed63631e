#include "pipeline/SolutionFormats.h"

#include <stdexcept>

#include "io/RestartCsv.h"
#include "io/SolutionFile.h"
#include "util/Errors.h"

namespace harley::pipeline {

namespace {

class HarleySolutionFormat : public SolutionFormat {
 public:
  std::string name() const override { return "HARLEY solution"; }
  std::vector<std::string> extensions() const override { return {}; }
  bool atItsOwnPoints() const override { return false; }
  SolutionInput read(const std::string& path, const std::vector<Point2>&, double,
                     ProgressObserver* observer) const override {
    return {readSolutionFile(path, observer), PointForm::Conservative};
  }
  void write(const std::string& path, const SolutionOutput& output) const override {
    writeSolutionFile(path, *output.solution, output.encoding);
  }
};

class RestartCsvFormat : public SolutionFormat {
 public:
  std::string name() const override { return "SU2 restart CSV"; }
  std::vector<std::string> extensions() const override { return {".csv"}; }
  bool atItsOwnPoints() const override { return true; }
  SolutionInput read(const std::string& path, const std::vector<Point2>& gridPoints, double,
                     ProgressObserver*) const override {
    return {matchToGrid(readRestartCsv(path), gridPoints), PointForm::Conservative};
  }
  void write(const std::string& path, const SolutionOutput& output) const override {
    writeRestartCsv(path, output.grid->points, output.solution->values);
  }
};

// The VTK files' place in a build without VTK: named, and refused with the reason.
class VtkUnavailableFormat : public SolutionFormat {
 public:
  std::string name() const override { return "VTK point data (not in this build)"; }
  std::vector<std::string> extensions() const override { return {".vtu", ".vtk"}; }
  std::vector<std::string> writtenExtensions() const override { return {".vtu"}; }
  bool atItsOwnPoints() const override { return true; }
  SolutionInput read(const std::string& path, const std::vector<Point2>&, double,
                     ProgressObserver*) const override {
    throw InputError(path, 0, "reading a solution from a VTK file needs a build with VTK");
  }
  void write(const std::string& path, const SolutionOutput&) const override {
    throw OutputError("cannot write " + path + ": a VTK solution needs a build with VTK");
  }
};

// Every solution registry has a fallback (coreSolutionFormats registers it): its absence is a bug.
const SolutionFormat& orFallback(const SolutionFormat* format) {
  if (!format) throw std::logic_error("a solution format registry without a fallback");
  return *format;
}

}  // namespace

const SolutionFormat& SolutionFormatRegistry::forReading(const std::string& path) const {
  return orFallback(byExtensionOrFallback(path));
}

const SolutionFormat& SolutionFormatRegistry::forWriting(const std::string& path) const {
  return orFallback(byExtensionOrFallback(path, &SolutionFormat::writtenExtensions));
}

SolutionFormatRegistry coreSolutionFormats() {
  SolutionFormatRegistry r;
  r.add(std::make_shared<HarleySolutionFormat>(), true);
  r.add(std::make_shared<RestartCsvFormat>());
  r.add(std::make_shared<VtkUnavailableFormat>());
  return r;
}

}  // namespace harley::pipeline
