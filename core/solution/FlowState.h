#pragma once
/// \file FlowState.h
/// The flow solution's state at a vertex: the conserved variables of the 2-D compressible Euler equations,
/// U = (rho, rho u, rho v, E) (manual 2.1.5), for an ideal gas with ratio of specific heats gamma, and the
/// scalar functions of it that the refinement measures and the studio's colours use.

#include <array>
#include <optional>
#include <string_view>

#include "io/Solution.h"  // Conserved

namespace harley {

/// gamma of air, the manual's (and formats.md's) default.
inline constexpr double kDefaultGamma = 1.4;

/// The scalars a flow state gives (the first five are the manual's, in its -r order).
enum class FlowScalar {
  Velocity,            ///< |u| = sqrt(u^2 + v^2)
  Pressure,            ///< p = (gamma - 1) (E - rho |u|^2 / 2)
  Density,             ///< rho
  Entropy,             ///< s = ln(p / rho^gamma)
  StagnationEnthalpy,  ///< H = (E + p) / rho
  Mach,                ///< |u| / sqrt(gamma p / rho)
};

inline constexpr std::array<FlowScalar, 6> kFlowScalars = {
    FlowScalar::Velocity, FlowScalar::Pressure,           FlowScalar::Density,
    FlowScalar::Entropy,  FlowScalar::StagnationEnthalpy, FlowScalar::Mach};

double velocityMagnitude(const Conserved& u);
double pressure(const Conserved& u, double gamma);
double entropy(const Conserved& u, double gamma);
double stagnationEnthalpy(const Conserved& u, double gamma);
double machNumber(const Conserved& u, double gamma);
double flowScalar(FlowScalar f, const Conserved& u, double gamma);

/// "velocity", "pressure", "density", "entropy", "enthalpy", "mach" (the studio's --colour-by names).
const char* flowScalarKey(FlowScalar f);
/// "Velocity", "Pressure", "Density", "Entropy", "Stag Enthalpy", "Mach" (the manual's words).
const char* flowScalarTitle(FlowScalar f);
/// The scalar whose flowScalarKey() is `key` (exact, lower case); nullopt for any other text.
std::optional<FlowScalar> flowScalarFromKey(std::string_view key);

/// The conserved state of primitive variables (rho, u, v, p).
Conserved conservedFromPrimitive(double rho, double u, double v, double p, double gamma);

}  // namespace harley
