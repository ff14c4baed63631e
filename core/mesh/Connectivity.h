#pragma once
/// \file Connectivity.h
/// Reachability of cells through shared edges.

#include <cstddef>

#include "mesh/Mesh.h"

namespace harley {

/// The manual's "number of unreachable cells": cells that a flood fill started from the first cell does not
/// reach by crossing edges between cells. Zero for every mesh the engine makes; anything else means the
/// domain fell apart into pieces.
std::size_t unreachableCellCount(const Mesh& mesh);

}  // namespace harley
