// A second plugin calling itself "csv" (and writing "csv"): loading it beside
// the real csv plugin must fail, naming both library files.
#include "hydra/io/result_io.hpp"

namespace {
class Duplicate final : public hydra::ResultWriter {
 public:
  void write(const hydra::RunResults&, const std::filesystem::path&) const override {}
};
}  // namespace

HYDRA_PLUGIN({.name = "csv", .version = "0.0.1", .summary = "test fixture: a duplicate plugin name"},
             hydra::entry<Duplicate>({.format = "csv"}))
