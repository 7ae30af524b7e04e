#pragma once
// Interface of I/O plugins: mesh readers and writers, mesh generators and
// result writers. A plugin overrides what its descriptor says it provides
// (mesh_formats, generators, result_formats, readable_result_formats); the
// rest throws.

#include <filesystem>
#include <string>
#include <vector>

#include <boost/config.hpp>

#include "hydra/mesh/mesh.hpp"
#include "hydra/plugin/plugin.hpp"
#include "hydra/results.hpp"

namespace hydra {

class BOOST_SYMBOL_VISIBLE IoPlugin : public Plugin {
 public:
  ~IoPlugin() override;

  // Reads a mesh file. Coordinates are dimensional, in metres, as in the
  // file; a WAMIT ULEN (the length for non-dimensional output, not a scale
  // factor) goes to Mesh::length_scale(). A half/quarter mesh comes back as
  // stored, with stored_symmetry() set.
  // Errors are hydra::InputError naming the file and line.
  virtual Mesh read_mesh(const std::filesystem::path& file, const std::string& format) const;

  virtual void write_mesh(const Mesh& mesh, const std::filesystem::path& file,
                          const std::string& format) const;

  // Generates a mesh; `params` were validated against the generator's spec.
  virtual Mesh generate_mesh(const std::string& generator, const ParamSet& params) const;

  // Writes the run's results into `directory` (which exists).
  virtual void write_results(const RunResults& results, const std::filesystem::path& directory,
                             const std::string& format) const;

  // Reads results back from `paths` (each a file or a stem naming every file
  // of the format that exists with it), merged into one RunResults; `params`
  // were filled from the descriptor's reader_params. Errors are
  // hydra::InputError naming the file and line.
  virtual RunResults read_results(const std::vector<std::filesystem::path>& paths, const std::string& format,
                                  const ParamSet& params) const;
};

}  // namespace hydra
