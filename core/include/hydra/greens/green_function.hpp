#pragma once
// Interface of Green-function plugins: the pulsating source of unit strength
// satisfying the linearised free-surface condition, the sea-bed condition and
// the radiation condition, for time dependence Re{X e^{i omega t}}
// (docs/conventions.md):
//   G(x, xi) = 1/|x - xi| + (images and wave part) ,
// so that a source distribution sigma gives the potential ∫ sigma G dS.
//
// The core assembles influence matrices pair by pair through influence_*();
// the frequency-independent part (Rankine terms, and their images where they
// do not depend on frequency) is asked for once per mesh, the rest for each
// frequency. Methods marked const are called concurrently from several
// threads and must be thread-safe.

#include <complex>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <boost/config.hpp>

#include "hydra/mesh/mesh.hpp"
#include "hydra/plugin/plugin.hpp"
#include "hydra/environment.hpp"

namespace hydra {

struct GreenValue {
  std::complex<double> value = 0.0;                          // G(x, xi)
  Eigen::Vector3cd gradient = Eigen::Vector3cd::Zero();      // grad with respect to the field point x
};

// Integrals over one flat source panel P for a field point x:
//   single_layer = ∫_P G(x, xi) dS_xi
//   double_layer = ∫_P dG/dn_xi (x, xi) dS_xi      (n: the panel's normal, into the fluid)
//   gradient     = ∫_P grad_x G(x, xi) dS_xi
// For x on the panel itself (its centroid) the principal values are returned:
// the jumps (±2π) are added by the solver.
struct PanelInfluence {
  std::complex<double> single_layer = 0.0;
  std::complex<double> double_layer = 0.0;
  Eigen::Vector3cd gradient = Eigen::Vector3cd::Zero();

  PanelInfluence& operator+=(const PanelInfluence& o) {
    single_layer += o.single_layer;
    double_layer += o.double_layer;
    gradient += o.gradient;
    return *this;
  }
};

inline constexpr double kInfiniteFrequency = std::numeric_limits<double>::infinity();

class BOOST_SYMBOL_VISIBLE GreenFunction : public Plugin {
 public:
  using Spec = GreenFunctionSpec;
  static constexpr PluginRole kRole = PluginRole::green_function;
  ~GreenFunction() override;

  // Every reason this Green function cannot serve `environment`, the panels
  // it would be prepared with (every body's hull panels, then their lids')
  // and the circular frequencies `omegas` [rad/s] (0 and infinity are the
  // limits): one message per refusal, for the user (what is wrong, what to
  // do; core adds where the config chose this plugin), none if it can (e.g.
  // a deep-water function refuses finite depth where the water is shallow
  // for a wave or for the body). Either list may be empty, and only what
  // depends on the others is checked then: core asks with the frequencies
  // before any mesh is read, then with the panels, before any work.
  // prepare() and the other methods are called only where it refused nothing.
  virtual std::vector<std::string> validate(const Environment& environment, const std::vector<Panel>& panels,
                                            const std::vector<double>& omegas) const = 0;

  // Point value G(x, xi) and grad_x G at circular frequency omega [rad/s],
  // including the Rankine parts. omega = 0 and omega = infinity are the
  // rigid-wall (dG/dz = 0) and zero-potential (G = 0) free-surface limits.
  virtual GreenValue evaluate(const Vec3& x, const Vec3& xi, double omega) const = 0;

  // Called once per mesh and environment before any influence_*() call,
  // with panels and an environment validate() refused nothing for; the
  // plugin may precompute per-panel data (quadrature points, tables).
  virtual void prepare(const std::vector<Panel>& panels, const Environment& environment) = 0;

  // The frequency-independent part of the influence of panel `panel` at x.
  virtual PanelInfluence influence_rankine(int panel, const Vec3& x) const = 0;

  // The frequency-dependent rest at omega (0 <= omega <= infinity): the sum
  // of both parts is the influence of G.
  virtual PanelInfluence influence_wave(int panel, const Vec3& x, double omega) const = 0;

  // Both wave parts between panels i and j at once: panel j's at x_i and
  // panel i's at x_j, where x_i = g c_i and x_j = g c_j are the centroids of
  // panels i and j (the solver's collocation points) reflected by the same
  // `reflection` g (a mask of mesh.hpp's kReflectX, kReflectY; 0: none; the
  // symmetry classes' influences, solver.hpp). The same as the two
  // influence_wave() calls; a plugin may evaluate its kernel once for both
  // where its quadrature is the one-point rule: the free-surface Green
  // function is symmetric, G(x, xi) = G(xi, x), and invariant under g, so
  // G(g c_i, c_j) = G(g c_j, c_i) (deep_water and finite_depth do: it halves
  // the assembly; greens/panel_integration.hpp).
  virtual void influence_wave_pair(int i, const Vec3& x_i, int j, const Vec3& x_j, int reflection, double omega,
                                   PanelInfluence& j_at_i, PanelInfluence& i_at_j) const {
    (void)reflection;
    j_at_i = influence_wave(j, x_i, omega);
    i_at_j = influence_wave(i, x_j, omega);
  }
};

}  // namespace hydra
