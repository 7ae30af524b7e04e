// libFuzzer harness for the YAML config loader, hydra::load_config, as
// `hydra check` calls it. The input is written to config.yaml in a scratch
// directory that also holds box.gdf (tests/data/meshes), so that a config
// naming `mesh: {file: box.gdf}` gets past the mesh file's existence check
// into the rest of the validation.

#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "config/config.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  hydra::fuzz::registry();
  std::filesystem::copy_file(std::filesystem::path(HYDRA_TEST_DATA) / "meshes" / "box.gdf",
                             hydra::fuzz::scratch_directory() / "box.gdf",
                             std::filesystem::copy_options::overwrite_existing);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = hydra::fuzz::write_input(data, size, "config.yaml");
  hydra::fuzz::guarded([&] {
    // A registry of its own per input: load_config adds the config's
    // plugins.paths to it, which must not carry over to the next input. The
    // libraries stay mapped by registry(), so loading them again is cheap.
    hydra::PluginRegistry registry;
    registry.add_search_path(HYDRA_PLUGIN_DIR);
    hydra::load_config(file, registry);
  });
  return 0;
}
