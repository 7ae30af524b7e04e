#pragma once
// Interfaces of the mesh plugins, one per role: a reader and a writer of one
// mesh file format, and a mesh generator. A plugin's class derives from one
// of them and is registered with hydra::entry<T> (plugin/plugin.hpp), which
// takes its role from the class; a library holding a format's reader and
// writer registers two classes.

#include <filesystem>

#include <boost/config.hpp>

#include "hydra/mesh/mesh.hpp"
#include "hydra/plugin/plugin.hpp"

namespace hydra {

class BOOST_SYMBOL_VISIBLE MeshReader : public Plugin {
 public:
  using Spec = MeshReaderSpec;
  static constexpr PluginRole kRole = PluginRole::mesh_reader;
  ~MeshReader() override;

  // Reads a mesh file. Coordinates are dimensional, in metres, as in the
  // file; a WAMIT ULEN (the length for non-dimensional output, not a scale
  // factor) goes to Mesh::length_scale(). A half/quarter mesh comes back as
  // stored, with stored_symmetry() set.
  // Errors are hydra::InputError naming the file and line.
  virtual Mesh read(const std::filesystem::path& file) const = 0;
};

class BOOST_SYMBOL_VISIBLE MeshWriter : public Plugin {
 public:
  using Spec = MeshWriterSpec;
  static constexpr PluginRole kRole = PluginRole::mesh_writer;
  ~MeshWriter() override;

  // Writes `mesh` as stored (a format without symmetry flags writes
  // mesh.reflected(), the full body).
  virtual void write(const Mesh& mesh, const std::filesystem::path& file) const = 0;
};

class BOOST_SYMBOL_VISIBLE MeshGenerator : public Plugin {
 public:
  using Spec = GeneratorSpec;
  static constexpr PluginRole kRole = PluginRole::mesh_generator;
  ~MeshGenerator() override;

  // Generates a mesh; `params` were validated against the spec's params
  // (those left out take their defaults). One object serves many calls.
  virtual Mesh generate(const ParamSet& params) const = 0;
};

}  // namespace hydra
