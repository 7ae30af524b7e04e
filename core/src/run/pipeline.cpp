#include "run/pipeline.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <ctime>
#include <exception>
#include <fstream>
#include <map>
#include <mutex>
#include <numbers>
#include <optional>
#include <thread>
#include <tuple>

#include <fmt/format.h>
#include <omp.h>

#include <spdlog/spdlog.h>

#include "bem/lid.hpp"
#include "bem/motions.hpp"
#include "bem/solver.hpp"
#include "run/checkpoint.hpp"
#include "hydra/drift/drift_method.hpp"
#include "hydra/dofs.hpp"
#include "hydra/error.hpp"
#include "hydra/hydrostatics/hydrostatics.hpp"
#include "hydra/io/mesh_io.hpp"
#include "hydra/io/result_io.hpp"
#include "mesh/checks.hpp"
#include "util/interrupt.hpp"
#include "hydra/version.hpp"

namespace fs = std::filesystem;

// OpenBLAS's thread count is process-wide (not per calling thread).
extern "C" {
void openblas_set_num_threads(int threads);
int openblas_get_num_threads(void);
}

namespace hydra {

std::string symmetry_name(const Symmetry& s);

namespace {

// The panels of `mesh` lying in the free surface z = 0 (every vertex within
// `tolerance`): an interior lid, as WAMIT's low-order GDFs for IRR = 1 carry
// after the hull (manual 10.3). Returns them; `mesh` keeps the others.
Mesh split_free_surface_panels(Mesh& mesh, double tolerance) {
  std::vector<std::array<Vec3, 4>> hull, lid;
  std::vector<int> hull_lines, lid_lines;
  for (const Panel& p : mesh.panels()) {
    bool on_surface = true;
    for (int k = 0; k < p.vertex_count; ++k) on_surface = on_surface && std::abs(p.vertices[k].z()) <= tolerance;
    std::array<Vec3, 4> q = p.vertices;
    for (int k = p.vertex_count; k < 4; ++k) q[k] = p.vertices[p.vertex_count - 1];
    (on_surface ? lid : hull).push_back(q);
    (on_surface ? lid_lines : hull_lines).push_back(p.source_line);
  }
  const auto part = [&](const std::vector<std::array<Vec3, 4>>& quads, const std::vector<int>& lines) {
    Mesh m = Mesh::from_quads(quads, lines);
    m.set_stored_symmetry(mesh.stored_symmetry());
    m.set_symmetry(mesh.symmetry());
    m.set_length_scale(mesh.length_scale());
    m.set_source(mesh.source());
    return m;
  };
  if (lid.empty()) return Mesh{};
  Mesh lid_mesh = part(lid, lid_lines);
  mesh = part(hull, hull_lines);
  return lid_mesh;
}

}  // namespace

Mesh load_body_mesh(const BodyConfig& body, const PluginRegistry& registry, Mesh* file_lid) {
  Mesh mesh;
  if (body.mesh.generator.empty()) {
    mesh = registry.create_as<MeshReader>(registry.mesh_format(body.mesh.format), ParamSet{})->read(body.mesh.file);
  } else {
    try {
      const auto generator = registry.create_as<MeshGenerator>(registry.generator(body.mesh.generator), ParamSet{});
      mesh = generator->generate(body.mesh.generator_params);
    } catch (const InputError& e) {
      // A generator knows its parameters, not where the config set them.
      if (!e.where().empty()) throw;
      throw InputError(body.mesh.where, std::string("bodies: ") + e.what());
    }
  }
  if (mesh.source().empty())
    mesh.set_source(body.mesh.generator.empty() ? body.mesh.file.string() : "generator " + body.mesh.generator);
  check_coordinates(mesh);  // before its size sets the tolerance of z = 0 below
  // Panels on z = 0 solved as hull panels would give wrong results without a
  // word: they are the lid if the body asks for one, an error otherwise.
  Mesh surface = split_free_surface_panels(mesh, 1e-6 * mesh.characteristic_length());
  if (surface.size() > 0) {
    const int line = surface.panels()[0].source_line;
    if (!body.lid || !body.lid_mesh.file.empty())
      throw InputError(SourceLocation{mesh.source(), line},
                       fmt::format("body '{}': {} panels lie on the free surface z = 0, an interior lid as WAMIT IRR = 1 "
                                   "meshes have; set 'lid: true' (without a lid file) to use them as the body's lid, "
                                   "or remove them from the mesh", body.name, surface.size()));
    if (mesh.size() == 0)
      throw InputError(SourceLocation{mesh.source(), line},
                       fmt::format("body '{}': every panel lies on z = 0; the mesh must describe the wetted hull", body.name));
    spdlog::info("body '{}': the {} panels of {} on z = 0 are its lid (WAMIT IRR = 1 layout)", body.name,
                 surface.size(), mesh.source());
    if (file_lid) *file_lid = surface.reflected();
  }
  // Checks run on the stored panels so that errors point at lines of the file.
  for (const auto& w : check_mesh(mesh)) spdlog::warn("{}", w);
  Mesh full = mesh.reflected();
  // The config's planes add to a half mesh's; either way the full body must
  // have them, checked here so that the error names the body before any work.
  const Symmetry planes{full.symmetry().x_plane || body.symmetry.x_plane,
                        full.symmetry().y_plane || body.symmetry.y_plane};
  full.set_symmetry(planes);
  if (reflection_mask(planes) != 0) {
    SymmetryImages images;
    const std::string defect = match_symmetry_images(full, planes, 1e-6 * full.characteristic_length(), images);
    if (!defect.empty())
      throw InputError(body.symmetry_where, fmt::format("body '{}': the mesh {} is not symmetric about {}: {}",
                                                        body.name, full.source(), symmetry_name(planes), defect));
  }
  return full;
}

// The solver's symmetry classes take the lid's panels with the hull's: a lid
// read from a file must have the hull's planes too (the automatic lid has
// them by construction, lid.hpp).
void check_lid_symmetry(const BodyConfig& body, const Mesh& lid, const Mesh& hull) {
  if (reflection_mask(hull.symmetry()) == 0) return;
  SymmetryImages images;
  const std::string defect = match_symmetry_images(lid, hull.symmetry(), 1e-6 * hull.characteristic_length(), images);
  if (!defect.empty())
    throw InputError(SourceLocation{lid.source()},
                     fmt::format("body '{}': the lid is not symmetric about {} like the hull: {}; give a symmetric lid "
                                 "(a half or quarter lid with ISX/ISY is reflected)", body.name,
                                 symmetry_name(hull.symmetry()), defect));
}

// The body's lid (config `lid`): built from the waterline of the full mesh,
// or read (a half lid reflected like a half hull) and checked against it.
Mesh load_lid(const BodyConfig& body, const Mesh& hull, Mesh file_lid, const PluginRegistry& registry) {
  if (!body.lid) return Mesh{};
  try {
    if (file_lid.size() > 0) {  // the lid panels of the hull's file
      check_lid(file_lid, hull, body.name);
      check_lid_symmetry(body, file_lid, hull);
      return file_lid;
    }
    if (body.lid_mesh.file.empty()) return make_lid(hull, body.name);
    auto reader = registry.create_as<MeshReader>(registry.mesh_format(body.lid_mesh.format), ParamSet{});
    Mesh lid = reader->read(body.lid_mesh.file).reflected();
    if (lid.source().empty()) lid.set_source(body.lid_mesh.file.string());
    check_lid(lid, hull, body.name);
    check_lid_symmetry(body, lid, hull);
    return lid;
  } catch (const InputError& e) {
    if (!e.where().empty() && !body.lid_mesh.file.empty()) throw;
    throw InputError(body.lid_where, e.what());
  }
}

std::string symmetry_name(const Symmetry& s) {
  if (s.x_plane && s.y_plane) return "x = 0 and y = 0";
  if (s.x_plane) return "x = 0";
  return s.y_plane ? "y = 0" : "no plane";
}

namespace {

// Physical sanity of a body that is not fixed: warn, never silently accept.
void check_equilibrium(const BodyConfig& body, const Hydrostatics& h, const Environment& env) {
  if (body.fixed || !body.mass) return;
  const double displaced = env.rho * h.volume;
  if (std::abs(body.mass->mass - displaced) > 0.01 * displaced)
    spdlog::warn("body '{}': mass {:.6g} kg differs from the displaced mass rho V = {:.6g} kg by {:.2f}%: "
                 "the body is not in hydrostatic equilibrium", body.name, body.mass->mass, displaced,
                 100.0 * (body.mass->mass - displaced) / displaced);
  const double lever = std::hypot(body.mass->cog.x() - h.cob.x(), body.mass->cog.y() - h.cob.y());
  if (lever > 1e-3 * std::sqrt(h.waterplane_area))
    spdlog::warn("body '{}': CoG and centre of buoyancy are {:.3g} m apart horizontally: the body is not in "
                 "equilibrium (static heel or trim)", body.name, lever);
  if (h.volume_spread() > 1e-3)
    spdlog::warn("body '{}': the three volume estimates differ by {:.2f}% ({:.6g}, {:.6g}, {:.6g} m^3): the "
                 "mesh may be open at the waterline or have inconsistently oriented panels", body.name,
                 100.0 * h.volume_spread(), h.volume_estimates.x(), h.volume_estimates.y(), h.volume_estimates.z());
}

void check_depth(const BodyConfig& body, const Mesh& mesh, const Environment& env) {
  if (env.deep()) return;
  for (const auto& p : mesh.panels())
    for (int k = 0; k < p.vertex_count; ++k)
      if (p.vertices[k].z() < -env.depth * (1.0 + 1e-9)) {
        // A generated panel has no line: the config's mesh entry is the place.
        const bool generated = p.source_line == 0 && !body.mesh.generator.empty();
        throw InputError(generated ? body.mesh.where : SourceLocation{mesh.source(), p.source_line},
                         fmt::format("{}body '{}' reaches z = {:.6g} m, below the sea bed at z = -{} m; "
                                     "increase environment.depth or fix the mesh",
                                     generated ? mesh.source() + ": " : "", body.name, p.vertices[k].z(), env.depth));
      }
}

BodyResults body_hydrostatics(const BodyConfig& body, const Mesh& mesh, const Environment& env) {
  BodyResults r;
  r.name = body.name;
  r.fixed = body.fixed;
  const MassProperties mass = body.mass.value_or(MassProperties{});
  const Vec3 reference = body.reference_point.value_or(body.mass ? body.mass->cog : Vec3::Zero());
  r.hydrostatics = compute_hydrostatics(mesh, mass, env.rho, env.g, reference);
  spdlog::info("body '{}': {} panels, volume {:.6g} m^3 (estimates differ by {:.2e}), waterplane area {:.6g} m^2",
               body.name, mesh.size(), r.hydrostatics.volume, r.hydrostatics.volume_spread(),
               r.hydrostatics.waterplane_area);
  check_equilibrium(body, r.hydrostatics, env);
  return r;
}

// The writers write into OUTDIR/.hydra-writing, and each file is renamed
// into OUTDIR once all are written: an interruption leaves the previous
// complete files, never a half-written one.
void write_outputs(const RunResults& results, const RunConfig& config, const PluginRegistry& registry) {
  const fs::path dir = config.outputs.directory, staging = dir / ".hydra-writing";
  std::error_code ec;
  fs::remove_all(staging, ec);  // left by a run killed while writing
  fs::create_directories(staging, ec);
  if (ec)
    throw InputError(SourceLocation{dir.string()},
                     fmt::format("cannot create the output directory ({}); choose a writable outputs.directory",
                                 ec.message()));
  for (std::size_t i = 0; i < config.outputs.formats.size(); ++i) {
    const std::string& format = config.outputs.formats[i];
    const LoadedPlugin& plugin = registry.result_format(format);
    const ParamSet params = i < config.outputs.format_params.size() ? config.outputs.format_params[i]
                                                                    : ParamSet::defaults(plugin.descriptor.params);
    registry.create_as<ResultWriter>(plugin, params)->write(results, staging);
  }
  std::vector<fs::path> written;  // listed first: renaming while listing may skip files
  for (const auto& e : fs::recursive_directory_iterator(staging))
    if (e.is_regular_file()) written.push_back(e.path());
  for (const fs::path& file : written) {
    const fs::path target = dir / fs::relative(file, staging);
    fs::create_directories(target.parent_path());
    fs::rename(file, target);
  }
  fs::remove_all(staging);
  spdlog::info("results written to {}", dir.string());
}

FrequencyResults frequency_results(const std::string& green, const FirstOrderSolution& solution,
                                   const std::vector<BodyDynamics>& dynamics) {
  FrequencyResults f;
  f.green = green;
  f.omega = solution.omega();
  f.added_mass = solution.added_mass();
  f.damping = solution.damping();
  f.froude_krylov = solution.froude_krylov();
  f.diffraction = solution.diffraction_force();
  f.excitation = f.froude_krylov + f.diffraction;
  f.rao = solve_motions(f.omega, dynamics, f.added_mass, f.damping, f.excitation);
  return f;
}

// The panel pressures of PanelPressures: radiation per unit motion amplitude
// (i omega times the pressure per unit velocity), diffraction with the
// incident wave added.
PanelPressures panel_pressures(const std::string& green, const FirstOrderSolution& solution) {
  const Eigen::MatrixXcd per_problem = solution.panel_pressure();
  const std::complex<double> i_omega(0.0, solution.omega());
  const std::complex<double> incident_factor(0.0, -solution.omega() * solution.environment().rho);
  PanelPressures p;
  p.green = green;
  p.omega = solution.omega();
  p.radiation = i_omega * per_problem.leftCols(solution.radiation_count());
  p.diffraction = per_problem.rightCols(static_cast<Eigen::Index>(solution.headings().size())) +
                  incident_factor * solution.incident_potential();
  return p;
}

// Whether a writer chosen in outputs.formats reads RunResults::panel_fields
// (a default format whose plugin is missing fails when the outputs are written).
bool writers_need_panel_fields(const RunConfig& config, const PluginRegistry& registry) {
  for (const auto& format : config.outputs.formats) {
    try {
      if (std::get<ResultWriterSpec>(registry.result_format(format).descriptor.spec).needs_panel_fields) return true;
    } catch (const InputError&) {
    }
  }
  return false;
}

// Kochin function of the total disturbance at `directions` equally spaced
// angles, for every heading (directions x headings).
Eigen::MatrixXcd total_kochin(const FirstOrderSolution& solution, const Eigen::MatrixXcd& rao, int directions) {
  std::vector<double> thetas;
  for (int d = 0; d < directions; ++d) thetas.push_back(2.0 * std::numbers::pi * d / directions);
  Eigen::MatrixXcd per_problem(directions, solution.problem_count());
  for (int p = 0; p < solution.problem_count(); ++p) per_problem.col(p) = solution.kochin(p, thetas);
  Eigen::MatrixXcd H(directions, rao.cols());
  for (Eigen::Index h = 0; h < rao.cols(); ++h)
    H.col(h) = per_problem * solution.total_weights(rao, static_cast<int>(h));
  return H;
}

// The configured Green functions, each checked to serve the environment at
// every frequency: refused with the config's location before any work is done.
std::vector<std::shared_ptr<GreenFunction>> checked_greens(const RunConfig& config, const PluginRegistry& registry) {
  std::vector<std::shared_ptr<GreenFunction>> greens;
  for (const auto& choice : config.greens) {
    greens.push_back(registry.create_as<GreenFunction>(registry.get(choice.plugin, PluginKind::green), choice.params));
    std::string reason;
    if (!greens.back()->supports(config.environment, reason)) throw InputError(choice.where, reason);
    for (double omega : config.omegas)
      if (!greens.back()->supports_frequency(config.environment, omega, reason))
        throw InputError(choice.where, reason);
  }
  return greens;
}


// Which symmetry planes the solver uses, and those of single bodies it cannot
// (a plane is used only when every body has it).
void log_symmetry(const std::vector<SolverBody>& bodies, const Symmetry& used) {
  if (reflection_mask(used) != 0)
    spdlog::info("symmetry about {}: {} problems of a {} of the size per problem", symmetry_name(used),
                 used.x_plane && used.y_plane ? 4 : 2, used.x_plane && used.y_plane ? "quarter" : "half");
  for (const auto& b : bodies) {
    const Symmetry s = b.mesh.symmetry();
    if ((s.x_plane && !used.x_plane) || (s.y_plane && !used.y_plane))
      spdlog::info("body '{}' is symmetric about {}, but not every body is: the full problem is solved for "
                   "that plane", b.name, symmetry_name(s));
  }
}

// ---- the frequency sweep -------------------------------------------------------

// Everything the frequencies of one Green function share, read-only (but for
// the checkpoint, which takes concurrent saves): several frequencies may be
// solved from it at once.
struct Sweep {
  const std::string& green;
  const FirstOrderSolver& solver;
  const std::vector<double>& headings;  // rad
  const std::vector<double>& headings_deg;
  const std::vector<BodyDynamics>& dynamics;
  const std::vector<ExternalForces>& external;
  const std::vector<std::pair<std::string, std::shared_ptr<DriftMethod>>>& drifts;
  const std::vector<MassProperties>& masses;
  const std::vector<Hydrostatics>& statics;
  int kochin_directions;
  bool panel_pressures;  // RunResults::panel_fields wanted by a writer
  Checkpoint& checkpoint;
};

// A frequency of the config the sweep solves: its value and its place in
// config.omegas (for the messages).
struct PendingFrequency {
  double omega = 0.0;
  std::size_t index = 0, count = 0;
};

// A frequency whose results are not finite failed: a system singular or so
// ill-conditioned that the LU did not notice, or a Green function outside its
// range. Refused here, so that no NaN reaches a file or the checkpoint.
void check_finite(const FrequencyRecord& r) {
  const FrequencyResults& f = r.frequency;
  const std::pair<const char*, bool> finite[] = {
      {"added mass", f.added_mass.allFinite()}, {"damping", f.damping.allFinite()},
      {"Froude-Krylov force", f.froude_krylov.allFinite()}, {"diffraction force", f.diffraction.allFinite()},
      {"motions (RAO)", f.rao.allFinite()}, {"Kochin function", f.kochin.allFinite()},
      {"panel pressures", !r.pressures || (r.pressures->radiation.allFinite() && r.pressures->diffraction.allFinite())}};
  for (const auto& [quantity, ok] : finite)
    if (!ok)
      throw Error(fmt::format("the {} is not finite (NaN or infinity): a singular system or a Green function "
                              "outside its range; check the mesh, or leave this frequency out", quantity));
  for (const DriftResult& d : r.drift)
    if (!std::isfinite(d.value))
      throw Error(fmt::format("{}: the mean drift ({} of body {}, heading {} deg) is not finite (NaN or infinity); "
                              "leave this frequency or the method out", d.method, d.term, d.body, d.heading_deg));
}

struct FrequencyOutcome {
  FrequencyRecord record;
  SolveTimings timings;
};

FrequencyOutcome solve_frequency(const Sweep& s, double omega) {
  const FirstOrderSolution solution = s.solver.solve(omega, s.headings);
  const SolveTimings& t = FirstOrderAccess::timings(solution);
  FrequencyOutcome out{{frequency_results(s.green, solution, s.dynamics), {},
                        {s.green, omega, t.assembly, t.factorization, t.solve}, std::nullopt}, t};
  FrequencyRecord& r = out.record;
  if (!solution.limiting_frequency()) {
    if (s.panel_pressures) r.pressures = panel_pressures(s.green, solution);
    if (s.kochin_directions > 0) r.frequency.kochin = total_kochin(solution, r.frequency.rao, s.kochin_directions);
    DriftInput input{solution, r.frequency.rao, s.masses, s.statics};
    input.external = s.external;
    for (const auto& [method, drift] : s.drifts)
      for (int h = 0; h < static_cast<int>(s.headings.size()); ++h)
        for (const DriftValue& v : drift->compute(input, h))
          r.drift.push_back(DriftResult{s.green, method, omega, s.headings_deg[h], v.body, v.dof, v.term, v.value});
  }
  check_finite(r);
  return out;
}

std::string frequency_name(const std::string& green, const PendingFrequency& f) {
  return fmt::format("{} at omega = {:.6g} rad/s (frequency {} of {})", green, f.omega, f.index + 1, f.count);
}

// Rethrows the InputError being handled with its frequency named, so that it
// reads the same whichever way the frequencies were run.
[[noreturn]] void rethrow_at_frequency(const std::string& green, const PendingFrequency& f) {
  try {
    throw;
  } catch (const InputError& e) {
    std::string what = e.what();
    const std::string where = e.where().str() + ": ";
    if (!e.where().empty() && what.rfind(where, 0) == 0) what.erase(0, where.size());
    throw InputError(e.where(), frequency_name(green, f) + ": " + what);
  }
}

// The "[i/n]" progress lines, numbered in the order frequencies finish (one
// line at a time when several run at once), and the frequencies that failed.
class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total) {}
  void finished(const std::string& green, double omega, const SolveTimings& t) {
    const std::lock_guard<std::mutex> lock(mutex_);
    spdlog::info("[{}/{}] {} omega = {:.5g} rad/s: assembly {:.2f} s, {} {:.2f} s, solve {:.2f} s", ++done_, total_,
                 green, omega, t.assembly, describe(t.linear_solves), t.factorization, t.solve);
  }
  void failed(const std::string& green, const PendingFrequency& f, const std::string& why) {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    spdlog::error("[{}/{}] {}: {}; the other frequencies go on", done_, total_, frequency_name(green, f), why);
    failures_.push_back({green, f.omega, why});
  }
  std::vector<RunMetadata::FrequencyFailure> failures() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return failures_;
  }

 private:
  mutable std::mutex mutex_;
  std::size_t done_ = 0, total_;
  std::vector<RunMetadata::FrequencyFailure> failures_;
};

// One frequency, solved and saved to the checkpoint; nullopt if it failed at
// run time (logged, the sweep goes on). An InputError is the config's, the
// same at every frequency: it ends the run.
std::optional<FrequencyRecord> attempt(const Sweep& s, const PendingFrequency& f, Progress& progress) {
  try {
    FrequencyOutcome o = solve_frequency(s, f.omega);
    s.checkpoint.save(o.record);
    progress.finished(s.green, f.omega, o.timings);
    return std::move(o.record);
  } catch (const InputError&) {
    rethrow_at_frequency(s.green, f);
  } catch (const std::exception& e) {  // Error, std::bad_alloc, a plugin's own
    progress.failed(s.green, f, e.what());
  }
  return std::nullopt;
}

// OpenMP's thread count (of the calling thread, which starts the parallel
// regions) and OpenBLAS's (process-wide), set for a scope and restored after.
class ThreadCounts {
 public:
  ThreadCounts(int openmp, int openblas) : openmp_(omp_get_max_threads()), openblas_(openblas_get_num_threads()) {
    omp_set_num_threads(openmp);
    openblas_set_num_threads(openblas);
  }
  ~ThreadCounts() {
    omp_set_num_threads(openmp_);
    openblas_set_num_threads(openblas_);
  }
  ThreadCounts(const ThreadCounts&) = delete;
  ThreadCounts& operator=(const ThreadCounts&) = delete;

 private:
  int openmp_, openblas_;
};

// The records of `pending` in its order: nullopt for a frequency that failed
// or was not started (the run was interrupted).
using SweepRecords = std::vector<std::optional<FrequencyRecord>>;

SweepRecords sweep_serially(const Sweep& s, const std::vector<PendingFrequency>& pending, Progress& progress) {
  SweepRecords out(pending.size());
  for (std::size_t i = 0; i < pending.size() && !interrupt_signal(); ++i) out[i] = attempt(s, pending[i], progress);
  return out;
}

// `workers` threads each solve whole frequencies on one thread: OpenMP set
// to one thread in each worker, OpenBLAS to one for the process while they
// run (several threads calling a one-thread OpenBLAS is its documented use in
// multithreaded programs). Frequencies are handed out in increasing order, so
// when one gives an InputError every lower one has started: those finish, no
// new one starts, and the lowest is rethrown, the error the serial sweep gives.
SweepRecords sweep_concurrently(const Sweep& s, const std::vector<PendingFrequency>& pending, int workers,
                                Progress& progress) {
  const std::size_t n = pending.size();
  SweepRecords out(n);
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  auto work = [&] {
    omp_set_num_threads(1);
    for (std::size_t i = next++; i < n && !stop && !interrupt_signal(); i = next++) {
      try {
        out[i] = attempt(s, pending[i], progress);
      } catch (...) {
        errors[i] = std::current_exception();
        stop = true;
      }
    }
  };
  {
    const ThreadCounts one_blas_thread(omp_get_max_threads(), 1);  // this thread's OpenMP count unchanged
    std::vector<std::jthread> pool;
    for (int w = 0; w < workers; ++w) pool.emplace_back(work);
  }  // joined
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return out;
}

// ---- how many frequencies at once ------------------------------------------------

// The run's threads: the config's, else OpenMP's default (OMP_NUM_THREADS,
// else the cores this process may run on).
int run_threads(const ParallelConfig& parallel) {
  return parallel.threads > 0 ? parallel.threads : omp_get_max_threads();
}

// Memory that can still be allocated without swapping: MemAvailable, within a
// cgroup (v2) limit when there is one (containers).
double available_memory_bytes() {
  double available = static_cast<double>(sysconf(_SC_AVPHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  std::ifstream meminfo("/proc/meminfo");
  for (std::string line; std::getline(meminfo, line);)
    if (line.rfind("MemAvailable:", 0) == 0) available = 1024.0 * std::stod(line.substr(13));
  std::ifstream max("/sys/fs/cgroup/memory.max"), current("/sys/fs/cgroup/memory.current");
  std::string limit;
  double used = 0.0;
  if (max >> limit && limit != "max" && current >> used) available = std::min(available, std::stod(limit) - used);
  return std::max(available, 0.0);
}

// The size of one frequency's problem: unknowns of its largest system (hull
// and lid panels, per symmetry class) and the bytes it holds while solved
// (solver.cpp: per class S and the potential system, with velocities also
// the source system, N x N complex each at most; linear_solve.hpp: half a
// system more for mixed precision's single copy or GMRES's bases), with a
// quarter more for the right-hand sides and LAPACK's workspace
// (docs/performance.md).
struct FrequencySize {
  int unknowns = 0;
  double bytes = 0.0;
};

FrequencySize frequency_size(const FirstOrderSolver& solver, const std::vector<SolverBody>& bodies, bool velocities) {
  const double complex_bytes = 16.0, margin = 1.25;
  int unknowns = solver.geometry().panel_count();
  for (const auto& b : bodies) unknowns += static_cast<int>(b.lid.size());
  const int classes = 1 << std::popcount(static_cast<unsigned>(reflection_mask(solver.symmetry())));
  const double m = (unknowns + classes - 1) / classes;
  const double matrices = classes * m * m * (velocities ? 3.0 : 2.0) + 0.5 * m * m;
  return {static_cast<int>(m), margin * complex_bytes * matrices};
}

// OpenBLAS's threads in a serial sweep. Its products and LU round
// differently on several threads than on one (they split the work
// differently), while everything else gives the same bits on any number of
// threads (docs/performance.md); so up to the size where frequencies run
// concurrently by default (one OpenBLAS thread each), the serial sweep's
// OpenBLAS runs on one thread too, and the results depend neither on the
// mode nor on the thread count.
int serial_blas_threads(int threads, int unknowns) { return unknowns <= kConcurrentMaxUnknowns ? 1 : threads; }

std::string frequencies_mode_name(ConcurrentFrequencies mode) {
  return mode == ConcurrentFrequencies::automatic ? "automatic" : mode == ConcurrentFrequencies::yes ? "true" : "false";
}

void log_concurrency(const std::string& green, int workers, int threads, std::size_t frequencies,
                     const FrequencySize& size, ConcurrentFrequencies mode, double available) {
  if (workers > 1) {
    spdlog::info("{}: {} frequencies at a time, 1 thread each ({} unknowns per system, {:.0f} MB each of {:.0f} MB "
                 "available; parallel.frequencies: {})", green, workers, size.unknowns, size.bytes / 1e6,
                 available / 1e6, frequencies_mode_name(mode));
    return;
  }
  spdlog::info("{}: one frequency at a time on {} thread{}, OpenBLAS on {} ({} unknowns per system; parallel.frequencies: "
               "{})", green, threads, threads == 1 ? "" : "s", serial_blas_threads(threads, size.unknowns),
               size.unknowns, frequencies_mode_name(mode));
  if (mode == ConcurrentFrequencies::yes && threads > 1 && frequencies > 1)
    spdlog::warn("{}: parallel.frequencies is true, but {} MB per frequency leave room for only one in {:.0f}% of "
                 "the {:.0f} MB available", green, size.bytes / 1e6, 100 * kConcurrentMemoryFraction, available / 1e6);
}

// How many frequencies of `size` the sweep runs at once, logged with why.
int sweep_workers(const RunConfig& config, const std::string& green, int threads, const FrequencySize& size) {
  const double available = available_memory_bytes();
  const int workers = concurrent_frequencies(config.parallel.frequencies, threads, config.omegas.size(), size.unknowns,
                                             size.bytes, available);
  log_concurrency(green, workers, threads, config.omegas.size(), size, config.parallel.frequencies, available);
  return workers;
}

// ---- the sweeps of every Green function --------------------------------------------

// The frequencies of `green` the checkpoint does not hold.
std::vector<PendingFrequency> pending_frequencies(const std::vector<double>& omegas, const std::string& green,
                                                  const Checkpoint& checkpoint, bool need_pressures) {
  std::vector<PendingFrequency> out;
  for (std::size_t i = 0; i < omegas.size(); ++i)
    if (!checkpoint.find(green, omegas[i], need_pressures)) out.push_back({omegas[i], i, omegas.size()});
  return out;
}

// Adds the records of `green` to the results in the config's frequency
// order: a pending frequency's from the sweep (solved[k] is pending[k]'s),
// the others' from the checkpoint; a frequency that failed or was not
// started is missing.
void collect_records(const std::vector<double>& omegas, const std::string& green,
                     const std::vector<PendingFrequency>& pending, Checkpoint& checkpoint, bool need_pressures,
                     SweepRecords& solved, RunResults& results) {
  std::size_t next = 0;
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    const bool was_pending = next < pending.size() && pending[next].index == i;
    std::optional<FrequencyRecord> r = was_pending ? std::move(solved[next++]) : checkpoint.take(green, omegas[i]);
    if (!r) continue;
    results.metadata.timings.push_back(r->timing);
    results.frequencies.push_back(std::move(r->frequency));
    results.drift.insert(results.drift.end(), r->drift.begin(), r->drift.end());
    if (need_pressures && r->pressures) results.panel_fields.frequencies.push_back(std::move(*r->pressures));
  }
}

// Solves every frequency of every Green function the checkpoint in
// OUTDIR/checkpoint does not hold (all of them unless `resume`), saving each
// as it finishes; returns the checkpoint, for the caller to delete once the
// outputs of a complete run are written.
std::unique_ptr<Checkpoint> solve_frequencies(const RunConfig& config, const PluginRegistry& registry,
                                              const std::vector<std::shared_ptr<GreenFunction>>& greens,
                                              const std::vector<Mesh>& meshes, const std::vector<Mesh>& lids,
                                              bool need_pressures, bool resume, RunResults& results) {
  std::vector<SolverBody> bodies;
  std::vector<BodyDynamics> dynamics;
  std::vector<ExternalForces> external;
  std::vector<MassProperties> masses;
  std::vector<Hydrostatics> statics;
  for (std::size_t b = 0; b < config.bodies.size(); ++b) {
    const auto& body = config.bodies[b];
    const Hydrostatics& h = results.bodies[b].hydrostatics;
    bodies.push_back(SolverBody{body.name, meshes[b], h.reference_point, body.fixed, lids[b]});
    if (body.lid) spdlog::info("body '{}': lid of {} panels (irregular-frequency removal)", body.name, bodies.back().lid.size());
    dynamics.push_back(BodyDynamics{h.mass_matrix, h.restoring, body.external_stiffness, body.external_damping, body.fixed});
    external.push_back({body.external_stiffness, body.external_damping});
    masses.push_back(body.mass.value_or(MassProperties{}));
    statics.push_back(h);
  }
  auto checkpoint = std::make_unique<Checkpoint>(config.outputs.directory,
                                                 run_fingerprint(config, registry, bodies, dynamics, masses), resume);
  std::vector<double> headings;
  for (double deg : config.headings_deg) headings.push_back(deg * std::numbers::pi / 180.0);
  results.headings_deg = config.headings_deg;
  std::vector<std::pair<std::string, std::shared_ptr<DriftMethod>>> drifts;
  SolverOptions options;
  options.linear = config.linear_solver;
  for (const auto& choice : config.drifts) {
    drifts.emplace_back(choice.plugin,
                        registry.create_as<DriftMethod>(registry.get(choice.plugin, PluginKind::drift), choice.params));
    options.velocities = options.velocities || drifts.back().second->needs_velocities();
  }
  std::vector<std::vector<PendingFrequency>> pending;
  std::size_t total = 0;
  for (const auto& choice : config.greens) {
    pending.push_back(pending_frequencies(config.omegas, choice.plugin, *checkpoint, need_pressures));
    total += pending.back().size();
  }
  const std::size_t all = config.omegas.size() * config.greens.size();
  if (resume && checkpoint->size() > 0)
    spdlog::info("{} of {} frequencies from the checkpoint, {} to solve", all - total, all, total);
  const int threads = run_threads(config.parallel);
  const ThreadCounts all_threads(threads, threads);  // OpenMP's for the Rankine parts; OpenBLAS's set per sweep
  Progress progress(total);
  for (std::size_t g = 0; g < config.greens.size(); ++g) {
    const std::string& green = config.greens[g].plugin;
    SweepRecords solved(pending[g].size());  // none solved if interrupted before this Green function
    if (!pending[g].empty() && !interrupt_signal()) {
      const FirstOrderSolver solver(bodies, config.environment, greens[g], options);
      spdlog::info("{}: {} panels, frequency-independent influence in {:.2f} s", green,
                   solver.geometry().panel_count(), solver.rankine_assembly_seconds());
      results.metadata.rankine_assembly.emplace_back(green, solver.rankine_assembly_seconds());
      log_symmetry(bodies, solver.symmetry());
      const Sweep sweep{green,  solver, headings, config.headings_deg, dynamics, external, drifts, masses, statics,
                        config.outputs.kochin_directions, need_pressures, *checkpoint};
      const FrequencySize size = frequency_size(solver, bodies, options.velocities);
      // Chosen for all the config's frequencies, not only those left: a
      // resumed sweep runs as the uninterrupted one did (serial_blas_threads).
      const int workers = sweep_workers(config, green, threads, size);
      const ThreadCounts blas(threads, serial_blas_threads(threads, size.unknowns));
      solved = workers > 1 ? sweep_concurrently(sweep, pending[g],
                                                std::min(workers, static_cast<int>(pending[g].size())), progress)
                           : sweep_serially(sweep, pending[g], progress);
    }
    collect_records(config.omegas, green, pending[g], *checkpoint, need_pressures, solved, results);
  }
  results.metadata.failures = progress.failures();
  results.metadata.interrupted_by = interrupt_signal();
  return checkpoint;
}

// The printed summary of drift_comparison.csv.
void log_drift_comparison(const RunResults& results) {
  const auto rows = compare_drift(results);
  if (rows.empty()) return;
  spdlog::info("mean drift, largest difference over frequency and heading between methods:");
  for (const auto& c : rows)
    spdlog::info("  {} {} {:<5} {:>12} vs {:<12}: {:10.4g} (absolute), {:6.2f}% of the peak", c.green,
                 results.bodies[c.body].name, dof_name(c.dof), c.method_a, c.method_b, c.max_absolute, 100.0 * c.max_relative);
}

// The printed summary of green_comparison.csv: each quantity's worst dof per pair.
void log_green_comparison(const RunResults& results) {
  const auto rows = compare_greens(results);
  if (rows.empty()) return;
  spdlog::info("first order, largest difference over frequency between Green functions (worst dof):");
  std::map<std::tuple<std::string, std::string, std::string>, const GreenComparison*> worst;
  for (const auto& c : rows) {
    auto& w = worst[{c.quantity, c.green_a, c.green_b}];
    if (!w || c.max_relative > w->max_relative) w = &c;
  }
  for (const auto& [key, c] : worst)
    spdlog::info("  {:<10} {} vs {}: {:6.3f}% of the peak ({} {})", c->quantity, c->green_a, c->green_b,
                 100.0 * c->max_relative, results.bodies[c->body].name, dof_name(c->dof));
}


// ---- the run's metadata (RunMetadata) ------------------------------------------

std::string local_time_iso8601(std::time_t t) {
  std::tm tm{};
  localtime_r(&t, &tm);
  char text[40];
  return std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S%z", &tm) ? text : "";
}

std::string host_name() {
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 ? name : "";
}

// Each plugin the run uses, once per role, in the order the run uses them.
std::vector<RunMetadata::PluginUse> plugins_used(const RunConfig& config, const PluginRegistry& registry) {
  std::vector<RunMetadata::PluginUse> out;
  auto add = [&](const std::string& role, const LoadedPlugin& p) {
    const auto same = [&](const RunMetadata::PluginUse& u) { return u.role == role && u.name == p.descriptor.name; };
    if (std::none_of(out.begin(), out.end(), same))
      out.push_back({role, p.descriptor.name, to_string(p.descriptor.kind), p.descriptor.version});
  };
  for (const auto& body : config.bodies) {
    add("mesh", registry.get(body.mesh.plugin, PluginKind::io));
    if (body.lid && !body.lid_mesh.file.empty()) add("mesh", registry.get(body.lid_mesh.plugin, PluginKind::io));
  }
  if (!config.hydrostatics_only()) {
    for (const auto& g : config.greens) add("green", registry.get(g.plugin, PluginKind::green));
    for (const auto& d : config.drifts) add("drift", registry.get(d.plugin, PluginKind::drift));
  }
  for (const auto& format : config.outputs.formats) add("output", registry.result_format(format));
  return out;
}

}  // namespace

int concurrent_frequencies(ConcurrentFrequencies mode, int threads, std::size_t frequencies, int unknowns,
                           double bytes_per_frequency, double available_bytes) {
  if (mode == ConcurrentFrequencies::no) return 1;
  if (mode == ConcurrentFrequencies::automatic && unknowns > kConcurrentMaxUnknowns) return 1;
  const double fit = std::floor(kConcurrentMemoryFraction * available_bytes / std::max(bytes_per_frequency, 1.0));
  const double workers = std::min({static_cast<double>(threads), static_cast<double>(frequencies), fit});
  return std::max(1, static_cast<int>(workers));
}

namespace {

// What check_run checks, with what the run needs of it.
struct CheckedRun {
  std::vector<std::shared_ptr<GreenFunction>> greens;  // none for hydrostatics only
  std::vector<Mesh> meshes, lids;                      // per body; an empty lid: none
};

CheckedRun checked_run(const RunConfig& config, const PluginRegistry& registry) {
  CheckedRun out;
  if (!config.hydrostatics_only()) out.greens = checked_greens(config, registry);
  for (const auto& body : config.bodies) {
    Mesh file_lid;
    out.meshes.push_back(load_body_mesh(body, registry, &file_lid));
    out.lids.push_back(load_lid(body, out.meshes.back(), std::move(file_lid), registry));
    check_depth(body, out.meshes.back(), config.environment);
  }
  return out;
}

}  // namespace

std::vector<Mesh> check_run(const RunConfig& config, const PluginRegistry& registry) {
  return checked_run(config, registry).meshes;
}

RunResults run_pipeline(const RunConfig& config, const PluginRegistry& registry, RunMetadata metadata,
                        const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  RunResults results;
  results.metadata = std::move(metadata);
  RunMetadata& m = results.metadata;
  if (m.config_file.empty()) m.config_file = config.file.string();
  m.hydra_version = kVersion;
  m.started = local_time_iso8601(std::time(nullptr));
  m.host = host_name();
  m.threads = run_threads(config.parallel);
  m.plugins = plugins_used(config, registry);
  results.name = config.name;
  results.environment = config.environment;
  const CheckedRun run = checked_run(config, registry);  // every input error before any work
  const bool need_pressures = writers_need_panel_fields(config, registry);
  for (std::size_t b = 0; b < config.bodies.size(); ++b) {
    const auto& body = config.bodies[b];
    results.bodies.push_back(body_hydrostatics(body, run.meshes[b], config.environment));
    if (need_pressures) results.panel_fields.bodies.push_back(BodyPanels{body.name, run.meshes[b].panels()});
    m.panels.push_back({body.name, static_cast<int>(run.meshes[b].size()), static_cast<int>(run.lids[b].size())});
  }
  if (!run.meshes.empty()) results.length_scale = run.meshes[0].length_scale();  // WAMIT's ULEN: the first body's
  std::unique_ptr<Checkpoint> checkpoint;
  if (!config.hydrostatics_only())
    checkpoint = solve_frequencies(config, registry, run.greens, run.meshes, run.lids, need_pressures, options.resume,
                                   results);
  log_green_comparison(results);
  log_drift_comparison(results);
  m.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_outputs(results, config, registry);
  if (checkpoint && m.failures.empty() && m.interrupted_by == 0) checkpoint->remove();
  return results;
}

}  // namespace hydra
