#include "pipeline/Smooth.h"

#include <optional>

#include "solution/Adaptation.h"

namespace harley::pipeline {

SmoothOutcome smooth(Mesh& mesh, std::vector<Conserved>* values, const InputSolution* field,
                     const SmoothRequest& request) {
  request.options.validate();  // an impossible coefficient or count, before anything moves
  SmoothOutcome outcome;
  if (request.options.iterations == 0 || request.options.coefficient == 0.0) return outcome;
  if (!values) {
    outcome.report = smoothMesh(mesh, request.options);
    return outcome;
  }
  std::optional<InputSolution> before;
  if (!field) field = &before.emplace(mesh, *values);
  outcome.report = smoothAdapted(mesh, *values, *field, request.options);
  outcome.interpolated = true;
  return outcome;
}

}  // namespace harley::pipeline
