#include "mesh/Mesh.h"

#include <cassert>

namespace harley {

VertexId Mesh::addVertex(const Point2& p) {
  points_.push_back(p);
  vertexTriangle_.push_back(kNoId);
  return static_cast<VertexId>(points_.size() - 1);
}

TriangleId Mesh::addTriangle(VertexId a, VertexId b, VertexId c) {
  Triangle t;
  t.v = {a, b, c};
  triangles_.push_back(t);
  flags_.push_back(0);
  const auto id = static_cast<TriangleId>(triangles_.size() - 1);
  for (VertexId x : t.v) setVertexTriangle(x, id);
  return id;
}

std::size_t Mesh::cellCount() const {
  std::size_t n = 0;
  for (TriangleId t = 0; t < triangles_.size(); ++t) n += isCell(t) ? 1 : 0;
  return n;
}

void Mesh::setConstrained(TriangleId t, int i, bool on) {
  const auto set = [&](TriangleId x, int k) {
    flags_[x] = on ? (flags_[x] | (1u << k)) : (flags_[x] & ~(1u << k));
  };
  set(t, i);
  const TriangleId u = triangles_[t].n[i];
  if (u != kNoId) set(u, triangles_[u].neighbourIndex(t));
}

void Mesh::reserve(std::size_t vertices, std::size_t triangles) {
  points_.reserve(vertices);
  vertexTriangle_.reserve(vertices);
  triangles_.reserve(triangles);
  flags_.reserve(triangles);
}

void Mesh::flip(TriangleId t, int i) {
  // Before: t = (a, b, c) with a at i, u = (d, c, b) with d at j; the shared edge is b-c.
  // After:  t = (a, b, d) keeping its positions, u = (d, c, a) keeping its positions; the new edge is a-d.
  Triangle& T = triangles_[t];
  const TriangleId u = T.n[i];
  Triangle& U = triangles_[u];
  const int j = U.neighbourIndex(t);
  assert(j >= 0);
  const int i1 = next3(i), i2 = prev3(i);
  const int j1 = next3(j), j2 = prev3(j);
  const VertexId a = T.v[i], b = T.v[i1], c = T.v[i2], d = U.v[j];
  const TriangleId nCA = T.n[i1];  // across c-a, moves to u
  const TriangleId nBD = U.n[j1];  // across b-d, moves to t
  const std::uint8_t tf = flags_[t], uf = flags_[u];
  const bool cCA = (tf >> i1) & 1u, cBD = (uf >> j1) & 1u;

  T.v[i2] = d;
  U.v[j2] = a;
  T.n[i] = nBD;
  T.n[i1] = u;
  U.n[j] = nCA;
  U.n[j1] = t;
  relink(nBD, u, t);
  relink(nCA, t, u);

  // Keep the untouched edges' flags (i2 in t, j2 in u) and move the two outer edges that changed triangle.
  flags_[t] = static_cast<std::uint8_t>((tf & (1u << i2)) | (cBD ? 1u << i : 0u) | (tf & ~7u));
  flags_[u] = static_cast<std::uint8_t>((uf & (1u << j2)) | (cCA ? 1u << j : 0u) | (uf & ~7u));

  // b and c each lost one of the two triangles; a and d kept theirs.
  setVertexTriangle(b, t);
  setVertexTriangle(c, u);
}

}  // namespace harley
