// The flow state's scalars (core/solution/FlowState): each formula against states whose values were worked
// out by hand, and conservedFromPrimitive as the inverse of the primitive variables.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <string>

#include "solution/FlowState.h"

namespace harley {
namespace {

// Relative agreement to a few units in the last place of values of order 1..100.
void expectClose(double actual, double expected) {
  EXPECT_NEAR(actual, expected, 1e-14 * std::max(1.0, std::fabs(expected))) << "expected " << expected;
}

// State A, gamma = 1.4: rho = 1.4, (u, v) = (3, 4), p = 1.
//   |u| = 5; E = p / (gamma - 1) + rho |u|^2 / 2 = 2.5 + 17.5 = 20; rho u = 4.2, rho v = 5.6.
//   c = sqrt(gamma p / rho) = sqrt(1.4 / 1.4) = 1, so M = 5; H = (E + p) / rho = 21 / 1.4 = 15.
const Conserved kStateA{1.4, 4.2, 5.6, 20.0};

// State B, gamma = 2: rho = 2, (u, v) = (0, 0), p = 4 = rho^gamma, so s = ln(1) = 0.
//   E = p / (gamma - 1) = 4; H = (4 + 4) / 2 = 4; c = sqrt(2 * 4 / 2) = 2; M = 0.
const Conserved kStateB{2.0, 0.0, 0.0, 4.0};

// State C, gamma = 2: rho = 1, (u, v) = (-1, 1), p = e, so s = ln(e / 1) = 1.
//   |u| = sqrt(2); E = e + 1; H = 2e + 1; c = sqrt(2e); M = sqrt(2) / sqrt(2e) = 1 / sqrt(e).
const double kE = 2.718281828459045;
const Conserved kStateC{1.0, -1.0, 1.0, kE + 1.0};

// State D, gamma = 5/3: rho = 0.5, (u, v) = (0, -2), p = 0.3.
//   E = 0.3 / (2/3) + 0.25 * 4 = 0.45 + 1 = 1.45; H = (1.45 + 0.3) / 0.5 = 3.5;
//   c = sqrt((5/3) 0.3 / 0.5) = 1, M = 2; s = ln(0.3 / 0.5^(5/3)) = ln(0.3) + (5/3) ln 2.
const double kGammaD = 5.0 / 3.0;
const Conserved kStateD{0.5, 0.0, -1.0, 1.45};

TEST(FlowState, StateAWorkedByHand) {
  expectClose(velocityMagnitude(kStateA), 5.0);
  expectClose(pressure(kStateA, 1.4), 1.0);
  expectClose(stagnationEnthalpy(kStateA, 1.4), 15.0);
  expectClose(machNumber(kStateA, 1.4), 5.0);
  // ln(1 / 1.4^1.4) = -1.4 ln 1.4, ln 1.4 = 0.336472236621212930...
  expectClose(entropy(kStateA, 1.4), -1.4 * 0.33647223662121293);
}

TEST(FlowState, StatesAtRestAndUnitEntropy) {
  expectClose(velocityMagnitude(kStateB), 0.0);
  expectClose(pressure(kStateB, 2.0), 4.0);
  expectClose(entropy(kStateB, 2.0), 0.0);
  expectClose(stagnationEnthalpy(kStateB, 2.0), 4.0);
  expectClose(machNumber(kStateB, 2.0), 0.0);

  expectClose(velocityMagnitude(kStateC), 1.4142135623730951);
  expectClose(pressure(kStateC, 2.0), kE);
  expectClose(entropy(kStateC, 2.0), 1.0);
  expectClose(stagnationEnthalpy(kStateC, 2.0), 2.0 * kE + 1.0);
  expectClose(machNumber(kStateC, 2.0), 0.60653065971263342);  // e^(-1/2)
}

TEST(FlowState, MonatomicGas) {
  expectClose(velocityMagnitude(kStateD), 2.0);
  expectClose(pressure(kStateD, kGammaD), 0.3);
  expectClose(stagnationEnthalpy(kStateD, kGammaD), 3.5);
  expectClose(machNumber(kStateD, kGammaD), 2.0);
  // ln 0.3 = -1.2039728043259361, ln 2 = 0.69314718055994531.
  expectClose(entropy(kStateD, kGammaD), -1.2039728043259361 + 5.0 / 3.0 * 0.69314718055994531);
}

TEST(FlowState, EntropyOfExtremeDensitiesStaysFinite) {
  // rho^gamma alone would overflow (1e300^1.4) or underflow (1e-300^1.4); the entropy does not.
  // rho = 1e300 at rest, p = 1e300: s = ln(1e300) (1 - 1.4) = -0.4 * 300 ln 10.
  const Conserved dense{1e300, 0.0, 0.0, 1e300 / 0.4};
  expectClose(entropy(dense, 1.4), -0.4 * 300.0 * 2.302585092994046);
  const Conserved thin{1e-300, 0.0, 0.0, 1e-300 / 0.4};
  expectClose(entropy(thin, 1.4), 0.4 * 300.0 * 2.302585092994046);
}

TEST(FlowState, FlowScalarDispatchesToEachFunction) {
  const double gamma = 1.4;
  EXPECT_EQ(flowScalar(FlowScalar::Velocity, kStateA, gamma), velocityMagnitude(kStateA));
  EXPECT_EQ(flowScalar(FlowScalar::Pressure, kStateA, gamma), pressure(kStateA, gamma));
  EXPECT_EQ(flowScalar(FlowScalar::Density, kStateA, gamma), 1.4);
  EXPECT_EQ(flowScalar(FlowScalar::Entropy, kStateA, gamma), entropy(kStateA, gamma));
  EXPECT_EQ(flowScalar(FlowScalar::StagnationEnthalpy, kStateA, gamma), stagnationEnthalpy(kStateA, gamma));
  EXPECT_EQ(flowScalar(FlowScalar::Mach, kStateA, gamma), machNumber(kStateA, gamma));
}

TEST(FlowState, KeysAndTitles) {
  const char* const keys[] = {"velocity", "pressure", "density", "entropy", "enthalpy", "mach"};
  const char* const titles[] = {"Velocity", "Pressure", "Density", "Entropy", "Stag Enthalpy", "Mach"};
  for (std::size_t k = 0; k < kFlowScalars.size(); ++k) {
    EXPECT_STREQ(flowScalarKey(kFlowScalars[k]), keys[k]);
    EXPECT_STREQ(flowScalarTitle(kFlowScalars[k]), titles[k]);
    EXPECT_EQ(flowScalarFromKey(keys[k]), kFlowScalars[k]);
  }
  EXPECT_EQ(flowScalarFromKey("Mach"), std::nullopt);
  EXPECT_EQ(flowScalarFromKey(""), std::nullopt);
  EXPECT_EQ(flowScalarFromKey("stagnation enthalpy"), std::nullopt);
}

TEST(FlowState, ConservedFromPrimitiveGivesTheHandWorkedStates) {
  const Conserved a = conservedFromPrimitive(1.4, 3.0, 4.0, 1.0, 1.4);
  expectClose(a.rho, kStateA.rho);
  expectClose(a.rhoU, kStateA.rhoU);
  expectClose(a.rhoV, kStateA.rhoV);
  expectClose(a.E, kStateA.E);
  const Conserved d = conservedFromPrimitive(0.5, 0.0, -2.0, 0.3, kGammaD);
  expectClose(d.rhoU, 0.0);
  expectClose(d.rhoV, -1.0);
  expectClose(d.E, 1.45);
}

TEST(FlowState, ConservedFromPrimitiveIsInvertedByTheScalars) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> positive(0.05, 20.0);
  std::uniform_real_distribution<double> speed(-5.0, 5.0);
  for (int i = 0; i < 1000; ++i) {
    const double gamma = i % 2 == 0 ? 1.4 : 1.0 + positive(random) / 10.0;
    const double rho = positive(random), u = speed(random), v = speed(random), p = positive(random);
    const Conserved c = conservedFromPrimitive(rho, u, v, p, gamma);
    EXPECT_EQ(c.rho, rho);
    EXPECT_NEAR(c.rhoU / c.rho, u, 1e-14 * (1 + std::fabs(u)));
    EXPECT_NEAR(c.rhoV / c.rho, v, 1e-14 * (1 + std::fabs(v)));
    // p is recovered from E less the kinetic energy: relative to the larger of the two.
    const double kinetic = 0.5 * rho * (u * u + v * v);
    EXPECT_NEAR(pressure(c, gamma), p, 1e-13 * (p + kinetic));
    EXPECT_NEAR(velocityMagnitude(c), std::sqrt(u * u + v * v), 1e-14 * 10);
    const double soundSpeed = std::sqrt(gamma * p / rho);
    EXPECT_NEAR(machNumber(c, gamma), std::sqrt(u * u + v * v) / soundSpeed,
                1e-11 * (1 + std::sqrt(u * u + v * v) / soundSpeed));
  }
}

}  // namespace
}  // namespace harley
