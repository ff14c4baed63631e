#pragma once
// The solver meshes the solver-format tests write: the examples triangulated (and refined) as `harley`
// does, through the pipeline, in grid numbering (pipeline/SolverMeshOutput.h).
#include <string>
#include <vector>

#include "io/PointFile.h"
#include "io/SolverMesh.h"
#include "pipeline/GridOutput.h"
#include "pipeline/Refine.h"
#include "pipeline/SolverMeshOutput.h"
#include "pipeline/Triangulate.h"
#include "support/TestData.h"

namespace harley::test {

/// `input` triangulated, refined to a 25-degree smallest angle when `minAngle` > 0, as a solver mesh with
/// `markers`.
inline SolverMesh solverMeshOfInput(const PointInput& input, double minAngle = 0,
                                    std::vector<Marker> markers = {}) {
  pipeline::TriangulateOutcome t = pipeline::triangulateInput(input, {});
  if (minAngle > 0 && !t.pointCloud()) {
    pipeline::RefineRequest r;
    r.options.measure = ShapeMeasure::MinAngle;
    r.options.target = minAngle;
    pipeline::refine(t.domain, nullptr, r);
  }
  return pipeline::solverMeshOf(pipeline::gridOf(t.domain).grid, markers);
}

inline SolverMesh solverMeshOfExample(const std::string& example, double minAngle = 0,
                                      std::vector<Marker> markers = {}) {
  return solverMeshOfInput(readPointFile(sourcePath("examples/" + example)), minAngle, std::move(markers));
}

inline Marker marker(std::string name, MarkerKind kind) {
  Marker m;
  m.name = std::move(name);
  m.kind = kind;
  return m;
}

}  // namespace harley::test
