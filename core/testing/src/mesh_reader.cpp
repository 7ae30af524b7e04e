#include "hydra/testing/mesh_reader.hpp"

#include <fstream>

#include <gtest/gtest.h>

#include "hydra/error.hpp"
#include "hydra/testing/scratch.hpp"
#include "internal.hpp"
#include "mesh/checks.hpp"
#include "mesh/shaping.hpp"

namespace hydra::testing {

namespace {

// The entry of plugin `plugin` in `role` whose format is `format`.
template <class Interface>
std::shared_ptr<Interface> format_entry(const PluginDirectories& dirs, const std::string& plugin,
                                        const std::string& format) {
  const PluginRegistry& registry = registry_of(dirs);
  for (const LoadedPlugin* e : registry.entries(plugin, Interface::kRole))
    if (entry_name(e->descriptor) == format) return registry.create_as<Interface>(*e, ParamSet{});
  throw Error(std::string("MeshReader: plugin '") + plugin + "' has no " + to_string(Interface::kRole) +
              " of format '" + format + "'");
}

}  // namespace

MeshReader::MeshReader(const std::string& plugin, std::string format, const PluginDirectories& dirs)
    : plugin_(plugin),
      format_(std::move(format)),
      dirs_(dirs),
      reader_(format_entry<hydra::MeshReader>(dirs_, plugin_, format_)) {}

Mesh MeshReader::read_wetted(const std::filesystem::path& file) const {
  Mesh mesh = read(file);
  if (mesh.source().empty()) mesh.set_source(file.string());
  check_coordinates(mesh);
  return shape_mesh(std::move(mesh), MeshShaping{});
}

void MeshReader::write(const Mesh& mesh, const std::filesystem::path& file, const std::string& format) const {
  format_entry<hydra::MeshWriter>(dirs_, plugin_, format)->write(mesh, file);
}

std::filesystem::path MeshReader::write_text(const std::string& name, const std::string& content) const {
  const std::filesystem::path file = scratch_directory(format_) / name;
  std::ofstream(file, std::ios::binary) << content;
  return file;
}

void MeshReader::expect_error(const std::string& name, const std::string& content, int line,
                              const std::string& fragment) const {
  SCOPED_TRACE(name);
  try {
    read(write_text(name, content));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

}  // namespace hydra::testing
