#include "solution/FlowState.h"

#include <cmath>

namespace harley {

namespace {

// |rho u|^2 / rho = rho |u|^2, twice the kinetic energy per unit volume.
double twiceKineticEnergy(const Conserved& u) { return (u.rhoU * u.rhoU + u.rhoV * u.rhoV) / u.rho; }

}  // namespace

double velocityMagnitude(const Conserved& u) {
  const double vx = u.rhoU / u.rho;
  const double vy = u.rhoV / u.rho;
  return std::sqrt(vx * vx + vy * vy);
}

double pressure(const Conserved& u, double gamma) {
  return (gamma - 1.0) * (u.E - 0.5 * twiceKineticEnergy(u));
}

double entropy(const Conserved& u, double gamma) {
  // ln(p / rho^gamma) without forming rho^gamma, which overflows or underflows long before the ratio does.
  return std::log(pressure(u, gamma)) - gamma * std::log(u.rho);
}

double stagnationEnthalpy(const Conserved& u, double gamma) { return (u.E + pressure(u, gamma)) / u.rho; }

double machNumber(const Conserved& u, double gamma) {
  const double soundSpeed = std::sqrt(gamma * pressure(u, gamma) / u.rho);
  return velocityMagnitude(u) / soundSpeed;
}

double flowScalar(FlowScalar f, const Conserved& u, double gamma) {
  switch (f) {
    case FlowScalar::Velocity:
      return velocityMagnitude(u);
    case FlowScalar::Pressure:
      return pressure(u, gamma);
    case FlowScalar::Density:
      return u.rho;
    case FlowScalar::Entropy:
      return entropy(u, gamma);
    case FlowScalar::StagnationEnthalpy:
      return stagnationEnthalpy(u, gamma);
    case FlowScalar::Mach:
      return machNumber(u, gamma);
  }
  return std::nan("");
}

const char* flowScalarKey(FlowScalar f) {
  switch (f) {
    case FlowScalar::Velocity:
      return "velocity";
    case FlowScalar::Pressure:
      return "pressure";
    case FlowScalar::Density:
      return "density";
    case FlowScalar::Entropy:
      return "entropy";
    case FlowScalar::StagnationEnthalpy:
      return "enthalpy";
    case FlowScalar::Mach:
      return "mach";
  }
  return "";
}

const char* flowScalarTitle(FlowScalar f) {
  switch (f) {
    case FlowScalar::Velocity:
      return "Velocity";
    case FlowScalar::Pressure:
      return "Pressure";
    case FlowScalar::Density:
      return "Density";
    case FlowScalar::Entropy:
      return "Entropy";
    case FlowScalar::StagnationEnthalpy:
      return "Stag Enthalpy";
    case FlowScalar::Mach:
      return "Mach";
  }
  return "";
}

std::optional<FlowScalar> flowScalarFromKey(std::string_view key) {
  for (const FlowScalar f : kFlowScalars) {
    if (key == flowScalarKey(f)) return f;
  }
  return std::nullopt;
}

Conserved conservedFromPrimitive(double rho, double u, double v, double p, double gamma) {
  Conserved c;
  c.rho = rho;
  c.rhoU = rho * u;
  c.rhoV = rho * v;
  c.E = p / (gamma - 1.0) + 0.5 * rho * (u * u + v * v);
  return c;
}

}  // namespace harley
