#pragma once
/// \file Connectivity.h
/// Adjacency queries: the edge between two vertices, and reachability of cells through shared edges.

#include <cstddef>
#include <vector>

#include "mesh/Mesh.h"

namespace harley {

/// An edge as (triangle, corner opposite): the edge (v[i+1], v[i+2]) of triangle t.
struct EdgeRef {
  TriangleId triangle = kNoId;
  int index = -1;
  bool found() const { return triangle != kNoId; }
};

/// The edge from u to w, seen from the triangle on its left (u, w, x), found by turning round u; not found
/// when u and w are not joined. O(degree of u).
EdgeRef findEdge(const Mesh& mesh, VertexId u, VertexId w);

/// Calls visit(t, k) for every triangle t incident to v (ghosts included), with k the corner of t at v,
/// turning counter-clockwise round v once from its hint: in t = (v, a, b) the next triangle is the one
/// across v-b.
template <class Visit>
void forEachTriangleAround(const Mesh& mesh, VertexId v, Visit&& visit) {
  const TriangleId start = mesh.vertexTriangle(v);
  if (start == kNoId) return;
  TriangleId t = start;
  do {
    const Triangle& T = mesh.triangle(t);
    const int k = T.indexOf(v);
    visit(t, k);
    t = T.n[next3(k)];
  } while (t != start);
}

/// For each vertex, whether it is a corner of a cell (the box corners round a domain's curves, and points
/// skipped or merged, are not): the grid's points, as every writer and every count of points takes them.
std::vector<bool> cellVertexFlags(const Mesh& mesh);

/// The manual's "number of unreachable cells": cells that a flood fill started from the first cell does not
/// reach by crossing edges between cells. Zero for every mesh the engine makes; anything else means the
/// domain fell apart into pieces. Without cells outside the domain it is zero at once (the cells then
/// triangulate the convex hull, a disc); only a mesh with outside cells is flooded.
std::size_t unreachableCellCount(const Mesh& mesh);
/// The same on at most `threads` threads (1: one flood fill on the calling thread).
std::size_t unreachableCellCount(const Mesh& mesh, unsigned threads);

}  // namespace harley
