#pragma once
/// \file EditableMesh.h
/// How a snapshot's mesh can be edited in place (docs/dev/architecture.md, "Editing in the studio"): a mesh
/// made by shareMesh lives inside a Domain that the edit controller may change through a DomainEditor. The
/// snapshot still hands out `shared_ptr<const Mesh>`: readers see a const mesh, and only the undo stack's
/// edit commands write to it, in stack order, so the mesh's contents are always those of the stack's current
/// index and every snapshot kept by a command is consistent again whenever that command reinstalls it.

#include <memory>

#include "domain/DomainTriangulation.h"
#include "mesh/Mesh.h"

namespace harley::ui {

/// The mesh as a snapshot holds it, editable in place by the edit controller (the mesh is moved in, not
/// copied). Every operation that makes a mesh for the document should make it with this.
std::shared_ptr<const Mesh> shareMesh(Mesh mesh);

/// The domain a mesh made by shareMesh lives in (its curves are the controller's working copy, set from the
/// snapshot before each edit); null for a mesh made any other way, which the controller copies once into a
/// shareMesh mesh before its first edit.
Domain* editableDomain(const std::shared_ptr<const Mesh>& mesh);

}  // namespace harley::ui
