// Out-of-line virtual destructors (the key functions that put each
// interface's vtable and typeinfo in hydra_core, shared by every plugin), and
// the "not provided" defaults of IoPlugin.
#include "hydra/drift/drift_method.hpp"
#include "hydra/error.hpp"
#include "hydra/greens/green_function.hpp"
#include "hydra/io/io_plugin.hpp"
#include "hydra/plugin/plugin.hpp"

namespace hydra {

Plugin::~Plugin() = default;
GreenFunction::~GreenFunction() = default;
DriftMethod::~DriftMethod() = default;
IoPlugin::~IoPlugin() = default;

Mesh IoPlugin::read_mesh(const std::filesystem::path& file, const std::string& format) const {
  throw Error(file.string() + ": this I/O plugin does not read mesh format '" + format + "'");
}
void IoPlugin::write_mesh(const Mesh&, const std::filesystem::path& file,
                          const std::string& format) const {
  throw Error(file.string() + ": this I/O plugin does not write mesh format '" + format + "'");
}
Mesh IoPlugin::generate_mesh(const std::string& generator, const ParamSet&) const {
  throw Error("this I/O plugin has no mesh generator '" + generator + "'");
}
void IoPlugin::write_results(const RunResults&, const std::filesystem::path&,
                             const std::string& format) const {
  throw Error("this I/O plugin does not write result format '" + format + "'");
}
RunResults IoPlugin::read_results(const std::vector<std::filesystem::path>&, const std::string& format,
                                  const ParamSet&) const {
  throw Error("this I/O plugin does not read result format '" + format + "'");
}

}  // namespace hydra
