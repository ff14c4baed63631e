#pragma once
/// \file BuildSizeField.h
/// A SizeSpec over a domain -> the graded field refinement reads (GradedSizeField.h).
///
/// The parts are sampled at the nodes of a uniform grid over the domain's bounding box (one spacing of margin
/// round it), of spacing s = max(sqrt(box area / 2^20), smallest size asked / 2): about a million nodes at
/// most. At each node the size is the minimum of: the maximum size (--size-max, by default the longer side
/// of the bounding box); each attractor's Threshold size at the node's distance to its curve or point; each
/// box's or disc's size at the node's distance to it; each expression's value at the node. Then no size is
/// below --size-min. The distances are taken s * sqrt(2) shorter than they are, the farthest a point of a
/// grid triangle is from its corners: so every corner of the triangle holding a point p has a size at most
/// the distance parts' size at p, and the interpolated field never exceeds what the attractors, boxes and
/// discs ask at any point (it asks a little less, within s * sqrt(2) of their edges). The node sizes are
/// then graded.

#include <memory>

#include "domain/DomainTriangulation.h"
#include "size/GradedSizeField.h"
#include "size/SizeSpec.h"

namespace harley {

/// The domain's curves give the attractors' curves (1-based) and the bounding box. Throws ImpossibleRequest,
/// naming the option, for what validateSizeSpec refuses, an attractor on a curve the domain does not have,
/// an expression muParser refuses, and an expression whose value at a grid node is not a positive number
/// (the message names the node); InputError "FILE:LINE: what" for a region point outside the domain.
std::shared_ptr<const GradedSizeField> buildSizeField(const SizeSpec& spec, const Domain& domain);

}  // namespace harley
