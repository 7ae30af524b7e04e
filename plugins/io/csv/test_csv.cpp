// The csv result writer, loaded through the registry like any plugin.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "hydra/io/result_io.hpp"
#include "plugin/registry.hpp"

namespace {

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CsvWriter, WritesTidyHydrostaticsWithHeaderAndRoundTripPrecision) {
  hydra::PluginRegistry registry;
  registry.add_search_path(HYDRA_PLUGIN_DIR);
  registry.load_all();
  auto writer = registry.create_as<hydra::ResultWriter>(registry.result_format("csv"), hydra::ParamSet{});
  hydra::RunResults r;
  r.name = "t";
  hydra::BodyResults b;
  b.name = "hull, one";  // a comma forces RFC 4180 quoting
  b.hydrostatics.volume = 2.0 / 3.0;
  r.bodies.push_back(b);
  const auto dir = std::filesystem::temp_directory_path() / "hydra_test_csv";
  std::filesystem::create_directories(dir);
  writer->write(r, dir);
  const std::string text = read_file(dir / "hydrostatics.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')), "body,quantity,value");
  // 2/3 printed with enough digits to read back exactly.
  EXPECT_NE(text.find("\"hull, one\",volume,0.6666666666666666\n"), std::string::npos) << text;
  std::filesystem::remove_all(dir);
}

}  // namespace
