#include "bem/solver.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <numeric>
#include <span>

#include <fmt/format.h>

#include "bem/influence_pairs.hpp"
#include "hydra/error.hpp"

// BLAS (OpenBLAS), Fortran interface with 32-bit integers.
extern "C" {
void zgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const std::complex<double>* alpha, const std::complex<double>* a, const int* lda,
            const std::complex<double>* b, const int* ldb, const std::complex<double>* beta, std::complex<double>* c,
            const int* ldc, std::size_t la, std::size_t lb);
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

// Calls f(i0, i1, j0, j1) once for every pair of square tiles [i0, i1) x
// [j0, j1) of an n x n matrix with i0 >= j0, in parallel: the entries of the
// tile and of its transpose (j0 = i0: the tile itself) belong to one thread,
// within cache-sized column blocks.
constexpr int kTile = 64;
template <class TileFunction>
void for_each_tile_pair(int n, TileFunction&& f) {
  const int tiles = (n + kTile - 1) / kTile;
  std::vector<std::pair<int, int>> blocks;  // (row tile, column tile), row >= column
  for (int I = 0; I < tiles; ++I)
    for (int J = 0; J <= I; ++J) blocks.emplace_back(I, J);
  const int count = static_cast<int>(blocks.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (int b = 0; b < count; ++b) {
    const auto [I, J] = blocks[static_cast<std::size_t>(b)];
    f(I * kTile, std::min(n, (I + 1) * kTile), J * kTile, std::min(n, (J + 1) * kTile));
  }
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
// (fundamental i, j). Without symmetry planes it is the trivial group's: one
// reflection (the identity), one class, every panel its own fundamental.
//
// A panel lying across a plane is its own image there (its stabiliser Stab_j,
// the reflections leaving it in place, has more than the identity): the sum
// over g counts it |Stab_j| times, so its column carries 1 / |Stab_j|, and in
// a class antisymmetric under one of those reflections its value is zero (the
// row and column become the identity's).
struct SymmetryPlan {
  Symmetry planes;
  std::vector<int> reflections;               // the group: masks g within the planes, identity first; also the classes
  std::array<std::vector<int>, 4> images;     // hull fundamentals, then lid fundamentals
  int hull_size = 0;                          // the hulls' fundamental panels (the first of images[g])
  std::vector<double> weight;                 // 1 / |Stab_j|
  std::array<std::vector<bool>, 4> distinct;  // distinct[g][j]: images[g][j] differs from images[h][j], h < g
  std::array<std::vector<bool>, 4> present;   // present[s][j]: class s can be nonzero on panel j
  // Per reflection: S (all x all), D (all x hull) and n_i . grad S (hull x all).
  std::vector<Eigen::MatrixXd> single, dipole, normal_gradient;
  std::shared_ptr<const PanelOrbits> orbits;  // the same orbits for the solutions' panel_flow()
  int size() const { return static_cast<int>(images[0].size()); }
  int order() const { return static_cast<int>(reflections.size()); }
  // A group of one: the class values are the full problem's (project() and
  // recombine() copy, the class sums have one term, solver.cpp's accumulate).
  bool trivial() const { return order() == 1; }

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
    if (trivial()) return v;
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
    if (trivial()) {
      v.topRows(part.rows()) = part;
      return;
    }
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

// The trivial group's plan: n hull panels, then `lid` lid panels, each its own
// fundamental; no orbits (panel_flow() evaluates at every centroid).
std::shared_ptr<SymmetryPlan> make_trivial_plan(int n, int lid) {
  auto plan = std::make_shared<SymmetryPlan>();
  plan->reflections = {0};
  plan->images[0].resize(static_cast<std::size_t>(n + lid));
  std::iota(plan->images[0].begin(), plan->images[0].end(), 0);
  plan->hull_size = n;
  plan->classify_orbits();
  return plan;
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

// One system's matrices per symmetry class (solver.cpp, assemble()).
struct ClassMatrices {
  std::vector<Eigen::MatrixXcd> lhs, single, source_lhs;
};

// Rows [i0, i1) and columns [j0, j1) of the class matrices, i0 >= j0.
struct TileRange {
  int i0, i1, j0, j1;
};

// Core-owned storage of one wave block of at most kTile x kTile entries (the
// kernel writes into views of its top-left corner), with the entries the
// core fills itself (skip, column by column).
struct WaveTile {
  Eigen::MatrixXcd single, dipole, gradient_x, gradient_y, gradient_z;
  std::unique_ptr<bool[]> skip = std::make_unique<bool[]>(kTile * kTile);
  int rows = 0, cols = 0;

  explicit WaveTile(bool gradient)
      : single(kTile, kTile),
        dipole(kTile, kTile),
        gradient_x(gradient ? kTile : 0, gradient ? kTile : 0),
        gradient_y(gradient_x.rows(), gradient_x.cols()),
        gradient_z(gradient_x.rows(), gradient_x.cols()) {}

  void start(int r, int c) {
    rows = r, cols = c;
    std::fill(skip.get(), skip.get() + r * c, false);
  }
  std::span<const bool> skipped() const { return {skip.get(), static_cast<std::size_t>(rows * cols)}; }
  WaveBlock views() {
    const auto corner = [&](Eigen::MatrixXcd& m) -> WaveBlock::View {
      return m.size() == 0 ? WaveBlock::View(m) : WaveBlock::View(m.topLeftCorner(rows, cols));
    };
    return {corner(single), corner(dipole), corner(gradient_x), corner(gradient_y), corner(gradient_z)};
  }
  void set(int r, int c, const PanelInfluence& f) {
    skip[static_cast<std::size_t>(r + c * rows)] = true;
    single(r, c) = f.single_layer;
    dipole(r, c) = f.double_layer;
    if (gradient_x.size() == 0) return;
    gradient_x(r, c) = f.gradient.x(), gradient_y(r, c) = f.gradient.y(), gradient_z(r, c) = f.gradient.z();
  }
  PanelInfluence entry(int r, int c) const {
    PanelInfluence f{single(r, c), dipole(r, c), Eigen::Vector3cd::Zero()};
    if (gradient_x.size() != 0) f.gradient = Eigen::Vector3cd(gradient_x(r, c), gradient_y(r, c), gradient_z(r, c));
    return f;
  }
};

Symmetry common_symmetry(const std::vector<SolverBody>& bodies) {
  Symmetry s{true, true};
  for (const auto& b : bodies) {
    s.x_plane = s.x_plane && b.mesh.symmetry().x_plane;
    s.y_plane = s.y_plane && b.mesh.symmetry().y_plane;
  }
  if (bodies.empty()) s = Symmetry{};
  return s;
}

namespace {

// The planes the solver reduces by: those every body has (common_symmetry)
// about which the kernel's G is symmetric too.
Symmetry usable_planes(const std::vector<SolverBody>& bodies, const KernelProperties& kernel) {
  Symmetry s = common_symmetry(bodies);
  s.x_plane = s.x_plane && kernel.fore_aft_symmetric;
  s.y_plane = s.y_plane && kernel.port_starboard_symmetric;
  return s;
}

// Hull panels then every body's lid panels: the list the Green function is bound to.
std::vector<Panel> bound_panels(const BemGeometry& geometry, const std::vector<SolverBody>& bodies) {
  std::vector<Panel> all = geometry.panels;
  for (const auto& b : bodies) all.insert(all.end(), b.lid.panels().begin(), b.lid.panels().end());
  return all;
}

// The class matrices of a group of `count` reflections (count may be 0: none
// wanted): zero-filled where the class sums add several terms; in a group of
// one (the full problem) each entry is assigned its one term, and the
// matrices are left unfilled, with the kernel's advice for their pages.
std::vector<Eigen::MatrixXcd> class_matrices(int count, bool one_term, int rows, int cols) {
  std::vector<Eigen::MatrixXcd> m;
  for (int c = 0; c < count; ++c) {
    if (!one_term) {
      m.push_back(Eigen::MatrixXcd::Zero(rows, cols));
      continue;
    }
    m.emplace_back(rows, cols);
    advise_huge_pages(m.back());
  }
  return m;
}

}  // namespace

std::shared_ptr<const GreenKernel> bind_kernel(std::shared_ptr<const GreenFunction> green,
                                               const std::vector<Panel>& panels, const Environment& environment) {
  auto kernel = green->bind(panels, environment);
  if (!kernel) throw Error("green function: bind() returned no kernel");
  // The pair is destroyed second member first: the kernel before the plugin
  // object that keeps its library loaded.
  using Owner = std::pair<std::shared_ptr<const GreenFunction>, std::shared_ptr<const GreenKernel>>;
  auto owner = std::make_shared<Owner>(std::move(green), std::move(kernel));
  return {owner, owner->second.get()};
}

Symmetry FirstOrderSolver::symmetry() const { return plan_->trivial() ? Symmetry{} : plan_->planes; }

FirstOrderSolver::FirstOrderSolver(const std::vector<SolverBody>& bodies, const Environment& environment,
                                   std::shared_ptr<const GreenFunction> green, SolverOptions options)
    : geometry_(make_geometry(bodies)),
      environment_(environment),
      green_(std::move(green)),
      options_(options),
      bound_(bound_panels(*geometry_, bodies)) {
  // The run has validated the Green function before any work (run/prepare.hpp);
  // a solver made otherwise refuses here, as it would.
  if (const auto refusals = green_->validate(environment_, bound_, {}); !refusals.empty())
    throw InputError("green function: " + refusals.front());
  kernel_ = bind_kernel(green_, bound_, environment_);
  bound_shared_ = std::make_shared<const std::vector<Panel>>(bound_);
  const Symmetry planes = usable_planes(bodies, kernel_->properties());
  const int n = geometry_->panel_count(), lids = static_cast<int>(bound_.size()) - n;
  plan_ = options_.symmetry && reflection_mask(planes) != 0 ? make_symmetry_plan(bodies, planes)
                                                            : make_trivial_plan(n, lids);
  assemble_rankine();
}

const Vec3& FirstOrderSolver::collocation(int k) const { return bound_[static_cast<std::size_t>(k)].centroid; }
const Vec3& FirstOrderSolver::normal(int k) const { return bound_[static_cast<std::size_t>(k)].normal; }

// Per reflection g of the plan: g x_i for every fundamental panel i, the
// field points of the blocks the kernel fills.
std::vector<std::vector<Vec3>> FirstOrderSolver::reflected_collocation() const {
  const auto& plan = *plan_;
  std::vector<std::vector<Vec3>> points(static_cast<std::size_t>(plan.order()));
  for (int a = 0; a < plan.order(); ++a)
    for (int f : plan.images[0]) points[a].push_back(reflect(collocation(f), plan.reflections[a]));
  return points;
}

// Rankine parts of the (reduced) problem: the influence of fundamental panel
// j at g x_i for each reflection g. The Rankine terms (1/r and its
// free-surface and sea-bed images) depend on horizontal distance and depths
// only, so they are invariant under the reflection like G. With a lid, its
// fundamental panels follow the hulls' (F = hull + lid fundamentals), with
// the blocks of the extended systems (solver.hpp): S at every collocation
// point from every panel (F x F), D from the hull panels (F x Fh) and, for
// the source formulation, n_i . grad S at the hull's (Fh x F; the lid's rows
// need S only). The kernel writes them into the plan's matrices by columns.
void FirstOrderSolver::assemble_rankine() {
  const auto t0 = Clock::now();
  auto& plan = *plan_;
  const int F = plan.size(), Fh = plan.hull_size, m = plan.order();
  plan.single.assign(m, Eigen::MatrixXd(F, F));
  plan.dipole.assign(m, Eigen::MatrixXd(F, Fh));
  plan.normal_gradient.assign(options_.velocities ? m : 0, Eigen::MatrixXd(Fh, F));
  const auto points = reflected_collocation();
  // Chunks of columns, hull and lid apart (a lid column has no D).
  constexpr int kColumns = 8;
  const int hull_chunks = (Fh + kColumns - 1) / kColumns, chunks = hull_chunks + (F - Fh + kColumns - 1) / kColumns;
#pragma omp parallel for schedule(dynamic, 1)
  for (int k = 0; k < chunks; ++k) {
    const int j0 = k < hull_chunks ? k * kColumns : Fh + (k - hull_chunks) * kColumns;
    const int j1 = std::min(k < hull_chunks ? Fh : F, j0 + kColumns);
    for (int a = 0; a < m; ++a) rankine_columns(a, j0, j1, points[static_cast<std::size_t>(a)]);
  }
  rankine_seconds_ = seconds_since(t0);
}

// Reflection a's Rankine parts of fundamental panels [j0, j1), all hull or
// all lid, at g x_i: the hull's rows (with their normal gradients), then the
// lid's.
void FirstOrderSolver::rankine_columns(int a, int j0, int j1, const std::vector<Vec3>& points) {
  auto& plan = *plan_;
  const int F = plan.size(), Fh = plan.hull_size, cols = j1 - j0, g = plan.reflections[a];
  const bool hull_columns = j0 < Fh, velocities = options_.velocities;
  const std::span<const int> panels(plan.images[0].data() + j0, static_cast<std::size_t>(cols));
  const std::span<const Vec3> x(points);
  using View = RankineBlock::View;
  Eigen::MatrixXd none, gradient[3];
  for (auto& c : gradient) c.resize(velocities ? Fh : 0, velocities ? cols : 0);
  const auto dipole = [&](int i0, int rows) {
    return hull_columns ? View(plan.dipole[a].block(i0, j0, rows, cols)) : View(none);
  };
  RankineBlock hull{plan.single[a].block(0, j0, Fh, cols), dipole(0, Fh), gradient[0], gradient[1], gradient[2]};
  kernel_->rankine_block({panels, x.first(static_cast<std::size_t>(Fh))}, hull);
  if (F > Fh) {
    RankineBlock lid{plan.single[a].block(Fh, j0, F - Fh, cols), dipole(Fh, F - Fh), none, none, none};
    kernel_->rankine_block({panels, x.subspan(static_cast<std::size_t>(Fh))}, lid);
  }
  if (!velocities) return;
  // n_i . grad over g P_j at x_i = (g n_i) . grad over P_j at g x_i.
  for (int c = 0; c < cols; ++c)
    for (int i = 0; i < Fh; ++i) {
      const Eigen::Vector3cd grad(gradient[0](i, c), gradient[1](i, c), gradient[2](i, c));
      plan.normal_gradient[a](i, j0 + c) = grad.real().dot(reflect(normal(plan.images[0][i]), g));
    }
}

// Reflection a's wave parts on the tile pair [i0, i1) x [j0, j1) (i0 >= j0):
// `lower` gets fundamental panel j's at g x_i (rows i, columns j), `upper`
// panel i's at g x_j (rows j, columns i; where the tiles are one, i0 = j0,
// `lower` holds both). Pairs the kernel integrates by their centroids take
// both entries from one kernel value (influence_pairs.hpp), the kernel fills
// the rest.
void FirstOrderSolver::wave_tiles(int a, const TileRange& t, const std::vector<Vec3>& points,
                                  const WaveFrequency& frequency, WaveTile& lower, WaveTile& upper) const {
  const auto& plan = *plan_;
  const auto& fundamental = plan.images[0];
  const int g = plan.reflections[a];
  const bool one_tile = t.i0 == t.j0, reciprocal = kernel_->properties().reciprocal;
  lower.start(t.i1 - t.i0, t.j1 - t.j0);
  if (!one_tile) upper.start(t.j1 - t.j0, t.i1 - t.i0);
  WaveTile& transposed = one_tile ? lower : upper;
  for (int j = t.j0; j < t.j1; ++j)
    for (int i = std::max(t.i0, j + 1); i < t.i1; ++i) {
      const PairSide side_i{fundamental[i], points[i], normal(fundamental[i])};
      const PairSide side_j{fundamental[j], points[j], normal(fundamental[j])};
      PanelInfluence j_at_i, i_at_j;
      if (!centroid_pair(*kernel_, reciprocal, side_i, side_j, g, frequency, j_at_i, i_at_j)) continue;
      lower.set(i - t.i0, j - t.j0, j_at_i);
      transposed.set(j - t.j0, i - t.i0, i_at_j);
    }
  const std::span<const int> panels(fundamental);
  const std::span<const Vec3> x(points);
  const auto range = [](int from, int to) {
    return std::pair{static_cast<std::size_t>(from), static_cast<std::size_t>(to - from)};
  };
  const auto [i_first, i_count] = range(t.i0, t.i1);
  const auto [j_first, j_count] = range(t.j0, t.j1);
  WaveBlock lower_views = lower.views();
  kernel_->wave_block({panels.subspan(j_first, j_count), x.subspan(i_first, i_count), lower.skipped()}, frequency,
                      lower_views);
  if (one_tile) return;
  WaveBlock upper_views = upper.views();
  kernel_->wave_block({panels.subspan(i_first, i_count), x.subspan(j_first, j_count), upper.skipped()}, frequency,
                      upper_views);
}

// The class matrices M_s = sum_g chi_s(g) w_j M(g x_i, P_j) of (2 pi I - D),
// S and, for velocities, (-2 pi I + K) with this frequency's wave parts, on
// the first F fundamental panels (hull, then lid: the hull rows and lid
// columns of the extended systems, solver.hpp), with the jumps and the
// absent panels pinned.
ClassMatrices FirstOrderSolver::assemble(double omega, int F) const {
  const auto& plan = *plan_;
  const int Fh = plan.hull_size, m = plan.order();
  const bool velocities = options_.velocities, one_term = plan.trivial();
  const bool limit = omega == 0.0 || !std::isfinite(omega);
  const double K = limit ? 0.0 : omega * omega / environment_.g;  // the free-surface condition's
  const auto& fundamental = plan.images[0];
  ClassMatrices M{class_matrices(m, one_term, F, F), class_matrices(m, one_term, F, Fh),
                  class_matrices(velocities ? m : 0, one_term, F, F)};
  const auto accumulate = [one_term](std::complex<double>& entry, const std::complex<double>& term) {
    if (one_term)
      entry = term;
    else
      entry += term;
  };
  // Adds reflection a's part of fundamental panel j's influence at x_i.
  const auto add = [&](int i, int j, int a, const PanelInfluence& w) {
    const bool hull_row = i < Fh, hull_column = j < Fh;
    const int g = plan.reflections[a];
    const std::complex<double> single = plan.single[a](i, j) + w.single_layer;
    const std::complex<double> lhs = hull_column ? -(plan.dipole[a](i, j) + w.double_layer) : single;
    std::complex<double> source = 0.0;
    // Source system: dphi/dn on the hull's rows, 4 pi sigma + K psi on the lid's.
    if (velocities)
      source = hull_row
                   ? plan.normal_gradient[a](i, j) + normal_component(w.gradient, reflect(normal(fundamental[i]), g))
                   : K * single;
    for (int c = 0; c < m; ++c) {
      const double chi = character(plan.reflections[c], g) * plan.weight[j];
      if (hull_column) accumulate(M.single[c](i, j), chi * single);
      accumulate(M.lhs[c](i, j), chi * lhs);
      if (velocities) accumulate(M.source_lhs[c](i, j), chi * source);
    }
  };
  const auto points = reflected_collocation();
  const WaveFrequency frequency(omega);
  // Reflections in the same order for every entry.
  for_each_tile_pair(F, [&](int i0, int i1, int j0, int j1) {
    const TileRange t{i0, i1, j0, j1};
    WaveTile lower(velocities), upper(velocities);
    for (int a = 0; a < m; ++a) {
      wave_tiles(a, t, points[static_cast<std::size_t>(a)], frequency, lower, upper);
      for (int j = j0; j < j1; ++j)
        for (int i = i0; i < i1; ++i) {
          add(i, j, a, lower.entry(i - i0, j - j0));
          if (i0 != j0) add(j, i, a, upper.entry(j - j0, i - i0));
        }
    }
  });
  for (int c = 0; c < m; ++c) {
    M.lhs[c].diagonal().head(Fh).array() += 2.0 * std::numbers::pi;  // the jump on the hull's rows only
    plan.pin_absent(plan.reflections[c], M.lhs[c]);
    if (velocities) {
      M.source_lhs[c].diagonal().head(Fh).array() -= 2.0 * std::numbers::pi;
      M.source_lhs[c].diagonal().tail(F - Fh).array() += 4.0 * std::numbers::pi;
      plan.pin_absent(plan.reflections[c], M.source_lhs[c]);
    }
  }
  return M;
}

// At omega = 0 and infinity there are no irregular frequencies, and at
// infinity G = 1/r - 1/r' vanishes on z = 0 (the lid columns would be zero):
// the hulls' own systems are solved there (fundamental hull panels only).
FirstOrderSolution FirstOrderSolver::solve(double omega, const std::vector<double>& headings_rad) const {
  if (const auto refusals = green_->validate(environment_, {}, {omega}); !refusals.empty())
    throw InputError("green function: " + refusals.front());
  const bool limit = omega == 0.0 || !std::isfinite(omega);
  const std::vector<double> headings = limit ? std::vector<double>{} : headings_rad;
  const int F = limit ? plan_->hull_size : plan_->size();
  SolveTimings timings;
  const auto t0 = Clock::now();
  ClassMatrices M = assemble(omega, F);
  timings.assembly = seconds_since(t0);
  return solve_classes(omega, headings, M, std::move(timings));
}

// Each class: project q, solve, add its part to the full-mesh values (the
// potential on the hull panels, sources on hull and lid panels). The
// right-hand sides are -S q: radiation (generalised normals) and diffraction
// (-dphi_I/dn); the lid rows' condition of the source system is homogeneous.
FirstOrderSolution FirstOrderSolver::solve_classes(double omega, const std::vector<double>& headings, ClassMatrices& M,
                                                   SolveTimings timings) const {
  const auto& plan = *plan_;
  const int Fh = plan.hull_size, F = static_cast<int>(M.lhs.front().rows()), m = plan.order();
  const bool velocities = options_.velocities;
  const auto t0 = Clock::now();
  Eigen::MatrixXcd q = normal_velocities(*geometry_, omega, headings, environment_);
  const auto lid_panels = static_cast<Eigen::Index>(bound_.size()) - q.rows();
  const Eigen::Index source_rows = q.rows() + (F > Fh ? lid_panels : 0);  // hull, then lid panels
  Eigen::MatrixXcd potential = Eigen::MatrixXcd::Zero(q.rows(), q.cols());
  Eigen::MatrixXcd sources = velocities ? Eigen::MatrixXcd::Zero(source_rows, q.cols()) : Eigen::MatrixXcd();
  std::vector<Vec3> points;  // the classes' rows: fundamental hull (and lid) panels
  for (int i = 0; i < F; ++i) points.push_back(collocation(plan.images[0][static_cast<std::size_t>(i)]));
  for (int c = 0; c < m; ++c) {
    const int s = plan.reflections[c];
    const Eigen::MatrixXcd q_s = plan.project(q, s);
    Eigen::MatrixXcd phi_s = minus_product(M.single[c], q_s);
    plan.zero_absent(s, phi_s);
    M.single[c].resize(0, 0);  // release before the factorisation needs its workspace
    solve_system(M.lhs[c], phi_s, points, options_.linear, timings);
    M.lhs[c].resize(0, 0);
    plan.recombine(phi_s.topRows(Fh), s, potential);
    if (velocities) {
      Eigen::MatrixXcd sigma_s = Eigen::MatrixXcd::Zero(F, q.cols());
      sigma_s.topRows(Fh) = q_s;
      solve_system(M.source_lhs[c], sigma_s, points, options_.linear, timings);
      M.source_lhs[c].resize(0, 0);
      plan.recombine(sigma_s, s, sources);
    }
  }
  timings.solve = seconds_since(t0) - timings.factorization;
  FirstOrderSolution solution(geometry_, environment_, omega, headings, std::move(potential), std::move(q));
  FirstOrderAccess::set_state(solution,
                              {std::move(sources), velocities ? kernel_ : nullptr, velocities ? plan.orbits : nullptr,
                               std::move(timings), velocities ? bound_shared_ : nullptr});
  return solution;
}

}  // namespace hydra
