#include "run/metadata.hpp"

#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <map>
#include <tuple>

#include <spdlog/spdlog.h>

#include "hydra/dofs.hpp"
#include "hydra/version.hpp"
#include "run/sweep.hpp"

namespace hydra {

namespace {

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
std::vector<RunMetadata::PluginUse> plugins_used(const PreparedRun& run, const PluginRegistry& registry) {
  std::vector<RunMetadata::PluginUse> out;
  auto add = [&](const std::string& role, const LoadedPlugin& p) {
    const auto same = [&](const RunMetadata::PluginUse& u) { return u.role == role && u.name == p.descriptor.name; };
    if (std::none_of(out.begin(), out.end(), same))
      out.push_back({role, p.descriptor.name, to_string(p.descriptor.kind), p.descriptor.version});
  };
  for (const auto& body : run.config.bodies) {
    add("mesh", registry.get(body.mesh.plugin, PluginKind::io));
    if (body.lid && !body.lid_mesh.file.empty()) add("mesh", registry.get(body.lid_mesh.plugin, PluginKind::io));
  }
  for (const auto& g : run.greens) add("green", *g.plugin);
  for (const auto& d : run.drifts) add("drift", *d.plugin);
  for (const auto& w : run.writers) add("output", *w.plugin);
  return out;
}

}  // namespace

void start_metadata(RunMetadata& m, const PreparedRun& run, const PluginRegistry& registry, std::time_t started) {
  if (m.config_file.empty()) m.config_file = run.config.file.string();
  m.hydra_version = kVersion;
  m.started = local_time_iso8601(started);
  m.host = host_name();
  m.threads = run_threads(run.config.parallel);
  m.plugins = plugins_used(run, registry);
  for (const auto& b : run.bodies)
    m.panels.push_back({b.name, static_cast<int>(b.hull.size()), static_cast<int>(b.lid.size())});
}

void log_drift_comparison(const RunResults& results) {
  const auto rows = compare_drift(results);
  if (rows.empty()) return;
  spdlog::info("mean drift, largest difference over frequency and heading between methods:");
  for (const auto& c : rows)
    spdlog::info("  {} {} {:<5} {:>12} vs {:<12}: {:10.4g} (absolute), {:6.2f}% of the peak", c.green,
                 results.bodies[c.body].name, dof_name(c.dof), c.method_a, c.method_b, c.max_absolute,
                 100.0 * c.max_relative);
}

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

}  // namespace hydra
