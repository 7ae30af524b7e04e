#include "config/defaults.hpp"

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <mutex>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>
#include <boost/dll/runtime_symbol_info.hpp>

#include "hydra/util/suggest.hpp"

namespace fs = std::filesystem;

namespace hydra {

namespace {

SourceLocation at(const fs::path& file, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.is_null() ? SourceLocation{file.string()} : SourceLocation{file.string(), m.line + 1, m.column + 1};
}

// The mapping `key` of `parent`, with exactly `keys` (each a name).
YAML::Node section(const fs::path& file, const YAML::Node& parent, const std::string& key,
                   const std::vector<std::string>& keys) {
  const YAML::Node n = parent[key];
  if (!n || !n.IsMap()) throw InputError(at(file, n ? n : parent), "expected a mapping '" + key + "'");
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.IsScalar() ? it->first.Scalar() : "";
    if (std::find(keys.begin(), keys.end(), k) == keys.end())
      throw InputError(at(file, it->first), key + ": unknown key '" + k + "'" + suggestion_suffix(k, keys));
  }
  for (const auto& k : keys)
    if (!n[k]) throw InputError(at(file, n), key + ": missing key '" + k + "'");
  return n;
}

std::string name(const fs::path& file, const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar() || n.Scalar().empty()) throw InputError(at(file, n), what + ": expected a plugin or format name");
  return n.Scalar();
}

}  // namespace

const std::string& RunDefaults::compare_parameter(const std::string& setting) const {
  const auto it = compare_parameters.find(setting);
  if (it == compare_parameters.end())
    throw InputError(compare_where, "compare.parameters: no name for '" + setting + "'");
  return it->second;
}

RunDefaults read_defaults(const fs::path& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw InputError(SourceLocation{file.string()}, "defaults file not found");
  } catch (const YAML::Exception& e) {
    throw InputError(SourceLocation{file.string(), e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(SourceLocation{file.string()}, "expected a mapping of green, outputs, compare");
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string k = it->first.IsScalar() ? it->first.Scalar() : "";
    if (k != "green" && k != "outputs" && k != "compare")
      throw InputError(at(file, it->first),
                       "unknown key '" + k + "'" + suggestion_suffix(k, {"green", "outputs", "compare"}));
  }
  RunDefaults d;
  d.file = file;
  const YAML::Node green = section(file, root, "green", {"infinite_depth", "finite_depth"});
  d.infinite_depth_green = name(file, green["infinite_depth"], "green.infinite_depth");
  d.finite_depth_green = name(file, green["finite_depth"], "green.finite_depth");
  d.green_where = at(file, green);
  const YAML::Node formats = section(file, root, "outputs", {"formats"})["formats"];
  if (!formats.IsSequence() || formats.size() == 0)
    throw InputError(at(file, formats), "outputs.formats: expected a list of one or more output formats");
  for (const auto& f : formats) d.formats.push_back(name(file, f, "outputs.formats"));
  d.formats_where = at(file, formats);
  const YAML::Node compare = section(file, root, "compare", {"format", "parameters"});
  d.compare_format = name(file, compare["format"], "compare.format");
  const std::vector<std::string> settings = {"rho", "g", "length_scale", "first_column", "depth"};
  const YAML::Node parameters = section(file, compare, "parameters", settings);
  for (const auto& s : settings) d.compare_parameters[s] = name(file, parameters[s], "compare.parameters." + s);
  d.compare_where = at(file, parameters);
  return d;
}

const RunDefaults& run_defaults() {
  static std::once_flag once;
  static RunDefaults defaults;
  static std::exception_ptr failure;
  std::call_once(once, [] {
    try {
      if (const char* env = std::getenv("HYDRA_DEFAULTS"); env && *env) {
        defaults = read_defaults(env);
        return;
      }
      const fs::path dir = boost::dll::program_location().parent_path();
      const std::vector<fs::path> candidates = {dir / "defaults.yaml",
                                                dir / ".." / "share" / "hydra" / "defaults.yaml"};
      for (const auto& c : candidates)
        if (fs::is_regular_file(c)) {
          defaults = read_defaults(c.lexically_normal());
          return;
        }
      throw InputError(SourceLocation{candidates[0].string()},
                       fmt::format("hydra's defaults file is missing (nor {}): the plugins a config may leave out "
                                   "are named there; reinstall hydra, or set HYDRA_DEFAULTS to such a file",
                                   candidates[1].lexically_normal().string()));
    } catch (...) {
      failure = std::current_exception();
    }
  });
  if (failure) std::rethrow_exception(failure);
  return defaults;
}

}  // namespace hydra
