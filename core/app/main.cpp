// The hydra command line. The only place that maps errors to exit codes:
// 0 ok, 1 run-time failure, 2 usage or input error, 3 a run with frequencies
// that failed (the others written), 128 + N a run stopped by signal N
// (SIGINT 130, SIGTERM 143; the finished frequencies written): docs/errors.md.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <utility>

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "compare/compare.hpp"
#include "compare/comparison_plot.hpp"
#include "config/config.hpp"
#include "config/defaults.hpp"
#include "config/describe.hpp"
#include "hydra/error.hpp"
#include "hydra/hydrostatics/hydrostatics.hpp"
#include "hydra/io/mesh_io.hpp"
#include "hydra/io/result_io.hpp"
#include "hydra/io/text.hpp"
#include "hydra/version.hpp"
#include "mesh/checks.hpp"
#include "mesh/quality.hpp"
#include "mesh/shaping.hpp"
#include "plugin/registry.hpp"
#include "run/pipeline.hpp"
#include "run/prepare.hpp"
#include "util/interrupt.hpp"

namespace fs = std::filesystem;
using namespace hydra;

namespace {

void set_up_logging(int verbosity, bool quiet) {
  auto logger = spdlog::stderr_color_st("hydra");
  logger->set_pattern("hydra: %^%l%$: %v");
  // Default: progress and warnings on stderr; -v adds debug detail.
  logger->set_level(quiet ? spdlog::level::err : verbosity >= 1 ? spdlog::level::debug : spdlog::level::info);
  spdlog::set_default_logger(logger);
}

// A generator's or remesher's own summary, else its plugin's.
const std::string& entry_summary(const PluginDescriptor& d) {
  if (const auto* g = std::get_if<GeneratorSpec>(&d.spec)) return g->summary;
  if (const auto* r = std::get_if<RemesherSpec>(&d.spec)) return r->summary;
  return d.summary;
}

// Every entry of every plugin, with its role and the name it provides there.
int cmd_plugins(const PluginRegistry& registry) {
  fmt::print("{:<6} {:<14} {:<15} {:<13} {:<8} {}\n", "kind", "name", "role", "provides", "version", "summary");
  for (const auto& p : registry.plugins())
    fmt::print("{:<6} {:<14} {:<15} {:<13} {:<8} {}\n", to_string(p.descriptor.kind), p.descriptor.name,
               to_string(p.descriptor.role), entry_name(p.descriptor), p.descriptor.version,
               entry_summary(p.descriptor));
  if (registry.plugins().empty()) {
    std::vector<std::string> dirs;
    for (const auto& d : registry.search_paths()) dirs.push_back(d.string());
    fmt::print("(no plugins found in: {})\n", fmt::join(dirs, ":"));
  }
  return 0;
}

// `hydra describe NAME|SECTION`: a plugin's entries, or a config section's keys.
int cmd_describe(const PluginRegistry& registry, const std::string& name, const std::string& format) {
  fmt::print("{}", describe(registry, name, describe_format(format)));
  return 0;
}

// The exit code of a finished run_pipeline: 0 if every frequency was
// solved, else one line saying what is missing and how to get it.
int run_exit_code(const RunConfig& config, const RunResults& results) {
  const RunMetadata& m = results.metadata;
  const std::size_t total = config.omegas.size() * config.greens.size(), written = results.frequencies.size();
  if (m.interrupted_by != 0) {
    fmt::print(stderr,
               "hydra: error: interrupted by {}: {} holds the {} of {} frequencies finished; {} solves the "
               "others\n",
               signal_name(m.interrupted_by), config.outputs.directory.string(), written, total, resume_command(m));
    return 128 + m.interrupted_by;
  }
  if (!m.failures.empty()) {
    fmt::print(stderr,
               "hydra: error: {} of {} frequencies failed (logged above); {} holds the other {}; fix the "
               "cause, then {} solves only the failed ones\n",
               m.failures.size(), total, config.outputs.directory.string(), written, resume_command(m));
    return 3;
  }
  return 0;
}

int cmd_check(PluginRegistry& registry, const fs::path& file, const std::vector<std::string>& overrides) {
  const RunConfig config = load_config(file, registry, overrides);
  const PreparedRun run = prepare_run(config, registry);  // what `hydra run` checks, and nothing else
  for (const auto& body : run.bodies)
    fmt::print("body '{}': {} panels from {}\n", body.name, body.hull.size(), body.hull.source());
  fmt::print("{}: valid ({} bodies, {} frequencies, {} headings)\n", file.string(), config.bodies.size(),
             config.omegas.size(), config.headings_deg.size());
  return 0;
}

// The reader (or writer) and format name for a mesh file: `format` if given,
// else the format whose extension the file has (case-insensitive: CAD writes ".STL").
std::pair<const LoadedPlugin*, std::string> mesh_format_of(const PluginRegistry& registry, const fs::path& file,
                                                           std::string format, bool write = false) {
  if (!format.empty()) return {write ? &registry.mesh_writer(format) : &registry.mesh_format(format), format};
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const LoadedPlugin& p = write ? registry.mesh_writer_for_extension(ext) : registry.mesh_format_for_extension(ext);
  return {&p, entry_name(p.descriptor)};
}

// mesh-info's and mesh-convert's --rotate, --translate, --mirror, --draft,
// --repair: the MeshShaping a config's `transform`, `draft` and `repair` make.
struct ShapeOptions {
  std::vector<std::string> rotate, translate, mirror;
  std::optional<double> draft;
  bool repair = false;
  std::string remesh;  // a YAML mapping, as the config's `remesh`
  bool half_y = false;
  CLI::Option *rotate_option = nullptr, *translate_option = nullptr, *mirror_option = nullptr;
};

void add_shape_options(CLI::App* command, ShapeOptions& o) {
  o.rotate_option = command
                        ->add_option("--rotate", o.rotate,
                                     "AXIS:DEG, rotate about the axis x, y or z through the origin, right-handed "
                                     "(repeatable; the transforms apply in the order given)")
                        ->expected(1)
                        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  o.translate_option = command
                           ->add_option("--translate", o.translate,
                                        "DX,DY,DZ [m], shift every vertex (--translate=-1,0,0 for a negative first)")
                           ->expected(1)
                           ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  o.mirror_option = command->add_option("--mirror", o.mirror, "AXIS, reflect in the plane AXIS = 0 (x, y or z)")
                        ->expected(1)
                        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  command->add_option("--draft", o.draft, "T [m] > 0: after the transforms, put the lowest point at z = -T");
  command->add_flag("--repair", o.repair, "repair the surface before the transforms (as `repair: true`)");
  command->add_option("--remesh", o.remesh,
                      "'{tool: NAME, PARAM: VALUE, ...}': remesh the wetted surface after the clip at z = 0 (as "
                      "`remesh:`; `hydra describe gmsh_remesh`)");
  command->add_flag("--half-y", o.half_y,
                    "with --remesh: the hull is symmetric about y = 0; remesh its half y >= 0, kept as a half "
                    "mesh (GDF ISY = 1; as `symmetry: [y]`)");
}

int cli_axis(const std::string& option, const std::string& arg, const std::string& text) {
  if (text == "x" || text == "y" || text == "z") return text[0] - 'x';
  throw InputError(SourceLocation{option + " " + arg}, "'" + text + "' is not an axis: x, y or z");
}

double cli_number(const std::string& option, const std::string& arg, const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw InputError(SourceLocation{option + " " + arg}, "'" + text + "' is not a number");
}

// The transforms in the order of the command line (CLI11's parse order).
MeshShaping shaping_of(const CLI::App* command, const ShapeOptions& o, const PluginRegistry& registry) {
  MeshShaping shaping;
  std::size_t rotations = 0, translations = 0, mirrors = 0;
  for (const CLI::Option* option : command->parse_order()) {
    MeshTransform t;
    if (option == o.rotate_option) {
      const std::string& arg = o.rotate.at(rotations++);
      const auto colon = arg.find(':');
      if (colon == std::string::npos)
        throw InputError(SourceLocation{"--rotate " + arg}, "expected AXIS:DEG, e.g. --rotate x:180");
      t.kind = MeshTransform::Kind::rotate;
      t.axis = cli_axis("--rotate", arg, arg.substr(0, colon));
      t.degrees = cli_number("--rotate", arg, arg.substr(colon + 1));
    } else if (option == o.translate_option) {
      const std::string& arg = o.translate.at(translations++);
      std::vector<std::string> parts;
      std::stringstream in(arg);
      for (std::string part; std::getline(in, part, ',');) parts.push_back(part);
      if (parts.size() != 3) throw InputError(SourceLocation{"--translate " + arg}, "expected DX,DY,DZ, e.g. 0,0,-2");
      t.kind = MeshTransform::Kind::translate;
      for (int k = 0; k < 3; ++k) t.offset[k] = cli_number("--translate", arg, parts[k]);
    } else if (option == o.mirror_option) {
      const std::string& arg = o.mirror.at(mirrors++);
      t.kind = MeshTransform::Kind::mirror;
      t.axis = cli_axis("--mirror", arg, arg);
    } else {
      continue;
    }
    shaping.transforms.push_back(t);
  }
  if (o.draft) {
    if (!(*o.draft > 0.0))
      throw InputError(SourceLocation{fmt::format("--draft {}", *o.draft)}, "the draft must be > 0 m");
    shaping.draft = o.draft;
  }
  shaping.repair = o.repair;
  shaping.repair_where = SourceLocation{"--repair"};
  if (!o.remesh.empty()) shaping.remesh = remesh_option(o.remesh, registry);
  if (o.half_y && !shaping.remesh)
    throw InputError(SourceLocation{"--half-y"}, "--half-y halves the hull for --remesh: give --remesh too");
  shaping.half_y = o.half_y;
  return shaping;
}

// Reads a mesh file through its plugin, shapes it as a run would (repair,
// transforms, draft, the clip at z = 0: mesh/shaping.hpp) and runs the mesh
// checks on the stored panels (errors name the file's lines), logging their warnings.
Mesh read_checked_mesh(PluginRegistry& registry, const fs::path& file, const std::string& format_option,
                       const MeshShaping& shaping, std::string* format_used = nullptr) {
  if (!fs::is_regular_file(file)) throw InputError(SourceLocation{file.string()}, "mesh file not found");
  const auto [plugin, format] = mesh_format_of(registry, file, format_option);
  Mesh mesh = registry.create_as<MeshReader>(*plugin, ParamSet{})->read(file);
  if (mesh.source().empty()) mesh.set_source(file.string());
  check_coordinates(mesh);
  std::shared_ptr<MeshRemesher> remesher;
  RemeshStep remesh;  // no frequencies: the remesher is told no wavelength
  if (shaping.remesh) {
    remesher = registry.create_as<MeshRemesher>(registry.remesher(shaping.remesh->tool), shaping.remesh->params);
    remesh.remesher = remesher.get();
  }
  mesh = shape_mesh(std::move(mesh), shaping, "", remesh);
  for (const auto& w : check_mesh(mesh)) spdlog::warn("{}", w);
  if (format_used) *format_used = format;
  return mesh;
}

int cmd_mesh_info(PluginRegistry& registry, const fs::path& file, std::string format, const MeshShaping& shaping,
                  std::optional<double> wavelength) {
  registry.load_all();
  const Mesh stored = read_checked_mesh(registry, file, format, shaping, &format);
  const Mesh mesh = stored.reflected();
  const Hydrostatics h = compute_hydrostatics(mesh, MassProperties{}, 1.0, 1.0, Vec3::Zero());
  double waterline = 0.0, wetted = 0.0;
  for (const auto& s : mesh.waterline(1e-6 * mesh.characteristic_length())) waterline += s.length();
  for (const auto& p : mesh.panels()) wetted += p.area;
  fmt::print("file:              {}\nformat:            {}\npanels stored:     {}\npanels (full):     {}\n",
             file.string(), format, stored.size(), mesh.size());
  fmt::print("symmetry planes:   x=0: {}, y=0: {}\nlength scale ULEN: {}\n", mesh.symmetry().x_plane ? "yes" : "no",
             mesh.symmetry().y_plane ? "yes" : "no", mesh.length_scale());
  fmt::print("volume [m^3]:      {:.8g} (x: {:.8g}, y: {:.8g}, z: {:.8g})\n", h.volume, h.volume_estimates.x(),
             h.volume_estimates.y(), h.volume_estimates.z());
  fmt::print("centre of buoyancy [m]: ({:.6g}, {:.6g}, {:.6g})\n", h.cob.x(), h.cob.y(), h.cob.z());
  fmt::print("waterplane area [m^2]:  {:.8g}\nwaterline length [m]:   {:.8g}\n", h.waterplane_area, waterline);
  fmt::print("wetted area [m^2]:      {:.8g}\n", wetted);
  // The quality report (mesh/quality.hpp: size = longest edge, aspect = longest edge / width).
  const MeshQuality q = mesh_quality(mesh);
  fmt::print("panels:            {} quadrilaterals, {} triangles\n", q.quadrilaterals, q.triangles);
  fmt::print("panel area [m^2]:  min {:.4g}, mean {:.4g}, max {:.4g}\n", q.area_min, q.area_mean, q.area_max);
  fmt::print("aspect ratio:      max {:.4g}, 95th percentile {:.4g} (longest edge / width)\n", q.aspect_max,
             q.aspect_p95);
  fmt::print("panel size [m]:    max {:.4g}, mean {:.4g} (longest edge)\n", q.size_max, q.size_mean);
  if (q.size_waterline > 0.0)
    fmt::print("waterline size [m]: {:.4g}, {:.3g} of the mean (grading)\n", q.size_waterline, q.waterline_grading);
  if (wavelength) {
    const double per = panels_per_wavelength(q, *wavelength);
    fmt::print(
        "panels per wavelength: {:.4g} (wavelength {:g} m / largest panel {:.4g} m; 5 to 8 at least, the "
        "rule of thumb of WAMIT's and Capytaine's users)\n",
        per, *wavelength, q.size_max);
  }
  return 0;
}

// hydra mesh-convert IN OUT: read and check IN, write OUT; formats from the
// extensions unless given. Formats without symmetry flags get the full body.
int cmd_mesh_convert(PluginRegistry& registry, const fs::path& in, const fs::path& out, const std::string& in_format,
                     const std::string& out_format_option, const MeshShaping& shaping) {
  std::string read_format;
  const Mesh mesh = read_checked_mesh(registry, in, in_format, shaping, &read_format);
  const auto [writer, out_format] = mesh_format_of(registry, out, out_format_option, true);
  registry.create_as<MeshWriter>(*writer, ParamSet{})->write(mesh, out);
  fmt::print("{} ({}, {} panels) -> {} ({})\n", in.string(), read_format, mesh.size(), out.string(), out_format);
  return 0;
}

struct CompareArgs {
  std::string result;
  std::vector<std::string> references;
  std::string result_column = "period", reference_column = "period";
  double depth = 0.0;  // 0: the reference's .out, else infinite
  double g = 9.80665;
  std::string output;
  std::string plots;  // directory of SVG plots, one per row with frequencies (empty: none)
  std::optional<double> max_relative;
  double max_omega = std::numeric_limits<double>::infinity();
};

std::string number_or_blank(double v, const char* format) {
  return std::isnan(v) ? std::string() : fmt::format(fmt::runtime(format), v);
}

// --plots DIR: DIR/<quantity>_<i>[_<j>].svg for each row with frequencies,
// from the same results the rows were computed from.
void write_comparison_plots(const fs::path& dir, const RunResults& result, const RunResults& reference,
                            const std::vector<ComparisonRow>& rows) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw Error(dir.string() + ": cannot create the plot directory: " + error.message());
  int written = 0;
  for (const auto& row : rows) {
    const ComparisonSeries series = comparison_series(result, reference, row);
    if (series.reference_omega.empty()) continue;  // restoring
    plot::write_svg(plot::comparison_plot(row, series), dir / (plot::comparison_plot_name(row) + ".svg"));
    ++written;
  }
  spdlog::info("{} plots written to {}", written, dir.string());
}

// hydra compare RESULT REFERENCE...: both sides read by the reader of the
// defaults' format (defaults.yaml: wamit) with the same rho, g and length
// scale, so that relative differences are those of the non-dimensional files
// (docs/results.md, "hydra compare").
int cmd_compare(PluginRegistry& registry, const CompareArgs& a) {
  const RunDefaults& defaults = run_defaults();
  const std::string& format = defaults.compare_format;
  const LoadedPlugin& plugin = registry.result_reader(format);
  const auto reader = registry.create_as<ResultReader>(plugin, ParamSet::defaults(plugin.descriptor.params));
  const auto& specs = std::get<ResultReaderSpec>(plugin.descriptor.spec).params;
  ParamSet common = ParamSet::defaults(specs);
  const auto set = [&](ParamSet& params, const std::string& setting, ParamValue value) {
    const std::string& name = defaults.compare_parameter(setting);
    if (std::none_of(specs.begin(), specs.end(), [&](const ParamSpec& p) { return p.name == name; }))
      throw InputError(defaults.compare_where, fmt::format("compare.parameters.{}: the {} reader has no parameter '{}'",
                                                           setting, format, name));
    params.set(name, std::move(value));
  };
  set(common, "rho", 1025.0);
  set(common, "g", a.g);
  set(common, "length_scale", 1.0);
  ParamSet result_params = common, reference_params = common;
  set(result_params, "first_column", a.result_column);
  set(reference_params, "first_column", a.reference_column);
  set(reference_params, "depth", a.depth);
  const RunResults result = up_to_omega(reader->read({fs::path(a.result)}, result_params), a.max_omega);
  const std::vector<fs::path> references(a.references.begin(), a.references.end());
  const RunResults reference = up_to_omega(reader->read(references, reference_params), a.max_omega);
  const auto rows = compare_results(result, reference);
  if (rows.empty()) throw InputError("nothing to compare: the result and the reference hold no quantity in common");

  fmt::print("{:<20} {:>4} {:>4} {:>7} {:>12} {:>12} {:>12} {:>11} {:>11} {:>8}\n", "quantity", "i", "j", "points",
             "max_abs", "ref_peak", "max_rel", "omega", "period", "heading");
  for (const auto& r : rows) {
    const bool headed = !std::isnan(r.omega) && r.quantity != "added_mass" && r.quantity != "damping";
    const double period = r.omega == 0.0 ? std::numeric_limits<double>::infinity() : 2.0 * std::numbers::pi / r.omega;
    fmt::print("{:<20} {:>4} {:>4} {:>7} {:>12.4e} {:>12.4e} {:>12.4e} {:>11} {:>11} {:>8}\n", r.quantity, r.i,
               r.j > 0 ? std::to_string(r.j) : "", r.points, r.max_absolute, r.reference_peak, r.max_relative,
               number_or_blank(r.omega, "{:.6g}"), number_or_blank(std::isnan(r.omega) ? r.omega : period, "{:.6g}"),
               headed ? fmt::format("{:g}", r.heading_deg) : "");
  }
  const fs::path where = fs::is_directory(a.result) ? fs::path(a.result) : fs::path(a.result).parent_path();
  const fs::path csv = a.output.empty() ? where / "comparison.csv" : fs::path(a.output);
  text::write_file(csv, csv_text(comparison_table(rows)), "comparison");
  spdlog::info("comparison written to {}", csv.string());
  if (!a.plots.empty()) write_comparison_plots(a.plots, result, reference, rows);

  if (a.max_relative) {
    const auto worst = std::max_element(rows.begin(), rows.end(),
                                        [](const auto& x, const auto& y) { return x.max_relative < y.max_relative; });
    const auto above =
        std::count_if(rows.begin(), rows.end(), [&](const auto& r) { return r.max_relative > *a.max_relative; });
    if (above > 0) {
      fmt::print(stderr, "hydra: compare: {} of {} rows above --max-relative {:g} (largest: {} {} {} at {:.4e})\n",
                 above, rows.size(), *a.max_relative, worst->quantity, worst->i,
                 worst->j > 0 ? std::to_string(worst->j) : "", worst->max_relative);
      return 1;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"HydRA: Hydrodynamic Response Analysis, a potential-flow panel code"};
  app.set_version_flag("--version", std::string("hydra ") + kVersion);
  app.require_subcommand(1);
  // Global options after the subcommand too: `hydra plugins --plugin-path DIR`.
  app.fallthrough();
  int verbosity = 0;
  bool quiet = false;
  std::vector<std::string> plugin_paths;
  app.add_flag("-v,--verbose", verbosity, "debug messages");
  app.add_flag("-q,--quiet", quiet, "only errors");
  app.add_option("--plugin-path", plugin_paths, "extra plugin directory (searched after HYDRA_PLUGIN_PATH)");

  std::string config_file, name, mesh_file, mesh_format;
  auto* run = app.add_subcommand("run", "run a pipeline config");
  run->add_option("config", config_file, "YAML config")->required();
  std::vector<std::string> overrides;
  run->add_option("--set", overrides,
                  "KEY=VALUE: set a config value over the file's (KEY a dotted path such as "
                  "frequencies.omega or bodies.0.lid, VALUE YAML); repeatable");
  bool resume = false;
  run->add_flag("--resume", resume,
                "continue an interrupted run: take the finished frequencies of OUTDIR/checkpoint "
                "and solve only the others (the inputs must be the same; frequencies may be added)");
  auto* check = app.add_subcommand("check", "validate a config (and its meshes) without solving");
  check->add_option("config", config_file, "YAML config")->required();
  check->add_option("--set", overrides, "KEY=VALUE: as for run");
  auto* plugins = app.add_subcommand("plugins", "list the plugins found");
  auto* describe = app.add_subcommand("describe", "print a plugin's parameters or a config section's keys");
  describe
      ->add_option("name", name,
                   "a plugin's name, or a config section (environment, bodies, frequencies, "
                   "headings, solver, parallel, outputs, plugins, config)")
      ->required();
  std::string describe_format_name = "text";
  describe->add_option("--format", describe_format_name, "text, markdown or json");
  auto* mesh_info = app.add_subcommand("mesh-info", "read a mesh file, check it and print its geometry");
  mesh_info->add_option("mesh", mesh_file, "mesh file")->required();
  mesh_info->add_option("--format", mesh_format, "mesh format (default: from the extension)");
  ShapeOptions info_shape, convert_shape;
  add_shape_options(mesh_info, info_shape);
  std::optional<double> wavelength;
  mesh_info->add_option("--wavelength", wavelength, "L [m]: also print the panels per wavelength L")
      ->check(CLI::PositiveNumber);

  std::string convert_in, convert_out, convert_in_format, convert_out_format;
  auto* mesh_convert = app.add_subcommand("mesh-convert", "read a mesh file, check it and write it in another format");
  mesh_convert->add_option("in", convert_in, "mesh file to read")->required();
  mesh_convert->add_option("out", convert_out, "mesh file to write")->required();
  mesh_convert->add_option("--in-format", convert_in_format,
                           "format of IN (default: from its extension: .gdf .pnl .dat .stl .msh)");
  mesh_convert->add_option("--out-format", convert_out_format,
                           "format of OUT (default: from its extension; stl_ascii for an ASCII STL)");
  add_shape_options(mesh_convert, convert_shape);

  CompareArgs compare_args;
  auto* compare = app.add_subcommand(
      "compare", "compare a run's WAMIT files with reference WAMIT/HAMS files (writes comparison.csv)");
  compare->add_option("result", compare_args.result, "HydRA output directory with wamit files, or their stem")
      ->required();
  compare
      ->add_option("references", compare_args.references,
                   "reference stems (every WAMIT file of that stem) or files (.1 .3 .3fk .3sc .4 .hst .7 .8 .9 .out)")
      ->required();
  compare->add_option("--reference-first-column", compare_args.reference_column, "first column of the reference files")
      ->check(CLI::IsMember({"period", "omega", "wavenumber"}));
  compare
      ->add_option("--result-first-column", compare_args.result_column,
                   "first column of the result files (the writer's first_column)")
      ->check(CLI::IsMember({"period", "omega"}));
  compare
      ->add_option("--depth", compare_args.depth,
                   "water depth [m] for reference wavenumbers (default: the .out's, else infinite)")
      ->check(CLI::PositiveNumber);
  compare->add_option("--g", compare_args.g, "gravity [m/s^2] (default 9.80665)")->check(CLI::PositiveNumber);
  compare->add_option("--output", compare_args.output,
                      "comparison CSV file (default: RESULT's directory/comparison.csv)");
  compare->add_option("--plots", compare_args.plots,
                      "directory (created) of SVG plots of result and reference against omega, one per row");
  compare
      ->add_option("--max-omega", compare_args.max_omega,
                   "leave out wave frequencies above this [rad/s] on both sides, e.g. where the mesh no longer "
                   "resolves the waves (limits 0 and infinity are kept)")
      ->check(CLI::PositiveNumber);
  compare
      ->add_option("--max-relative", compare_args.max_relative, "exit 1 if any row's max_relative exceeds this value")
      ->check(CLI::NonNegativeNumber);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  set_up_logging(verbosity, quiet);

  try {
    PluginRegistry registry;
    registry.add_default_search_paths();
    for (const auto& p : plugin_paths) registry.add_search_path(p);
    if (*run) {
      const RunConfig config = load_config(config_file, registry, overrides);
      RunMetadata metadata;
      metadata.config_file = config_file;
      metadata.config_text = config.text;  // what was parsed, even if the file changes during the run
      metadata.overrides = overrides;
      catch_interrupts();
      const RunResults results = run_pipeline(config, registry, std::move(metadata), RunOptions{resume});
      return run_exit_code(config, results);
    }
    if (*check) return cmd_check(registry, config_file, overrides);
    registry.load_all();
    if (*plugins) return cmd_plugins(registry);
    if (*describe) return cmd_describe(registry, name, describe_format_name);
    if (*mesh_info)
      return cmd_mesh_info(registry, mesh_file, mesh_format, shaping_of(mesh_info, info_shape, registry), wavelength);
    if (*mesh_convert)
      return cmd_mesh_convert(registry, convert_in, convert_out, convert_in_format, convert_out_format,
                              shaping_of(mesh_convert, convert_shape, registry));
    if (*compare) return cmd_compare(registry, compare_args);
  } catch (const InputError& e) {
    fmt::print(stderr, "hydra: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "hydra: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
