#pragma once
// The water a body floats in (docs/conventions.md: SI units, z up, the
// undisturbed free surface at z = 0).

#include <limits>

namespace hydra {

struct Environment {
  double rho = 1025.0;                                     // kg/m^3
  double g = 9.81;                                         // m/s^2
  double depth = std::numeric_limits<double>::infinity();  // m; infinity: deep water
  bool deep() const { return depth == std::numeric_limits<double>::infinity(); }
};

}  // namespace hydra
