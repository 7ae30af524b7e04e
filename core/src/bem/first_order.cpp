#include "hydra/bem/first_order.hpp"

#include "bem/first_order_internal.hpp"

#include <cmath>
#include <deque>
#include <mutex>
#include <numbers>
#include <numeric>
#include <span>
#include <string>

#include "hydra/bem/panel_quadrature.hpp"
#include "hydra/error.hpp"

namespace hydra {

FirstOrderSolution::FirstOrderSolution(std::shared_ptr<const BemGeometry> geometry, Environment environment,
                                       double omega, std::vector<double> headings_rad, Eigen::MatrixXcd potential,
                                       Eigen::MatrixXcd normal_velocity)
    : geometry_(std::move(geometry)),
      environment_(environment),
      omega_(omega),
      k_(hydra::wavenumber(omega, environment)),
      headings_(std::move(headings_rad)),
      potential_(std::move(potential)),
      normal_velocity_(std::move(normal_velocity)),
      solver_(std::make_shared<const SolverState>()) {}

bool FirstOrderSolution::has_velocities() const { return solver_->sources.size() > 0; }

const Eigen::MatrixXcd& FirstOrderSolution::panel_sources() const { return solver_->sources; }

Eigen::MatrixXcd FirstOrderSolution::pressure_integral(const Eigen::MatrixXcd& potentials) const {
  const auto& panels = geometry_->panels;
  Eigen::VectorXd area(static_cast<Eigen::Index>(panels.size()));
  for (std::size_t p = 0; p < panels.size(); ++p) area[static_cast<Eigen::Index>(p)] = panels[p].area;
  return geometry_->generalised_normals.transpose().cast<std::complex<double>>() *
         (area.cast<std::complex<double>>().asDiagonal() * potentials);
}

Eigen::MatrixXcd FirstOrderSolution::incident_potential() const {
  const auto& panels = geometry_->panels;
  Eigen::MatrixXcd phi(static_cast<Eigen::Index>(panels.size()), static_cast<Eigen::Index>(headings_.size()));
  for (std::size_t h = 0; h < headings_.size(); ++h) {
    const IncidentWave wave(omega_, headings_[h], environment_);
    for (std::size_t p = 0; p < panels.size(); ++p) phi(p, h) = wave.potential(panels[p].centroid);
  }
  return phi;
}

Eigen::MatrixXcd FirstOrderSolution::incident_normal_velocity() const {
  const auto& panels = geometry_->panels;
  Eigen::MatrixXcd v(static_cast<Eigen::Index>(panels.size()), static_cast<Eigen::Index>(headings_.size()));
  for (std::size_t h = 0; h < headings_.size(); ++h) {
    const IncidentWave wave(omega_, headings_[h], environment_);
    for (std::size_t p = 0; p < panels.size(); ++p)
      v(p, h) = normal_component(wave.velocity(panels[p].centroid), panels[p].normal);
  }
  return v;
}

Eigen::MatrixXd FirstOrderSolution::added_mass() const {
  return -environment_.rho * pressure_integral(potential_.leftCols(radiation_count())).real();
}

Eigen::MatrixXd FirstOrderSolution::damping() const {
  if (limiting_frequency()) return Eigen::MatrixXd::Zero(radiation_count(), radiation_count());
  return environment_.rho * omega_ * pressure_integral(potential_.leftCols(radiation_count())).imag();
}

Eigen::MatrixXcd FirstOrderSolution::froude_krylov() const {
  const std::complex<double> i_omega_rho(0.0, omega_ * environment_.rho);
  return i_omega_rho * pressure_integral(incident_potential());
}

Eigen::MatrixXcd FirstOrderSolution::diffraction_force() const {
  const std::complex<double> i_omega_rho(0.0, omega_ * environment_.rho);
  return i_omega_rho * pressure_integral(potential_.rightCols(static_cast<Eigen::Index>(headings_.size())));
}

Eigen::MatrixXcd FirstOrderSolution::haskind_excitation() const {
  const auto& panels = geometry_->panels;
  Eigen::VectorXd area(static_cast<Eigen::Index>(panels.size()));
  for (std::size_t p = 0; p < panels.size(); ++p) area[static_cast<Eigen::Index>(p)] = panels[p].area;
  const Eigen::MatrixXcd radiation = potential_.leftCols(radiation_count());
  const std::complex<double> i_omega_rho(0.0, omega_ * environment_.rho);
  return i_omega_rho *
         (pressure_integral(incident_potential()) -
          radiation.transpose() * (area.cast<std::complex<double>>().asDiagonal() * incident_normal_velocity()));
}

// The last field_flow() results of a solution, by their points (compared
// exactly). Bounded: a drift method asks for a few point sets per body.
struct FirstOrderSolution::FlowCache {
  static constexpr std::size_t kEntries = 16;
  std::mutex mutex;
  std::deque<std::pair<std::vector<Vec3>, std::shared_ptr<const FlowValues>>> entries;

  std::shared_ptr<const FlowValues> find(const std::vector<Vec3>& points) {
    std::lock_guard lock(mutex);
    for (const auto& [p, f] : entries)
      if (p == points) return f;
    return nullptr;
  }
  void add(const std::vector<Vec3>& points, std::shared_ptr<const FlowValues> f) {
    std::lock_guard lock(mutex);
    if (entries.size() == kEntries) entries.pop_front();
    entries.emplace_back(points, std::move(f));
  }
};

void FirstOrderAccess::set_state(FirstOrderSolution& s, FirstOrderSolution::SolverState state) {
  s.solver_ = std::make_shared<const FirstOrderSolution::SolverState>(std::move(state));
  s.flow_cache_ = std::make_shared<FirstOrderSolution::FlowCache>();
}

void FirstOrderAccess::set_sources(FirstOrderSolution& s, Eigen::MatrixXcd sources,
                                   std::shared_ptr<const GreenKernel> green,
                                   std::shared_ptr<const PanelOrbits> orbits) {
  auto state = std::make_shared<FirstOrderSolution::SolverState>(*s.solver_);
  state->sources = std::move(sources);
  state->green = std::move(green);
  state->orbits = std::move(orbits);
  s.solver_ = std::move(state);
  s.flow_cache_ = std::make_shared<FirstOrderSolution::FlowCache>();
}

Eigen::MatrixXcd FirstOrderSolution::panel_pressure() const {
  return std::complex<double>(0.0, -omega_ * environment_.rho) * potential_;
}

namespace {

std::vector<int> every_panel(int n) {
  std::vector<int> panels(static_cast<std::size_t>(n));
  std::iota(panels.begin(), panels.end(), 0);
  return panels;
}

// The influences of `panels` at one field point x, Rankine and wave parts, as
// two 1 x panels blocks of the kernel.
class PointInfluences {
 public:
  PointInfluences(const GreenKernel& kernel, const std::vector<int>& panels, const Vec3& x, double omega) {
    const auto n = static_cast<Eigen::Index>(panels.size());
    for (auto* m : {&rankine_.single, &rankine_.dipole, &rankine_.gx, &rankine_.gy, &rankine_.gz}) m->resize(1, n);
    for (auto* m : {&wave_.single, &wave_.dipole, &wave_.gx, &wave_.gy, &wave_.gz}) m->resize(1, n);
    RankineBlock r{rankine_.single, rankine_.dipole, rankine_.gx, rankine_.gy, rankine_.gz};
    WaveBlock w{wave_.single, wave_.dipole, wave_.gx, wave_.gy, wave_.gz};
    const BlockRequest request{panels, std::span<const Vec3>(&x, 1)};
    kernel.rankine_block(request, r);
    kernel.wave_block(request, WaveFrequency(omega), w);
  }
  // G's influence of panel j: the Rankine part, then the wave part added.
  PanelInfluence influence(int j) const {
    PanelInfluence f{
        rankine_.single(0, j), rankine_.dipole(0, j),
        Eigen::Vector3d(rankine_.gx(0, j), rankine_.gy(0, j), rankine_.gz(0, j)).cast<std::complex<double>>()};
    f += PanelInfluence{wave_.single(0, j), wave_.dipole(0, j),
                        Eigen::Vector3cd(wave_.gx(0, j), wave_.gy(0, j), wave_.gz(0, j))};
    return f;
  }

 private:
  template <class Matrix>
  struct Parts {
    Matrix single, dipole, gx, gy, gz;
  };
  Parts<Eigen::MatrixXd> rankine_;
  Parts<Eigen::MatrixXcd> wave_;
};

FlowValues zero_flow(Eigen::Index points, Eigen::Index problems) {
  FlowValues f;
  f.potential = Eigen::MatrixXcd::Zero(points, problems);
  for (auto& v : f.velocity) v = Eigen::MatrixXcd::Zero(points, problems);
  return f;
}

}  // namespace

FlowValues FirstOrderSolution::field_flow(const std::vector<Vec3>& points) const { return cached_flow(points, false); }

FlowValues FirstOrderSolution::cached_flow(const std::vector<Vec3>& points, bool hull_centroids) const {
  if (!has_velocities()) throw Error("fluid velocities were not solved for (SolverOptions::velocities)");
  if (auto kept = flow_cache_->find(points)) return *kept;
  auto f = std::make_shared<const FlowValues>(hull_centroids && solver_->orbits ? evaluate_centroid_flow_by_symmetry()
                                                                                : evaluate_field_flow(points));
  flow_cache_->add(points, f);
  return *f;
}

FlowValues FirstOrderSolution::evaluate_field_flow(const std::vector<Vec3>& points) const {
  const SolverState& solver = *solver_;
  // Every source: the hull's panels, then a lid's (the Green function's panel list).
  const auto n = static_cast<int>(solver.sources.rows());
  const auto m = static_cast<int>(points.size());
  FlowValues f = zero_flow(m, solver.sources.cols());
  const std::vector<int> panels = every_panel(n);
#pragma omp parallel for schedule(dynamic, 4)
  for (int i = 0; i < m; ++i) {
    const PointInfluences w(*solver.green, panels, points[static_cast<std::size_t>(i)], omega_);
    for (int j = 0; j < n; ++j) {
      const PanelInfluence influence = w.influence(j);
      f.potential.row(i) += influence.single_layer * solver.sources.row(j);
      for (int c = 0; c < 3; ++c) f.velocity[c].row(i) += influence.gradient[c] * solver.sources.row(j);
    }
  }
  return f;
}

// The flow at every hull centroid from the fundamental ones. G(g x, g xi) =
// G(x, xi) for each reflection g, and g P_j is panel g(j), so at the image
// g c_f of fundamental centroid c_f
//   phi(g c_f) = sum_j sigma_j I(g c_f, P_j) = sum_k sigma_{g(k)} I(c_f, P_k),
//   grad phi(g c_f) = R_g grad_x [sum_k sigma_{g(k)} I(x, P_k)] at x = c_f
// (R_g: the reflection's sign on x and y): one influence evaluation serves
// every image, 1/|G| of evaluate_field_flow's at all centroids.
FlowValues FirstOrderSolution::evaluate_centroid_flow_by_symmetry() const {
  const SolverState& solver = *solver_;
  const PanelOrbits& o = *solver.orbits;
  const auto& panels = geometry_->panels;
  const auto fundamental = static_cast<int>(o.hull_images[0].size());
  const auto n = static_cast<int>(solver.sources.rows());
  const auto order = static_cast<int>(o.reflections.size());
  std::vector<FlowValues> part;  // per reflection: the sums above at the fundamental centroids
  for (int r = 0; r < order; ++r) part.push_back(zero_flow(fundamental, solver.sources.cols()));
  const std::vector<int> every = every_panel(n);
#pragma omp parallel for schedule(dynamic, 4)
  for (int f = 0; f < fundamental; ++f) {
    const Vec3& x = panels[static_cast<std::size_t>(o.hull_images[0][static_cast<std::size_t>(f)])].centroid;
    const PointInfluences influences(*solver.green, every, x, omega_);
    for (int k = 0; k < n; ++k) {
      const PanelInfluence w = influences.influence(k);
      for (int r = 0; r < order; ++r) {
        const auto sigma =
            solver.sources.row(o.image_of[static_cast<std::size_t>(o.reflections[r])][static_cast<std::size_t>(k)]);
        part[r].potential.row(f) += w.single_layer * sigma;
        for (int c = 0; c < 3; ++c) part[r].velocity[c].row(f) += w.gradient[c] * sigma;
      }
    }
  }
  FlowValues out = zero_flow(static_cast<Eigen::Index>(panels.size()), solver.sources.cols());
  for (int r = 0; r < order; ++r) {
    const int g = o.reflections[r];
    const double sign[3] = {g & kReflectX ? -1.0 : 1.0, g & kReflectY ? -1.0 : 1.0, 1.0};
    for (int f = 0; f < fundamental; ++f) {
      const int p = o.hull_images[static_cast<std::size_t>(g)][static_cast<std::size_t>(f)];
      out.potential.row(p) = part[r].potential.row(f);
      for (int c = 0; c < 3; ++c) out.velocity[c].row(p) = sign[c] * part[r].velocity[c].row(f);
    }
  }
  return out;
}

FlowValues FirstOrderSolution::panel_flow() const {
  const auto& panels = geometry_->panels;
  std::vector<Vec3> centroids;
  for (const auto& p : panels) centroids.push_back(p.centroid);
  // Principal values at the centroids, then the jump -2 pi sigma n of the
  // single layer's gradient on the fluid side (Hess & Smith 1964), on the
  // hull's own panels (a lid's sources lie off the hull).
  FlowValues f = cached_flow(centroids, true);
  for (std::size_t i = 0; i < panels.size(); ++i)
    for (int c = 0; c < 3; ++c)
      f.velocity[c].row(static_cast<Eigen::Index>(i)) -=
          2.0 * std::numbers::pi * panels[i].normal[c] * solver_->sources.row(static_cast<Eigen::Index>(i));
  f.potential = potential_;  // the potential formulation's, the more accurate
  return f;
}

FlowValues FirstOrderSolution::waterline_flow() const { return waterline_flow(panel_flow()); }

FlowValues FirstOrderSolution::waterline_flow(const FlowValues& on_panels) const {
  const auto& wl = geometry_->waterline;
  FlowValues f = zero_flow(static_cast<Eigen::Index>(wl.size()), potential_.cols());
  for (std::size_t s = 0; s < wl.size(); ++s) {
    const auto row = static_cast<Eigen::Index>(s);
    const auto p = static_cast<Eigen::Index>(wl[s].panel);
    const Vec3 d = 0.5 * (wl[s].start + wl[s].end) - geometry_->panels[static_cast<std::size_t>(p)].centroid;
    f.potential.row(row) = on_panels.potential.row(p);
    for (int c = 0; c < 3; ++c) {
      f.velocity[c].row(row) = on_panels.velocity[c].row(p);
      f.potential.row(row) += d[c] * on_panels.velocity[c].row(p);
    }
  }
  return f;
}

Eigen::VectorXcd FirstOrderSolution::total_weights(const Eigen::MatrixXcd& rao, int heading) const {
  if (heading < 0 || heading >= static_cast<int>(headings_.size()))
    throw Error("total_weights: heading index " + std::to_string(heading) + " outside the solution's " +
                std::to_string(headings_.size()) + " headings");
  if (rao.rows() != radiation_count() || rao.cols() != static_cast<Eigen::Index>(headings_.size()))
    throw Error("total_weights: the RAO matrix is " + std::to_string(rao.rows()) + " x " + std::to_string(rao.cols()) +
                ", the solution needs " + std::to_string(radiation_count()) + " x " + std::to_string(headings_.size()) +
                " (zero rows for fixed bodies, not none)");
  Eigen::VectorXcd w = Eigen::VectorXcd::Zero(problem_count());
  const std::complex<double> i_omega(0.0, omega_);
  for (int j = 0; j < radiation_count(); ++j) w[j] = i_omega * rao(j, heading);
  w[diffraction_problem(heading)] = 1.0;
  return w;
}

FlowValues FirstOrderSolution::incident_flow(const std::vector<Vec3>& points, int heading) const {
  const IncidentWave wave(omega_, headings_[static_cast<std::size_t>(heading)], environment_);
  FlowValues f = zero_flow(static_cast<Eigen::Index>(points.size()), 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    f.potential(r, 0) = wave.potential(points[i]);
    const Eigen::Vector3cd v = wave.velocity(points[i]);
    for (int c = 0; c < 3; ++c) f.velocity[c](r, 0) = v[c];
  }
  return f;
}

FlowValues FirstOrderSolution::total_flow(const FlowValues& disturbance, const std::vector<Vec3>& points,
                                          const Eigen::MatrixXcd& rao, int heading) const {
  const Eigen::VectorXcd w = total_weights(rao, heading);
  FlowValues f = incident_flow(points, heading);
  f.potential += disturbance.potential * w;
  for (int c = 0; c < 3; ++c) f.velocity[c] += disturbance.velocity[c] * w;
  return f;
}

Eigen::VectorXcd FirstOrderSolution::kochin(int problem, const std::vector<double>& thetas) const {
  if (problem < 0 || problem >= problem_count())
    throw Error("kochin: problem " + std::to_string(problem) + " outside the solution's " +
                std::to_string(problem_count()) + " problems");
  return kochin(Eigen::VectorXcd::Unit(problem_count(), problem), thetas);
}

namespace {

// A quadrature node of a Kochin integral: its point, its weight (a share of
// the panel's area) with the vertical factor f(z) = cosh k(z+h) / cosh kh
// (e^{kz} in deep water) folded in, f'/f there, and its panel.
struct KochinNode {
  Vec3 x;
  double weight, df_over_f;
  std::size_t panel;
};

// The nodes on every panel: of a degree-2 rule (bem::panel_rule, medium), or
// the centroid (green_identity's, as its phi is constant on each panel). The
// centroid rule misses a panel's integral of e^{ik(x cos theta + y sin theta)}
// by (k h)^2 / 24 for a panel of size h, 7 % at 5 panels per wavelength; in
// green_identity's drift that error cancels between the scattered and the
// interference terms (1 % at most on the KCS, docs/validation.md).
std::vector<KochinNode> kochin_nodes(const std::vector<Panel>& panels, const Environment& environment, double k,
                                     bool degree_2) {
  const double h = environment.depth;
  std::vector<KochinNode> nodes;
  nodes.reserve(4 * panels.size());
  for (std::size_t p = 0; p < panels.size(); ++p)
    for (const bem::QuadraturePoint& q :
         degree_2 ? bem::panel_rule(panels[p], bem::QuadratureLevel::medium)
                  : std::vector<bem::QuadraturePoint>{{panels[p].centroid, panels[p].area}}) {
      const double z = q.x.z();
      // Written with e^{kz}, so that large kh cannot overflow.
      if (environment.deep())
        nodes.push_back({q.x, q.weight * std::exp(k * z), k, p});
      else
        nodes.push_back(
            {q.x, q.weight * std::exp(k * z) * (1.0 + std::exp(-2.0 * k * (z + h))) / (1.0 + std::exp(-2.0 * k * h)),
             k * std::tanh(k * (z + h)), p});
    }
  return nodes;
}

}  // namespace

// Two forms of the same far field (first_order.hpp). sources: phi = sum_j
// sigma_j ∫_{P_j} G dS, and G's far field -2 pi i K_e f(z) f(zeta) H0(kR)
// e^{ik(xi cos + eta sin)} gives
//   H(theta) = 4 pi sum_j sigma_j ∫_{P_j} f(zeta) e^{ik(xi cos theta + eta sin theta)} dS
// over the hull's and the lid's panels: exactly the far field of the flow that
// field_flow() evaluates and middle_field and near_field integrate.
// green_identity: Green's identity over the hull with the potential
// formulation's phi, constant on each panel: in short waves, where the
// scattered |H|^2 and the interference Re H(beta) of the far-field drift
// nearly cancel, its error of a few per cent in H made the KCS's surge drift
// 75 % off the other methods at lambda / L = 0.2 (docs/validation.md, "kcs").
Eigen::VectorXcd FirstOrderSolution::kochin(const Eigen::VectorXcd& weights, const std::vector<double>& thetas,
                                            KochinForm form) const {
  if (weights.size() != problem_count())
    throw Error("kochin: " + std::to_string(weights.size()) + " weights for a solution of " +
                std::to_string(problem_count()) + " problems");
  const bool from_sources = form == KochinForm::sources;
  if (from_sources && !(has_velocities() && solver_->source_panels))
    throw Error("kochin: the sources' form needs the source solution (SolverOptions::velocities)");
  const std::vector<Panel>& panels = from_sources ? *solver_->source_panels : geometry_->panels;
  const std::vector<KochinNode> nodes = kochin_nodes(panels, environment_, k_, from_sources);
  Eigen::VectorXcd sigma, phi, dphi_dn;
  if (from_sources)
    sigma = 4.0 * std::numbers::pi * (solver_->sources * weights);
  else
    phi = potential_ * weights, dphi_dn = normal_velocity_ * weights;
  Eigen::VectorXcd H = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(thetas.size()));
  for (std::size_t t = 0; t < thetas.size(); ++t) {
    const double c = std::cos(thetas[t]), s = std::sin(thetas[t]);
    std::complex<double> sum = 0.0;
    for (const KochinNode& q : nodes) {
      const auto i = static_cast<Eigen::Index>(q.panel);
      const std::complex<double> e = q.weight * std::exp(std::complex<double>(0.0, k_ * (q.x.x() * c + q.x.y() * s)));
      if (from_sources) {
        sum += sigma[i] * e;
      } else {
        const Vec3& n = panels[q.panel].normal;
        sum += phi[i] * e * std::complex<double>(q.df_over_f * n.z(), k_ * (n.x() * c + n.y() * s)) - dphi_dn[i] * e;
      }
    }
    H[static_cast<Eigen::Index>(t)] = sum;
  }
  return H;
}

double FirstOrderSolution::kochin_factor() const {
  if (environment_.deep()) return k_;
  const double kh = k_ * environment_.depth;
  // 2n tanh kh = tanh kh + 2kh / (2 cosh^2 kh) = tanh kh + kh / cosh^2 kh (no overflow of sinh 2kh).
  const double c = std::cosh(std::min(kh, 350.0));
  return k_ / (std::tanh(kh) + kh / (c * c));
}

}  // namespace hydra
