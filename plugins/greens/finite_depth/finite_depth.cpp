// The "finite_depth" Green-function plugin: panel influence coefficients of
// the pulsating source in water of constant depth h (finite_depth_kernel.hpp
// for the kernel, its equations and the switch between its two forms).
//
//   Rankine part (frequency independent): 1/r + 1/r' + 1/r2 (the source, its
//     image in the free surface z = 0 and in the sea bed z = -h), integrated
//     exactly over each flat panel (core's hydra::bem::rankine), multipole
//     beyond `far_ratio` diameters. A panel touching the sea bed has its bed
//     image next to itself (sharing the edge on z = -h); the exact formulas
//     hold there (on-plane and edge conventions of rankine.hpp).
//   Wave part G - 1/r - 1/r' - 1/r2: Gauss quadrature over the source panel,
//     with deep_water's distance-based policy: the centroid beyond `near_ratio`
//     diameters D when κ D <= `single_point_kd`, κ = max(k0, k_1) the largest
//     wavenumber on which the wave part varies (propagating k0, first
//     evanescent k_1 ~ π/h); 2x2 / 3 points nearer, 4x4 / 6 points within
//     one diameter (the logarithmic free-surface singularity, carried by the
//     deep-water term, is the only non-smooth feature).
//   Per-frequency data (roots, tables) are built on first use of each omega
//   and kept for the bound kernel's life (a few kB each) behind a mutex; the
//   last one used is read lock-free.
#include <atomic>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "finite_depth_kernel.hpp"
#include "hydra/bem/rankine.hpp"
#include "hydra/greens/green_function.hpp"
#include "hydra/greens/panel_integration.hpp"

namespace {

using hydra::PanelInfluence;
using hydra::Vec3;
using Cd = std::complex<double>;
using hydra::finite_depth::FrequencyKernel;

// Mirror image in the sea bed z = -h (as mirrored_in_free_surface: order
// reversed so that the normal is the mirror of panel.normal).
hydra::Panel mirrored_in_sea_bed(const hydra::Panel& panel, double h) {
  const int n = panel.vertex_count == 3 ? 3 : 4;
  std::array<Vec3, 4> v;
  for (int i = 0; i < n; ++i) {
    v[i] = panel.vertices[n - 1 - i];
    v[i].z() = -2.0 * h - v[i].z();
  }
  if (n == 3) v[3] = v[2];
  return hydra::make_panel(v, n, panel.source_line);
}

struct PanelData : hydra::greens::PanelIntegration {
  hydra::bem::PanelGeometry bed_image;  // mirror in the sea bed z = -h
};

// The kernel bound to one panel list and depth: each panel's integration
// data with its sea-bed image; the per-frequency tables are built on first
// use of each encounter frequency and kept for the kernel's life behind a
// mutex (a few kB each), the last one used read lock-free.
class FiniteDepthKernel final : public hydra::GreenKernel {
 public:
  FiniteDepthKernel(const std::vector<hydra::Panel>& panels, const hydra::Environment& env, double far_ratio,
                    double near_ratio, double single_point_kd, double series_radius)
      : far_ratio_(far_ratio),
        near_ratio_(near_ratio),
        single_point_kd_(single_point_kd),
        series_radius_(series_radius),
        g_(env.g),
        h_(env.depth) {
    data_.reserve(panels.size());
    for (const auto& p : panels) {
      PanelData d{hydra::greens::make_panel_integration(p), {}};
      d.bed_image = hydra::bem::make_panel_geometry(mirrored_in_sea_bed(p, h_));
      data_.push_back(std::move(d));
    }
  }

  // G(x, xi) = G(xi, x) with the sea bed too, and G depends on the
  // horizontal distance: symmetric about every vertical plane.
  hydra::KernelProperties properties() const override { return {.reciprocal = true}; }

  hydra::GreenValue evaluate(const Vec3& x, const Vec3& xi, const hydra::WaveFrequency& f) const override {
    const auto w = kernel(f).green(x, xi);
    return {w.G, w.grad};
  }

  void rankine_block(const hydra::BlockRequest& request, hydra::RankineBlock& block) const override {
    hydra::fill_block(request, block, [&](int panel, const Vec3& x) { return rankine(panel, x); });
  }

  void wave_block(const hydra::BlockRequest& request, const hydra::WaveFrequency& f,
                  hydra::WaveBlock& block) const override {
    const FrequencyKernel& k = kernel(f);
    hydra::fill_block(request, block, [&](int panel, const Vec3& x) { return wave(panel, x, k); });
  }

  double centroid_weight(int panel, const Vec3& x, const hydra::WaveFrequency& f) const override {
    const PanelData& d = data_[static_cast<std::size_t>(panel)];
    return d.one_point(x, largest_wavenumber(kernel(f)), near_ratio_, single_point_kd_) ? d.geometry.area : 0.0;
  }

  hydra::KernelPoint centroid_point(int panel, const Vec3& x, const hydra::WaveFrequency& f) const override {
    return kernel_point(kernel(f), x, data_[static_cast<std::size_t>(panel)].centroid);
  }

 private:
  PanelInfluence rankine(int panel, const Vec3& x) const {
    const PanelData& d = data_[static_cast<std::size_t>(panel)];
    PanelInfluence f;
    // Image relations of rankine.hpp, for either mirror plane.
    for (const auto* g : {&d.geometry, &d.surface_image, &d.bed_image}) {
      const auto r = hydra::bem::rankine(*g, x, far_ratio_);
      f.single_layer += r.source;
      f.double_layer += r.dipole;
      f.gradient += r.source_gradient.cast<Cd>();
    }
    return f;
  }

  PanelInfluence wave(int panel, const Vec3& x, const FrequencyKernel& k) const {
    const PanelData& d = data_[static_cast<std::size_t>(panel)];
    if (d.one_point(x, largest_wavenumber(k), near_ratio_, single_point_kd_))
      return hydra::centroid_influence(kernel_point(k, x, d.centroid), d.normal, d.geometry.area);
    PanelInfluence f;
    for (const auto& q : d.gauss_rule(x)) hydra::add_point(f, kernel_point(k, x, q.x), d.normal, q.weight);
    return f;
  }

  static hydra::KernelPoint kernel_point(const FrequencyKernel& k, const Vec3& x, const Vec3& xi) {
    const auto v = k.wave_part(x, xi);
    return {v.G, v.grad, v.dG_dzeta};
  }

  // The wavenumber the wave part varies on horizontally (k0 = the
  // propagating one; k1 the first evanescent mode's decay).
  static double largest_wavenumber(const FrequencyKernel& k) {
    return std::isfinite(k.K()) ? std::max(k.k0(), k.k1()) : k.k1();
  }

  // Entries are immutable once built and live as long as the kernel, so the
  // lock-free fast path may hand out the last one used.
  struct Entry {
    double omega;
    FrequencyKernel kernel;
  };

  const FrequencyKernel& kernel(const hydra::WaveFrequency& f) const {
    hydra::refuse_forward_speed(f, "finite_depth");
    const double omega = f.encounter;
    const Entry* last = last_.load(std::memory_order_acquire);
    if (last && last->omega == omega) return last->kernel;
    std::lock_guard lock(mutex_);
    auto& slot = kernels_[omega];
    if (!slot) {
      const double K = std::isfinite(omega) ? omega * omega / g_ : omega;
      slot = std::make_unique<Entry>(Entry{omega, FrequencyKernel(h_, K, series_radius_)});
    }
    last_.store(slot.get(), std::memory_order_release);
    return slot->kernel;
  }

  double far_ratio_, near_ratio_, single_point_kd_, series_radius_;
  double g_, h_;
  std::vector<PanelData> data_;
  mutable std::mutex mutex_;
  mutable std::map<double, std::unique_ptr<Entry>> kernels_;
  mutable std::atomic<const Entry*> last_{nullptr};
};

class FiniteDepth final : public hydra::GreenFunction {
 public:
  FiniteDepth(double far_ratio, double near_ratio, double single_point_kd, double series_radius)
      : far_ratio_(far_ratio),
        near_ratio_(near_ratio),
        single_point_kd_(single_point_kd),
        series_radius_(series_radius) {}

  // A finite depth; no vertex below the sea bed (core refuses those first,
  // naming the mesh line); omega = 0 is refused: between the rigid lid and
  // the sea bed a source's flux spreads out like ln R, so the heave added
  // mass diverges as omega -> 0 (the kernel's regularised K = 0 value would
  // give a finite, arbitrary one).
  std::vector<std::string> validate(const hydra::Environment& env, const std::vector<hydra::Panel>& panels,
                                    const std::vector<double>& omegas) const override {
    if (!(std::isfinite(env.depth) && env.depth > 0))
      return {"finite_depth is the constant-depth Green function; environment.depth is " + std::to_string(env.depth) +
              ": give a finite depth > 0 m, or use 'deep_water' for depth: infinite"};
    std::vector<std::string> refusals;
    for (double omega : omegas)
      if (!(omega > 0.0))
        refusals.push_back(
            "finite_depth: omega = 0 has no finite heave added mass in water of finite depth (it "
            "diverges logarithmically as omega -> 0); give omega > 0");
    const double h = env.depth, tolerance = 1e-9 * h;
    for (std::size_t i = 0; i < panels.size(); ++i)
      for (int k = 0; k < panels[i].vertex_count; ++k)
        if (panels[i].vertices[k].z() < -h - tolerance) {
          refusals.push_back(
              "finite_depth: panel " + std::to_string(i) + " (input line " + std::to_string(panels[i].source_line) +
              ") has a vertex at z = " + std::to_string(panels[i].vertices[k].z()) + " m, below the sea bed z = -" +
              std::to_string(h) + " m; deepen environment.depth or fix the mesh");
          return refusals;  // the first such panel: the mesh is the same mistake throughout
        }
    return refusals;
  }

  std::shared_ptr<const hydra::GreenKernel> bind(const std::vector<hydra::Panel>& panels,
                                                 const hydra::Environment& env) const override {
    return std::make_shared<FiniteDepthKernel>(panels, env, far_ratio_, near_ratio_, single_point_kd_, series_radius_);
  }

 private:
  double far_ratio_, near_ratio_, single_point_kd_, series_radius_;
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
                "Rankine terms (source and both images): exact panel integrals nearer than this many panel "
                "diameters, multipole beyond"},
      ParamSpec{"near_ratio",
                ParamType::real,
                "",
                3.0,
                1.0,
                100.0,
                {},
                "wave part: one-point (centroid) quadrature beyond this many panel diameters, Gauss rules nearer"},
      ParamSpec{"single_point_kd",
                ParamType::real,
                "",
                0.5,
                0.0,
                10.0,
                {},
                "wave part: one-point quadrature only on panels with kappa D at most this (D: panel diameter, "
                "kappa = max(k0, k1), k1 ~ pi/depth the first evanescent wavenumber)"},
      ParamSpec{"series_radius",
                ParamType::real,
                "",
                1.0,
                0.5,
                2.0,
                {},
                "horizontal distance R, in units of the depth, from which John's eigenfunction series is used "
                "(nearer: deep-water term plus tabulated remainder)"},
  };
}

FiniteDepth* create(const hydra::ParamSet& p) {
  return new FiniteDepth(p.real("far_ratio"), p.real("near_ratio"), p.real("single_point_kd"), p.real("series_radius"));
}

}  // namespace

HYDRA_PLUGIN({.name = "finite_depth",
              .version = "1.0.0",
              .summary = "constant-depth pulsating source (John's series far, deep-water term plus per-frequency "
                         "Chebyshev tables near; exact Rankine panel integrals with free-surface and sea-bed images)"},
             hydra::entry<FiniteDepth>({}, params(), create))
