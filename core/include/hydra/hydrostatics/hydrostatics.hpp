#pragma once
// Hydrostatics and rigid-body mass of a floating body.
//
// Every surface integral is over the mean wetted surface S_b only: the
// waterplane closing it lies in z = 0, where the integrands below vanish or
// are recovered by the divergence theorem (e.g. A_wp = -∫_Sb n_z dS).
// Integrands are at most quadratic, so the 3-point edge-midpoint rule on each
// triangle of a panel is exact.

#include <Eigen/Core>

#include "hydra/mesh/mesh.hpp"

namespace hydra {

using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;

struct MassProperties {
  double mass = 0.0;            // kg
  Vec3 cog = Vec3::Zero();      // m
  Mat3 inertia = Mat3::Zero();  // kg m^2, about the CoG, body axes
};

struct Hydrostatics {
  Vec3 reference_point = Vec3::Zero();      // moments and rotations are about this point
  double volume = 0.0;                      // mean of the three estimates below [m^3]
  Vec3 volume_estimates = Vec3::Zero();     // ∫x n_x, ∫y n_y, ∫z n_z over S_b [m^3]
  Vec3 cob = Vec3::Zero();                  // centre of buoyancy [m]
  double waterplane_area = 0.0;             // [m^2]
  Vec3 waterplane_centroid = Vec3::Zero();  // centre of flotation (z = 0) [m]
  Mat6 restoring = Mat6::Zero();            // hydrostatic + gravity restoring, WAMIT convention [SI]
  Mat6 mass_matrix = Mat6::Zero();          // rigid-body mass matrix about reference_point [SI]
  double mass = 0.0;                        // [kg]

  // Largest relative difference between the three volume estimates.
  double volume_spread() const;
};

// Computes hydrostatics of `mesh` (full body, normals into the fluid) for a
// body of `mass` in water of density rho [kg/m^3] and gravity g [m/s^2].
// The restoring matrix follows WAMIT (manual, Sec. 3.1): with waterplane
// moments about the reference point r,
//   C33 = rho g A_wp, C34 = rho g ∫y dA, C35 = -rho g ∫x dA,
//   C44 = rho g ∫y^2 dA + rho g V z_b - m g z_g,
//   C45 = -rho g ∫xy dA, C46 = -rho g V x_b + m g x_g,
//   C55 = rho g ∫x^2 dA + rho g V z_b - m g z_g, C56 = -rho g V y_b + m g y_g,
// all coordinates relative to r; C43, C53 mirror C34, C35.
Hydrostatics compute_hydrostatics(const Mesh& mesh, const MassProperties& mass, double rho, double g,
                                  const Vec3& reference_point);

// 6x6 rigid-body mass matrix about `reference_point`.
Mat6 rigid_body_mass_matrix(const MassProperties& mass, const Vec3& reference_point);

}  // namespace hydra
