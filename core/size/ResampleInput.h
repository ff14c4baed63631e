#pragma once
/// \file ResampleInput.h
/// An input's curves resampled by the --curve-spacing parts (CurveSpacing.h) before it is triangulated: the
/// one step harley's Cases 2 and 3 and the studio's triangulate take alike.

#include <cstddef>
#include <vector>

#include "io/PointFile.h"
#include "size/CurveSpacing.h"

namespace harley {

/// One curve resampled: its number (1-based) and its point counts before and after.
struct CurveResampled {
  std::size_t curve = 0, before = 0, after = 0;
};

/// `input` with each curve a spacing names resampled, in the spacings' order (a resampled point takes the
/// curve's first line, for messages). Throws ImpossibleRequest naming the option for a curve the input does
/// not have ("--curve-spacing 7:0.1: there is no curve 7 (the input has 4 curves)") or a bad spacing.
PointInput resampleInputCurves(const PointInput& input, const std::vector<CurveSpacing>& spacings,
                               double cornerAngle, std::vector<CurveResampled>* done = nullptr);

}  // namespace harley
