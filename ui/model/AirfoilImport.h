#pragma once
/// \file AirfoilImport.h
/// File > Import of airfoil elements (issue 18): one or several airfoil coordinate files (io/AirfoilFile.h),
/// one element each, in a far field made for them (pipeline/AirfoilInput.h), read into the document's input
/// exactly as `harley -i A.dat [-i B.dat ...] --far-field ...` reads them: the same curves, in the same
/// order, with the same markers (`airfoil` or `element_K`, and `farfield`).

#include <QStringList>
#include <vector>

#include "io/Markers.h"
#include "io/PointFile.h"
#include "pipeline/AirfoilInput.h"

namespace harley::ui {

struct AirfoilImport {
  PointInput input;             ///< the elements' curves, then the far field
  std::vector<Marker> markers;  ///< one per curve
  /// One line per element, as harley prints them: "Airfoil element 1 FILE: Selig, 61 points".
  QStringList report;
};

/// Reads `files` and builds the input. Throws InputError ("FILE:LINE: what") for a bad file (a line that is
/// not two numbers, NaN, one point), CurveError (an InputError naming the element's file, line and point) for
/// a self-intersecting element or elements that cross, ImpossibleRequest for a far field that cannot be
/// made. Changes nothing.
AirfoilImport importAirfoils(const QStringList& files, const pipeline::FarField& farField);

}  // namespace harley::ui
