#pragma once
// Linear incident waves (docs/conventions.md): time dependence e^{i omega t},
// heading beta = direction of propagation from +x, anticlockwise; per unit
// amplitude the elevation is eta = exp(-i k (x cos beta + y sin beta)) and
//   phi_I = (i g / omega) Z(z) exp(-i k (x cos beta + y sin beta)),
//   Z(z) = e^{k z} (deep water) or cosh(k (z + h)) / cosh(k h) (depth h),
// so that eta = -(1/g) d Phi/dt on z = 0 (Newman 1977, Marine Hydrodynamics, 6.17).

#include <complex>

#include <Eigen/Core>

#include "hydra/environment.hpp"
#include "hydra/mesh/mesh.hpp"

namespace hydra {

// Wavenumber k solving omega^2 = g k tanh(k h) (h = infinity: k = omega^2/g).
// Newton iteration from Eckart's (1952) approximation; accurate to round-off.
double wavenumber(double omega, const Environment& environment);

// v . n for a complex vector and a real normal. (Eigen's dot() conjugates its
// first argument: never use it for this.)
inline std::complex<double> normal_component(const Eigen::Vector3cd& v, const Vec3& n) {
  return v.x() * n.x() + v.y() * n.y() + v.z() * n.z();
}

class IncidentWave {
 public:
  IncidentWave(double omega, double heading_rad, const Environment& environment);

  double omega() const { return omega_; }
  double wavenumber() const { return k_; }
  double heading() const { return beta_; }

  std::complex<double> elevation(double x, double y) const;
  std::complex<double> potential(const Vec3& x) const;
  Eigen::Vector3cd velocity(const Vec3& x) const;  // grad phi_I

 private:
  std::complex<double> horizontal(const Vec3& x) const;  // exp(-i k (x cos b + y sin b))
  double depth_factor(double z) const;
  double depth_factor_derivative(double z) const;
  double omega_, beta_, k_, g_, depth_;
};

}  // namespace hydra
