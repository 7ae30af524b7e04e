// libFuzzer harness for one mesh reader (HYDRA_FUZZ_FORMAT: gdf, hams, nemoh,
// stl, gmsh), as `hydra mesh-info` uses it: read the file through the plugin
// registry, shape it (orientation check, clip at z = 0: mesh/shaping.hpp),
// check the mesh, then the geometry computed from a checked mesh
// (reflection of a half mesh, hydrostatics, waterline).

#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "hydra/hydrostatics/hydrostatics.hpp"
#include "hydra/io/mesh_io.hpp"
#include "hydra/mesh/mesh.hpp"
#include "mesh/checks.hpp"
#include "mesh/shaping.hpp"

namespace {

const hydra::MeshReader& reader() {
  static const auto io = [] {
    auto& r = hydra::fuzz::registry();
    return r.create_as<hydra::MeshReader>(r.mesh_format(HYDRA_FUZZ_FORMAT), hydra::ParamSet{});
  }();
  return *io;
}

}  // namespace

// Loads the plugins before fuzzing starts, so that libFuzzer counts the
// reader plugin's coverage among the modules it reports at start.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  reader();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& io = reader();
  const auto file = hydra::fuzz::write_input(data, size, std::string("mesh.") + HYDRA_FUZZ_EXTENSION);
  hydra::fuzz::guarded([&] {
    hydra::Mesh read = io.read(file);
    hydra::check_coordinates(read);
    const hydra::Mesh stored = hydra::shape_mesh(std::move(read), hydra::MeshShaping{});
    hydra::check_mesh(stored);
    const hydra::Mesh mesh = stored.reflected();
    hydra::compute_hydrostatics(mesh, hydra::MassProperties{}, 1.0, 1.0, hydra::Vec3::Zero());
    mesh.waterline(1e-6 * mesh.characteristic_length());
  });
  return 0;
}
