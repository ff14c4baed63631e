#include "layers/LayerMeasure.h"

#include <limits>

namespace harley {

bool OutsideLayersMeasure::inLayer(const Mesh& mesh, TriangleId t) const {
  const Triangle& T = mesh.triangle(t);
  return layer_->contains(T.v[0], T.v[1], T.v[2]);
}

double OutsideLayersMeasure::badness(const Mesh& mesh, TriangleId t) const {
  if (inLayer(mesh, t)) return -std::numeric_limits<double>::infinity();
  return outer_->badness(mesh, t);
}

}  // namespace harley
