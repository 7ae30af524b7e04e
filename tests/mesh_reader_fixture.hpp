#pragma once
// One mesh format's plugin, loaded through the registry as the hydra
// executable loads it: its reader, its writers, and scratch files for its
// tests (the plugin tests of plugins/io/*: gmsh, nemoh, hams, stl).
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "hydra/error.hpp"
#include "hydra/io/mesh_io.hpp"
#include "hydra/mesh/mesh.hpp"
#include "plugin/registry.hpp"
#include "scratch.hpp"

class MeshReader {
 public:
  // libhydra_plugin_<plugin>.so of HYDRA_PLUGIN_DIR, reading mesh format `format`.
  MeshReader(const std::string& plugin, std::string format) : format_(std::move(format)) {
    registry_.load_library(std::filesystem::path(HYDRA_PLUGIN_DIR) / ("libhydra_plugin_" + plugin + ".so"));
    io_ = registry_.create_as<hydra::MeshReader>(registry_.mesh_format(format_), hydra::ParamSet{});
  }
  hydra::Mesh read(const std::filesystem::path& file) const { return io_->read(file); }
  // Writes `mesh` as the plugin's mesh format `format`.
  void write(const hydra::Mesh& mesh, const std::filesystem::path& file, const std::string& format) const {
    registry_.create_as<hydra::MeshWriter>(registry_.mesh_writer(format), hydra::ParamSet{})->write(mesh, file);
  }

  // `content` as the file `name` of this reader's scratch directory.
  std::filesystem::path write_text(const std::string& name, const std::string& content) const {
    const std::filesystem::path file = scratch_directory(format_) / name;
    std::ofstream(file, std::ios::binary) << content;
    return file;
  }

  // Reading `content` fails with an InputError at `line` (0: none named)
  // that names the file and says `fragment`.
  void expect_error(const std::string& name, const std::string& content, int line, const std::string& fragment) const {
    SCOPED_TRACE(name);
    try {
      read(write_text(name, content));
      ADD_FAILURE() << "no error";
    } catch (const hydra::InputError& e) {
      EXPECT_EQ(e.where().line, line) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }

 private:
  std::string format_;
  hydra::PluginRegistry registry_;
  std::shared_ptr<hydra::MeshReader> io_;
};
