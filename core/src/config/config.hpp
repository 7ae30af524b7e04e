#pragma once
// The run configuration (YAML), validated key by key: docs/config.md.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bem/linear_solve.hpp"
#include "hydra/error.hpp"
#include "hydra/hydrostatics/hydrostatics.hpp"
#include "hydra/plugin/params.hpp"
#include "hydra/results.hpp"
#include "mesh/shaping.hpp"

namespace hydra {

class PluginRegistry;

// A plugin named in the config with its validated parameters.
struct PluginChoice {
  std::string plugin;
  ParamSet params;
  SourceLocation where;
};

struct MeshChoice {
  // Exactly one of file / generator is set.
  std::filesystem::path file;  // absolute (resolved against the config's directory)
  std::string format;          // mesh format name (from `format` or the extension)
  std::string generator;
  ParamSet generator_params;
  std::string plugin;  // the I/O plugin that reads or generates it
  SourceLocation where;
  // transform, draft, repair, remesh: what shape_mesh does to the mesh read
  // (mesh/shaping.hpp); a lid file takes none of them.
  MeshShaping shaping;
};

struct BodyConfig {
  std::string name;
  MeshChoice mesh;
  bool fixed = false;
  std::optional<MassProperties> mass;   // required unless fixed
  std::optional<Vec3> reference_point;  // default: the CoG (origin for a fixed body without mass)
  Mat6 external_stiffness = Mat6::Zero();
  Mat6 external_damping = Mat6::Zero();
  // Vertical symmetry planes of the (full) mesh, `symmetry: [x, y]` or
  // {x_plane: true, y_plane: true}; added to those of a half mesh's file.
  Symmetry symmetry;
  SourceLocation symmetry_where;
  // Interior free-surface lid for irregular-frequency removal (solver.hpp):
  // `lid: true` builds it from the waterline (lid.hpp), `lid: {file: ...,
  // format: ...}` reads it (lid_mesh.file set); `lid: false` or absent: none.
  bool lid = false;
  MeshChoice lid_mesh;
  SourceLocation lid_where;
  SourceLocation where;
};

struct OutputConfig {
  std::filesystem::path directory;  // relative paths are relative to the working directory
  std::vector<std::string> formats;
  // The writer's parameters, one per format (its descriptor's defaults for a
  // plain name, validated values for `{plugin: NAME, PARAM: VALUE, ...}`).
  std::vector<ParamSet> format_params;
  // Where each format was given (its list entry; `outputs` or the file for
  // the defaults), for a writer's refusal of its parameters.
  std::vector<SourceLocation> format_where;
  int kochin_directions = 0;  // > 0: write kochin.csv at this many equally spaced directions (deep water)
};

// `parallel`: how a frequency sweep uses the threads (docs/config.md,
// docs/performance.md "Frequencies in parallel").
enum class ConcurrentFrequencies { automatic, yes, no };

struct ParallelConfig {
  int threads = 0;  // 0: automatic (OpenMP's default: OMP_NUM_THREADS, else the cores this process may use)
  // yes: up to `threads` frequencies at once, one thread each; no: one at a
  // time on all threads; automatic: by problem size and memory.
  ConcurrentFrequencies frequencies = ConcurrentFrequencies::automatic;
};

struct RunConfig {
  std::filesystem::path file;
  std::string text;  // the file as read and parsed, before --set (RunMetadata::config_text)
  std::string name;
  Environment environment;
  std::vector<BodyConfig> bodies;
  std::vector<double> omegas;        // rad/s; 0 and +infinity are the limiting frequencies
  std::vector<double> headings_deg;  // WAMIT convention, degrees
  std::vector<PluginChoice> greens;
  std::vector<PluginChoice> drifts;
  OutputConfig outputs;
  ParallelConfig parallel;
  std::vector<std::filesystem::path> plugin_paths;
  LinearSolveOptions linear_solver;  // `solver`: how the boundary-integral systems are solved

  bool hydrostatics_only() const { return omegas.empty(); }
};

// Reads and validates `file`. Adds the config's plugins.paths to `registry`,
// loads all plugins, and validates plugin names and parameters against their
// descriptors. Throws InputError "file:line:col: ..." on the first problem.
// `overrides` are "KEY=VALUE" settings applied over the file before
// validation (hydra run --set): KEY a dotted path (bodies.0.lid), VALUE YAML.
RunConfig load_config(const std::filesystem::path& file, PluginRegistry& registry,
                      const std::vector<std::string>& overrides = {});

// `hydra mesh-info` / `mesh-convert --remesh '{tool: gmsh, panels: 2400}'`:
// the YAML mapping a config's `remesh` holds, validated the same way.
RemeshRequest remesh_option(const std::string& text, const PluginRegistry& registry);

}  // namespace hydra
