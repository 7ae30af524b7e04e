#pragma once
// The plugins hydra takes where a config, or `hydra compare`, names none:
// data, not code (core/defaults.yaml; docs/config.md, "Defaults"), so that
// core names no plugin.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "hydra/error.hpp"

namespace hydra {

struct RunDefaults {
  std::filesystem::path file;  // where they were read
  // Without `green`: the Green function of an infinite and of a finite depth.
  std::string infinite_depth_green, finite_depth_green;
  SourceLocation green_where;
  // Without `outputs.formats`.
  std::vector<std::string> formats;
  SourceLocation formats_where;
  // hydra compare: the readable result format, and its reader's name of each
  // setting compare gives (rho, g, length_scale, first_column, depth).
  std::string compare_format;
  std::map<std::string, std::string> compare_parameters;
  SourceLocation compare_where;

  // The reader's name of compare's `setting`; InputError at the file if none.
  const std::string& compare_parameter(const std::string& setting) const;
};

// Reads and checks a defaults file; InputError naming its line otherwise.
RunDefaults read_defaults(const std::filesystem::path& file);

// The defaults of this hydra, read once: HYDRA_DEFAULTS if set, else
// defaults.yaml beside the executable (the build tree), else
// ../share/hydra/defaults.yaml from it (an installation); InputError naming
// where they were looked for if there are none.
const RunDefaults& run_defaults();

}  // namespace hydra
