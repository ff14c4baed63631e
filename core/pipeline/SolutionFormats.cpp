#include "pipeline/SolutionFormats.h"

#include <algorithm>
#include <cctype>

#include "io/RestartCsv.h"
#include "io/SolutionFile.h"
#include "util/Errors.h"

namespace harley::pipeline {

namespace {

std::string lowerCase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

// Whether `path` ends in `extension` with a name before it (".csv" alone is no CSV file).
bool hasExtension(const std::string& lowerPath, const std::string& extension) {
  return lowerPath.size() > extension.size() && lowerPath.ends_with(lowerCase(extension));
}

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

}  // namespace

void SolutionFormatRegistry::add(std::shared_ptr<const SolutionFormat> format, bool fallback) {
  if (fallback) fallback_ = format;
  formats_.push_back(std::move(format));
}

const SolutionFormat& SolutionFormatRegistry::byName(const std::string& path, bool writing) const {
  const std::string name = lowerCase(path);
  for (auto it = formats_.rbegin(); it != formats_.rend(); ++it)
    for (const std::string& e : writing ? (*it)->writtenExtensions() : (*it)->extensions())
      if (hasExtension(name, e)) return **it;
  if (!fallback_) throw std::logic_error("a solution format registry without a fallback");
  return *fallback_;
}

const SolutionFormat& SolutionFormatRegistry::forReading(const std::string& path) const {
  return byName(path, false);
}

const SolutionFormat& SolutionFormatRegistry::forWriting(const std::string& path) const {
  return byName(path, true);
}

std::vector<const SolutionFormat*> SolutionFormatRegistry::formats() const {
  std::vector<const SolutionFormat*> out;
  for (const auto& f : formats_) out.push_back(f.get());
  return out;
}

SolutionFormatRegistry coreSolutionFormats() {
  SolutionFormatRegistry r;
  r.add(std::make_shared<HarleySolutionFormat>(), true);
  r.add(std::make_shared<RestartCsvFormat>());
  r.add(std::make_shared<VtkUnavailableFormat>());
  return r;
}

}  // namespace harley::pipeline
