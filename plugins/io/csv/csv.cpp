// Result writer: one tidy CSV file per table (header row, SI units).
#include "hydra/error.hpp"
#include "hydra/io/result_io.hpp"
#include "hydra/io/text.hpp"

namespace {

class CsvWriter final : public hydra::ResultWriter {
 public:
  void write(const hydra::RunResults& results, const std::filesystem::path& directory) const override {
    for (const auto& table : hydra::tidy_tables(results))
      hydra::text::write_file(directory / (table.name + ".csv"), hydra::csv_text(table), "table");
  }
};

}  // namespace

HYDRA_PLUGIN({.name = "csv",
              .version = "1.0.0",
              .summary = "tidy CSV result files (one observation per row, header row, SI units)"},
             hydra::entry<CsvWriter>({.format = "csv"}))
