#pragma once
// Shared by the libFuzzer harnesses (docs/testing.md, "Fuzzing"): the plugins,
// loaded once per process, and a scratch file to hand the fuzz input to the
// readers, which take a path.
//
// A hydra::InputError is the expected end of a bad input; anything else
// (another exception, a crash, a sanitizer report, a hang) is a bug, so
// guarded() aborts on any other exception and libFuzzer reports it with the
// input that caused it.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "hydra/error.hpp"
#include "hydra/util/log.hpp"
#include "plugin/registry.hpp"

namespace hydra::fuzz {

// Every plugin next to the harness (the build's bin/), loaded once: loading
// libraries per input would dominate the time and leak nothing useful.
inline PluginRegistry& registry() {
  static PluginRegistry* instance = [] {
    auto* r = new PluginRegistry;  // never destroyed: the plugins stay loaded until exit
    r->add_search_path(HYDRA_PLUGIN_DIR);
    r->load_all();
    // Readers' warnings (non-planar panels, ...) are expected and would only
    // slow the fuzzer down.
    log::set_sink([](log::Level, const std::string&) {});
    return r;
  }();
  return *instance;
}

// A directory of this process's own in RAM (/dev/shm where there is one),
// removed at exit; libFuzzer's -jobs/-workers run several processes at once.
inline const std::filesystem::path& scratch_directory() {
  static const std::filesystem::path dir = [] {
    std::error_code ec;
    std::filesystem::path base = "/dev/shm";
    if (!std::filesystem::is_directory(base, ec)) base = std::filesystem::temp_directory_path();
    auto d = base / ("hydra-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(scratch_directory(), ignored);
    });
    return d;
  }();
  return dir;
}

// Writes the fuzz input to scratch_directory()/name and returns its path.
inline std::filesystem::path write_input(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const auto file = scratch_directory() / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz harness: cannot write %s\n", file.c_str());
    std::abort();
  }
  return file;
}

// Runs `body`; an InputError is a handled bad input, any other exception a bug.
template <class Body>
void guarded(Body&& body) {
  try {
    body();
  } catch (const InputError&) {
    // the expected outcome of a bad input
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz harness: exception other than hydra::InputError: %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz harness: exception of a type other than std::exception\n");
    std::abort();
  }
}

}  // namespace hydra::fuzz
