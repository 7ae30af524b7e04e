// Plugin discovery, loading errors and object lifetime (Boost.DLL).
#include <cstdlib>
#include <fstream>
#include <memory>

#include <gtest/gtest.h>

#include "hydra/drift/drift_method.hpp"
#include "hydra/io/mesh_io.hpp"
#include "hydra/io/result_io.hpp"
#include "hydra/mesh/remesher.hpp"
#include "hydra/testing/errors.hpp"
#include "hydra/testing/scratch.hpp"
#include "test_support.hpp"

using hydra::testing::scratch_directory;

using hydra::PluginRegistry;
using hydra::testing::expect_input_error;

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
  expect_input_error([&] { r.create_as<hydra::DriftMethod>(r.get("csv"), hydra::ParamSet{}); }, {"does not implement"});
}

// ---- entries and roles (plugin.hpp: hydra::entry<T>, HYDRA_PLUGIN) ----------

namespace {

class SomeWriter final : public hydra::ResultWriter {
 public:
  explicit SomeWriter(const hydra::ParamSet& p) : label(p.has("label") ? p.string("label") : "") {}
  void write(const hydra::RunResults&, const std::filesystem::path&) const override {}
  std::string label;
};

class SomeDrift final : public hydra::DriftMethod {
 public:
  std::vector<hydra::DriftValue> compute(const hydra::DriftInput&, int) const override { return {}; }
};

}  // namespace

TEST(Registry, AnEntrysKindAndRoleAreThoseOfItsClass) {
  const auto entries = hydra::plugin_entries({.name = "p", .version = "2.0", .summary = "s"},
                                             hydra::entry<SomeWriter>({.format = "w", .needs_panel_fields = true}),
                                             hydra::entry<SomeDrift>());
  ASSERT_EQ(entries.size(), 2u);
  const auto& w = entries[0].descriptor;
  EXPECT_EQ(w.role, hydra::PluginRole::result_writer);
  EXPECT_EQ(w.kind, hydra::PluginKind::io);
  EXPECT_TRUE(std::get<hydra::ResultWriterSpec>(w.spec).needs_panel_fields);
  EXPECT_EQ(hydra::entry_name(w), "w");  // found by its format
  const auto& d = entries[1].descriptor;
  EXPECT_EQ(d.role, hydra::PluginRole::drift_method);
  EXPECT_EQ(d.kind, hydra::PluginKind::drift);
  EXPECT_EQ(hydra::entry_name(d), "p");  // a drift method by its plugin's name
  for (const auto& e : entries) {        // the plugin's part, once for every entry
    EXPECT_EQ(e.descriptor.name, "p");
    EXPECT_EQ(e.descriptor.version, "2.0");
    EXPECT_EQ(e.descriptor.summary, "s");
    EXPECT_EQ(e.descriptor.abi_version, hydra::kAbiVersion);
  }
  // Made as T(params) when T has that constructor.
  hydra::ParamSet params;
  params.set("label", std::string("given"));
  std::unique_ptr<hydra::Plugin> made(entries[0].create(params));
  ASSERT_NE(dynamic_cast<SomeWriter*>(made.get()), nullptr);
  EXPECT_EQ(dynamic_cast<SomeWriter*>(made.get())->label, "given");
}

TEST(Registry, ALibraryHoldsEntriesOfSeveralRoles) {
  PluginRegistry r;
  r.load_library(test_plugins + "/multi/libhydra_plugin_multi.so");
  ASSERT_EQ(r.plugins().size(), 5u);
  std::vector<hydra::PluginRole> roles;
  for (const auto& p : r.plugins()) {
    roles.push_back(p.descriptor.role);
    EXPECT_EQ(p.descriptor.name, "multi");
    EXPECT_EQ(p.library.filename(), "libhydra_plugin_multi.so");
  }
  EXPECT_EQ(roles, (std::vector<hydra::PluginRole>{hydra::PluginRole::result_writer, hydra::PluginRole::result_reader,
                                                   hydra::PluginRole::mesh_generator, hydra::PluginRole::drift_method,
                                                   hydra::PluginRole::mesh_remesher}));
  // One lookup per role, each finding its entry; the kinds follow the classes.
  EXPECT_EQ(r.get("multi", hydra::PluginKind::drift).descriptor.role, hydra::PluginRole::drift_method);
  EXPECT_EQ(r.get("multi", hydra::PluginKind::io).descriptor.role, hydra::PluginRole::result_writer);
  EXPECT_EQ(r.entries("multi", hydra::PluginRole::result_reader).size(), 1u);
  const auto& writer = r.result_format("multi");
  const auto& reader = r.result_reader("multi");
  const auto& square = r.generator("multi_square");
  EXPECT_EQ(&r.entry(hydra::PluginRole::mesh_generator, "multi_square"), &square);
  const auto& shift = r.remesher("multi_shift");
  EXPECT_EQ(&r.entry(hydra::PluginRole::mesh_remesher, "multi_shift"), &shift);
  EXPECT_EQ(shift.descriptor.kind, hydra::PluginKind::io);
  EXPECT_STREQ(hydra::to_string(shift.descriptor.role), "mesh remesher");
  expect_input_error([&] { r.remesher("multi_shfit"); },
                     {"no I/O plugin provides the remeshing tool 'multi_shfit'", "multi_shift"});
  expect_input_error([&] { r.remesher("multi_square"); },
                     {"the remeshing tool 'multi_square' (there is a mesh generator of plugin 'multi')"});
  // The writer's parameter goes to its constructor, the reader's to each read.
  const auto dir = scratch_directory("hydra_test_multi");
  std::filesystem::create_directories(dir);
  hydra::RunResults results;
  results.bodies.resize(1);
  results.bodies[0].hydrostatics.volume = 1.5;
  r.create_as<hydra::ResultWriter>(writer, hydra::ParamSet::defaults(writer.descriptor.params))->write(results, dir);
  auto read_params = hydra::ParamSet::defaults(std::get<hydra::ResultReaderSpec>(reader.descriptor.spec).params);
  read_params.set("offset", 0.25);
  const auto back = r.create_as<hydra::ResultReader>(reader, hydra::ParamSet{})->read({dir}, read_params);
  EXPECT_EQ(back.bodies.at(0).hydrostatics.volume, 2 * 1.5 + 0.25);
  const auto mesh =
      r.create_as<hydra::MeshGenerator>(square, hydra::ParamSet{})
          ->generate(hydra::ParamSet::defaults(std::get<hydra::GeneratorSpec>(square.descriptor.spec).params));
  ASSERT_EQ(mesh.size(), 1u);
  EXPECT_DOUBLE_EQ(mesh.panels()[0].area, 1.0);
  // The remesher's parameter goes to its constructor.
  const auto shifted = r.create_as<hydra::MeshRemesher>(shift, hydra::ParamSet::defaults(shift.descriptor.params))
                           ->remesh(mesh, hydra::RemeshContext{});
  ASSERT_EQ(shifted.size(), 1u);
  EXPECT_DOUBLE_EQ(shifted.panels()[0].centroid.z(), -1.5);
  std::filesystem::remove_all(dir);
}

TEST(Registry, ALookupOfARoleAPluginLacksNamesWhatExists) {
  PluginRegistry r;
  r.add_search_path(HYDRA_PLUGIN_DIR);
  r.load_all();
  // csv writes csv and reads nothing; wamit is the one reader.
  expect_input_error([&] { r.result_reader("csv"); },
                     {"no I/O plugin provides the readable result format 'csv' (there is a result writer of plugin "
                      "'csv'); valid: wamit"});
  expect_input_error([&] { r.mesh_writer_for_extension(".OBJ"); },
                     {"no I/O plugin provides a writable mesh format for the extension '.obj'; valid: .gdf"});
  expect_input_error([&] { r.generator("gdf"); },
                     {"the mesh generator 'gdf' (there is a mesh reader of plugin 'gdf' and a mesh writer of plugin "
                      "'gdf')"});
  // An entry made as another role's interface is refused before anything is made.
  expect_input_error([&] { r.create_as<hydra::MeshReader>(r.result_format("csv"), hydra::ParamSet{}); },
                     {"libhydra_plugin_csv.so",
                      "plugin 'csv' is a result writer 'csv': it does not implement the "
                      "mesh reader interface"});
}

TEST(Registry, AnEntryWithTheRoleAndNameOfAnotherIsRefusedNamingBothLibraries) {
  PluginRegistry r;
  r.add_search_path(HYDRA_PLUGIN_DIR);
  r.add_search_path(test_plugins + "/role_clash");
  expect_input_error([&] { r.load_all(); },
                     {"libhydra_plugin_role_clash.so", "a mesh reader 'gdf' is already loaded from",
                      "libhydra_plugin_gdf.so (plugin 'gdf')"});
  EXPECT_EQ(r.find("gdf_again"), nullptr);  // refused whole
}
