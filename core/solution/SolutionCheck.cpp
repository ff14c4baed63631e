#include "solution/SolutionCheck.h"

#include <charconv>

#include "solution/FlowState.h"
#include "util/Errors.h"

namespace harley {

namespace {

// The shortest text that reads back as the same double.
std::string realText(double value) {
  char digits[32];
  const auto result = std::to_chars(digits, digits + sizeof digits, value);
  return std::string(digits, result.ptr);
}

}  // namespace

void checkSolution(const Solution& solution, std::size_t gridPoints, double gamma, const std::string& name) {
  const std::size_t n = solution.values.size();
  if (n != gridPoints) {
    throw InputError(
        name, 0, "the solution has " + std::to_string(n) + " points, the grid " + std::to_string(gridPoints));
  }
  for (std::size_t j = 0; j < n; ++j) {
    const Conserved& u = solution.values[j];
    const std::string point = "point " + std::to_string(j + 1);
    if (!(u.rho > 0.0))
      throw InputError(name, 0,
                       point + ": the density (rho) is " + realText(u.rho) + ": it must be positive");
    const double p = pressure(u, gamma);
    if (!(p > 0.0)) {
      throw InputError(name, 0,
                       point + ": the pressure (gamma " + realText(gamma) + ") is " + realText(p) +
                           ": it must be positive");
    }
  }
}

}  // namespace harley
