// Result writer: one tidy CSV file per table (header row, SI units).
#include "hydra/error.hpp"
#include "hydra/io/io_plugin.hpp"
#include "hydra/io/text.hpp"

namespace {

class CsvWriter final : public hydra::IoPlugin {
 public:
  void write_results(const hydra::RunResults& results, const std::filesystem::path& directory,
                     const std::string&) const override {
    for (const auto& table : hydra::tidy_tables(results))
      hydra::text::write_file(directory / (table.name + ".csv"), hydra::csv_text(table), "table");
  }
};

hydra::PluginDescriptor describe() {
  hydra::PluginDescriptor d;
  d.name = "csv";
  d.kind = hydra::PluginKind::io;
  d.version = "1.0.0";
  d.summary = "tidy CSV result files (one observation per row, header row, SI units)";
  d.result_formats = {"csv"};
  return d;
}

hydra::Plugin* create(const hydra::ParamSet&) { return new CsvWriter(); }

}  // namespace

HYDRA_PLUGIN(describe, create)
