// The "deep_water" Green-function plugin: panel influence coefficients of the
// infinite-depth pulsating source (hydra/greens/deep_water_wave_term.hpp for the kernel).
//
//   Rankine part (frequency independent): 1/r + 1/r', integrated exactly over
//     each flat panel (Newman 1986 closed forms, core's hydra::bem::rankine),
//     with the multipole expansion beyond `far_ratio` panel diameters.
//   Wave part: 2K F(KR, -KZ) - 2 pi i K e^{KZ} J0(KR) by Gauss quadrature over
//     the source panel; 1 point (centroid) beyond `near_ratio` diameters D if
//     K D <= `single_point_kd` (the midpoint rule errs by about
//     ((D/R)^2 + (K D)^2) / 24: the integrand varies on the scales R and 1/K),
//     a 2x2 (quadrilateral) or 3-point (triangle) rule otherwise, and 4x4 /
//     6-point for pairs closer than one diameter (the wave part has a
//     logarithmic singularity only where both points approach the free
//     surface together).
//   Limits: omega = 0 -> wave part 0; omega = infinity -> wave part -2/r',
//     integrated exactly as the image.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "hydra/bem/rankine.hpp"
#include "hydra/greens/deep_water_wave_term.hpp"
#include "hydra/greens/green_function.hpp"
#include "hydra/greens/panel_integration.hpp"

namespace {

using hydra::PanelInfluence;
using hydra::Vec3;
using Cd = std::complex<double>;

using PanelData = hydra::greens::PanelIntegration;

constexpr double kDeepEnoughKh = 6.0 * std::numbers::pi;
constexpr double kDeepEnoughDepthPerSize = 10.0;

// The kernel bound to one panel list: each panel's exact-integration
// geometry and Gauss rules (panel_integration.hpp), immutable.
class DeepWaterKernel final : public hydra::GreenKernel {
 public:
  DeepWaterKernel(const std::vector<hydra::Panel>& panels, double g, double far_ratio, double near_ratio,
                  double single_point_kd)
      : g_(g), far_ratio_(far_ratio), near_ratio_(near_ratio), single_point_kd_(single_point_kd) {
    data_.reserve(panels.size());
    for (const auto& p : panels) data_.push_back(hydra::greens::make_panel_integration(p));
  }

  // G(x, xi) = G(xi, x), and G depends on the horizontal distance: symmetric
  // about every vertical plane.
  hydra::KernelProperties properties() const override { return {.reciprocal = true}; }

  hydra::GreenValue evaluate(const Vec3& x, const Vec3& xi, const hydra::WaveFrequency& f) const override {
    hydra::refuse_forward_speed(f, "deep_water");
    const auto v = hydra::greens::deep_water::green(x, xi, wavenumber(f));
    return {v.G, v.grad};
  }

  void rankine_block(const hydra::BlockRequest& request, hydra::RankineBlock& block) const override {
    hydra::fill_block(request, block, [&](int panel, const Vec3& x) { return rankine(panel, x); });
  }

  void wave_block(const hydra::BlockRequest& request, const hydra::WaveFrequency& f,
                  hydra::WaveBlock& block) const override {
    hydra::refuse_forward_speed(f, "deep_water");
    const double K = wavenumber(f);
    hydra::fill_block(request, block, [&](int panel, const Vec3& x) { return wave(panel, x, K); });
  }

  double centroid_weight(int panel, const Vec3& x, const hydra::WaveFrequency& f) const override {
    const PanelData& d = data_[static_cast<std::size_t>(panel)];
    const double K = wavenumber(f);
    return K > 0.0 && std::isfinite(K) && d.one_point(x, K, near_ratio_, single_point_kd_) ? d.geometry.area : 0.0;
  }

  hydra::KernelPoint centroid_point(int panel, const Vec3& x, const hydra::WaveFrequency& f) const override {
    return kernel_point(x, data_[static_cast<std::size_t>(panel)].centroid, wavenumber(f));
  }

 private:
  PanelInfluence rankine(int panel, const Vec3& x) const {
    const PanelData& d = data_[static_cast<std::size_t>(panel)];
    const auto direct = hydra::bem::rankine(d.geometry, x, far_ratio_);
    const auto image = hydra::bem::rankine(d.surface_image, x, far_ratio_);
    // Image relations (rankine.hpp): ∫_P 1/r' dS = S of the mirrored panel at
    // x, with the same gradient, and dipole w.r.t. the mirrored normal.
    PanelInfluence f;
    f.single_layer = direct.source + image.source;
    f.double_layer = direct.dipole + image.dipole;
    f.gradient = (direct.source_gradient + image.source_gradient).cast<Cd>();
    return f;
  }

  PanelInfluence wave(int panel, const Vec3& x, double K) const {
    const PanelData& d = data_[static_cast<std::size_t>(panel)];
    PanelInfluence f;
    if (K == 0.0) return f;
    if (!std::isfinite(K)) {  // wave part -> -2/r'
      const auto image = hydra::bem::rankine(d.surface_image, x, far_ratio_);
      f.single_layer = -2.0 * image.source;
      f.double_layer = -2.0 * image.dipole;
      f.gradient = (-2.0 * image.source_gradient).cast<Cd>();
      return f;
    }
    if (d.one_point(x, K, near_ratio_, single_point_kd_))
      return hydra::centroid_influence(kernel_point(x, d.centroid, K), d.normal, d.geometry.area);
    for (const auto& q : d.gauss_rule(x)) hydra::add_point(f, kernel_point(x, q.x, K), d.normal, q.weight);
    return f;
  }

  double wavenumber(const hydra::WaveFrequency& f) const {
    return std::isfinite(f.encounter) ? f.encounter * f.encounter / g_ : f.encounter;
  }

  static hydra::KernelPoint kernel_point(const Vec3& x, const Vec3& xi, double K) {
    const auto v = hydra::greens::deep_water::wave_part(x, xi, K);
    return {v.G, v.grad, v.grad.z()};  // G depends on z + zeta: dG/dzeta = dG/dz
  }

  double g_, far_ratio_, near_ratio_, single_point_kd_;
  std::vector<PanelData> data_;
};

class DeepWater final : public hydra::GreenFunction {
 public:
  DeepWater(double far_ratio, double near_ratio, double single_point_kd)
      : far_ratio_(far_ratio), near_ratio_(near_ratio), single_point_kd_(single_point_kd) {}

  // Finite depth too where the water is deep for the waves and for the body:
  // the sea bed changes G's wave part like e^{-2Kh}, negligible from three
  // wavelengths (Kh >= 6 pi), and through its images by about (L/h)^2 / 2 for
  // a body of size L (finite_depth's tests: 1e-5 at L/h = 1/100; the truncated
  // cylinder's A33, B33, X3 within 4e-5 at h = 12 L, K h = 7.6); so h >= 10 L
  // is required as well, and omega = 0 or infinity are refused, where only
  // the images remain.
  std::vector<std::string> validate(const hydra::Environment& env, const std::vector<hydra::Panel>& panels,
                                    const std::vector<double>& omegas) const override {
    if (!(env.depth > 0.0))
      return {"deep_water: environment.depth = " + std::to_string(env.depth) + " m is not positive"};
    if (env.deep()) return {};
    std::vector<std::string> refusals;
    for (double omega : omegas) {
      const double Kh = std::isfinite(omega) ? omega * omega / env.g * env.depth : 0.0;
      if (Kh >= kDeepEnoughKh) continue;
      refusals.push_back(fmt::format(
          "deep_water: at omega = {:.4g} rad/s the depth {:.4g} m is {:.2f} wavelengths; it stands for finite depth "
          "only from 3 wavelengths (K h >= 6 pi){}: use the finite_depth Green function, or depth: infinite",
          omega, env.depth, Kh / (2 * std::numbers::pi),
          std::isfinite(omega) && omega > 0 ? "" : " and not at the limiting frequencies"));
    }
    if (!panels.empty()) {
      const double size = bodies_size(panels);
      if (env.depth < kDeepEnoughDepthPerSize * size)
        refusals.push_back(fmt::format(
            "deep_water: the depth {:.4g} m is {:.1f} times the bodies' size {:.4g} m; it stands for finite depth "
            "only from {:.0f} times (the sea bed's images change G by about (size/depth)^2/2): use the finite_depth "
            "Green function, or depth: infinite",
            env.depth, env.depth / size, size, kDeepEnoughDepthPerSize));
    }
    return refusals;
  }

  std::shared_ptr<const hydra::GreenKernel> bind(const std::vector<hydra::Panel>& panels,
                                                 const hydra::Environment& env) const override {
    return std::make_shared<DeepWaterKernel>(panels, env.g, far_ratio_, near_ratio_, single_point_kd_);
  }

 private:
  // The horizontal extent of the panels or their depth, whichever is larger.
  static double bodies_size(const std::vector<hydra::Panel>& panels) {
    Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
    for (const auto& p : panels)
      for (int v = 0; v < p.vertex_count; ++v) lo = lo.cwiseMin(p.vertices[v]), hi = hi.cwiseMax(p.vertices[v]);
    return std::max({hi.x() - lo.x(), hi.y() - lo.y(), -lo.z()});
  }

  double far_ratio_, near_ratio_, single_point_kd_;
};

std::vector<hydra::ParamSpec> params() {
  using hydra::ParamSpec;
  using hydra::ParamType;
  return {
      ParamSpec{"far_ratio",
                ParamType::real,
                "",
                hydra::bem::kDefaultFarRatio,
                2.0,
                100.0,
                {},
                "Rankine terms: exact panel integrals nearer than this many panel diameters, multipole beyond"},
      ParamSpec{"near_ratio",
                ParamType::real,
                "",
                3.0,
                1.0,
                100.0,
                {},
                "wave term: one-point (centroid) quadrature beyond this many panel diameters, Gauss rules nearer"},
      ParamSpec{"single_point_kd",
                ParamType::real,
                "",
                0.5,
                0.0,
                10.0,
                {},
                "wave term: one-point quadrature only on panels with K D at most this (D: panel diameter)"},
  };
}

DeepWater* create(const hydra::ParamSet& p) {
  return new DeepWater(p.real("far_ratio"), p.real("near_ratio"), p.real("single_point_kd"));
}

}  // namespace

HYDRA_PLUGIN({.name = "deep_water",
              .version = "1.0.0",
              .summary = "infinite-depth pulsating source (Chebyshev-fitted wave term, exact Rankine panel integrals)"},
             hydra::entry<DeepWater>({}, params(), create))
