#pragma once
/// \file FirstHeight.h
/// The first boundary-layer height from a target y+ (issue 19): the flat-plate estimate of the skin
/// friction, Cf = (2 log10 Re - 0.65)^-2.3 (Schlichting), and from it the wall distance of y+,
/// y = y+ L / (Re sqrt(Cf / 2)), in the units of the reference length L.

namespace harley {

/// Cf = (2 log10(re) - 0.65)^-2.3. Needs re > about 2.1 (so that the base is positive).
double flatPlateSkinFriction(double reynolds);

/// y0 = yplus * length / (reynolds * sqrt(Cf / 2)).
double firstHeightForYPlus(double yplus, double reynolds, double length);

}  // namespace harley
