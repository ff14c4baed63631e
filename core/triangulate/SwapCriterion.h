#pragma once
/// \file SwapCriterion.h
/// The local edge-swapping criteria plugged into the one insertion/swapping mechanism (Inserter).

namespace harley {

enum class SwapCriterion {
  MaxMin,  ///< the incircle test: the result is the (constrained) Delaunay triangulation
  MinMax,  ///< swap when it lowers the larger of the two triangles' maximum angles (locally optimal)
};

}  // namespace harley
