#pragma once
/// \file DomainTriangulation.h
/// Triangulating the region bounded by boundary curves, with prescribed interior points (the manual's
/// Cases 2 and 3, before refinement): triangulate the curve points, recover every curve segment as an edge
/// by swapping (the constrained Delaunay triangulation for MaxMin; for MinMax the free edges are then
/// MinMax-optimised), mark the triangles outside the outer curve and inside the inner curves, then insert
/// the interior points with the chosen criterion.

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "geometry/Point.h"
#include "io/Markers.h"
#include "mesh/Mesh.h"
#include "triangulate/SwapCriterion.h"
#include "triangulate/Triangulation.h"
#include "util/Progress.h"

namespace harley {

/// A boundary curve as the domain holds it: its vertices in boundary order, oriented with the domain on the
/// left (the outer curve counter-clockwise, inner curves clockwise), as the grid file wants them.
struct DomainCurve {
  std::vector<VertexId> vertices;
};

/// The extra vertices round a domain's curves: the corners of a box, so that no boundary segment lies on the
/// convex hull. They are vertices of the mesh but of no cell, and are left out of the grid.
inline constexpr std::size_t kBoxCornerCount = 4;

struct Domain {
  Mesh mesh;
  /// The curves in input order, the last one the outer boundary. Refinement inserts split points into them.
  std::vector<DomainCurve> curves;
  /// One marker per curve, in the curves' order (io/Markers.h): the default `curve_K` unless named. Every
  /// operation keeps the curves' count and order, so the markers stay with their curves.
  std::vector<Marker> markers;
  std::size_t interiorInserted = 0;
  std::size_t interiorOutside = 0;     ///< interior points outside the domain: skipped
  std::size_t interiorOnCurve = 0;     ///< interior points exactly on a boundary curve: skipped
  std::size_t interiorDuplicates = 0;  ///< interior points equal to a vertex already there: merged
};

/// Each curve's vertex list, as the grid conversion (mesh/GridConversion.h) and the studio's snapshot take
/// them; and back.
std::vector<std::vector<VertexId>> curveVertices(const std::vector<DomainCurve>& curves);
std::vector<DomainCurve> domainCurves(const std::vector<std::vector<VertexId>>& curves);

struct DomainOptions {
  SwapCriterion criterion = SwapCriterion::MaxMin;
  InsertionOrder order = InsertionOrder::Spatial;  ///< for the interior points
  ProgressObserver* observer = nullptr;
};

/// Triangulates the domain bounded by `curves` (each a closed polygon; the last one the outer boundary;
/// already validated: simple, non-crossing, inner curves inside the outer one) with `interior` points.
/// `counterClockwise[k]` says how curve k is oriented as given. Throws GeometryError if a segment cannot be
/// recovered (which validated curves never cause), OperationCancelled on request.
Domain triangulateDomain(const std::vector<std::vector<Point2>>& curves,
                         const std::vector<bool>& counterClockwise, std::span<const Point2> interior,
                         const DomainOptions& options);

/// Marks every real triangle outside or inside the domain from the constrained edges: a flood fill from the
/// hull's ghosts that counts the constrained edges crossed; odd counts are inside. Returns the number of
/// cells.
std::size_t classifyDomain(Mesh& mesh);

/// Makes a-b an edge of the mesh and constrains it, by the swaps that recover a boundary segment (Sloan's
/// method, as triangulateDomain uses it): for edges that must stay, such as a boundary layer's
/// (layers/LayerMesh.h). Returns the edges the swaps made, for the criterion to re-examine. Throws
/// GeometryError when a-b passes through a vertex or crosses a constrained edge.
std::vector<std::pair<VertexId, VertexId>> recoverConstrainedEdge(Mesh& mesh, VertexId a, VertexId b);

}  // namespace harley
