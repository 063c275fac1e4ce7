#include "units/unit_system.hpp"

#include <cmath>

namespace sphs {

double UnitSystem::entropy(double gamma) const {
  // [A] = [P] / [rho]^gamma
  return pressure() / std::pow(density(), gamma);
}

}  // namespace sphs
