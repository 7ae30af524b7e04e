#pragma once
// The pair shortcut, the core's side of the Green contract
// (hydra/greens/green_function.hpp): for a reciprocal kernel, both panels of
// a pair integrated by their centroids alone take their wave parts from one
// kernel value. It halves the assembly of large meshes, where most pairs are
// far apart (docs/theory/solver.md, "Assembly").

#include "hydra/greens/green_function.hpp"

namespace hydra {

// The kernel value at the swapped pair (x = g c_j, xi = c_i) from v at
// (x = g c_i, xi = c_j), for a reciprocal kernel invariant under the
// reflection g that depends on the horizontal offset and on z, zeta
// (KernelPoint): G(g c_j, c_i) = G(c_i, g c_j) = G(g c_i, c_j) (reciprocity,
// then invariance under g = g^-1); the horizontal offset of the swapped pair
// is -g times the first one (so is the horizontal gradient, exactly in
// floating point), and d/dz and d/dzeta exchange.
inline KernelPoint swapped_pair(const KernelPoint& v, int reflection) {
  const double sx = reflection & kReflectX ? 1.0 : -1.0, sy = reflection & kReflectY ? 1.0 : -1.0;
  return {v.G, Eigen::Vector3cd(sx * v.grad_x.x(), sy * v.grad_x.y(), v.dG_dzeta), v.grad_x.z()};
}

// One panel of a pair: its index in the kernel's list, its collocation point
// reflected by g (x = g c) and its normal.
struct PairSide {
  int panel;
  const Vec3& x;
  const Vec3& normal;
};

// The wave parts of panel j at x_i and of panel i at x_j from one kernel
// value, where the kernel is reciprocal and integrates both by their
// centroids (GreenKernel::centroid_weight); false (and nothing set)
// otherwise. The first is the kernel's own block entry bit for bit (the
// contract: centroid_influence() of its centroid_point()); the second, from
// swapped_pair(), equals the kernel's direct value to round-off (bit for bit
// where the kernel's arithmetic is symmetric in z and zeta, as deep_water's).
inline bool centroid_pair(const GreenKernel& kernel, bool reciprocal, const PairSide& i, const PairSide& j,
                          int reflection, const WaveFrequency& frequency, PanelInfluence& j_at_i,
                          PanelInfluence& i_at_j) {
  if (!reciprocal) return false;
  const double w_j = kernel.centroid_weight(j.panel, i.x, frequency);
  if (!(w_j > 0.0)) return false;
  const double w_i = kernel.centroid_weight(i.panel, j.x, frequency);
  if (!(w_i > 0.0)) return false;
  const KernelPoint v = kernel.centroid_point(j.panel, i.x, frequency);
  j_at_i = centroid_influence(v, j.normal, w_j);
  i_at_j = centroid_influence(swapped_pair(v, reflection), i.normal, w_i);
  return true;
}

}  // namespace hydra
