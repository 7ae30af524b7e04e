// Plugin discovery, loading errors and object lifetime (Boost.DLL).
#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "hydra/drift/drift_method.hpp"
#include "hydra/io/result_io.hpp"
#include "test_support.hpp"
#include "scratch.hpp"

using hydra::PluginRegistry;
using hydra::test::expect_input_error;

namespace {
const std::string test_plugins = HYDRA_TEST_PLUGIN_DIR;
}

TEST(Registry, FindsTheShippedPluginsWithTheirDescriptors) {
  PluginRegistry r;
  r.add_search_path(HYDRA_PLUGIN_DIR);
  r.load_all();
  for (const char* name : {"csv", "json", "gdf", "primitives"}) {
    const auto& p = r.get(name);
    EXPECT_EQ(p.descriptor.abi_version, hydra::kAbiVersion);
    EXPECT_FALSE(p.descriptor.summary.empty());
    EXPECT_FALSE(p.descriptor.version.empty());
    EXPECT_EQ(p.library.filename().string(), std::string("libhydra_plugin_") + name + ".so");
  }
  EXPECT_EQ(r.mesh_format("gdf").descriptor.name, "gdf");
  EXPECT_EQ(r.mesh_format_for_extension(".GDF").descriptor.name, "gdf");
  EXPECT_EQ(r.generator("wigley").descriptor.name, "primitives");
  EXPECT_EQ(r.result_format("csv").descriptor.name, "csv");
}

TEST(Registry, LoadingTwiceIsHarmless) {
  PluginRegistry r;
  r.add_search_path(HYDRA_PLUGIN_DIR);
  r.add_search_path(HYDRA_PLUGIN_DIR);
  r.load_all();
  const auto n = r.plugins().size();
  r.load_all();
  EXPECT_EQ(r.plugins().size(), n);
}

TEST(Registry, UnknownNameSuggestsTheNearest) {
  PluginRegistry r;
  r.add_search_path(HYDRA_PLUGIN_DIR);
  r.load_all();
  expect_input_error([&] { r.get("gfd"); }, {"unknown plugin 'gfd'", "did you mean 'gdf'"});
  expect_input_error([&] { r.get("csv", hydra::PluginKind::green); }, {"'csv' is a io plugin, not a green plugin"});
  expect_input_error([&] { r.mesh_format("stl2"); }, {"no I/O plugin provides the mesh format 'stl2'"});
  expect_input_error([&] { r.generator("hemisphre"); }, {"did you mean 'hemisphere'"});
}

TEST(Registry, AbiMismatchIsRefusedNamingTheLibrary) {
  PluginRegistry r;
  r.add_search_path(test_plugins + "/abi_mismatch");
  // The fixture's descriptor and create entry points trap if called: the
  // loader must stop at the version check.
  expect_input_error([&] { r.load_all(); },
                     {"libhydra_plugin_testabi.so", "ABI " + std::to_string(hydra::kAbiVersion + 1),
                      "this hydra has ABI " + std::to_string(hydra::kAbiVersion), "rebuild"});
}

TEST(Registry, OtherEigenAlignmentIsRefusedNamingBothValues) {
  PluginRegistry r;
  r.add_search_path(test_plugins + "/align_mismatch");
  // As above, the descriptor traps: the fingerprint comes first.
  const int core_align = hydra::build_fingerprint().eigen_max_align_bytes;
  ASSERT_NE(core_align, 64) << "core itself is built with EIGEN_MAX_ALIGN_BYTES=64: this case tests nothing";
  expect_input_error([&] { r.load_all(); },
                     {"libhydra_plugin_testalign.so", "plugin was built with EIGEN_MAX_ALIGN_BYTES = 64",
                      "but this hydra with " + std::to_string(core_align), "rebuild the plugin"});
}

TEST(Registry, TheFingerprintNamesThisBuild) {
  const auto f = hydra::build_fingerprint();
  const std::string compiler = f.compiler, library = f.standard_library;
#if defined(__clang__)
  EXPECT_EQ(compiler, "clang " + std::to_string(__clang_major__));
#else
  EXPECT_EQ(compiler, "gcc " + std::to_string(__GNUC__));
#endif
  EXPECT_EQ(library, "libstdc++ " + std::to_string(_GLIBCXX_RELEASE));
  EXPECT_EQ(f.eigen_version[0], EIGEN_WORLD_VERSION);
  EXPECT_EQ(f.eigen_version[1], EIGEN_MAJOR_VERSION);
#ifdef NDEBUG
  EXPECT_EQ(f.ndebug, 1);
#else
  EXPECT_EQ(f.ndebug, 0);
#endif
}

TEST(Registry, MissingEntrySymbolIsRefused) {
  PluginRegistry r;
  r.add_search_path(test_plugins + "/no_entry");
  expect_input_error([&] { r.load_all(); }, {"libhydra_plugin_noentry.so", "entry symbol", "HYDRA_PLUGIN"});
}

TEST(Registry, DuplicateNameIsRefusedNamingBothLibraries) {
  PluginRegistry r;
  r.add_search_path(HYDRA_PLUGIN_DIR);
  r.add_search_path(test_plugins + "/duplicate");
  expect_input_error([&] { r.load_all(); },
                     {"libhydra_plugin_duplicate_csv.so", "'csv' is already loaded", "libhydra_plugin_csv.so"});
}

TEST(Registry, UnloadableFileIsAClearError) {
  const auto dir = scratch_directory("hydra_test_bad_plugin");
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "libhydra_plugin_garbage.so") << "not an ELF file"; }
  PluginRegistry r;
  r.add_search_path(dir);
  expect_input_error([&] { r.load_all(); }, {"libhydra_plugin_garbage.so", "cannot load plugin library"});
  std::filesystem::remove_all(dir);
}

TEST(Registry, SearchPathOrderIsExecutableDirThenEnvironment) {
  ::setenv("HYDRA_PLUGIN_PATH", (test_plugins + "/fixture::/nonexistent").c_str(), 1);
  PluginRegistry r;
  r.add_default_search_paths();
  ::unsetenv("HYDRA_PLUGIN_PATH");
  ASSERT_GE(r.search_paths().size(), 3u);
  EXPECT_EQ(r.search_paths()[1], std::filesystem::weakly_canonical(test_plugins + "/fixture"));
  r.load_all();  // a missing directory in the list is skipped
  EXPECT_NE(r.find("fixture"), nullptr);
}

// Boost.DLL: once the library is unloaded, calling into an object made by it
// is undefined behaviour. Objects hold their library: using one after the
// registry is gone must work (ASan would flag a call into unmapped code).
TEST(Registry, ObjectsKeepTheirLibraryLoaded) {
  std::shared_ptr<hydra::ResultWriter> writer;
  {
    PluginRegistry r;
    r.add_search_path(HYDRA_PLUGIN_DIR);
    r.load_all();
    writer = r.create_as<hydra::ResultWriter>(r.result_format("csv"), hydra::ParamSet{});
  }
  const auto dir = scratch_directory("hydra_test_lifetime");
  std::filesystem::create_directories(dir);
  hydra::RunResults results;
  results.bodies.resize(1);
  writer->write(results, dir);
  EXPECT_TRUE(std::filesystem::exists(dir / "hydrostatics.csv"));
  writer.reset();  // the destructor's code is still mapped until here
  std::filesystem::remove_all(dir);
}

TEST(Registry, WrongInterfaceIsReported) {
  PluginRegistry r;
  r.add_search_path(HYDRA_PLUGIN_DIR);
  r.load_all();
  expect_input_error([&] { r.create_as<hydra::DriftMethod>(r.get("csv"), hydra::ParamSet{}); },
                     {"does not implement"});
}
