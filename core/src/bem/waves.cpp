#include "hydra/bem/waves.hpp"

#include <cmath>

#include "hydra/error.hpp"

namespace hydra {

double wavenumber(double omega, const Environment& env) {
  const double K = omega * omega / env.g;
  if (env.deep() || !std::isfinite(K)) return K;
  const double h = env.depth;
  if (K * h > 20.0) return K;  // tanh(kh) = 1 to 1e-17
  // Eckart's approximation, then Newton on f(k) = k tanh(k h) - K.
  double k = K / std::sqrt(std::tanh(K * h));
  for (int it = 0; it < 50; ++it) {
    const double t = std::tanh(k * h);
    const double f = k * t - K;
    const double df = t + k * h * (1.0 - t * t);
    const double dk = f / df;
    k -= dk;
    if (std::abs(dk) <= 1e-15 * k) return k;
  }
  throw Error("wavenumber: Newton iteration did not converge for omega = " + std::to_string(omega));
}

IncidentWave::IncidentWave(double omega, double heading_rad, const Environment& env)
    : omega_(omega), beta_(heading_rad), k_(hydra::wavenumber(omega, env)), g_(env.g), depth_(env.depth) {}

std::complex<double> IncidentWave::horizontal(const Vec3& x) const {
  const double phase = k_ * (x.x() * std::cos(beta_) + x.y() * std::sin(beta_));
  return std::polar(1.0, -phase);
}

double IncidentWave::depth_factor(double z) const {
  if (!std::isfinite(depth_) || k_ * depth_ > 20.0) return std::exp(k_ * z);
  return std::cosh(k_ * (z + depth_)) / std::cosh(k_ * depth_);
}

double IncidentWave::depth_factor_derivative(double z) const {
  if (!std::isfinite(depth_) || k_ * depth_ > 20.0) return k_ * std::exp(k_ * z);
  return k_ * std::sinh(k_ * (z + depth_)) / std::cosh(k_ * depth_);
}

std::complex<double> IncidentWave::elevation(double x, double y) const { return horizontal(Vec3(x, y, 0.0)); }

std::complex<double> IncidentWave::potential(const Vec3& x) const {
  const std::complex<double> amplitude(0.0, g_ / omega_);
  return amplitude * depth_factor(x.z()) * horizontal(x);
}

Eigen::Vector3cd IncidentWave::velocity(const Vec3& x) const {
  const std::complex<double> amplitude(0.0, g_ / omega_);
  const std::complex<double> h = amplitude * horizontal(x);
  const std::complex<double> minus_ik(0.0, -k_);
  const double Z = depth_factor(x.z());
  return Eigen::Vector3cd(minus_ik * std::cos(beta_) * Z * h, minus_ik * std::sin(beta_) * Z * h,
                          depth_factor_derivative(x.z()) * h);
}

}  // namespace hydra
