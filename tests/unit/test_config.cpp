// The YAML config: values, defaults, and an error naming file:line:col with a
// suggestion for every kind of mistake.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>

#include <gtest/gtest.h>

#include "config/config.hpp"
#include "config/defaults.hpp"
#include "hydra/greens/green_function.hpp"
#include "hydra/testing/errors.hpp"
#include "hydra/testing/scratch.hpp"
#include "plugin/registry.hpp"
#include "test_support.hpp"

using hydra::testing::scratch_directory;

using hydra::testing::expect_input_error;
namespace fs = std::filesystem;

namespace {

const std::string fixture_dir = std::string(HYDRA_TEST_PLUGIN_DIR) + "/fixture";

// Writes `text` to a fresh config file and returns its path.
fs::path write_config(const std::string& name, const std::string& text) {
  const fs::path dir = scratch_directory("hydra_test_config");
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  return file;
}

hydra::RunConfig load(const std::string& name, const std::string& text) {
  hydra::PluginRegistry registry;
  registry.add_search_path(HYDRA_PLUGIN_DIR);
  return hydra::load_config(write_config(name, text), registry);
}

const std::string body = R"(bodies:
  - name: hemi
    mesh: {generator: hemisphere, radius: 1.0, panels: 256}
    mass: {mass: 2094.395, cog: [0, 0, -0.375], radii_of_gyration: [0.5093, 0.5093, 0.6325]}
)";

}  // namespace

TEST(Config, FullConfigIsReadWithUnitsAndDefaults) {
  const auto c = load("full", R"(name: hemisphere
environment: {rho: 1025, g: 9.80665, depth: infinite}
plugins: {paths: [)" + fixture_dir +
                                  R"(]}
)" + body + R"(frequencies: {omega: {from: 0.3, to: 5.4, count: 40}}
headings: [0, 90]
drift: [{plugin: fixture, label: a, distance: 7.5, order: 2, weights: [0.5, 1]}]
outputs: {directory: out/x, formats: [csv]}
)");
  EXPECT_EQ(c.name, "hemisphere");
  EXPECT_EQ(c.environment.rho, 1025.0);
  EXPECT_EQ(c.environment.g, 9.80665);
  EXPECT_TRUE(c.environment.deep());
  ASSERT_EQ(c.bodies.size(), 1u);
  const auto& b = c.bodies[0];
  EXPECT_EQ(b.name, "hemi");
  EXPECT_EQ(b.mesh.generator, "hemisphere");
  EXPECT_EQ(b.mesh.generator_params.real("radius"), 1.0);
  EXPECT_EQ(b.mesh.generator_params.integer("panels"), 256);
  ASSERT_TRUE(b.mass);
  EXPECT_NEAR(b.mass->inertia(0, 0), 2094.395 * 0.5093 * 0.5093, 1e-9);
  EXPECT_NEAR(b.mass->inertia(2, 2), 2094.395 * 0.6325 * 0.6325, 1e-9);
  ASSERT_EQ(c.omegas.size(), 40u);
  EXPECT_DOUBLE_EQ(c.omegas.front(), 0.3);
  EXPECT_DOUBLE_EQ(c.omegas.back(), 5.4);
  EXPECT_EQ(c.headings_deg, (std::vector<double>{0, 90}));
  ASSERT_EQ(c.drifts.size(), 1u);
  EXPECT_EQ(c.drifts[0].params.real("distance"), 7.5);
  EXPECT_EQ(c.drifts[0].params.integer("order"), 2);
  EXPECT_EQ(c.drifts[0].params.string("mode"), "fast");  // default filled in
  EXPECT_EQ(c.drifts[0].params.real_list("weights"), (std::vector<double>{0.5, 1}));
  EXPECT_EQ(c.outputs.directory, fs::path("out/x"));
  EXPECT_EQ(c.outputs.formats, std::vector<std::string>{"csv"});
}

TEST(Config, DefaultsWithoutOptionalSections) {
  const auto c = load("minimal", body);
  EXPECT_EQ(c.name, "minimal");
  EXPECT_EQ(c.environment.rho, 1000.0);
  EXPECT_EQ(c.environment.g, 9.81);
  EXPECT_TRUE(c.hydrostatics_only());
  EXPECT_EQ(c.headings_deg, std::vector<double>{0.0});
  EXPECT_EQ(c.outputs.formats, (std::vector<std::string>{"csv", "json"}));
}

TEST(Config, PeriodsAndLimitingFrequencies) {
  const auto c = load("periods", body + "frequencies: {period: [0, 2, infinite]}\n");
  ASSERT_EQ(c.omegas.size(), 3u);
  EXPECT_TRUE(std::isinf(c.omegas[0]));  // WAMIT: period 0 is infinite frequency
  EXPECT_DOUBLE_EQ(c.omegas[1], std::numbers::pi);
  EXPECT_EQ(c.omegas[2], 0.0);
  const auto d = load("omegas", body + "frequencies: {omega: [0, 1.5, infinite]}\n");
  EXPECT_EQ(d.omegas[0], 0.0);
  EXPECT_TRUE(std::isinf(d.omegas[2]));
}

TEST(Config, UnknownKeyNamesLineColumnAndSuggests) {
  expect_input_error([] { load("typo", body + "frequncies: {omega: [1]}\n"); },
                     {"typo.yaml:5:1", "unknown key 'frequncies'", "did you mean 'frequencies'"});
  expect_input_error([] { load("envtypo", "environment: {rh: 1000}\n" + body); },
                     {"envtypo.yaml:1:15", "environment", "unknown key 'rh'", "did you mean 'rho'"});
}

TEST(Config, WrongTypeAndRange) {
  expect_input_error([] { load("type", "environment: {rho: abc}\n" + body); },
                     {"type.yaml:1:20", "environment.rho", "'abc' is not a number"});
  expect_input_error([] { load("range", "environment: {rho: -5}\n" + body); }, {"range.yaml:1", "out of range"});
  expect_input_error([] { load("depth", "environment: {depth: -3}\n" + body); }, {"depth.yaml:1", "out of range"});
  expect_input_error([] { load("count", body + "frequencies: {omega: {from: 1, to: 2, count: 2.5}}\n"); },
                     {"count.yaml:5", "'2.5' is not an integer"});
  expect_input_error([] { load("order", body + "frequencies: {omega: {from: 2, to: 1, count: 3}}\n"); },
                     {"order.yaml:5", "smaller than 'from'"});
  expect_input_error([] { load("neg", body + "frequencies: {omega: [1, -2]}\n"); }, {"neg.yaml:5", "out of range"});
  expect_input_error([] { load("list", "environment: {rho: [1, 2]}\n" + body); }, {"expected a single value"});
}

TEST(Config, MissingRequiredKeys) {
  expect_input_error([] { load("nobodies", "name: x\n"); }, {"nobodies.yaml", "missing required key 'bodies'"});
  expect_input_error([] { load("nomass", "bodies:\n  - mesh: {generator: hemisphere}\n"); },
                     {"nomass.yaml:2", "needs 'mass'", "fixed: true"});
  expect_input_error([] { load("nocog", "bodies:\n  - mesh: {generator: hemisphere}\n    mass: {mass: 1}\n"); },
                     {"nocog.yaml:3", "missing required key 'cog'"});
}

TEST(Config, FixedBodyNeedsNoMass) {
  const auto c = load("fixed", "bodies:\n  - mesh: {generator: hemisphere}\n    fixed: true\n");
  EXPECT_TRUE(c.bodies[0].fixed);
  EXPECT_FALSE(c.bodies[0].mass);
  EXPECT_EQ(c.bodies[0].name, "body1");
}

TEST(Config, MeshErrors) {
  expect_input_error([] { load("nofile", "bodies:\n  - mesh: {file: nothere.gdf}\n    fixed: true\n"); },
                     {"nofile.yaml:2:18", "does not exist", "relative to the config file"});
  expect_input_error([] { load("gen", "bodies:\n  - mesh: {generator: hemisphre}\n    fixed: true\n"); },
                     {"gen.yaml:2:23", "did you mean 'hemisphere'"});
  expect_input_error(
      [] { load("genparam", "bodies:\n  - mesh: {generator: hemisphere, radius: -1}\n    fixed: true\n"); },
      {"genparam.yaml:2", "radius", "out of range"});
  expect_input_error([] { load("genkey", "bodies:\n  - mesh: {generator: hemisphere, raduis: 1}\n    fixed: true\n"); },
                     {"genkey.yaml:2", "unknown key 'raduis'", "did you mean 'radius'"});
  expect_input_error([] { load("both", "bodies:\n  - mesh: {generator: hemisphere, file: a.gdf}\n    fixed: true\n"); },
                     {"exactly one of 'file'"});
  expect_input_error([] { load("fmt", "bodies:\n  - mesh: {file: fmt.yaml, format: stl9}\n    fixed: true\n"); },
                     {"fmt.yaml:2", "no I/O plugin provides the mesh format 'stl9'"});
}

TEST(Config, PluginNamesAndParameters) {
  const std::string head = "plugins: {paths: [" + fixture_dir + "]}\n" + body;
  expect_input_error([&] { load("plug", head + "drift: fixtur\n"); },
                     {"plug.yaml:6", "unknown drift plugin 'fixtur'", "did you mean 'fixture'"});
  expect_input_error([&] { load("kind", head + "drift: csv\n"); }, {"kind.yaml:6", "is a io plugin"});
  expect_input_error([&] { load("req", head + "drift: fixture\n"); },
                     {"req.yaml:6", "missing required parameter 'label'"});
  expect_input_error([&] { load("prange", head + "drift: {plugin: fixture, label: a, distance: 500}\n"); },
                     {"prange.yaml:6", "drift.distance", "out of range", "[0, 100]"});
  expect_input_error([&] { load("pchoice", head + "drift: {plugin: fixture, label: a, mode: exakt}\n"); },
                     {"pchoice.yaml:6", "'exakt' is not allowed", "did you mean 'exact'"});
  expect_input_error([&] { load("pkey", head + "drift: {plugin: fixture, label: a, distnce: 1}\n"); },
                     {"pkey.yaml:6", "unknown key 'distnce'", "did you mean 'distance'"});
  expect_input_error([&] { load("pbool", head + "drift: {plugin: fixture, label: a, enabled: maybe}\n"); },
                     {"pbool.yaml:6", "not a boolean"});
  expect_input_error(
      [&] { load("twice", head + "drift: [{plugin: fixture, label: a}, {plugin: fixture, label: b}]\n"); },
      {"twice.yaml:6", "listed twice"});
  expect_input_error([&] { load("format", body + "outputs: {formats: [csv, netcfd]}\n"); },
                     {"format.yaml:5", "output format 'netcfd'"});
}

TEST(Config, StructuralErrors) {
  expect_input_error([] { load("syntax", "bodies: [\n  - {a: 1\n"); }, {"syntax.yaml:", "YAML syntax error"});
  expect_input_error([] { load("scalar", "just a string\n"); }, {"scalar.yaml", "must be a mapping"});
  expect_input_error([] { load("dup", body + "  - name: hemi\n    mesh: {generator: hemisphere}\n    fixed: true\n"); },
                     {"dup.yaml:5", "two bodies are named 'hemi'"});
  expect_input_error(
      [] {
        load("inertia",
             "bodies:\n  - mesh: {generator: hemisphere}\n    mass: {mass: 1, cog: [0, 0, 0], inertia: [[1, 2, 0], [0, "
             "1, 0], [0, 0, 1]]}\n");
      },
      {"inertia.yaml:3", "symmetric"});
  expect_input_error([] { load("nofile_at_all_xyz_missing", ""); }, {"must be a mapping"});
  hydra::PluginRegistry registry;
  expect_input_error([&] { hydra::load_config("/nonexistent/x.yaml", registry); },
                     {"/nonexistent/x.yaml", "not found"});
}

// Keys that are not names: an anchor with no key after it (the input
// tests/fuzz found), a list and a mapping as keys.
TEST(Config, KeysMustBeNames) {
  expect_input_error(
      [] { load("anchorkey", "bodies:\n  - mesh: {generator: hemisphere}\n    mass: {mass: 1,&cog: [0, 0, 0]}\n"); },
      {"anchorkey.yaml:3:20", "bodies[0].mass: a key must be a name, not a list, a mapping or empty"});
  expect_input_error([] { load("listkey", "[name, x]: 1\n"); }, {"listkey.yaml:1:1", "a key must be a name"});
  expect_input_error([] { load("mapkey", "environment: {{a: 1}: 2}\n"); },
                     {"mapkey.yaml:1:15", "environment: a key must be a name"});
}

TEST(Config, ExclusiveMinimumOfALength) {
  // primitives' radius is declared > 0: zero is refused at the config's line.
  expect_input_error([] { load("zero", "bodies:\n  - mesh: {generator: hemisphere, radius: 0}\n    fixed: true\n"); },
                     {"zero.yaml:2", "radius", "expected a value > 0"});
}

TEST(Config, KochinOutputInAnyDepth) {
  EXPECT_EQ(load("kochin", body + "outputs: {kochin_directions: 72}\n").outputs.kochin_directions, 72);
  EXPECT_EQ(load("kochin_depth", "environment: {depth: 10}\n" + body + "outputs: {kochin_directions: 72}\n")
                .outputs.kochin_directions,
            72);
}

// Symmetry planes of a body's mesh: a list of planes or a mapping of flags;
// whether the mesh has them is checked when it is loaded (test_symmetry.cpp).
TEST(Config, SymmetryPlanesAsListOrMapping) {
  const std::string head = "bodies:\n  - mesh: {generator: hemisphere}\n    fixed: true\n";
  const auto list = load("symlist", head + "    symmetry: [x, y]\n");
  EXPECT_TRUE(list.bodies[0].symmetry.x_plane);
  EXPECT_TRUE(list.bodies[0].symmetry.y_plane);
  EXPECT_EQ(list.bodies[0].symmetry_where.line, 4);
  const auto map = load("symmap", head + "    symmetry: {y_plane: true}\n");
  EXPECT_FALSE(map.bodies[0].symmetry.x_plane);
  EXPECT_TRUE(map.bodies[0].symmetry.y_plane);
  const auto none = load("symnone", head);
  EXPECT_FALSE(none.bodies[0].symmetry.x_plane || none.bodies[0].symmetry.y_plane);
  expect_input_error([&] { load("symz", head + "    symmetry: [x, z]\n"); },
                     {"symz.yaml:4", "'z' is not a symmetry plane"});
  expect_input_error([&] { load("symtwice", head + "    symmetry: [y, y]\n"); }, {"symtwice.yaml:4", "listed twice"});
  expect_input_error([&] { load("symkey", head + "    symmetry: {y_plan: true}\n"); },
                     {"symkey.yaml:4", "unknown key 'y_plan'", "y_plane"});
  expect_input_error([&] { load("symbool", head + "    symmetry: {x_plane: maybe}\n"); },
                     {"symbool.yaml:4", "not a boolean"});
  expect_input_error([&] { load("symscalar", head + "    symmetry: x\n"); },
                     {"symscalar.yaml:4", "expected a list of symmetry planes"});
}

// The irregular-frequency lid of a body: `lid: true` (automatic) or a mesh
// file; anything else refused at its line.
TEST(Config, LidTrueFalseOrAFile) {
  const std::string head = "bodies:\n  - mesh: {generator: cylinder}\n    fixed: true\n";
  const auto automatic = load("lidtrue", head + "    lid: true\n");
  EXPECT_TRUE(automatic.bodies[0].lid);
  EXPECT_TRUE(automatic.bodies[0].lid_mesh.file.empty());
  EXPECT_EQ(automatic.bodies[0].lid_where.line, 4);
  EXPECT_FALSE(load("lidfalse", head + "    lid: false\n").bodies[0].lid);
  EXPECT_FALSE(load("lidnone", head).bodies[0].lid);
  expect_input_error([&] { load("lidbad", head + "    lid: maybe\n"); }, {"lidbad.yaml:4", "expected lid: true"});
  expect_input_error([&] { load("lidlist", head + "    lid: [1, 2]\n"); }, {"lidlist.yaml:4", "expected lid: true"});
  expect_input_error([&] { load("lidgen", head + "    lid: {generator: cylinder}\n"); },
                     {"lidgen.yaml:4", "read from a file"});
  expect_input_error([&] { load("lidfile", head + "    lid: {file: nothere.gdf}\n"); },
                     {"lidfile.yaml:4", "does not exist"});
}

// How the boundary-integral systems are solved (linear_solve.hpp): `solver:
// {method, tolerance, max_iterations}`, automatic and 1e-10 by default.
TEST(Config, LinearSolver) {
  const auto defaults = load("solvernone", body);
  EXPECT_EQ(defaults.linear_solver.method, hydra::LinearMethod::automatic);
  EXPECT_EQ(defaults.linear_solver.tolerance, 1e-10);
  EXPECT_EQ(defaults.linear_solver.max_iterations, 0);
  const auto c = load("solver", body + "solver: {method: gmres, tolerance: 1e-12, max_iterations: 50}\n");
  EXPECT_EQ(c.linear_solver.method, hydra::LinearMethod::gmres);
  EXPECT_EQ(c.linear_solver.tolerance, 1e-12);
  EXPECT_EQ(c.linear_solver.max_iterations, 50);
  for (const std::string m : {"automatic", "lu", "mixed", "gmres"})
    EXPECT_EQ(
        hydra::linear_method_name(load("solver_" + m, body + "solver: {method: " + m + "}\n").linear_solver.method), m);
  expect_input_error(
      [] { load("solvermethod", body + "solver: {method: gmrs}\n"); },
      {"solvermethod.yaml:5:18", "solver.method", "'gmrs' is not a linear solver", "did you mean 'gmres'"});
  expect_input_error([] { load("solverkey", body + "solver: {methd: lu}\n"); },
                     {"solverkey.yaml:5:10", "unknown key 'methd'", "did you mean 'method'"});
  expect_input_error([] { load("solvertol", body + "solver: {tolerance: 1e-2}\n"); },
                     {"solvertol.yaml:5:21", "solver.tolerance", "out of range", "[1e-14, 0.001]"});
  expect_input_error([] { load("solvertype", body + "solver: {tolerance: tight}\n"); },
                     {"solvertype.yaml:5:21", "'tight' is not a number"});
  expect_input_error([] { load("solveriter", body + "solver: {method: gmres, max_iterations: 0}\n"); },
                     {"solveriter.yaml:5", "solver.max_iterations", "out of range"});
  expect_input_error([] { load("solverscalar", body + "solver: gmres\n"); },
                     {"solverscalar.yaml:5:9", "solver", "expected a mapping {method:"});
  expect_input_error([] { load("solverlist", body + "solver: {method: [lu]}\n"); },
                     {"solverlist.yaml:5", "expected a single value"});
}

namespace {

hydra::RunConfig load_with(const std::string& name, const std::string& text, const std::vector<std::string>& set) {
  hydra::PluginRegistry registry;
  registry.add_search_path(HYDRA_PLUGIN_DIR);
  return hydra::load_config(write_config(name, text), registry, set);
}

}  // namespace

// `hydra run CONFIG --set KEY=VALUE`: a value over the file's, validated as
// if written there; its errors name the option.
TEST(Config, OverridesReplaceAndAddValues) {
  const auto c = load_with(
      "set", body + "frequencies: {omega: [1, 2, 3]}\nheadings: [0, 90]\n",
      {"frequencies.omega=[0.5]", "headings=45", "bodies.0.lid=true", "environment.depth=50", "solver={method: lu}"});
  ASSERT_EQ(c.omegas.size(), 1u);
  EXPECT_EQ(c.omegas[0], 0.5);
  EXPECT_EQ(c.headings_deg, std::vector<double>{45.0});
  EXPECT_TRUE(c.bodies[0].lid);
  EXPECT_EQ(c.environment.depth, 50.0);
  // A later setting of the same key wins, as on any command line.
  EXPECT_EQ(load_with("set2", body, {"headings=10", "headings=20"}).headings_deg, std::vector<double>{20.0});
}

TEST(Config, OverrideErrorsNameTheOption) {
  expect_input_error([] { load_with("bad1", body, {"environment.rho=abc"}); },
                     {"bad1.yaml: --set environment.rho=abc", "environment.rho", "'abc' is not a number"});
  expect_input_error([] { load_with("bad2", body, {"environment.rh=1"}); },
                     {"--set environment.rh=1", "unknown key 'rh'", "did you mean 'rho'"});
  expect_input_error([] { load_with("bad3", body, {"frequencies"}); }, {"--set frequencies", "expected KEY=VALUE"});
  expect_input_error([] { load_with("bad4", body, {"bodies.3.lid=true"}); }, {"'bodies' has 1 elements, no element 3"});
  expect_input_error([] { load_with("bad5", body, {"headings=[1,"}); }, {"--set headings=[1,", "YAML syntax error"});
  expect_input_error([] { load_with("bad6", "name: x\n" + body, {"name.x=1"}); }, {"'name' is not a mapping"});
  // A mapping the option created names the option too.
  expect_input_error([] { load_with("bad8", body, {"name.x=1"}); }, {"--set name.x=1", "expected a single value"});
  // Errors elsewhere in the file still name its line.
  expect_input_error([] { load_with("bad7", "environment: {rho: abc}\n" + body, {"headings=5"}); },
                     {"bad7.yaml:1:20", "'abc' is not a number"});
}

TEST(Config, HeadingsAsARange) {
  const auto c = load("hrange", body + "headings: {from: -180, to: 180, count: 37}\n");
  ASSERT_EQ(c.headings_deg.size(), 37u);
  EXPECT_EQ(c.headings_deg.front(), -180.0);
  EXPECT_EQ(c.headings_deg[18], 0.0);
  EXPECT_EQ(c.headings_deg.back(), 180.0);
  expect_input_error([] { load("hrange2", body + "headings: {from: 90, to: 0, count: 3}\n"); },
                     {"hrange2.yaml:5", "'to' (0) is smaller than 'from' (90)"});
}

TEST(Config, EmptyOrRepeatedHeadingsAreRefusedAtTheirNode) {
  expect_input_error([] { load("hempty", body + "headings: []\n"); },
                     {"hempty.yaml:5:11", "headings: the list is empty; give at least one heading"});
  expect_input_error([] { load("htwice", body + "headings: [0, 90, 0]\n"); },
                     {"htwice.yaml:5:19", "0 deg is the heading of entry [0] too"});
}

// ---- the defaults (core/defaults.yaml, config/defaults.hpp) -------------------------

// The defaults file beside the executables (the build's copy of
// core/defaults.yaml) names installed plugins in their roles: Green
// functions that serve their depth, writers of its formats, a reader of
// compare's format with a parameter for each of compare's settings. The
// config takes them where it names none.
TEST(Defaults, TheShippedFileNamesInstalledPluginsInTheirRoles) {
  const fs::path shipped = fs::path(HYDRA_PLUGIN_DIR) / "defaults.yaml";
  const hydra::RunDefaults d = hydra::read_defaults(shipped);
  EXPECT_EQ(hydra::run_defaults().file, shipped.lexically_normal());
  std::ifstream a(shipped), b(fs::path(HYDRA_SOURCE_DIR) / "core" / "defaults.yaml");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}), std::string(std::istreambuf_iterator<char>(b), {}));
  hydra::PluginRegistry registry;
  registry.add_search_path(HYDRA_PLUGIN_DIR);
  registry.load_all();
  hydra::Environment deep, finite;
  finite.depth = 100.0;
  for (const auto& [green, env] : {std::pair{d.infinite_depth_green, deep}, std::pair{d.finite_depth_green, finite}}) {
    const auto& p = registry.get(green, hydra::PluginKind::green);
    const auto g = registry.create_as<hydra::GreenFunction>(p, hydra::ParamSet::defaults(p.descriptor.params));
    EXPECT_TRUE(g->validate(env, {}, {1.0}).empty()) << green;
  }
  for (const auto& format : d.formats) EXPECT_NO_THROW(registry.result_format(format)) << format;
  const auto& reader = registry.result_reader(d.compare_format);
  // (Pairs rather than structured bindings: clang before 16 cannot capture those in a lambda.)
  for (const auto& parameter : d.compare_parameters) {
    const std::string& name = parameter.second;
    const auto& specs = std::get<hydra::ResultReaderSpec>(reader.descriptor.spec).params;
    EXPECT_TRUE(std::any_of(specs.begin(), specs.end(), [&](const hydra::ParamSpec& s) { return s.name == name; }))
        << parameter.first << " -> " << name;
  }
  const auto c = load("defaults", body + "frequencies: {omega: [1.0]}\n");
  ASSERT_EQ(c.greens.size(), 1u);
  EXPECT_EQ(c.greens[0].plugin, d.infinite_depth_green);
  EXPECT_EQ(c.outputs.formats, d.formats);
  EXPECT_EQ(load("finite", "environment: {depth: 100}\n" + body + "frequencies: {omega: [1.0]}\n").greens[0].plugin,
            d.finite_depth_green);
}

TEST(Defaults, MistakesInTheFileNameItsLine) {
  const std::string good =
      "green: {infinite_depth: deep_water, finite_depth: finite_depth}\n"
      "outputs: {formats: [csv]}\n"
      "compare:\n  format: wamit\n"
      "  parameters: {rho: rho, g: g, length_scale: ULEN, first_column: first_column, depth: depth}\n";
  EXPECT_EQ(hydra::read_defaults(write_config("good_defaults", good)).formats, std::vector<std::string>{"csv"});
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"gren: {}\n" + good, {"bad_defaults.yaml:1:1", "unknown key 'gren'", "did you mean 'green'"}},
      {"green: {infinite_depth: deep_water}\noutputs: {formats: [csv]}\n",
       {"bad_defaults.yaml:1:8", "green: missing key 'finite_depth'"}},
      {"green: {infinite_depth: deep_water, finite_depth: finite_depth}\noutputs: {formats: []}\n",
       {"bad_defaults.yaml:2:20", "outputs.formats: expected a list of one or more output formats"}},
      {good.substr(0, good.find("  parameters")) + "  parameters: {rho: rho}\n",
       {"bad_defaults.yaml:5:15", "parameters: missing key 'g'"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.first);
    expect_input_error([&] { hydra::read_defaults(write_config("bad_defaults", c.first)); }, c.second);
  }
  expect_input_error([&] { hydra::read_defaults("/nonexistent/defaults.yaml"); },
                     {"/nonexistent/defaults.yaml", "defaults file not found"});
}
