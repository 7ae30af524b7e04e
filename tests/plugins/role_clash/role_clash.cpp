// A plugin of its own name with a reader of a format another plugin reads
// ("gdf"): loading it beside the gdf plugin must fail, naming both libraries.
#include "hydra/io/mesh_io.hpp"

namespace {
class Reader final : public hydra::MeshReader {
 public:
  hydra::Mesh read(const std::filesystem::path&) const override { return hydra::Mesh{}; }
};
}  // namespace

HYDRA_PLUGIN({.name = "gdf_again", .version = "0.0.1", .summary = "test fixture: a second reader of 'gdf'"},
             hydra::entry<Reader>({.format = "gdf", .extensions = {".gdf"}}))
