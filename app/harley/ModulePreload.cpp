#include "ModulePreload.h"

#include "PartitionCase.h"
#include "common/FormatChoice.h"
#include "common/ModuleFormats.h"

namespace harley::cli {

void loadFormatModulesFor(const CommandLine& cl) {
  for (const std::string& path : outputPaths(cl)) {
    if (wantsPvtu(path))
      loadVtkModuleToWrite(path);
    else
      loadModuleToWrite(meshFormatsOfThisBuild().forPath(path), path);
  }
  if (cl.outputSolutionGiven) {
    loadModuleToWrite(solutionFormatsOfThisBuild().forWriting(cl.outputSolution), cl.outputSolution);
    for (const std::string& path : cl.moreSolutionOutputs)
      loadModuleToWrite(solutionFormatsOfThisBuild().forWriting(path), path);
  }
  if (!cl.inputSolution.empty())
    loadModuleToRead(solutionFormatsOfThisBuild().forReading(cl.inputSolution), cl.inputSolution);
}

}  // namespace harley::cli
