#include "layers/FirstHeight.h"

#include <cmath>

namespace harley {

double flatPlateSkinFriction(double reynolds) { return std::pow(2.0 * std::log10(reynolds) - 0.65, -2.3); }

double firstHeightForYPlus(double yplus, double reynolds, double length) {
  // u_tau / U = sqrt(Cf / 2); y+ = y u_tau / nu and Re = U L / nu give y = y+ L / (Re u_tau / U).
  return yplus * length / (reynolds * std::sqrt(0.5 * flatPlateSkinFriction(reynolds)));
}

}  // namespace harley
