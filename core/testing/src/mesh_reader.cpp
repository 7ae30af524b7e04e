#include "hydra/testing/mesh_reader.hpp"

#include <algorithm>
#include <fstream>

#include <gtest/gtest.h>

#include "hydra/error.hpp"
#include "hydra/testing/scratch.hpp"
#include "internal.hpp"

namespace hydra::testing {

MeshReader::MeshReader(const std::string& plugin, std::string format, const PluginDirectories& dirs)
    : format_(std::move(format)) {
  const PluginRegistry& registry = registry_of(dirs);
  const LoadedPlugin& p = registry.get(plugin, PluginKind::io);
  const auto& formats = p.descriptor.mesh_formats;
  if (std::none_of(formats.begin(), formats.end(), [&](const MeshFormatSpec& f) { return f.name == format_; }))
    throw Error("MeshReader: plugin '" + plugin + "' (" + p.library.string() + ") has no mesh format '" + format_ + "'");
  io_ = registry.create_as<IoPlugin>(p, ParamSet{});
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
