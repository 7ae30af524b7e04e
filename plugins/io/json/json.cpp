// Result writer: one JSON file per tidy table, an array of row objects
// ({"body": "hemi", "quantity": "volume", "value": 2.0943}), SI units; and
// metadata.json, the run's RunMetadata as one object.
#include <cmath>

#include <nlohmann/json.hpp>

#include "hydra/error.hpp"
#include "hydra/io/result_io.hpp"
#include "hydra/io/text.hpp"

namespace {

nlohmann::json to_json(const hydra::Table& table) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : table.rows) {
    nlohmann::json r = nlohmann::json::object();
    for (std::size_t i = 0; i < row.size() && i < table.columns.size(); ++i)
      std::visit([&](const auto& v) { r[table.columns[i]] = v; }, row[i]);
    rows.push_back(std::move(r));
  }
  return rows;
}

// RunMetadata as one object, its fields by name (times in seconds).
nlohmann::json to_json(const hydra::RunMetadata& m) {
  nlohmann::json plugins = nlohmann::json::array(), panels = nlohmann::json::array(), timings = nlohmann::json::array(),
                 rankine = nlohmann::json::object();
  for (const auto& p : m.plugins)
    plugins.push_back({{"role", p.role}, {"name", p.name}, {"kind", p.kind}, {"version", p.version}});
  for (const auto& b : m.panels) panels.push_back({{"body", b.body}, {"hull", b.hull}, {"lid", b.lid}});
  for (const auto& t : m.timings)  // omega infinity as a string: JSON has no infinity
    timings.push_back({{"green", t.green},
                       {"omega", std::isfinite(t.omega) ? nlohmann::json(t.omega) : "inf"},
                       {"assembly", t.assembly},
                       {"factorization", t.factorization},
                       {"solve", t.solve}});
  for (const auto& [green, seconds] : m.rankine_assembly) rankine[green] = seconds;
  nlohmann::json failures = nlohmann::json::array();
  for (const auto& f : m.failures)
    failures.push_back({{"green", f.green},
                        {"omega", std::isfinite(f.omega) ? nlohmann::json(f.omega) : "inf"},
                        {"message", f.message}});
  return {{"failures", failures},
          {"interrupted_by", m.interrupted_by},
          {"config_file", m.config_file},
          {"config_text", m.config_text},
          {"overrides", m.overrides},
          {"hydra_version", m.hydra_version},
          {"started", m.started},
          {"host", m.host},
          {"threads", m.threads},
          {"plugins", plugins},
          {"panels", panels},
          {"timings", timings},
          {"rankine_assembly", rankine},
          {"wall_seconds", m.wall_seconds}};
}

void write_json(const nlohmann::json& value, const std::filesystem::path& file) {
  hydra::text::write_file(file, value.dump(1) + "\n", "JSON results");
}

class JsonWriter final : public hydra::ResultWriter {
 public:
  void write(const hydra::RunResults& results, const std::filesystem::path& directory) const override {
    for (const auto& table : hydra::tidy_tables(results))
      write_json(to_json(table), directory / (table.name + ".json"));
    write_json(to_json(results.metadata), directory / "metadata.json");
  }
};

}  // namespace

HYDRA_PLUGIN({.name = "json",
              .version = "1.0.0",
              .summary = "JSON result files: each tidy table as an array of row objects, SI units; metadata.json"},
             hydra::entry<JsonWriter>({.format = "json"}))
