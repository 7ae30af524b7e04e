#pragma once
// What a plugin says about itself: the single source for `hydra plugins`,
// `hydra describe NAME` and for validating the plugin's part of a config.

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace hydra {

enum class PluginKind { green, drift, io };

const char* to_string(PluginKind kind);

enum class ParamType { real, integer, boolean, string, real_list };

const char* to_string(ParamType type);

// A parameter's value. Integers are stored as long long, lists as vector<double>.
using ParamValue = std::variant<bool, long long, double, std::string, std::vector<double>>;

// Human-readable rendering of a value ("1.5", "true", "[0, 1]", "'abc'").
std::string to_string(const ParamValue& value);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::real;
  std::string unit;                       // SI unit, "" if dimensionless or not numeric
  std::optional<ParamValue> default_value;  // absent: the parameter is required
  std::optional<double> min;              // inclusive bounds for real/integer (and list entries)
  std::optional<double> max;
  std::vector<std::string> choices;       // allowed values of a string parameter (empty: any)
  std::string doc;                        // one line
  bool min_exclusive = false;             // true: values must be > min (e.g. a length > 0)
};

// A named mesh generator offered by an I/O plugin (config: mesh: {generator: NAME, ...}).
struct GeneratorSpec {
  std::string name;
  std::string summary;
  std::vector<ParamSpec> params;
};

// A mesh file format an I/O plugin reads and/or writes.
struct MeshFormatSpec {
  std::string name;                     // config: mesh: {format: NAME}
  std::vector<std::string> extensions;  // ".gdf"; used when `format` is omitted
  bool can_read = false;
  bool can_write = false;
};

struct PluginDescriptor {
  std::string name;
  PluginKind kind = PluginKind::io;
  std::string version;
  int abi_version = 0;
  std::string summary;            // one line
  std::vector<ParamSpec> params;  // parameters of the plugin itself

  // I/O plugins only: what they provide.
  std::vector<MeshFormatSpec> mesh_formats;
  std::vector<std::string> result_formats;  // config: outputs.formats (written; `params` go to the writer)
  std::vector<std::string> readable_result_formats;  // read back by IoPlugin::read_results (hydra compare)
  std::vector<ParamSpec> reader_params;               // parameters of read_results
  // A result writer that reads RunResults::panel_fields (per-panel geometry
  // and pressures, large): the pipeline fills them only when a writer chosen
  // in outputs.formats says so.
  bool needs_panel_fields = false;
  std::vector<GeneratorSpec> generators;
};

// Finds a parameter spec by name, nullptr if absent.
const ParamSpec* find_param(const std::vector<ParamSpec>& specs, const std::string& name);

}  // namespace hydra
