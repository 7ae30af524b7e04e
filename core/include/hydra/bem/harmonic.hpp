#pragma once
// Complex amplitudes of harmonic vectors (e^{i omega t}, docs/conventions.md)
// and the first-order rigid motion of a body, for second-order (drift)
// methods: products and time averages written once.
//
// Eigen's cross() returns conj(a x b) for complex scalars (and dot()
// conjugates its first argument, see normal_component in waves.hpp): for
// complex amplitudes use complex_cross() below, never Eigen's.
#include <complex>

#include <Eigen/Core>

#include "hydra/mesh/mesh.hpp"

namespace hydra {

using CVec3 = Eigen::Vector3cd;

// The bilinear cross product a x b of complex amplitudes.
inline CVec3 complex_cross(const CVec3& a, const CVec3& b) {
  return {a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(), a.x() * b.y() - a.y() * b.x()};
}

// Time average of the cross product of two harmonic vectors: <a x b> = (1/2) Re{a x conj(b)}.
inline Vec3 mean_cross(const CVec3& a, const CVec3& b) { return 0.5 * complex_cross(a, b.conjugate()).real(); }

// Time average of the quadratic part of a small rotation alpha(t) (Pinkster
// 1980, eq. 3.11: H y = (1/2) alpha x (alpha x y)): <H> y = (1/4) Re{alpha x (conj(alpha) x y)}.
inline Vec3 mean_rotation_h(const CVec3& alpha, const Vec3& y) {
  return 0.25 * complex_cross(alpha, complex_cross(alpha.conjugate(), y.cast<std::complex<double>>())).real();
}

// First-order motion of a rigid body: translation xi of its reference point
// and rotation alpha about it (RAO rows 6b..6b+5 at one heading).
struct RigidMotion {
  CVec3 xi = CVec3::Zero();
  CVec3 alpha = CVec3::Zero();
  // Displacement X = xi + alpha x r of the body point at arm r from the reference point.
  CVec3 displacement(const Vec3& arm) const { return xi + complex_cross(alpha, arm.cast<std::complex<double>>()); }
  bool at_rest() const { return xi.isZero() && alpha.isZero(); }
};

// Body `body`'s motion at heading index `heading` of an RAO matrix (6B x
// headings); zero when the matrix has no rows for it.
inline RigidMotion rigid_motion(const Eigen::MatrixXcd& rao, int body, int heading) {
  RigidMotion m;
  if (rao.rows() < 6 * (body + 1)) return m;
  m.xi = rao.block(6 * body, heading, 3, 1);
  m.alpha = rao.block(6 * body + 3, heading, 3, 1);
  return m;
}

}  // namespace hydra
