// The "double_body" Green-function plugin (HydRA's out-of-tree plugin
// template, docs/plugins.md): the zero-frequency Green function
//
//   G(x, xi) = 1/|x - xi| + 1/|x - xi'| ,   xi' = (xi, eta, -zeta) ,
//
// a source and its image in the free surface z = 0, so that dG/dz = 0 on
// z = 0: the free surface as a rigid wall, the omega -> 0 limit of the linear
// free-surface condition dG/dz - K G = 0 (K = omega^2 / g). Its potential is
// also the double-body flow of forward-speed theory (the hull and its mirror
// image in unbounded fluid). It has no wave part, so it solves omega = 0
// only: added mass at zero frequency, no damping, no waves (radiation only).
//
// Panel integrals: core's exact Rankine integrals (hydra/bem/rankine.hpp)
// over each panel and over its mirror image (the image relations there:
// ∫_P 1/r' dS is the source integral of the mirrored panel, its dipole the
// mirrored panel's own), with the multipole expansion beyond `far_ratio`
// panel diameters, as the deep_water plugin does for its Rankine part.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "hydra/bem/rankine.hpp"
#include "hydra/greens/green_function.hpp"

namespace {

using hydra::PanelInfluence;
using hydra::Vec3;
using Cd = std::complex<double>;

// The kernel bound to one panel list (the contract:
// hydra/greens/green_function.hpp): each panel's exact-integration geometry
// and its mirror's, immutable. The core allocates the blocks, chooses the
// field points (mirror images too, for symmetric bodies) and the order of
// the loops; fill_block() writes them entry by entry.
class DoubleBodyKernel final : public hydra::GreenKernel {
 public:
  DoubleBodyKernel(const std::vector<hydra::Panel>& panels, double far_ratio) : far_ratio_(far_ratio) {
    for (const auto& p : panels) {
      direct_.push_back(hydra::bem::make_panel_geometry(p));
      image_.push_back(hydra::bem::make_panel_geometry(hydra::bem::mirrored_in_free_surface(p)));
    }
  }

  // G(x, xi) = G(xi, x), symmetric about every vertical plane; no wave part,
  // so no centroid rule to share (the defaults of centroid_weight()).
  hydra::KernelProperties properties() const override { return {.reciprocal = true}; }

  hydra::GreenValue evaluate(const Vec3& x, const Vec3& xi, const hydra::WaveFrequency&) const override {
    const Vec3 image(xi.x(), xi.y(), -xi.z());
    const Vec3 d = x - xi, e = x - image;
    const double r = d.norm(), s = e.norm();
    hydra::GreenValue v;
    v.value = 1.0 / r + 1.0 / s;
    v.gradient = (-d / (r * r * r) - e / (s * s * s)).cast<Cd>();
    return v;
  }

  void rankine_block(const hydra::BlockRequest& request, hydra::RankineBlock& block) const override {
    hydra::fill_block(request, block, [&](int panel, const Vec3& x) { return rankine(panel, x); });
  }

  // No wave part: G does not depend on the frequency.
  void wave_block(const hydra::BlockRequest& request, const hydra::WaveFrequency&,
                  hydra::WaveBlock& block) const override {
    hydra::fill_block(request, block, [](int, const Vec3&) { return PanelInfluence{}; });
  }

 private:
  PanelInfluence rankine(int panel, const Vec3& x) const {
    const auto i = static_cast<std::size_t>(panel);
    const auto direct = hydra::bem::rankine(direct_[i], x, far_ratio_);
    const auto image = hydra::bem::rankine(image_[i], x, far_ratio_);
    PanelInfluence f;
    f.single_layer = direct.source + image.source;
    f.double_layer = direct.dipole + image.dipole;
    f.gradient = (direct.source_gradient + image.source_gradient).cast<Cd>();
    return f;
  }

  double far_ratio_;
  std::vector<hydra::bem::PanelGeometry> direct_, image_;
};

class DoubleBody final : public hydra::GreenFunction {
 public:
  explicit DoubleBody(double far_ratio) : far_ratio_(far_ratio) {}

  // Every refusal for `hydra check` (the contract: hydra/greens/green_function.hpp).
  // A sea bed would add images of its own: deep water only; and the rigid
  // free surface is the omega -> 0 limit only.
  std::vector<std::string> validate(const hydra::Environment& env, const std::vector<hydra::Panel>&,
                                    const std::vector<double>& omegas) const override {
    std::vector<std::string> refusals;
    if (!env.deep())
      refusals.push_back(
          "double_body: only in deep water (environment.depth: infinite); a sea bed needs its own images");
    for (double omega : omegas)
      if (omega != 0.0)
        refusals.push_back(
            "double_body: the rigid free surface is the omega -> 0 limit, not omega = " + std::to_string(omega) +
            " rad/s; give frequencies: {omega: [0]} (or use deep_water for waves)");
    return refusals;
  }

  std::shared_ptr<const hydra::GreenKernel> bind(const std::vector<hydra::Panel>& panels,
                                                 const hydra::Environment&) const override {
    return std::make_shared<DoubleBodyKernel>(panels, far_ratio_);
  }

 private:
  double far_ratio_;
};

std::vector<hydra::ParamSpec> params() {
  return {hydra::ParamSpec{"far_ratio",
                           hydra::ParamType::real,
                           "",
                           hydra::bem::kDefaultFarRatio,
                           2.0,
                           100.0,
                           {},
                           "exact panel integrals nearer than this many panel diameters, multipole beyond"}};
}

DoubleBody* create(const hydra::ParamSet& p) { return new DoubleBody(p.real("far_ratio")); }

}  // namespace

// One entry, a Green function (the role follows the class): its name is the plugin's.
HYDRA_PLUGIN({.name = "double_body",
              .version = "1.0.0",
              .summary = "zero-frequency (rigid free surface) source 1/r + 1/r', the double-body flow; omega = 0 only "
                         "(out-of-tree template)"},
             hydra::entry<DoubleBody>({}, params(), create))
