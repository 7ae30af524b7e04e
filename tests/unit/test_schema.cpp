// The config schema (config/schema.hpp) as the parsers use it, and `hydra
// describe` of sections and plugins in each format (config/describe.hpp).
#include <algorithm>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bem/linear_solve.hpp"
#include "config/config.hpp"
#include "config/describe.hpp"
#include "config/schema.hpp"
#include "hydra/testing/errors.hpp"
#include "hydra/testing/scratch.hpp"
#include "plugin/registry.hpp"
#include "test_support.hpp"

using hydra::testing::scratch_directory;

using hydra::testing::expect_input_error;
namespace fs = std::filesystem;

namespace {

hydra::RunConfig load(const std::string& name, const std::string& text) {
  const fs::path dir = scratch_directory("hydra_test_schema");
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  hydra::PluginRegistry registry;
  registry.add_search_path(HYDRA_PLUGIN_DIR);
  return hydra::load_config(file, registry);
}

const std::string body = R"(bodies:
  - name: hemi
    mesh: {generator: hemisphere, radius: 1.0, panels: 256}
    mass: {mass: 2094.395, cog: [0, 0, -0.375], radii_of_gyration: [0.5093, 0.5093, 0.6325]}
)";

const hydra::ParamSpec& spec(const std::string& section, const std::string& key) {
  return hydra::key(hydra::section(section), key).param;
}

std::size_t count_lines_starting(const std::string& text, const std::string& start) {
  std::istringstream in(text);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.rfind(start, 0) == 0;
  return n;
}

}  // namespace

// The range in the message is the schema's, as describe prints it.
TEST(Schema, RangeRefusedWithTheSchemasRange) {
  const struct {
    std::string section, key, yaml;
  } cases[] = {{"environment", "rho", "environment: {rho: 2e5}\n"},
               {"environment", "g", "environment: {g: 0}\n"},
               {"solver", "tolerance", "solver: {tolerance: 0.5}\n"},
               {"solver", "max_iterations", "solver: {max_iterations: 0}\n"},
               {"parallel", "threads", "parallel: {threads: 5000}\n"},
               {"outputs", "kochin_directions", "outputs: {kochin_directions: -1}\n"},
               {"frequencies.range", "count", "frequencies: {omega: {from: 1, to: 2, count: 0}}\n"},
               {"bodies.mass", "mass",
                "bodies: [{mesh: {generator: hemisphere}, mass: {mass: 0, cog: [0, 0, 0], "
                "radii_of_gyration: [1, 1, 1]}}]\n"}};
  for (const auto& c : cases) {
    const std::string range = hydra::range_text(spec(c.section, c.key));
    ASSERT_FALSE(range.empty()) << c.key;
    // Node's words for each bound: "in [a, b]", "in (0, b]", "> 0".
    const std::string expected = range.front() == '>' ? range : "in " + range;
    const std::string yaml = c.section == "bodies.mass" ? c.yaml : c.yaml + body;
    expect_input_error([&] { load("range_" + c.key, yaml); }, {"out of range: expected a value " + expected});
  }
}

TEST(Schema, UnknownKeySuggestsFromTheSchemasKeys) {
  expect_input_error([] { load("unknown_env", "environment: {rhoo: 1000}\n" + body); },
                     {"unknown_env.yaml:1:15", "environment: unknown key 'rhoo'; did you mean 'rho'?"});
  expect_input_error([] { load("unknown_par", "parallel: {thread: 2}\n" + body); },
                     {"parallel: unknown key 'thread'; did you mean 'threads'?"});
  expect_input_error([] { load("unknown_top", "enviroment: {}\n" + body); },
                     {"unknown key 'enviroment'; did you mean 'environment'?"});
  // Far from every key: the schema's whole list.
  expect_input_error([] { load("unknown_solver", "solver: {zzzzzzzzzz: 1}\n" + body); },
                     {"valid: method, tolerance, max_iterations"});
}

// Defaults the parser fills are the schema's; choices a parser checks in its
// own words are the schema's too.
TEST(Schema, DefaultsAndChoicesAreThoseParsed) {
  const auto c = load("defaults", body);
  EXPECT_EQ(c.environment.rho, std::get<double>(*spec("environment", "rho").default_value));
  EXPECT_EQ(c.environment.g, std::get<double>(*spec("environment", "g").default_value));
  EXPECT_EQ(c.linear_solver.tolerance, std::get<double>(*spec("solver", "tolerance").default_value));
  EXPECT_EQ(spec("solver", "method").choices, hydra::linear_method_names());
  EXPECT_EQ(c.outputs.kochin_directions, std::get<long long>(*spec("outputs", "kochin_directions").default_value));
  EXPECT_EQ(c.headings_deg, std::get<std::vector<double>>(*spec("config", "headings").default_value));
}

TEST(Schema, EverySectionIsFoundAndTopIsConfig) {
  for (const auto& name : hydra::section_names()) EXPECT_NE(hydra::find_section(name), nullptr) << name;
  EXPECT_EQ(hydra::find_section("top"), hydra::find_section("config"));
  EXPECT_EQ(hydra::find_section("nothing"), nullptr);
  EXPECT_EQ(hydra::key_location(hydra::section("bodies"), hydra::key(hydra::section("bodies"), "lid")),
            "bodies[i].lid");
  EXPECT_EQ(hydra::key_location(hydra::section("config"), hydra::key(hydra::section("config"), "name")), "name");
}

TEST(Describe, SectionJsonHoldsEveryKeyWithTypeUnitDefaultRangeDoc) {
  for (const auto& s : hydra::config_sections()) {
    const auto j = nlohmann::json::parse(hydra::describe_section(s, hydra::DescribeFormat::json));
    EXPECT_EQ(j["section"], s.name);
    ASSERT_EQ(j["keys"].size(), s.keys.size()) << s.name;
    for (std::size_t i = 0; i < s.keys.size(); ++i) {
      const auto& k = j["keys"][i];
      EXPECT_EQ(k["name"], s.keys[i].param.name);
      EXPECT_EQ(k["location"], hydra::key_location(s, s.keys[i]));
      for (const char* field : {"type", "unit", "default", "range", "doc", "min", "max", "choices"})
        EXPECT_TRUE(k.contains(field)) << s.name << "." << s.keys[i].param.name << ": " << field;
      EXPECT_FALSE(k["doc"].get<std::string>().empty()) << s.name << "." << s.keys[i].param.name;
    }
  }
  const auto env =
      nlohmann::json::parse(hydra::describe_section(hydra::section("environment"), hydra::DescribeFormat::json));
  EXPECT_EQ(env["keys"][0]["name"], "rho");
  EXPECT_EQ(env["keys"][0]["unit"], "kg/m^3");
  EXPECT_EQ(env["keys"][0]["default"], 1000.0);
  EXPECT_EQ(env["keys"][0]["range"], "(0, 100000]");
  EXPECT_EQ(env["keys"][0]["min_exclusive"], true);
  EXPECT_EQ(env["keys"][2]["default"], "`infinite`");
}

TEST(Describe, SectionMarkdownHasARowPerKey) {
  for (const auto& s : hydra::config_sections()) {
    const std::string md = hydra::describe_section(s, hydra::DescribeFormat::markdown);
    EXPECT_EQ(md.rfind("| key | type | unit | default | range/choices | meaning |\n|---|", 0), 0u) << md;
    EXPECT_EQ(count_lines_starting(md, "| `"), s.keys.size()) << md;
    for (const auto& k : s.keys) EXPECT_NE(md.find("| `" + k.param.name + "` |"), std::string::npos) << md;
  }
  const std::string md = hydra::describe_section(hydra::section("solver"), hydra::DescribeFormat::markdown);
  EXPECT_NE(md.find("| `tolerance` | real |  | `1e-10` | [1e-14, 0.001] |"), std::string::npos) << md;
}

TEST(Describe, PluginInEachFormat) {
  const auto& registry = hydra::test::shipped_plugins();
  const auto& deep = registry.get("deep_water");
  const std::string md = hydra::describe(registry, "deep_water", hydra::DescribeFormat::markdown);
  EXPECT_EQ(md.rfind("# Plugin `deep_water`", 0), 0u) << md;
  EXPECT_EQ(count_lines_starting(md, "| `"), deep.descriptor.params.size()) << md;
  const auto j = nlohmann::json::parse(hydra::describe(registry, "primitives", hydra::DescribeFormat::json));
  EXPECT_EQ(j["name"], "primitives");
  const auto hemisphere = std::find_if(j["entries"].begin(), j["entries"].end(),
                                       [](const auto& e) { return e["provides"] == "hemisphere"; });
  ASSERT_NE(hemisphere, j["entries"].end());
  EXPECT_EQ((*hemisphere)["location"], "bodies[i].mesh");
  EXPECT_EQ((*hemisphere)["parameters"][0]["name"], "radius");
  EXPECT_EQ((*hemisphere)["parameters"][0]["unit"], "m");
  const std::string text = hydra::describe(registry, "primitives", hydra::DescribeFormat::text);
  EXPECT_NE(text.find("radius (real, m, default 1"), std::string::npos) << text;
}

TEST(Describe, UnknownNameSuggestsAPluginOrASection) {
  const auto& registry = hydra::test::shipped_plugins();
  expect_input_error([&] { hydra::describe(registry, "enviroment", hydra::DescribeFormat::text); },
                     {"'enviroment' is neither a plugin nor a config section; did you mean 'environment'?"});
  expect_input_error([&] { hydra::describe(registry, "deep_wter", hydra::DescribeFormat::text); },
                     {"did you mean 'deep_water'?"});
  expect_input_error([] { hydra::describe_format("mardown"); }, {"did you mean 'markdown'?"});
}
