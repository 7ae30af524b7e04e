#include "run/outputs.hpp"

#include <filesystem>
#include <system_error>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "hydra/error.hpp"

namespace fs = std::filesystem;

namespace hydra {

void write_outputs(const RunResults& results, const PreparedRun& run) {
  const fs::path dir = run.config.outputs.directory, staging = dir / ".hydra-writing";
  std::error_code ec;
  fs::remove_all(staging, ec);  // left by a run killed while writing
  fs::create_directories(staging, ec);
  if (ec)
    throw InputError(
        SourceLocation{dir.string()},
        fmt::format("cannot create the output directory ({}); choose a writable outputs.directory", ec.message()));
  for (const auto& writer : run.writers) writer.object->write(results, staging);
  std::vector<fs::path> written;  // listed first: renaming while listing may skip files
  for (const auto& e : fs::recursive_directory_iterator(staging))
    if (e.is_regular_file()) written.push_back(e.path());
  for (const fs::path& file : written) {
    const fs::path target = dir / fs::relative(file, staging);
    fs::create_directories(target.parent_path());
    fs::rename(file, target);
  }
  fs::remove_all(staging);
  spdlog::info("results written to {}", dir.string());
}

}  // namespace hydra
