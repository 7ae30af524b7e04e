// The json result writer, loaded through the registry like any plugin: each
// tidy table as an array of row objects, and metadata.json, read back.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hydra/io/result_io.hpp"
#include "plugin/registry.hpp"

namespace fs = std::filesystem;

namespace {

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in) << file;
  return nlohmann::json::parse(in);
}

// The row of `table` whose `key` columns have these values.
nlohmann::json row(const nlohmann::json& table, const nlohmann::json& key) {
  for (const auto& r : table) {
    bool match = true;
    for (const auto& [k, v] : key.items()) match = match && r.at(k) == v;
    if (match) return r;
  }
  ADD_FAILURE() << "no row " << key.dump() << " in " << table.dump();
  return {};
}

// One body, one frequency and heading, metadata of every kind of field.
hydra::RunResults sample() {
  hydra::RunResults r;
  r.name = "t";
  hydra::BodyResults b;
  b.name = "hull, one";
  b.hydrostatics.volume = 2.0 / 3.0;  // not a short decimal: read back exactly or not at all
  b.hydrostatics.restoring(2, 2) = 9810.0;
  r.bodies.push_back(b);
  r.headings_deg = {90.0};
  hydra::FrequencyResults f;
  f.green = "deep_water";
  f.omega = 1.25;
  f.added_mass = Eigen::MatrixXd::Zero(6, 6);
  f.added_mass(2, 2) = 1.0 / 3.0;
  f.damping = Eigen::MatrixXd::Zero(6, 6);
  f.excitation = f.froude_krylov = f.diffraction = f.rao = Eigen::MatrixXcd::Zero(6, 1);
  f.excitation(2, 0) = {3.0, -4.0};
  r.frequencies.push_back(f);
  hydra::RunMetadata& m = r.metadata;
  m.config_file = "c.yaml";
  m.config_text = "name: t\n";
  m.overrides = {"headings=[90]"};
  m.hydra_version = "0.1.0";
  m.started = "2025-01-31T14:05:00+0100";
  m.host = "h";
  m.threads = 2;
  m.plugins = {{"output", "json", "io", "1.0.0"}};
  m.panels = {{"hull, one", 64, 8}};
  m.timings = {{"deep_water", 1.25, 0.5, 0.25, 0.125},
               {"deep_water", std::numeric_limits<double>::infinity(), 1.0, 2.0, 3.0}};
  m.rankine_assembly = {{"deep_water", 0.75}};
  m.wall_seconds = 4.5;
  m.failures = {{"deep_water", 2.5, "the solve failed"}};
  m.interrupted_by = 15;
  return r;
}

}  // namespace

TEST(JsonWriter, WritesEachTidyTableAndTheMetadataThatReadBack) {
  hydra::PluginRegistry registry;
  registry.add_search_path(HYDRA_PLUGIN_DIR);
  registry.load_all();
  const auto& plugin = registry.result_format("json");
  EXPECT_EQ(plugin.descriptor.name, "json");
  const auto writer = registry.create_as<hydra::ResultWriter>(plugin, hydra::ParamSet{});
  const auto dir = fs::path(HYDRA_BINARY_DIR) / "test_output" / "json";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const hydra::RunResults r = sample();
  writer->write(r, dir);

  // One file per tidy table, and metadata.json.
  std::set<std::string> expected = {"metadata.json"}, written;
  for (const auto& t : hydra::tidy_tables(r)) expected.insert(t.name + ".json");
  for (const auto& e : fs::directory_iterator(dir)) written.insert(e.path().filename().string());
  EXPECT_EQ(written, expected);

  const auto hydrostatics = read_json(dir / "hydrostatics.json");
  ASSERT_TRUE(hydrostatics.is_array());
  EXPECT_EQ(row(hydrostatics, {{"body", "hull, one"}, {"quantity", "volume"}})["value"].get<double>(), 2.0 / 3.0);
  EXPECT_EQ(row(hydrostatics, {{"quantity", "C33"}})["value"].get<double>(), 9810.0);
  const auto added_mass = read_json(dir / "added_mass.json");
  EXPECT_EQ(added_mass.size(), 36u);
  const auto a33 = row(added_mass, {{"dof_i", "heave"}, {"dof_j", "heave"}});
  EXPECT_EQ(a33["green"], "deep_water");
  EXPECT_EQ(a33["omega"].get<double>(), 1.25);
  EXPECT_EQ(a33["value"].get<double>(), 1.0 / 3.0);
  const auto x3 = row(read_json(dir / "excitation.json"), {{"dof", "heave"}, {"component", "total"}});
  EXPECT_EQ(x3["heading_deg"].get<double>(), 90.0);
  EXPECT_EQ(x3["abs"].get<double>(), 5.0);

  const auto m = read_json(dir / "metadata.json");
  EXPECT_EQ(m["config_file"], "c.yaml");
  EXPECT_EQ(m["config_text"], "name: t\n");
  EXPECT_EQ(m["overrides"], nlohmann::json::array({"headings=[90]"}));
  EXPECT_EQ(m["hydra_version"], "0.1.0");
  EXPECT_EQ(m["started"], "2025-01-31T14:05:00+0100");
  EXPECT_EQ(m["host"], "h");
  EXPECT_EQ(m["threads"], 2);
  EXPECT_EQ(m["plugins"],
            nlohmann::json::parse(R"([{"role": "output", "name": "json", "kind": "io", "version": "1.0.0"}])"));
  EXPECT_EQ(m["panels"], nlohmann::json::parse(R"([{"body": "hull, one", "hull": 64, "lid": 8}])"));
  ASSERT_EQ(m["timings"].size(), 2u);
  EXPECT_EQ(m["timings"][0]["omega"].get<double>(), 1.25);
  EXPECT_EQ(m["timings"][0]["factorization"].get<double>(), 0.25);
  EXPECT_EQ(m["timings"][1]["omega"], "inf");  // JSON has no infinity
  EXPECT_EQ(m["rankine_assembly"]["deep_water"].get<double>(), 0.75);
  EXPECT_EQ(m["wall_seconds"].get<double>(), 4.5);
  EXPECT_EQ(m["failures"],
            nlohmann::json::parse(R"([{"green": "deep_water", "omega": 2.5, "message": "the solve failed"}])"));
  EXPECT_EQ(m["interrupted_by"], 15);
}
