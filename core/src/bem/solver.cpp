#include "bem/solver.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <bit>
#include <chrono>
#include <cmath>
#include <numbers>
#include <span>

#include <fmt/format.h>

#include "hydra/error.hpp"

// BLAS (OpenBLAS), Fortran interface with 32-bit integers.
extern "C" {
void zgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const std::complex<double>* alpha, const std::complex<double>* a, const int* lda,
            const std::complex<double>* b, const int* ldb, const std::complex<double>* beta,
            std::complex<double>* c, const int* ldc, std::size_t la, std::size_t lb);
}

namespace hydra {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::shared_ptr<BemGeometry> make_geometry(const std::vector<SolverBody>& bodies) {
  auto g = std::make_shared<BemGeometry>();
  std::size_t total = 0;
  for (const auto& b : bodies) total += b.mesh.size();
  const int B = static_cast<int>(bodies.size());
  g->generalised_normals = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(total), 6 * B);
  for (int b = 0; b < B; ++b) {
    g->body_names.push_back(bodies[b].name);
    g->reference_points.push_back(bodies[b].reference_point);
    g->fixed.push_back(bodies[b].fixed);
    for (const auto& p : bodies[b].mesh.panels()) {
      const auto row = static_cast<Eigen::Index>(g->panels.size());
      g->generalised_normals.block<1, 3>(row, 6 * b) = p.normal.transpose();
      g->generalised_normals.block<1, 3>(row, 6 * b + 3) =
          (p.centroid - bodies[b].reference_point).cross(p.normal).transpose();
      g->panels.push_back(p);
      g->body_of_panel.push_back(b);
    }
    const int offset = static_cast<int>(g->panels.size() - bodies[b].mesh.size());
    for (auto s : bodies[b].mesh.waterline(1e-6 * bodies[b].mesh.characteristic_length())) {
      s.panel += offset;
      g->waterline.push_back(s);
    }
  }
  return g;
}

// Boundary values dphi/dn of every problem on the panels (panels x (6B + H)):
// generalised normals (radiation) and -dphi_I/dn (diffraction).
Eigen::MatrixXcd normal_velocities(const BemGeometry& geometry, double omega, const std::vector<double>& headings,
                                   const Environment& environment) {
  const int n = geometry.panel_count();
  const int R = 6 * geometry.body_count(), H = static_cast<int>(headings.size());
  Eigen::MatrixXcd q(n, R + H);
  q.leftCols(R) = geometry.generalised_normals.cast<std::complex<double>>();
  for (int h = 0; h < H; ++h) {
    const IncidentWave wave(omega, headings[h], environment);
    for (int i = 0; i < n; ++i)
      q(i, R + h) = -normal_component(wave.velocity(geometry.panels[i].centroid), geometry.panels[i].normal);
  }
  return q;
}

// -S q (zgemm: the product of two panels x panels matrices is the costliest
// step after the LU).
// `single` may have more rows than columns (the lid's rows below the hull's).
Eigen::MatrixXcd minus_product(const Eigen::MatrixXcd& single, const Eigen::MatrixXcd& q) {
  const int n = static_cast<int>(single.rows()), k = static_cast<int>(single.cols()), cols = static_cast<int>(q.cols());
  Eigen::MatrixXcd rhs(n, cols);
  const std::complex<double> minus_one(-1.0), zero(0.0);
  const char no = 'N';
  zgemm_(&no, &no, &n, &cols, &k, &minus_one, single.data(), &n, q.data(), &k, &zero, rhs.data(), &n, 1, 1);
  return rhs;
}

// Hull panels then every body's lid panels: the list the Green function is prepared with.
std::vector<Panel> lid_panels(const std::vector<SolverBody>& bodies) {
  std::vector<Panel> lid;
  for (const auto& b : bodies) lid.insert(lid.end(), b.lid.panels().begin(), b.lid.panels().end());
  return lid;
}

// One system by the configured method (linear_solve.hpp); `points` are its
// rows' collocation points (GMRES's block-Jacobi clusters).
void solve_system(Eigen::MatrixXcd& matrix, Eigen::MatrixXcd& rhs, std::span<const Vec3> points,
                  const LinearSolveOptions& options, SolveTimings& timings) {
  timings.linear_solves.push_back(linear_solve(matrix, rhs, options, points));
  timings.factorization += timings.linear_solves.back().factorization();
}

// Asks the kernel to back a fresh matrix with transparent huge pages (2 MiB)
// before its first touch: a per-frequency matrix of 4096 panels is 268 MB,
// 65k page faults of 4 KiB otherwise (measured ~10% of the assembly on this
// VM). Only advice: where THP is off nothing changes.
void advise_huge_pages(Eigen::MatrixXcd& m) {
  constexpr std::uintptr_t kHuge = 2u << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(m.data());
  const auto end = begin + static_cast<std::uintptr_t>(m.size()) * sizeof(std::complex<double>);
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1), last = end & ~(kHuge - 1);
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

// Calls f(i, j) once for every pair i >= j of 0..n-1, in parallel, by
// square tiles of the matrix so that writing both (i, j) and (j, i) stays
// within cache-sized column blocks; each pair belongs to one thread.
template <class PairFunction>
void for_each_panel_pair(int n, PairFunction&& f) {
  constexpr int kTile = 64;
  const int tiles = (n + kTile - 1) / kTile;
  std::vector<std::pair<int, int>> blocks;  // (row tile, column tile), row >= column
  for (int I = 0; I < tiles; ++I)
    for (int J = 0; J <= I; ++J) blocks.emplace_back(I, J);
  const int count = static_cast<int>(blocks.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (int b = 0; b < count; ++b) {
    const auto [I, J] = blocks[static_cast<std::size_t>(b)];
    const int j_end = std::min(n, (J + 1) * kTile), i_end = std::min(n, (I + 1) * kTile);
    for (int j = J * kTile; j < j_end; ++j)
      for (int i = std::max(I * kTile, j); i < i_end; ++i) f(i, j);
  }
}

// set(i, j, w) with w the wave part of panel j's influence at point(i), the
// centroid of panel i in the Green function's list, for all i, j < n: by
// pairs, so that the plugin may evaluate both directions at once.
template <class Point, class Set>
void for_each_wave_influence(const GreenFunction& green, int n, double omega, Point&& point, Set&& set) {
  for_each_panel_pair(n, [&](int i, int j) {
    if (i == j) return set(i, i, green.influence_wave(i, point(i), omega));
    PanelInfluence j_at_i, i_at_j;
    green.influence_wave_pair(i, point(i), j, point(j), 0, omega, j_at_i, i_at_j);
    set(i, j, j_at_i);
    set(j, i, i_at_j);
  });
}

// chi_s(g) of symmetry class s for reflection g (both masks of planes): -1
// for each plane the class is antisymmetric about and g reflects in.
double character(int symmetry_class, int reflection) {
  return std::popcount(static_cast<unsigned>(symmetry_class & reflection)) % 2 ? -1.0 : 1.0;
}

}  // namespace

// The reduced problem's geometry: all bodies' fundamental panels and their
// images, the hulls' first and then the lids' (indices in the Green
// function's list: hull panels, then lid panels), and the Rankine parts of
// the influence of fundamental panel j at g x_i for each reflection g
// (fundamental i, j).
//
// A panel lying across a plane is its own image there (its stabiliser Stab_j,
// the reflections leaving it in place, has more than the identity): the sum
// over g counts it |Stab_j| times, so its column carries 1 / |Stab_j|, and in
// a class antisymmetric under one of those reflections its value is zero (the
// row and column become the identity's).
struct SymmetryPlan {
  Symmetry planes;
  std::vector<int> reflections;  // the group: masks g within the planes, identity first; also the classes
  std::array<std::vector<int>, 4> images;   // hull fundamentals, then lid fundamentals
  int hull_size = 0;                          // the hulls' fundamental panels (the first of images[g])
  std::vector<double> weight;                 // 1 / |Stab_j|
  std::array<std::vector<bool>, 4> distinct;  // distinct[g][j]: images[g][j] differs from images[h][j], h < g
  std::array<std::vector<bool>, 4> present;   // present[s][j]: class s can be nonzero on panel j
  // Per reflection: S (all x all), D (all x hull) and n_i . grad S (hull x all).
  std::vector<Eigen::MatrixXd> single, dipole, normal_gradient;
  std::shared_ptr<const PanelOrbits> orbits;  // the same orbits for the solutions' panel_flow()
  int size() const { return static_cast<int>(images[0].size()); }
  int order() const { return static_cast<int>(reflections.size()); }

  void classify_orbits() {
    weight.assign(size(), 0.0);
    for (int s : reflections) present[s].assign(size(), true);
    for (int g : reflections) distinct[g].assign(size(), true);
    for (int j = 0; j < size(); ++j)
      for (int g : reflections) {
        for (int h : reflections)
          if (h < g && images[h][j] == images[g][j]) distinct[g][j] = false;
        if (images[g][j] != images[0][j]) continue;  // g not in Stab_j
        weight[j] += 1.0;
        for (int s : reflections)
          if (character(s, g) < 0.0) present[s][j] = false;
      }
    for (auto& w : weight) w = 1.0 / w;
  }

  // The class-s part (1/|G|) sum_g chi_s(g) v(g P_f) of full-mesh hull panel
  // values v (hull panels x columns), on the fundamental hull panels.
  Eigen::MatrixXcd project(const Eigen::MatrixXcd& v, int symmetry_class) const {
    Eigen::MatrixXcd part = Eigen::MatrixXcd::Zero(hull_size, v.cols());
    for (int g : reflections)
      for (int f = 0; f < hull_size; ++f) part.row(f) += character(symmetry_class, g) * v.row(images[g][f]);
    part /= static_cast<double>(order());
    zero_absent(symmetry_class, part);  // zero but for round-off
    return part;
  }

  void zero_absent(int symmetry_class, Eigen::MatrixXcd& part) const {
    for (int f = 0; f < part.rows(); ++f)
      if (!present[symmetry_class][f]) part.row(f).setZero();
  }

  // Adds class s's values on the first part.rows() fundamental panels to
  // full-mesh values: v(g P_f) += chi_s(g) part(f), once per distinct panel.
  void recombine(const Eigen::MatrixXcd& part, int symmetry_class, Eigen::MatrixXcd& v) const {
    for (int g : reflections)
      for (int f = 0; f < part.rows(); ++f)
        if (distinct[g][f]) v.row(images[g][f]) += character(symmetry_class, g) * part.row(f);
  }

  // Class s's equation on a panel where it must vanish: phi_s = 0 (identity row and column).
  void pin_absent(int symmetry_class, Eigen::MatrixXcd& matrix) const {
    for (int f = 0; f < matrix.rows(); ++f)
      if (!present[symmetry_class][f]) {
        matrix.row(f).setZero();
        matrix.col(f).setZero();
        matrix(f, f) = 1.0;
      }
  }
};

namespace {

// Adds the orbits of `mesh`'s panels (indices from `offset`) to the plan:
// `known` if they are about the plan's planes, else matched here.
void add_orbits(SymmetryPlan& plan, const Mesh& mesh, const SymmetryImages& known, const std::string& what,
                int offset) {
  const bool same_planes = known.planes.x_plane == plan.planes.x_plane && known.planes.y_plane == plan.planes.y_plane;
  SymmetryImages images = known;
  if (!same_planes || known.fundamental_count() == 0) {
    const std::string defect = match_symmetry_images(mesh, plan.planes, 1e-6 * mesh.characteristic_length(), images);
    if (!defect.empty()) throw InputError(SourceLocation{mesh.source()}, what + " is not symmetric: " + defect);
  }
  for (int g : plan.reflections)
    for (int p : images.images[g]) plan.images[g].push_back(p + offset);
}

std::shared_ptr<SymmetryPlan> make_symmetry_plan(const std::vector<SolverBody>& bodies, const Symmetry& planes) {
  auto plan = std::make_shared<SymmetryPlan>();
  plan->planes = planes;
  const int mask = reflection_mask(planes);
  for (int g = 0; g < 4; ++g)
    if ((g & ~mask) == 0) plan->reflections.push_back(g);
  int offset = 0;
  for (const auto& b : bodies) {
    add_orbits(*plan, b.mesh, b.images, "body '" + b.name + "'", offset);
    offset += static_cast<int>(b.mesh.size());
  }
  plan->hull_size = plan->size();
  for (const auto& b : bodies) {  // the lids after every hull, as the Green function's list
    if (b.lid.size() == 0) continue;
    add_orbits(*plan, b.lid, b.lid_images, "body '" + b.name + "': the lid", offset);
    offset += static_cast<int>(b.lid.size());
  }
  plan->classify_orbits();
  auto orbits = std::make_shared<PanelOrbits>();
  orbits->reflections = plan->reflections;
  for (int g : plan->reflections) {
    const auto& images = plan->images[static_cast<std::size_t>(g)];
    orbits->hull_images[static_cast<std::size_t>(g)].assign(images.begin(), images.begin() + plan->hull_size);
    orbits->image_of[static_cast<std::size_t>(g)].assign(static_cast<std::size_t>(offset), -1);
  }
  // Reflections commute and are their own inverses: g maps h P_f to (g h) P_f, g h = g ^ h.
  for (int f = 0; f < plan->size(); ++f)
    for (int h : plan->reflections)
      for (int g : plan->reflections)
        orbits->image_of[static_cast<std::size_t>(g)][static_cast<std::size_t>(plan->images[h][f])] =
            plan->images[static_cast<std::size_t>(g ^ h)][static_cast<std::size_t>(f)];
  plan->orbits = orbits;
  return plan;
}

}  // namespace

Symmetry common_symmetry(const std::vector<SolverBody>& bodies) {
  Symmetry s{true, true};
  for (const auto& b : bodies) {
    s.x_plane = s.x_plane && b.mesh.symmetry().x_plane;
    s.y_plane = s.y_plane && b.mesh.symmetry().y_plane;
  }
  if (bodies.empty()) s = Symmetry{};
  return s;
}

Symmetry FirstOrderSolver::symmetry() const { return symmetry_ ? symmetry_->planes : Symmetry{}; }

FirstOrderSolver::FirstOrderSolver(const std::vector<SolverBody>& bodies, const Environment& environment,
                                   std::shared_ptr<GreenFunction> green, SolverOptions options)
    : geometry_(make_geometry(bodies)),
      environment_(environment),
      green_(std::move(green)),
      options_(options),
      lid_panels_(lid_panels(bodies)) {
  // The run has validated the Green function before any work (run/prepare.hpp);
  // a solver made otherwise refuses here, as it would.
  std::vector<Panel> all = geometry_->panels;
  all.insert(all.end(), lid_panels_.begin(), lid_panels_.end());
  if (const auto refusals = green_->validate(environment_, all, {}); !refusals.empty())
    throw InputError("green function: " + refusals.front());
  green_->prepare(all, environment_);
  const Symmetry planes = common_symmetry(bodies);
  if (options_.symmetry && reflection_mask(planes) != 0) symmetry_ = make_symmetry_plan(bodies, planes);
  assemble_rankine();
}

void FirstOrderSolver::assemble_rankine() {
  const auto t0 = Clock::now();
  // Without a lid the extended system's blocks are the hull's own (N = n).
  if (symmetry_) assemble_rankine_symmetric();
  else assemble_rankine_lid();
  rankine_seconds_ = seconds_since(t0);
}

FirstOrderSolution FirstOrderSolver::solve(double omega, const std::vector<double>& headings_rad) const {
  if (const auto refusals = green_->validate(environment_, {}, {omega}); !refusals.empty())
    throw InputError("green function: " + refusals.front());
  SolveTimings timings;
  const int n = geometry_->panel_count();
  const bool limit = omega == 0.0 || !std::isfinite(omega);
  const std::vector<double> headings = limit ? std::vector<double>{} : headings_rad;
  if (symmetry_) return solve_symmetric(omega, headings);
  if (!lid_panels_.empty()) return solve_with_lid(omega, headings);
  const auto& panels = geometry_->panels;

  // (2 pi I - D) and S, Rankine parts plus this frequency's wave parts; and
  // for velocities the source-formulation matrix (-2 pi I + K).
  auto t0 = Clock::now();
  const bool velocities = options_.velocities;
  Eigen::MatrixXcd lhs(n, n), single(n, n), source_lhs(velocities ? n : 0, velocities ? n : 0);
  for (auto* m : {&lhs, &single, &source_lhs}) advise_huge_pages(*m);
  // influence of panel j at centroid i
  const auto set = [&](int i, int j, const PanelInfluence& w) {
    single(i, j) = rankine_single_(i, j) + w.single_layer;
    lhs(i, j) = -(rankine_double_(i, j) + w.double_layer);
    if (velocities)
      source_lhs(i, j) = rankine_normal_gradient_(i, j) + normal_component(w.gradient, panels[i].normal);
  };
  for_each_wave_influence(*green_, n, omega, [&](int i) -> const Vec3& { return panels[i].centroid; }, set);
  lhs.diagonal().array() += 2.0 * std::numbers::pi;
  if (velocities) source_lhs.diagonal().array() -= 2.0 * std::numbers::pi;
  timings.assembly = seconds_since(t0);

  // Right-hand sides -S q: radiation (generalised normals) and diffraction (-dphi_I/dn).
  return factor_and_solve(lhs, single, source_lhs, omega, headings, timings);
}

// The common end of solve() and solve_with_lid(): right-hand sides -S q, the
// LU of the potential system (rows and columns beyond the hull panels are the
// lid's: their sources stay here) and, with velocities, of the source system.
FirstOrderSolution FirstOrderSolver::factor_and_solve(Eigen::MatrixXcd& lhs, Eigen::MatrixXcd& single,
                                                      Eigen::MatrixXcd& source_lhs, double omega,
                                                      const std::vector<double>& headings,
                                                      SolveTimings timings) const {
  const auto t0 = Clock::now();
  Eigen::MatrixXcd q = normal_velocities(*geometry_, omega, headings, environment_);
  Eigen::MatrixXcd rhs = minus_product(single, q);
  single.resize(0, 0);  // release before the factorisation needs its workspace
  std::vector<Vec3> points(static_cast<std::size_t>(lhs.rows()));
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = collocation(static_cast<int>(i));
  solve_system(lhs, rhs, points, options_.linear, timings);
  const int n = geometry_->panel_count();
  Eigen::MatrixXcd potential = rhs.rows() == n ? std::move(rhs) : Eigen::MatrixXcd(rhs.topRows(n));
  Eigen::MatrixXcd sources;
  if (options_.velocities) {
    lhs.resize(0, 0);
    // Rows beyond the hull's are the lid's homogeneous condition (solver.hpp).
    sources = Eigen::MatrixXcd::Zero(source_lhs.rows(), q.cols());
    sources.topRows(n) = q;
    solve_system(source_lhs, sources, std::span<const Vec3>(points).first(static_cast<std::size_t>(source_lhs.rows())),
                 options_.linear, timings);
  }
  timings.solve = seconds_since(t0) - timings.factorization;
  FirstOrderSolution solution(geometry_, environment_, omega, headings, std::move(potential), std::move(q));
  FirstOrderAccess::set_state(solution, {std::move(sources), options_.velocities ? green_ : nullptr, nullptr, std::move(timings)});
  return solution;
}

// Rankine parts of the reduced problem: influence of fundamental panel j at
// g x_i for each reflection g. The Rankine terms (1/r and its free-surface
// and sea-bed images) depend on horizontal distance and depths only, so they
// are invariant under the reflection like G.
// With a lid, its fundamental panels follow the hulls' (F = hull + lid
// fundamentals), with the blocks of the extended systems (solver.hpp).
void FirstOrderSolver::assemble_rankine_symmetric() {
  auto& plan = *symmetry_;
  const int F = plan.size(), Fh = plan.hull_size, m = plan.order();
  const bool velocities = options_.velocities;
  plan.single.assign(m, Eigen::MatrixXd(F, F));
  plan.dipole.assign(m, Eigen::MatrixXd(F, Fh));
  plan.normal_gradient.assign(velocities ? m : 0, Eigen::MatrixXd(Fh, F));
  const auto& panels = geometry_->panels;
  const auto& fundamental = plan.images[0];
#pragma omp parallel for schedule(dynamic, 8)
  for (int j = 0; j < F; ++j)
    for (int i = 0; i < F; ++i) {
      const Vec3& x = collocation(fundamental[i]);
      for (int a = 0; a < m; ++a) {
        const int g = plan.reflections[a];
        const PanelInfluence f = green_->influence_rankine(fundamental[j], reflect(x, g));
        plan.single[a](i, j) = f.single_layer.real();
        if (j < Fh) plan.dipole[a](i, j) = f.double_layer.real();
        // n_i . grad over g P_j at x_i = (g n_i) . grad over P_j at g x_i.
        if (velocities && i < Fh)
          plan.normal_gradient[a](i, j) = f.gradient.real().dot(reflect(panels[fundamental[i]].normal, g));
      }
    }
}

// The class matrices M_s = sum_g chi_s(g) M(x_i, g P_j) of (2 pi I - D), S
// and, for velocities, (-2 pi I + K), with this frequency's wave parts.
namespace {
struct ClassMatrices {
  std::vector<Eigen::MatrixXcd> lhs, single, source_lhs;
};
}  // namespace

// The class systems with a lid: the hull rows and lid columns as in
// solve_with_lid(), per class; at omega = 0 and infinity the hulls' own
// (fundamental hull panels only).
FirstOrderSolution FirstOrderSolver::solve_symmetric(double omega, const std::vector<double>& headings) const {
  const auto& plan = *symmetry_;
  const bool limit = omega == 0.0 || !std::isfinite(omega);
  const int Fh = plan.hull_size, F = limit ? Fh : plan.size(), m = plan.order();
  const bool velocities = options_.velocities;
  const double K = limit ? 0.0 : omega * omega / environment_.g;
  const auto& panels = geometry_->panels;
  const auto& fundamental = plan.images[0];
  SolveTimings timings;

  auto t0 = Clock::now();
  ClassMatrices M;
  M.lhs.assign(m, Eigen::MatrixXcd::Zero(F, F));
  M.single.assign(m, Eigen::MatrixXcd::Zero(F, Fh));
  M.source_lhs.assign(velocities ? m : 0, Eigen::MatrixXcd::Zero(F, F));
  // Adds reflection a's part of fundamental panel j's influence at x_i.
  const auto add = [&](int i, int j, int a, const PanelInfluence& w) {
    const bool hull_row = i < Fh, hull_column = j < Fh;
    const int g = plan.reflections[a];
    const std::complex<double> single = plan.single[a](i, j) + w.single_layer;
    const std::complex<double> lhs = hull_column ? -(plan.dipole[a](i, j) + w.double_layer) : single;
    std::complex<double> source = 0.0;
    if (velocities)
      source = hull_row ? plan.normal_gradient[a](i, j) +
                              normal_component(w.gradient, reflect(panels[fundamental[i]].normal, g))
                        : K * single;
    for (int c = 0; c < m; ++c) {
      const double chi = character(plan.reflections[c], g) * plan.weight[j];
      if (hull_column) M.single[c](i, j) += chi * single;
      M.lhs[c](i, j) += chi * lhs;
      if (velocities) M.source_lhs[c](i, j) += chi * source;
    }
  };
  // By pairs (G(g x_i, xi_j) = G(g x_j, xi_i)), reflections in the same order for every entry.
  for_each_panel_pair(F, [&](int i, int j) {
    const Vec3 &x_i = collocation(fundamental[i]), &x_j = collocation(fundamental[j]);
    for (int a = 0; a < m; ++a) {
      const int g = plan.reflections[a];
      if (i == j) {
        add(i, i, a, green_->influence_wave(fundamental[i], reflect(x_i, g), omega));
        continue;
      }
      PanelInfluence j_at_i, i_at_j;
      green_->influence_wave_pair(fundamental[i], reflect(x_i, g), fundamental[j], reflect(x_j, g), g, omega,
                                  j_at_i, i_at_j);
      add(i, j, a, j_at_i);
      add(j, i, a, i_at_j);
    }
  });
  for (int c = 0; c < m; ++c) {
    M.lhs[c].diagonal().head(Fh).array() += 2.0 * std::numbers::pi;
    plan.pin_absent(plan.reflections[c], M.lhs[c]);
    if (velocities) {
      M.source_lhs[c].diagonal().head(Fh).array() -= 2.0 * std::numbers::pi;
      M.source_lhs[c].diagonal().tail(F - Fh).array() += 4.0 * std::numbers::pi;
      plan.pin_absent(plan.reflections[c], M.source_lhs[c]);
    }
  }
  timings.assembly = seconds_since(t0);

  // Each class: project q, solve, add its part to the full-mesh values
  // (the potential on the hull panels, sources on hull and lid panels).
  t0 = Clock::now();
  Eigen::MatrixXcd q = normal_velocities(*geometry_, omega, headings, environment_);
  const Eigen::Index source_rows = q.rows() + (F > Fh ? static_cast<Eigen::Index>(lid_panels_.size()) : 0);
  Eigen::MatrixXcd potential = Eigen::MatrixXcd::Zero(q.rows(), q.cols());
  Eigen::MatrixXcd sources = velocities ? Eigen::MatrixXcd::Zero(source_rows, q.cols()) : Eigen::MatrixXcd();
  std::vector<Vec3> points;  // the classes' rows: fundamental hull (and lid) panels
  for (int i = 0; i < F; ++i) points.push_back(collocation(fundamental[static_cast<std::size_t>(i)]));
  for (int c = 0; c < m; ++c) {
    const int s = plan.reflections[c];
    const Eigen::MatrixXcd q_s = plan.project(q, s);
    Eigen::MatrixXcd phi_s = minus_product(M.single[c], q_s);
    plan.zero_absent(s, phi_s);
    M.single[c].resize(0, 0);
    solve_system(M.lhs[c], phi_s, points, options_.linear, timings);
    M.lhs[c].resize(0, 0);
    plan.recombine(phi_s.topRows(Fh), s, potential);
    if (velocities) {
      Eigen::MatrixXcd sigma_s = Eigen::MatrixXcd::Zero(F, q.cols());  // the lid rows' condition is homogeneous
      sigma_s.topRows(Fh) = q_s;
      solve_system(M.source_lhs[c], sigma_s, points, options_.linear, timings);
      M.source_lhs[c].resize(0, 0);
      plan.recombine(sigma_s, s, sources);
    }
  }
  timings.solve = seconds_since(t0) - timings.factorization;
  FirstOrderSolution solution(geometry_, environment_, omega, headings, std::move(potential), std::move(q));
  FirstOrderAccess::set_state(solution, {std::move(sources), velocities ? green_ : nullptr,
                                         velocities ? plan.orbits : nullptr, std::move(timings)});
  return solution;
}

// ------------------------------------------------------------------- lid

const Vec3& FirstOrderSolver::collocation(int i) const {
  const int n = geometry_->panel_count();
  return i < n ? geometry_->panels[i].centroid : lid_panels_[static_cast<std::size_t>(i - n)].centroid;
}

// Rankine parts of the (extended) system, also without a lid (N = n): S at every collocation point (hull
// and lid) from every panel (N x N), D from the hull panels (N x n), and
// for the source formulation n_i . grad S at the hull's centroids from every
// panel (n x N; the lid's rows need S only, solver.hpp).
void FirstOrderSolver::assemble_rankine_lid() {
  const int n = geometry_->panel_count();
  const int N = n + static_cast<int>(lid_panels_.size());
  rankine_single_.resize(N, N);
  rankine_double_.resize(N, n);
  if (options_.velocities) rankine_normal_gradient_.resize(n, N);
  const auto& panels = geometry_->panels;
#pragma omp parallel for schedule(dynamic, 8)
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) {
      const PanelInfluence f = green_->influence_rankine(j, collocation(i));
      rankine_single_(i, j) = f.single_layer.real();
      if (j < n) rankine_double_(i, j) = f.double_layer.real();
      if (options_.velocities && i < n) rankine_normal_gradient_(i, j) = f.gradient.real().dot(panels[i].normal);
    }
}

// The extended systems (solver.hpp) at omega; the hull rows of the
// potential system's solution are the potential, the source system's
// solution holds hull then lid sources. At omega = 0 and infinity there are
// no irregular frequencies, and at infinity G = 1/r - 1/r' vanishes on z = 0
// (the lid columns would be zero): the hull's own systems are solved there.
FirstOrderSolution FirstOrderSolver::solve_with_lid(double omega, const std::vector<double>& headings) const {
  const bool limit = omega == 0.0 || !std::isfinite(omega);
  const int n = geometry_->panel_count();
  const int N = limit ? n : n + static_cast<int>(lid_panels_.size());
  const bool velocities = options_.velocities;
  const auto& panels = geometry_->panels;
  const double K = limit ? 0.0 : omega * omega / environment_.g;  // the free-surface condition's
  SolveTimings timings;

  auto t0 = Clock::now();
  Eigen::MatrixXcd lhs(N, N), single(N, n), source_lhs(velocities ? N : 0, velocities ? N : 0);
  for (auto* m : {&lhs, &single, &source_lhs}) advise_huge_pages(*m);
  const auto set = [&](int i, int j, const PanelInfluence& w) {
    const std::complex<double> s = rankine_single_(i, j) + w.single_layer;
    // Source system: dphi/dn on the hull's rows, 4 pi sigma + K psi on the lid's.
    if (velocities)
      source_lhs(i, j) = i < n ? rankine_normal_gradient_(i, j) + normal_component(w.gradient, panels[i].normal)
                               : K * s;
    if (j >= n) {  // lid sources: + S mu on every row
      lhs(i, j) = s;
      return;
    }
    single(i, j) = s;
    lhs(i, j) = -(rankine_double_(i, j) + w.double_layer);
  };
  for_each_wave_influence(*green_, N, omega, [&](int i) -> const Vec3& { return collocation(i); }, set);
  lhs.diagonal().head(n).array() += 2.0 * std::numbers::pi;  // the jump on the hull's rows only
  if (velocities) {
    source_lhs.diagonal().head(n).array() -= 2.0 * std::numbers::pi;
    source_lhs.diagonal().tail(N - n).array() += 4.0 * std::numbers::pi;
  }
  timings.assembly = seconds_since(t0);

  return factor_and_solve(lhs, single, source_lhs, omega, headings, timings);
}

}  // namespace hydra
