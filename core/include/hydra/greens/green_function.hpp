#pragma once
// Interface of Green-function plugins: the pulsating source of unit strength
// satisfying the linearised free-surface condition, the sea-bed condition and
// the radiation condition, for time dependence Re{X e^{i omega t}}
// (docs/conventions.md):
//   G(x, xi) = 1/|x - xi| + (images and wave part) ,
// so that a source distribution sigma gives the potential ∫ sigma G dS.
//
// The contract has two objects (docs/architecture.md, "The Green contract"):
//   GreenFunction  the plugin object, stateless: it refuses what it cannot
//                  serve (validate) and binds itself to a panel list and an
//                  environment (bind);
//   GreenKernel    what bind() returns, immutable: it holds the per-panel
//                  data and fills blocks of influence matrices that the core
//                  allocates and names (BlockRequest), the frequency-
//                  independent part once per mesh, the wave part per
//                  frequency.
// The order of the loops, symmetry reflections (the core asks for blocks at
// reflected field points) and the pair shortcut of reciprocal kernels (one
// kernel value for both panels of a pair, GreenKernel::centroid_weight) are
// the core's: a kernel sees field points and panels only. Every method is
// const and called concurrently from several threads: it must be thread-safe.

#include <complex>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <boost/config.hpp>

#include "hydra/environment.hpp"
#include "hydra/mesh/mesh.hpp"
#include "hydra/plugin/plugin.hpp"

namespace hydra {

struct GreenValue {
  std::complex<double> value = 0.0;                      // G(x, xi)
  Eigen::Vector3cd gradient = Eigen::Vector3cd::Zero();  // grad with respect to the field point x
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

// The frequency a wave part is asked at. G of a source pulsating at the
// encounter frequency omega_e while it translates at speed U along +x depends
// on (omega_e, U) alone (Newman 1978, "The theory of ship motions"): the
// waves' own frequency omega = omega_e + k U cos(beta) enters the incident
// wave, not G. At rest (U = 0, all the core asks for now) omega_e = omega.
// Forward speed is reserved: a kernel whose properties() lack forward_speed
// is never asked with speed != 0 (and refuses it, refuse_forward_speed).
struct WaveFrequency {
  // At rest: a frequency is its omega (so that omega converts implicitly).
  WaveFrequency(double omega) : encounter(omega) {}  // NOLINT(google-explicit-constructor)
  WaveFrequency(double encounter_frequency, double forward_speed)
      : encounter(encounter_frequency), speed(forward_speed) {}
  double encounter;    // omega_e [rad/s]; 0 and kInfiniteFrequency are the limits
  double speed = 0.0;  // U [m/s], the body's speed along +x
};

// What a kernel lets the core exploit.
struct KernelProperties {
  // G(x, xi) = G(xi, x) (Green's reciprocity, every free-surface source at
  // rest, with or without a sea bed): the core may then take both entries of
  // a pair of panels from one kernel value where both are integrated by
  // their centroid alone (centroid_weight). Not so with forward speed:
  // G(x, xi; U) = G(xi, x; -U) (Newman 1978).
  bool reciprocal = false;
  // G(g x, g xi) = G(x, xi) for the reflection g in the vertical plane x = 0
  // (fore and aft) or y = 0 (port and starboard): the core reduces a
  // symmetric body's problems by these planes only. Forward speed along x
  // keeps y = 0 alone.
  bool fore_aft_symmetric = true;
  bool port_starboard_symmetric = true;
  // wave_block accepts a WaveFrequency with speed != 0 and waterline_block
  // is implemented (reserved: the core does not ask yet).
  bool forward_speed = false;
};

// A block of influences the core asks for: entry (r, c) is the influence of
// panel `panels[c]` (an index in the list the kernel was bound with) at the
// field point `points[r]`. The core chooses the points: collocation points,
// their mirror images for a symmetry class, field points of the flow.
struct BlockRequest {
  std::span<const int> panels;   // columns
  std::span<const Vec3> points;  // rows
  // Entries the core fills itself (the pair shortcut, which it owns): where
  // skip[r + c * points.size()] is true the kernel leaves the entry alone.
  // Empty: none; else points.size() * panels.size() flags, column by column.
  std::span<const bool> skip = {};
  bool skipped(std::size_t r, std::size_t c) const { return !skip.empty() && skip[r + c * points.size()]; }
};

// Views of core-owned matrices a kernel writes a block into, each
// points.size() x panels.size(), or empty (0 x 0): not wanted.
template <class Scalar>
struct InfluenceViews {
  using View = Eigen::Ref<Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>>;
  View single_layer, double_layer;          // PanelInfluence's
  View gradient_x, gradient_y, gradient_z;  // its gradient's components

  void store(Eigen::Index r, Eigen::Index c, const PanelInfluence& f) {
    put(single_layer, r, c, f.single_layer);
    put(double_layer, r, c, f.double_layer);
    put(gradient_x, r, c, f.gradient.x());
    put(gradient_y, r, c, f.gradient.y());
    put(gradient_z, r, c, f.gradient.z());
  }

 private:
  static void put(View& v, Eigen::Index r, Eigen::Index c, const std::complex<double>& value) {
    if (v.size() == 0) return;
    if constexpr (std::is_same_v<Scalar, double>)
      v(r, c) = value.real();
    else
      v(r, c) = value;
  }
};
// The frequency-independent part is real (Rankine terms and their images).
using RankineBlock = InfluenceViews<double>;
using WaveBlock = InfluenceViews<std::complex<double>>;

// Fills every entry of `block` the request does not skip with
// influence(panel, point): the way for kernels that integrate entry by
// entry (deep_water, finite_depth, examples/plugin-template).
template <class Scalar, class Influence>
void fill_block(const BlockRequest& request, InfluenceViews<Scalar>& block, Influence&& influence) {
  for (std::size_t c = 0; c < request.panels.size(); ++c)
    for (std::size_t r = 0; r < request.points.size(); ++r)
      if (!request.skipped(r, c))
        block.store(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c),
                    influence(request.panels[c], request.points[r]));
}

// The wave part's kernel at one point pair (x, xi) of a kernel that depends
// on the horizontal offset x - xi and on z and zeta (every free-surface
// source; zeta the source's z): G, grad_x G and dG/dzeta. Its gradient in
// xi is then (-dG/dx, -dG/dy, dG/dzeta).
struct KernelPoint {
  std::complex<double> G;
  Eigen::Vector3cd grad_x;
  std::complex<double> dG_dzeta;
};

// Adds one quadrature point xi of weight w of a panel of normal n for a
// field point x: w G, w dG/dn_xi and w grad_x G.
inline void add_point(PanelInfluence& f, const KernelPoint& v, const Vec3& n, double w) {
  f.single_layer += w * v.G;
  f.double_layer += w * (-v.grad_x.x() * n.x() - v.grad_x.y() * n.y() + v.dG_dzeta * n.z());
  f.gradient += w * v.grad_x;
}

// The centroid (one-point) rule: a panel of normal n and weight w (its area)
// integrated by the kernel value at its centroid.
inline PanelInfluence centroid_influence(const KernelPoint& v, const Vec3& n, double w) {
  PanelInfluence f;
  add_point(f, v, n, w);
  return f;
}

// Reserved for forward speed: the line integrals along the body's mean
// waterline that Green's theorem gains with a translating source (Brard
// 1972; Newman 1978): entry (r, c) is segment segments[c]'s at points[r].
struct WaterlineRequest {
  std::span<const WaterlineSegment> segments;  // columns, panel indices in the bound list
  std::span<const Vec3> points;                // rows
};

// Panel-by-panel influences of G bound to one panel list and environment
// (GreenFunction::bind): immutable, so that the solver's threads and every
// frequency share it; a cache (e.g. per-frequency tables) must be
// thread-safe.
class BOOST_SYMBOL_VISIBLE GreenKernel {
 public:
  virtual ~GreenKernel();

  virtual KernelProperties properties() const = 0;

  // Point value G(x, xi) and grad_x G at the frequency, the Rankine parts
  // included. Encounter frequencies 0 and infinity are the rigid-wall
  // (dG/dz = 0) and zero-potential (G = 0) free-surface limits.
  virtual GreenValue evaluate(const Vec3& x, const Vec3& xi, const WaveFrequency& frequency) const = 0;

  // The frequency-independent part of the influences of the request.
  virtual void rankine_block(const BlockRequest& request, RankineBlock& block) const = 0;

  // The frequency-dependent rest (0 <= omega_e <= infinity): the sum of both
  // parts is the influence of G.
  virtual void wave_block(const BlockRequest& request, const WaveFrequency& frequency, WaveBlock& block) const = 0;

  // The centroid rule of a reciprocal kernel, for the core's pair shortcut:
  // the weight w > 0 (the panel's area) where the kernel integrates panel
  // `panel`'s wave part at x by its centroid c alone, and 0 where by more
  // points. Where w > 0, wave_block's entry must be exactly (bit for bit)
  // centroid_influence(centroid_point(panel, x, frequency), n, w), n the
  // panel's normal: the core may then fill it, and the entry of the other
  // panel of the pair, from that one value. The default: never (the core
  // asks wave_block for every entry).
  virtual double centroid_weight(int panel, const Vec3& x, const WaveFrequency& frequency) const;
  // The wave part's kernel at (x, c), where centroid_weight() > 0.
  virtual KernelPoint centroid_point(int panel, const Vec3& x, const WaveFrequency& frequency) const;

  // Reserved for forward speed (properties().forward_speed; the core does
  // not call it yet): the waterline integrals of the translating source.
  // The default refuses (hydra::Error): a kernel at rest has none to give.
  virtual void waterline_block(const WaterlineRequest& request, const WaveFrequency& frequency, WaveBlock& block) const;

  // One entry, as a 1 x 1 block (tests, diagnostics; the solver asks for
  // blocks).
  PanelInfluence rankine_influence(int panel, const Vec3& x) const;
  PanelInfluence wave_influence(int panel, const Vec3& x, const WaveFrequency& frequency) const;
};

// Refuses a frequency with forward speed in a kernel that has none
// (hydra::Error naming `who`).
void refuse_forward_speed(const WaveFrequency& frequency, const char* who);

class BOOST_SYMBOL_VISIBLE GreenFunction : public Plugin {
 public:
  using Spec = GreenFunctionSpec;
  static constexpr PluginRole kRole = PluginRole::green_function;
  ~GreenFunction() override;

  // Every reason this Green function cannot serve `environment`, the panels
  // it would be bound to (every body's hull panels, then their lids') and
  // the circular frequencies `omegas` [rad/s] (0 and infinity are the
  // limits): one message per refusal, for the user (what is wrong, what to
  // do; core adds where the config chose this plugin), none if it can (e.g.
  // a deep-water function refuses finite depth where the water is shallow
  // for a wave or for the body). Either list may be empty, and only what
  // depends on the others is checked then: core asks with the frequencies
  // before any mesh is read, then with the panels, before any work.
  // bind() is called only where it refused nothing.
  virtual std::vector<std::string> validate(const Environment& environment, const std::vector<Panel>& panels,
                                            const std::vector<double>& omegas) const = 0;

  // The kernel of G for these panels (indices in this list name them in
  // every BlockRequest) and this environment, with what it precomputes per
  // panel (quadrature points, exact-integration geometry) and per
  // environment. The panel list may be empty (point values only).
  virtual std::shared_ptr<const GreenKernel> bind(const std::vector<Panel>& panels,
                                                  const Environment& environment) const = 0;
};

}  // namespace hydra
