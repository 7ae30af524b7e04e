#pragma once
// One mesh reader's I/O plugin, loaded through the registry as the hydra
// executable loads it, with scratch files for its tests (the tests of mesh
// reader plugins: gmsh, nemoh, hams, stl).
#include <filesystem>
#include <memory>
#include <string>

#include "hydra/io/io_plugin.hpp"
#include "hydra/mesh/mesh.hpp"
#include "hydra/testing/plugins.hpp"

namespace hydra::testing {

class MeshReader {
 public:
  // Plugin `plugin` (libhydra_plugin_<plugin>.so of `dirs`), reading mesh format `format`.
  MeshReader(const std::string& plugin, std::string format, const PluginDirectories& dirs = plugin_directories());
  const IoPlugin& io() const { return *io_; }
  Mesh read(const std::filesystem::path& file) const { return io_->read_mesh(file, format_); }

  // `content` as the file `name` of this reader's scratch directory.
  std::filesystem::path write_text(const std::string& name, const std::string& content) const;

  // Reading `content` fails with an InputError at `line` (0: none named)
  // that names the file and says `fragment` (GoogleTest failures otherwise).
  void expect_error(const std::string& name, const std::string& content, int line, const std::string& fragment) const;

 private:
  std::string format_;
  std::shared_ptr<IoPlugin> io_;
};

}  // namespace hydra::testing
