#pragma once
// One mesh format's reader (and the writers of its plugin), loaded through
// the registry as the hydra executable loads them, with scratch files for
// its tests (the tests of mesh format plugins: gmsh, nemoh, hams, stl).
#include <filesystem>
#include <memory>
#include <string>

#include "hydra/io/mesh_io.hpp"
#include "hydra/mesh/mesh.hpp"
#include "hydra/testing/plugins.hpp"

namespace hydra::testing {

class MeshReader {
 public:
  // The mesh reader of format `format` of plugin `plugin` (libhydra_plugin_<plugin>.so
  // of `dirs`): an Error if that plugin has none.
  MeshReader(const std::string& plugin, std::string format, const PluginDirectories& dirs = plugin_directories());
  Mesh read(const std::filesystem::path& file) const { return reader_->read(file); }
  // `file` read and shaped as a run's body mesh without transforms
  // (core/src/mesh/shaping.hpp): its orientation checked, clipped at z = 0.
  Mesh read_wetted(const std::filesystem::path& file) const;
  // Writes `mesh` in mesh format `format` of the same plugin (an Error if it writes none such).
  void write(const Mesh& mesh, const std::filesystem::path& file, const std::string& format) const;

  // `content` as the file `name` of this reader's scratch directory.
  std::filesystem::path write_text(const std::string& name, const std::string& content) const;

  // Reading `content` fails with an InputError at `line` (0: none named)
  // that names the file and says `fragment` (GoogleTest failures otherwise).
  void expect_error(const std::string& name, const std::string& content, int line, const std::string& fragment) const;

 private:
  std::string plugin_, format_;
  PluginDirectories dirs_;
  std::shared_ptr<hydra::MeshReader> reader_;
};

}  // namespace hydra::testing
