#include "pipeline/AdaptCycle.h"

#include <sstream>

#include "solution/SolutionMeasures.h"

namespace harley::pipeline {

std::string AdaptCycleOutcome::stopReason() const {
  std::ostringstream s;
  switch (start) {
    case AdaptStart::Refined:
      return report.stopReason;
    case AdaptStart::NoLimit:
      return "no maximum error or maximum number of cells: nothing refined";
    case AdaptStart::WithinMaxError:
      s.precision(16);
      s << "nothing needs refining: the largest measure, " << initialWorst << ", is within the maximum error";
      return s.str();
    case AdaptStart::AtCellLimit:
      s << "the mesh has " << cellsBefore << " cells already: nothing refined";
      return s.str();
  }
  return {};
}

double roundingLevelFor(const SolutionEncoding& encoding) {
  return encoding.kind == SolutionEncoding::Kind::Binary && encoding.realBytes == 4 ? 1e-6 : 1e-10;
}

AdaptCycleOutcome adaptCycle(Domain& domain, std::vector<Conserved>& values, const InputSolution& field,
                             const AdaptRequest& request) {
  const AdaptationOptions& o = request.options;
  o.measure.validate();
  AdaptCycleOutcome outcome;
  outcome.cellsBefore = domain.mesh.cellCount();
  outcome.initialWorst = maximumSolutionMeasure(domain.mesh, values, o.measure);
  if (o.maxError <= 0 && o.maxCells == 0)
    outcome.start = AdaptStart::NoLimit;
  else if (o.maxError > 0 && outcome.initialWorst <= o.maxError)
    outcome.start = AdaptStart::WithinMaxError;
  else if (o.maxCells > 0 && o.maxCells <= outcome.cellsBefore)
    outcome.start = AdaptStart::AtCellLimit;
  else
    outcome.report = adaptDomain(domain, values, field, o);
  return outcome;
}

}  // namespace harley::pipeline
