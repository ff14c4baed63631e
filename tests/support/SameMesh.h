#pragma once
// Whether two meshes are the same, bit for bit: points, triangle slots (corners, neighbours) and flags.
// The studio's document holds one mutable mesh, so a test keeps a copy of it and compares contents.
#include <cstring>

#include "mesh/Mesh.h"

namespace harley::test {

inline bool sameMesh(const Mesh& a, const Mesh& b) {
  if (a.vertexCount() != b.vertexCount() || a.triangleSlotCount() != b.triangleSlotCount()) return false;
  if (a.vertexCount() && std::memcmp(a.points().data(), b.points().data(), a.vertexCount() * sizeof(Point2)))
    return false;
  for (TriangleId t = 0; t < a.triangleSlotCount(); ++t)
    if (a.triangle(t).v != b.triangle(t).v || a.triangle(t).n != b.triangle(t).n || a.flags(t) != b.flags(t))
      return false;
  return true;
}

}  // namespace harley::test
