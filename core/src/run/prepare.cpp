#include "run/prepare.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "bem/lid.hpp"
#include "hydra/error.hpp"
#include "hydra/io/mesh_io.hpp"
#include "mesh/checks.hpp"
#include "mesh/quality.hpp"
#include "mesh/shaping.hpp"

namespace hydra {

namespace {

// ---- bodies: hull, lid, sea bed -------------------------------------------------

// The panels of `mesh` lying in the free surface z = 0 (every vertex within
// `tolerance`): an interior lid, as WAMIT's low-order GDFs for IRR = 1 carry
// after the hull (manual 10.3). Returns them; `mesh` keeps the others, and
// the panels of zero area (within the tolerance; the mesh checks refuse
// them as such, a panel whose vertices all coincide on z = 0 is no lid).
Mesh split_free_surface_panels(Mesh& mesh, double tolerance) {
  std::vector<std::array<Vec3, 4>> hull, lid;
  std::vector<int> hull_lines, lid_lines;
  for (const Panel& p : mesh.panels()) {
    bool on_surface = p.area > tolerance * tolerance;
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

// A body's hull as load_body_mesh makes it, with the mirror images its
// symmetry check matched (about the body's own planes).
struct LoadedHull {
  Mesh hull, file_lid;
  SymmetryImages images;
};

// `omegas`: the run's frequencies, whose shortest wavelength a remesher is told.
LoadedHull load_hull(const BodyConfig& body, const PluginRegistry& registry, const Environment& env,
                     const std::vector<double>& omegas) {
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
  check_coordinates(mesh);  // finite, in metres: before any geometry is computed from it
  // Repair, transforms, draft, the clip at z = 0, remesh (mesh/shaping.hpp);
  // a mesh at z <= 0 given none of them is left as it is.
  MeshShaping shaping = body.mesh.shaping;
  shaping.half_y = body.symmetry.y_plane;
  std::shared_ptr<MeshRemesher> remesher;
  RemeshStep remesh{nullptr, RemeshContext{shortest_wavelength(omegas, env)}};
  if (!std::isfinite(remesh.context.shortest_wavelength)) remesh.context.shortest_wavelength = 0.0;
  if (shaping.remesh) {
    remesher = registry.create_as<MeshRemesher>(registry.remesher(shaping.remesh->tool), shaping.remesh->params);
    remesh.remesher = remesher.get();
  }
  try {
    mesh = shape_mesh(std::move(mesh), shaping, body.name, remesh);
  } catch (const InputError& e) {
    // A generated mesh has no file: the config's mesh entry is the place.
    if (body.mesh.generator.empty() || e.where().line > 0) throw;
    throw InputError(body.mesh.where, e.what());  // "generator NAME: ..."
  }
  check_coordinates(mesh);  // before its size sets the tolerance of z = 0 below
  LoadedHull out;
  // Panels on z = 0 solved as hull panels would give wrong results without a
  // word: they are the lid if the body asks for one, an error otherwise.
  Mesh surface = split_free_surface_panels(mesh, 1e-6 * mesh.characteristic_length());
  if (surface.size() > 0) {
    const int line = surface.panels()[0].source_line;
    if (!body.lid || !body.lid_mesh.file.empty())
      throw InputError(
          SourceLocation{mesh.source(), line},
          fmt::format("body '{}': {} panels lie on the free surface z = 0, an interior lid as WAMIT IRR = 1 "
                      "meshes have; set 'lid: true' (without a lid file) to use them as the body's lid, "
                      "or remove them from the mesh",
                      body.name, surface.size()));
    if (mesh.size() == 0)
      throw InputError(
          SourceLocation{mesh.source(), line},
          fmt::format("body '{}': every panel lies on z = 0; the mesh must describe the wetted hull", body.name));
    spdlog::info("body '{}': the {} panels of {} on z = 0 are its lid (WAMIT IRR = 1 layout)", body.name,
                 surface.size(), mesh.source());
    out.file_lid = surface.reflected();
  }
  // Checks run on the stored panels so that errors point at lines of the file;
  // a hull's surface ends only at z = 0, on a half mesh's planes, on the sea bed.
  MeshCheckOptions checks;
  checks.closed_surface = true;
  checks.sea_bed_depth = env.depth;
  for (const auto& w : check_mesh(mesh, checks)) spdlog::warn("{}", w);
  out.hull = mesh.reflected();
  // The config's planes add to a half mesh's; either way the full body must
  // have them, checked here so that the error names the body before any work.
  const Symmetry planes{out.hull.symmetry().x_plane || body.symmetry.x_plane,
                        out.hull.symmetry().y_plane || body.symmetry.y_plane};
  out.hull.set_symmetry(planes);
  if (reflection_mask(planes) != 0) {
    const std::string defect =
        match_symmetry_images(out.hull, planes, 1e-6 * out.hull.characteristic_length(), out.images);
    if (!defect.empty())
      throw InputError(body.symmetry_where, fmt::format("body '{}': the mesh {} is not symmetric about {}: {}",
                                                        body.name, out.hull.source(), symmetry_name(planes), defect));
  }
  return out;
}

// The solver's symmetry classes take the lid's panels with the hull's: a lid
// read from a file must have the hull's planes too (the automatic lid has
// them by construction, lid.hpp). Returns the lid's mirror images about
// them, matched as the solver matches them (within 1e-6 of the lid's size).
SymmetryImages lid_symmetry(const BodyConfig& body, const Mesh& lid, const Mesh& hull) {
  SymmetryImages images;
  if (reflection_mask(hull.symmetry()) == 0) return images;
  const std::string defect = match_symmetry_images(lid, hull.symmetry(), 1e-6 * lid.characteristic_length(), images);
  if (!defect.empty())
    throw InputError(SourceLocation{lid.source()},
                     fmt::format("body '{}': the lid is not symmetric about {} like the hull: {}; give a symmetric lid "
                                 "(a half or quarter lid with ISX/ISY is reflected)",
                                 body.name, symmetry_name(hull.symmetry()), defect));
  return images;
}

// The body's lid (config `lid`): built from the waterline of the full mesh,
// or read (a half lid reflected like a half hull) and checked against it.
Mesh load_lid(const BodyConfig& body, const Mesh& hull, Mesh file_lid, const PluginRegistry& registry,
              SymmetryImages& images) {
  if (!body.lid) return Mesh{};
  try {
    if (file_lid.size() > 0) {  // the lid panels of the hull's file
      check_lid(file_lid, hull, body.name);
      images = lid_symmetry(body, file_lid, hull);
      return file_lid;
    }
    if (body.lid_mesh.file.empty()) {
      Mesh lid = make_lid(hull, body.name);
      images = lid_symmetry(body, lid, hull);
      return lid;
    }
    auto reader = registry.create_as<MeshReader>(registry.mesh_format(body.lid_mesh.format), ParamSet{});
    Mesh lid = reader->read(body.lid_mesh.file).reflected();
    if (lid.source().empty()) lid.set_source(body.lid_mesh.file.string());
    check_lid(lid, hull, body.name);
    images = lid_symmetry(body, lid, hull);
    return lid;
  } catch (const InputError& e) {
    if (!e.where().empty() && !body.lid_mesh.file.empty()) throw;
    throw InputError(body.lid_where, e.what());
  }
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

// Hull, lid and their mirror images (about the body's own planes), checked.
PreparedBody prepare_geometry(const BodyConfig& body, const PluginRegistry& registry, const Environment& env,
                              const std::vector<double>& omegas) {
  PreparedBody b;
  b.name = body.name;
  b.fixed = body.fixed;
  b.mesh_where = body.mesh.where;
  LoadedHull loaded = load_hull(body, registry, env, omegas);
  b.hull = std::move(loaded.hull);
  b.hull_images = std::move(loaded.images);
  b.lid = load_lid(body, b.hull, std::move(loaded.file_lid), registry, b.lid_images);
  check_depth(body, b.hull, env);
  b.mass = body.mass.value_or(MassProperties{});
  b.external = ExternalForces{body.external_stiffness, body.external_damping};
  return b;
}

// The planes every body has (a plane only some bodies have is not used:
// common_symmetry, solver.hpp), and each body's images about them: those of
// its checks where its planes are these, matched again otherwise.
Symmetry use_common_planes(std::vector<PreparedBody>& bodies) {
  Symmetry common{true, true};
  for (const auto& b : bodies) {
    common.x_plane = common.x_plane && b.hull.symmetry().x_plane;
    common.y_plane = common.y_plane && b.hull.symmetry().y_plane;
  }
  if (bodies.empty()) common = Symmetry{};
  for (auto& b : bodies) {
    const Symmetry own = b.hull.symmetry();
    if (own.x_plane == common.x_plane && own.y_plane == common.y_plane) continue;
    b.hull_images = b.lid_images = SymmetryImages{};
    if (reflection_mask(common) == 0) continue;
    // A subset of the planes the checks matched: no defect possible.
    match_symmetry_images(b.hull, common, 1e-6 * b.hull.characteristic_length(), b.hull_images);
    if (b.lid.size() > 0) match_symmetry_images(b.lid, common, 1e-6 * b.lid.characteristic_length(), b.lid_images);
  }
  return common;
}

// ---- hydrostatics ---------------------------------------------------------------

// Physical sanity of a body that is not fixed: warn, never silently accept.
void check_equilibrium(const BodyConfig& body, const Hydrostatics& h, const Environment& env) {
  if (body.fixed || !body.mass) return;
  const double displaced = env.rho * h.volume;
  if (std::abs(body.mass->mass - displaced) > 0.01 * displaced)
    spdlog::warn(
        "body '{}': mass {:.6g} kg differs from the displaced mass rho V = {:.6g} kg by {:.2f}%: "
        "the body is not in hydrostatic equilibrium",
        body.name, body.mass->mass, displaced, 100.0 * (body.mass->mass - displaced) / displaced);
  const double lever = std::hypot(body.mass->cog.x() - h.cob.x(), body.mass->cog.y() - h.cob.y());
  if (lever > 1e-3 * std::sqrt(h.waterplane_area))
    spdlog::warn(
        "body '{}': CoG and centre of buoyancy are {:.3g} m apart horizontally: the body is not in "
        "equilibrium (static heel or trim)",
        body.name, lever);
  if (h.volume_spread() > 1e-3)
    spdlog::warn(
        "body '{}': the three volume estimates differ by {:.2f}% ({:.6g}, {:.6g}, {:.6g} m^3): the "
        "mesh may be open at the waterline or have inconsistently oriented panels",
        body.name, 100.0 * h.volume_spread(), h.volume_estimates.x(), h.volume_estimates.y(), h.volume_estimates.z());
}

Hydrostatics body_hydrostatics(const BodyConfig& body, const Mesh& mesh, const Environment& env) {
  const MassProperties mass = body.mass.value_or(MassProperties{});
  const Vec3 reference = body.reference_point.value_or(body.mass ? body.mass->cog : Vec3::Zero());
  const Hydrostatics h = compute_hydrostatics(mesh, mass, env.rho, env.g, reference);
  spdlog::info("body '{}': {} panels, volume {:.6g} m^3 (estimates differ by {:.2e}), waterplane area {:.6g} m^2",
               body.name, mesh.size(), h.volume, h.volume_spread(), h.waterplane_area);
  check_equilibrium(body, h, env);
  return h;
}

// ---- memory ------------------------------------------------------------------------

std::string bytes_text(double bytes) {
  const char* units[] = {"bytes", "kB", "MB", "GB", "TB", "PB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 5) bytes /= 1000.0, ++u;
  return fmt::format("{:.3g} {}", bytes, units[u]);
}

// Rounded down to two significant digits (as a count that fits).
long long two_digits(double v) {
  if (v < 100.0) return static_cast<long long>(v);
  const double scale = std::pow(10.0, std::floor(std::log10(v)) - 1.0);
  return static_cast<long long>(std::floor(v / scale) * scale);
}

// One frequency's dense matrices and the solver's frequency-independent ones
// (memory.hpp) must fit in the memory available, or the run would end in
// std::bad_alloc (or swap for days): refused at the body with the most
// panels, saying how many fit (the memory grows as the square of the
// unknowns). Several frequencies at once are chosen only where they fit too
// (sweep.hpp).
void check_memory(const PreparedRun& run, int hull_panels, int lid_panels) {
  const double need = run.size.rankine_bytes + run.size.bytes, available = available_memory_bytes();
  if (available <= 0.0 || need <= available) return;  // unknown, or enough
  std::size_t largest = 0;
  for (std::size_t b = 1; b < run.bodies.size(); ++b)
    if (run.bodies[b].hull.size() > run.bodies[largest].hull.size()) largest = b;
  const PreparedBody& body = run.bodies[largest];
  std::vector<std::string> ways = {"give fewer panels (the memory grows as their square)"};
  if (reflection_mask(run.symmetry) != 3)
    ways.push_back("declare the symmetry planes the body has (with symmetry: [x, y] a quarter of it)");
  if (lid_panels > 0) ways.push_back("leave out the lid");
  std::string advice = ways[0];
  for (std::size_t i = 1; i < ways.size(); ++i) advice += (i + 1 == ways.size() ? " or " : ", ") + ways[i];
  throw InputError(
      body.mesh_where,
      fmt::format("body '{}': the dense matrices of {} panels{} need {} ({} frequency-independent, {} per "
                  "frequency solved), but {} of memory are available: about {} panels fit; {}",
                  body.name, hull_panels, lid_panels > 0 ? fmt::format(" and {} lid panels", lid_panels) : "",
                  bytes_text(need), bytes_text(run.size.rankine_bytes), bytes_text(run.size.bytes),
                  bytes_text(available), two_digits(hull_panels * std::sqrt(available / need)), advice));
}

// ---- plugins ----------------------------------------------------------------------

// A plugin that refuses its parameters in create() (InputError) knows them,
// not where the config gave them: its refusal gets the place of its node.
template <class Interface>
Instance<Interface> make_instance(const PluginRegistry& registry, const LoadedPlugin& plugin, std::string name,
                                  ParamSet params, SourceLocation where) {
  try {
    Instance<Interface> i{&plugin, registry.create_as<Interface>(plugin, params), std::move(name), std::move(params),
                          where};
    return i;
  } catch (const InputError& e) {
    if (!e.where().empty() || where.empty()) throw;
    throw InputError(where, e.what());
  }
}

// The first refusal of a Green function (GreenFunction::validate), at the
// config's location of the plugin; the others are logged.
void refuse(const Instance<GreenFunction>& green, const std::vector<std::string>& refusals) {
  if (refusals.empty()) return;
  for (std::size_t i = 1; i < refusals.size(); ++i) spdlog::debug("{}: also: {}", green.name, refusals[i]);
  throw InputError(green.where, refusals.front());
}

}  // namespace

std::string symmetry_name(const Symmetry& s) {
  if (s.x_plane && s.y_plane) return "x = 0 and y = 0";
  if (s.x_plane) return "x = 0";
  return s.y_plane ? "y = 0" : "no plane";
}

Mesh load_body_mesh(const BodyConfig& body, const PluginRegistry& registry, Mesh* file_lid,
                    const Environment& environment, const std::vector<double>& omegas) {
  LoadedHull loaded = load_hull(body, registry, environment, omegas);
  if (file_lid && loaded.file_lid.size() > 0) *file_lid = std::move(loaded.file_lid);
  return std::move(loaded.hull);
}

PreparedRun prepare_run(const RunConfig& config, const PluginRegistry& registry) {
  PreparedRun run(config);
  const Environment& env = config.environment;
  const bool frequencies = !config.hydrostatics_only();
  // What the config alone refuses first, before any mesh is read.
  if (frequencies)
    for (const auto& choice : config.greens) {
      run.greens.push_back(make_instance<GreenFunction>(registry, registry.get(choice.plugin, PluginKind::green),
                                                        choice.plugin, choice.params, choice.where));
      refuse(run.greens.back(), run.greens.back().object->validate(env, {}, config.omegas));
    }
  for (const auto& body : config.bodies) run.bodies.push_back(prepare_geometry(body, registry, env, config.omegas));
  run.symmetry = use_common_planes(run.bodies);
  // The panels as the solver gives them to the Green functions: hulls, then lids.
  std::vector<Panel> panels;
  int hull_panels = 0, lid_panels = 0;
  for (const auto& b : run.bodies) {
    panels.insert(panels.end(), b.hull.panels().begin(), b.hull.panels().end());
    hull_panels += static_cast<int>(b.hull.size());
  }
  for (const auto& b : run.bodies) {
    panels.insert(panels.end(), b.lid.panels().begin(), b.lid.panels().end());
    lid_panels += static_cast<int>(b.lid.size());
  }
  for (const auto& green : run.greens) refuse(green, green.object->validate(env, panels, {}));
  if (frequencies)
    for (const auto& choice : config.drifts) {
      run.drifts.push_back(make_instance<DriftMethod>(registry, registry.get(choice.plugin, PluginKind::drift),
                                                      choice.plugin, choice.params, choice.where));
      run.velocities = run.velocities || run.drifts.back().object->needs_velocities();
    }
  for (std::size_t i = 0; i < config.outputs.formats.size(); ++i) {
    const std::string& format = config.outputs.formats[i];
    const LoadedPlugin& plugin = registry.result_format(format);
    ParamSet params = i < config.outputs.format_params.size() ? config.outputs.format_params[i]
                                                              : ParamSet::defaults(plugin.descriptor.params);
    const SourceLocation where =
        i < config.outputs.format_where.size() ? config.outputs.format_where[i] : SourceLocation{};
    run.writers.push_back(make_instance<ResultWriter>(registry, plugin, format, std::move(params), where));
    run.panel_fields = run.panel_fields || std::get<ResultWriterSpec>(plugin.descriptor.spec).needs_panel_fields;
  }
  if (frequencies) {
    run.size = frequency_size(hull_panels, lid_panels, run.symmetry, run.velocities);
    check_memory(run, hull_panels, lid_panels);
  }
  for (std::size_t b = 0; b < run.bodies.size(); ++b)
    run.bodies[b].hydrostatics = body_hydrostatics(config.bodies[b], run.bodies[b].hull, env);
  // Panels too coarse for the shortest wave: a warning, the run goes on.
  const double wavelength = shortest_wavelength(config.omegas, env);
  if (std::isfinite(wavelength))
    for (const auto& b : run.bodies)
      if (const auto w = wavelength_warning(b.name, mesh_quality(b.hull), wavelength)) spdlog::warn("{}", *w);
  return run;
}

}  // namespace hydra
