#pragma once
// What a plugin says about itself: the single source for `hydra plugins`,
// `hydra describe NAME` and for validating the plugin's part of a config.
//
// A plugin is one shared library holding one or more entries (plugin.hpp:
// HYDRA_PLUGIN, hydra::entry<T>), each a class the core can make an object
// of, in the role of the interface the class derives from: a gdf library
// holds a mesh reader and a mesh writer, primitives six mesh generators. A
// PluginDescriptor describes one entry; its role data is the role's Spec.

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace hydra {

// The kind of a plugin, as `hydra plugins` and the run's metadata name it.
enum class PluginKind { green, drift, io };

const char* to_string(PluginKind kind);

// What an entry is: the interface its class derives from (GreenFunction,
// DriftMethod, MeshReader, MeshWriter, MeshGenerator, ResultWriter,
// ResultReader, MeshRemesher), in RoleSpec's order.
enum class PluginRole {
  green_function,
  drift_method,
  mesh_reader,
  mesh_writer,
  mesh_generator,
  result_writer,
  result_reader,
  mesh_remesher
};

const char* to_string(PluginRole role);  // "green function", "mesh reader", ...

constexpr PluginKind kind_of(PluginRole role) {
  if (role == PluginRole::green_function) return PluginKind::green;
  if (role == PluginRole::drift_method) return PluginKind::drift;
  return PluginKind::io;
}

enum class ParamType { real, integer, boolean, string, real_list };

const char* to_string(ParamType type);

// A parameter's value. Integers are stored as long long, lists as vector<double>.
using ParamValue = std::variant<bool, long long, double, std::string, std::vector<double>>;

// Human-readable rendering of a value ("1.5", "true", "[0, 1]", "'abc'").
std::string to_string(const ParamValue& value);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::real;
  std::string unit;                         // SI unit, "" if dimensionless or not numeric
  std::optional<ParamValue> default_value;  // absent: the parameter is required
  std::optional<double> min;                // inclusive bounds for real/integer (and list entries)
  std::optional<double> max;
  std::vector<std::string> choices;  // allowed values of a string parameter (empty: any)
  std::string doc;                   // one line
  bool min_exclusive = false;        // true: values must be > min (e.g. a length > 0)
};

// The role data of each interface (its Spec, given to hydra::entry<T>): the
// name the registry finds the entry by in its role, and what the run must
// know of it before making one. (Members other than the name default to
// empty, so that a designated initializer may leave them out.)
struct GreenFunctionSpec {};  // found by its plugin's name (config: green)
struct DriftMethodSpec {};    // found by its plugin's name (config: drift)

// A mesh file format read (config: mesh: {file, format}; `hydra mesh-info`).
struct MeshReaderSpec {
  std::string format;                     // config: mesh: {format: NAME}
  std::vector<std::string> extensions{};  // ".gdf"; used when `format` is omitted
};

// A mesh file format written (`hydra mesh-convert`).
struct MeshWriterSpec {
  std::string format;
  std::vector<std::string> extensions{};
};

// A mesh generator (config: mesh: {generator: NAME, PARAM: VALUE, ...}).
struct GeneratorSpec {
  std::string name;
  std::string summary{};            // one line
  std::vector<ParamSpec> params{};  // given to MeshGenerator::generate()
};

// A result format written into outputs.directory (config: outputs.formats).
struct ResultWriterSpec {
  std::string format;
  // The writer reads RunResults::panel_fields (per-panel geometry and
  // pressures, large): the pipeline fills them only when a writer chosen in
  // outputs.formats says so.
  bool needs_panel_fields = false;
};

// A result format read back (`hydra compare`).
struct ResultReaderSpec {
  std::string format;
  std::vector<ParamSpec> params{};  // given to ResultReader::read()
};

// A remesher of a body's wetted surface (config: bodies[i].mesh.remesh:
// {tool: NAME, PARAM: VALUE, ...}; mesh/remesher.hpp). Its parameters are
// the entry's own (PluginDescriptor::params), given to create().
struct RemesherSpec {
  std::string tool;       // config: mesh.remesh.tool: NAME
  std::string summary{};  // one line
};

// In PluginRole's order: the alternative an entry holds is its role.
using RoleSpec = std::variant<GreenFunctionSpec, DriftMethodSpec, MeshReaderSpec, MeshWriterSpec, GeneratorSpec,
                              ResultWriterSpec, ResultReaderSpec, RemesherSpec>;

// One entry of a plugin. hydra::entry<T> fills it from T and its Spec,
// HYDRA_PLUGIN with the plugin's name, version and summary: kind, role and
// spec follow T, so they cannot disagree with the class.
struct PluginDescriptor {
  std::string name;  // the plugin's (one for all entries of a library): `hydra describe NAME`
  PluginKind kind = PluginKind::io;
  PluginRole role = PluginRole::result_writer;
  std::string version;
  int abi_version = 0;
  std::string summary;            // one line, the plugin's
  std::vector<ParamSpec> params;  // given to the entry's create(): a Green function's, drift method's, result
                                  // writer's, remesher's
  RoleSpec spec;
};

// The name an entry is found by in its role: its format, generator or
// remeshing tool, or for a Green function or drift method its plugin's name.
const std::string& entry_name(const PluginDescriptor& descriptor);

// Finds a parameter spec by name, nullptr if absent.
const ParamSpec* find_param(const std::vector<ParamSpec>& specs, const std::string& name);

}  // namespace hydra
