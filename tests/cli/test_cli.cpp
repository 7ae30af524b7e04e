// The hydra command line, run as a user runs it: exit codes, messages, files.
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <numbers>
#include <regex>
#include <set>
#include <sstream>
#include <tuple>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include "cli_support.hpp"
#include "hydra/testing/scratch.hpp"
#include "xml_check.hpp"

using hydra::testing::scratch_directory;

namespace fs = std::filesystem;

namespace {

const std::string data = HYDRA_TEST_DATA;
const std::string examples = std::string(HYDRA_SOURCE_DIR) + "/configs/examples";

// One line: a bad input never dumps a stack trace or a wall of text.
void expect_one_line_error(const Result& r) {
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output.rfind("hydra: error: ", 0), 0u) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

}  // namespace

TEST(Cli, VersionHelpAndUsage) {
  auto r = run_hydra("--version");
  EXPECT_EQ(r.exit_code, 0);
  expect_contains(r, "hydra 0.1.0");
  r = run_hydra("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* sub : {"run", "check", "plugins", "describe", "mesh-info", "compare"}) expect_contains(r, sub);
  EXPECT_EQ(run_hydra("").exit_code, 2);
  EXPECT_EQ(run_hydra("frobnicate").exit_code, 2);
  EXPECT_EQ(run_hydra("run").exit_code, 2);  // missing CONFIG
}

TEST(Cli, PluginsListsKindNameVersionSummary) {
  const auto r = run_hydra("plugins");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* name : {"gdf", "primitives", "csv", "json", "wamit"}) expect_contains(r, name);
  expect_contains(r, "io     gdf");
}

TEST(Cli, DescribePrintsParametersWithUnitsAndDefaults) {
  auto r = run_hydra("describe primitives");
  EXPECT_EQ(r.exit_code, 0);
  expect_contains(r, "generator:   hemisphere");
  expect_contains(r, "radius (real, m, default 1");
  r = run_hydra("describe primitivs");
  expect_one_line_error(r);
  expect_contains(r, "did you mean 'primitives'");
}

// A config section, as JSON: every key with its place, type, unit, default, range, doc.
TEST(Cli, DescribeSectionAsJson) {
  const auto r = run_hydra("describe environment --format json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["section"], "environment");
  ASSERT_EQ(j["keys"].size(), 3u) << r.output;
  EXPECT_EQ(j["keys"][0]["location"], "environment.rho");
  EXPECT_EQ(j["keys"][0]["unit"], "kg/m^3");
  EXPECT_EQ(j["keys"][0]["default"], 1000.0);
  EXPECT_EQ(j["keys"][0]["range"], "(0, 100000]");
  EXPECT_EQ(j["keys"][2]["name"], "depth");
  EXPECT_EQ(run_hydra("describe top").output, run_hydra("describe config").output);
}

TEST(Cli, DescribePluginAsMarkdown) {
  const auto r = run_hydra("describe deep_water --format markdown");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "# Plugin `deep_water`");
  expect_contains(r, "| key | type | unit | default | range/choices | meaning |");
  expect_contains(r, "| `far_ratio` | real |");
}

TEST(Cli, DescribeUnknownNameOrFormatExits2WithASuggestion) {
  auto r = run_hydra("describe enviroment");
  expect_one_line_error(r);
  expect_contains(r, "'enviroment' is neither a plugin nor a config section; did you mean 'environment'?");
  r = run_hydra("describe solver --format mardown");
  expect_one_line_error(r);
  expect_contains(r, "did you mean 'markdown'?");
}

// report.html of the hemisphere example (plugins/io/html; its plots are
// tested there): the run's metadata as run_pipeline and the app filled it.
// (The version as `hydra --version` prints it: this file's run_hydra() hides the namespace.)
std::string hydra_version() {
  std::string v = run_hydra("--version").output;
  while (!v.empty() && std::isspace(static_cast<unsigned char>(v.back()))) v.pop_back();
  return v.substr(v.find(' ') + 1);
}

void expect_report_metadata(const fs::path& file, const std::string& config, const std::string& panels) {
  std::ifstream in(file);
  ASSERT_TRUE(in) << "no " << file;
  std::stringstream text;
  text << in.rdbuf();
  const std::string html = text.str();
  const XmlElement page = parse_xml(html.substr(html.find('\n') + 1));  // after <!DOCTYPE html>
  std::vector<std::vector<std::string>> rows;                           // of every table
  for (const auto* tr : page.all("tr")) {
    rows.emplace_back();
    for (const auto& td : tr->children) rows.back().push_back(td.text);
  }
  const auto row = [&](const std::vector<std::string>& first) {  // the row starting with `first`
    for (const auto& r : rows)
      if (r.size() >= first.size() && std::equal(first.begin(), first.end(), r.begin())) return r;
    ADD_FAILURE() << "no row " << fmt::format("{}", fmt::join(first, " | "));
    return std::vector<std::string>(first.size() + 1);
  };
  EXPECT_EQ(row({"config file"}).at(1), config);
  EXPECT_EQ(row({"hydra version"}).at(1), hydra_version());
  EXPECT_EQ(row({"hemi"}), (std::vector<std::string>{"hemi", panels, "0"}));  // hull and lid panels
  EXPECT_EQ(row({"deep_water", "40"}).size(), 6u);                            // 40 frequencies timed
  EXPECT_GT(std::stod(row({"wall time [s]"}).at(1)), 0.0);
  EXPECT_EQ(row({"started"}).at(1).size(), 24u);  // 2025-01-31T14:05:00+0100
  // Every plugin the run used, by role, with its kind and a version.
  for (const auto& [role, name, kind] :
       std::vector<std::tuple<std::string, std::string, std::string>>{{"mesh", "primitives", "io"},
                                                                      {"green", "deep_water", "green"},
                                                                      {"drift", "near_field", "drift"},
                                                                      {"drift", "far_field", "drift"},
                                                                      {"drift", "middle_field", "drift"},
                                                                      {"output", "csv", "io"},
                                                                      {"output", "json", "io"},
                                                                      {"output", "html", "io"}})
    EXPECT_FALSE(row({role, name, kind}).at(3).empty()) << name;
  const auto pre = page.all("pre");
  ASSERT_FALSE(pre.empty());
  EXPECT_NE(pre[0]->text.find("radii_of_gyration: [0.5093, 0.5093, 0.6325]"), std::string::npos);  // as in the file
  EXPECT_NE(html.find("override (--set): headings=[0, 90]"), std::string::npos);
  EXPECT_EQ(page.all("h2").size(), 6u);  // run, hydrostatics, radiation, excitation, rao, drift
}

TEST(Cli, RunTheHemisphereExampleWritesHydrostatics) {
  const fs::path cwd = scratch_directory("hydra_cli_run");
  fs::remove_all(cwd);
  fs::create_directories(cwd);
  // The override sets what the file has: it shows in the report's metadata, the results unchanged.
  const auto r = run_hydra("run " + quote(examples + "/hemisphere.yaml") + " --set 'headings=[0, 90]'", cwd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The panels the run logs (the generator's nearest to the 1024 asked for).
  std::smatch panels;
  ASSERT_TRUE(std::regex_search(r.output, panels, std::regex("body 'hemi': ([0-9]+) panels"))) << r.output;
  expect_report_metadata(cwd / "out/hemisphere/report.html", examples + "/hemisphere.yaml", panels[1]);
  std::ifstream csv(cwd / "out/hemisphere/hydrostatics.csv");
  ASSERT_TRUE(csv) << "no hydrostatics.csv";
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "body,quantity,value");
  double volume = NAN;
  while (std::getline(csv, line))
    if (line.rfind("hemi,volume,", 0) == 0) volume = std::stod(line.substr(12));
  // The issue's gate: within 0.5% of 2/3 pi a^3 on the example's 1024 panels.
  EXPECT_NEAR(volume, 2.0 / 3.0 * std::numbers::pi, 0.005 * 2.0 / 3.0 * std::numbers::pi);
  EXPECT_TRUE(fs::exists(cwd / "out/hemisphere/hydrostatics.json"));
  std::stringstream metadata;
  metadata << std::ifstream(cwd / "out/hemisphere/metadata.json").rdbuf();
  EXPECT_NE(metadata.str().find(fmt::format("\"hydra_version\": \"{}\"", hydra_version())), std::string::npos)
      << metadata.str().substr(0, 400);
  EXPECT_NE(metadata.str().find("\"hull\": " + panels[1].str()), std::string::npos);
  const std::vector<std::pair<std::string, std::string>> headers = {
      {"added_mass.csv", "green,omega,body_i,dof_i,body_j,dof_j,value"},
      {"damping.csv", "green,omega,body_i,dof_i,body_j,dof_j,value"},
      {"excitation.csv", "green,omega,heading_deg,body,dof,component,re,im,abs,phase_deg"},
      {"rao.csv", "green,omega,heading_deg,body,dof,re,im,abs,phase_deg"}};
  for (const auto& [file, header] : headers) {
    std::ifstream in(cwd / "out/hemisphere" / file);
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first, header) << file;
    std::size_t rows = 0;
    while (std::getline(in, first)) ++rows;
    // 40 frequencies; 36 coefficients, or 2 headings x 6 dofs (x 3 components).
    const std::size_t expected = file == "excitation.csv" ? 40 * 2 * 6 * 3 : file == "rao.csv" ? 40 * 2 * 6 : 40 * 36;
    EXPECT_EQ(rows, expected) << file;
  }
  expect_contains(r, "[40/40] deep_water");  // progress on stderr
  // The example runs the three drift methods and prints their comparison. On
  // its 1024 panels, below the first irregular frequency: surge far vs middle
  // 3.7%, far vs near 5.6% of the peak (at the pitch resonance), heave/pitch
  // middle vs near 1%: 5% and 8% bound them with the mesh's margin.
  expect_contains(r, "far_field vs near_field");
  std::ifstream comparison(cwd / "out/hemisphere/drift_comparison.csv");
  ASSERT_TRUE(comparison) << "no drift_comparison.csv";
  std::map<std::string, double> relative;
  for (std::string row; std::getline(comparison, row);) {
    std::vector<std::string> f;
    std::stringstream cells(row);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    if (f.size() == 7 && f[0] == "deep_water") relative[f[2] + " " + f[3] + " " + f[4]] = std::stod(f[6]);
  }
  EXPECT_LT(relative.at("surge far_field middle_field"), 0.05);
  EXPECT_LT(relative.at("surge far_field near_field"), 0.08);
  EXPECT_LT(relative.at("heave middle_field near_field"), 0.03);
  EXPECT_LT(relative.at("pitch middle_field near_field"), 0.03);
}

// Three drift methods in one run: drift.csv, drift_terms.csv (near-field
// breakdown), drift_comparison.csv and the printed summary. Agreement of the
// methods is tested in tests/physics/test_drift.cpp; here: the files.
TEST(Cli, DriftExampleWritesThreeMethodsAndTheirComparison) {
  const fs::path cwd = scratch_directory("hydra_cli_drift");
  fs::remove_all(cwd);
  fs::create_directories(cwd);
  const auto r = run_hydra("run " + quote(examples + "/drift_cylinder.yaml"), cwd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "far_field vs near_field");
  const fs::path out = cwd / "out/drift_cylinder";
  const std::vector<std::pair<std::string, std::string>> headers = {
      {"drift.csv", "green,method,omega,heading_deg,body,dof,value"},
      {"drift_terms.csv", "green,omega,heading_deg,body,dof,term,value"},
      {"drift_comparison.csv", "green,body,dof,method_a,method_b,max_absolute_difference,max_relative_difference"}};
  for (const auto& [file, header] : headers) {
    std::ifstream in(out / file);
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first, header) << file;
  }
  // kochin.csv: the optical theorem of a fixed, non-absorbing body,
  // ∫ |H|^2 dtheta = (4 pi omega / K^2) Re H(beta) (far_field.cpp), checks the
  // written Kochin function of the total disturbance; 36 directions integrate
  // the smooth periodic |H|^2 spectrally; 2% is the energy balance of the mesh.
  std::ifstream kochin(out / "kochin.csv");
  std::string row;
  std::getline(kochin, row);
  EXPECT_EQ(row, "green,omega,heading_deg,theta_deg,re,im");
  std::map<double, std::pair<double, double>> by_omega;  // omega -> (∫|H|^2, Re H(0))
  while (std::getline(kochin, row)) {
    std::stringstream ss(row);
    std::vector<std::string> c;
    for (std::string f; std::getline(ss, f, ',');) c.push_back(f);
    const double omega = std::stod(c[1]), theta = std::stod(c[3]), re = std::stod(c[4]), im = std::stod(c[5]);
    by_omega[omega].first += (re * re + im * im) * 2 * std::numbers::pi / 36;
    if (theta == 0.0) by_omega[omega].second = re;
  }
  EXPECT_EQ(by_omega.size(), 6u);
  for (const auto& [omega, v] : by_omega) {
    const double K = omega * omega / 9.81;
    EXPECT_NEAR(v.first, 4 * std::numbers::pi * omega / (K * K) * v.second, 0.02 * v.first) << omega;
  }
  std::ifstream drift(out / "drift.csv");
  std::string line;
  int surge_rows = 0;
  while (std::getline(drift, line))
    if (line.find(",cylinder,surge,") != std::string::npos) ++surge_rows;
  EXPECT_EQ(surge_rows, 3 * 6);  // three methods x six frequencies
}

// Two Green functions in one run (issue 5): in 100 m of water, deep for the
// waves and for the 1 m hemisphere, deep_water and finite_depth agree; the
// run writes and prints green_comparison. Measured: <= 7e-6 of each
// quantity's peak (the sea bed's images change G by ~(1/100)^2/2 = 5e-5).
TEST(Cli, DeepAndFiniteDepthGreenFunctionsAgreeInDeepWater) {
  const fs::path cwd = scratch_directory("hydra_cli_greens");
  fs::remove_all(cwd);
  fs::create_directories(cwd);
  const auto r = run_hydra("run " + quote(examples + "/deep_vs_finite_depth.yaml"), cwd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "largest difference over frequency between Green functions");
  std::ifstream csv(cwd / "out/deep_vs_finite_depth/green_comparison.csv");
  ASSERT_TRUE(csv) << "no green_comparison.csv";
  std::string row;
  std::getline(csv, row);
  EXPECT_EQ(row, "quantity,body,dof,green_a,green_b,max_absolute_difference,max_relative_difference");
  int rows = 0;
  while (std::getline(csv, row)) {
    ++rows;
    EXPECT_LT(std::stod(row.substr(row.rfind(',') + 1)), 2e-4) << row;
  }
  EXPECT_EQ(rows, 4 * 6);
}

TEST(Cli, CheckValidatesWithoutWriting) {
  const fs::path cwd = scratch_directory("hydra_cli_check");
  fs::remove_all(cwd);
  fs::create_directories(cwd);
  const auto r = run_hydra("check " + quote(examples + "/hemisphere.yaml"), cwd);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "valid");
  EXPECT_FALSE(fs::exists(cwd / "out"));
}

TEST(Cli, MeshInfoOfAValidMesh) {
  const auto r = run_hydra("mesh-info " + quote(data + "/meshes/box.gdf"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "panels (full):     5");
  expect_contains(r, "volume [m^3]:      1 ");
}

// Every bad mesh: a one-line error naming the file and line, exit code 2.
TEST(Cli, BadMeshesGiveOneLineErrorsWithFileAndLine) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"bad_count.gdf", {"bad_count.gdf", "NPAN"}},
      {"bad_token.gdf", {"bad_token.gdf:10", "abc"}},
      {"bad_nan.gdf", {"bad_nan.gdf:10"}},
      {"bad_zero_area.gdf", {"bad_zero_area.gdf:9", "zero area"}},
      {"bad_inverted.gdf", {"bad_inverted.gdf", "normals point into the body"}},
  };
  for (const auto& [file, fragments] : cases) {
    SCOPED_TRACE(file);
    const auto r = run_hydra("mesh-info " + quote(data + "/meshes/" + file));
    expect_one_line_error(r);
    for (const auto& f : fragments) expect_contains(r, f);
  }
}

TEST(Cli, BadConfigsGiveOneLineErrorsWithFileLineColumn) {
  const fs::path dir = scratch_directory("hydra_cli_configs");
  fs::create_directories(dir);
  fs::copy_file(data + "/meshes/bad_inverted.gdf", dir / "inverted.gdf", fs::copy_options::overwrite_existing);
  const std::string body = "bodies:\n  - mesh: {generator: hemisphere}\n    fixed: true\n";
  const std::vector<std::tuple<std::string, std::string, std::vector<std::string>>> cases = {
      {"key", "enviroment: {rho: 1000}\n" + body, {"key.yaml:1:1", "did you mean 'environment'"}},
      {"type", "environment: {g: fast}\n" + body, {"type.yaml:1:18", "'fast' is not a number"}},
      {"green", body + "green: deep_watr\n", {"green.yaml:4", "unknown green plugin 'deep_watr'"}},
      {"mesh", "bodies:\n  - mesh: {file: inverted.gdf}\n    fixed: true\n", {"inverted.gdf", "normals point into"}},
      // deep_water in 10 m of water for waves up to 40 m long: refused before any work.
      {"shallow",
       "environment: {depth: 10}\n" + body + "green: deep_water\nfrequencies: {omega: [1.0, 2.0]}\n",
       {"shallow.yaml:5", "omega = 1 rad/s", "use the finite_depth Green function"}},
      // The unit hemisphere reaches z = -1 m, below a 0.5 m deep sea bed.
      {"seabed",
       "environment: {depth: 0.5}\n" + body + "frequencies: {omega: [1.0]}\n",
       {"generator hemisphere", "below the sea bed", "increase environment.depth"}},
  };
  for (const auto& [name, text, fragments] : cases) {
    SCOPED_TRACE(name);
    std::ofstream(dir / (name + ".yaml")) << text;
    const auto r = run_hydra("run " + quote((dir / (name + ".yaml")).string()), dir);
    expect_one_line_error(r);
    for (const auto& f : fragments) expect_contains(r, f);
  }
}

TEST(Cli, AbiMismatchedPluginOnThePathIsAnError) {
  const auto r = run_hydra("--plugin-path " + quote(std::string(HYDRA_TEST_PLUGIN_DIR) + "/abi_mismatch") + " plugins");
  expect_one_line_error(r);
  expect_contains(r, "libhydra_plugin_testabi.so");
  expect_contains(r, "ABI");
}

TEST(Cli, PluginPathFromTheEnvironment) {
  const auto r = run_hydra("describe fixture");
  EXPECT_EQ(r.exit_code, 2);
  setenv("HYDRA_PLUGIN_PATH", (std::string(HYDRA_TEST_PLUGIN_DIR) + "/fixture").c_str(), 1);
  const auto s = run_hydra("describe fixture");
  unsetenv("HYDRA_PLUGIN_PATH");
  EXPECT_EQ(s.exit_code, 0) << s.output;
  expect_contains(s, "distance (real, m, default 2, range [0, 100]): a length with a range");
  expect_contains(s, "label (string, required)");
}

// A body's lid from the waterline (lid: true) or from a GDF file; a lid off
// the free surface is an error at its file's line. With the box's symmetry
// planes declared the lid is solved with them; a lid without them is an
// error naming its file.
TEST(Cli, LidAutomaticOrFromAFile) {
  const fs::path cwd = scratch_directory("hydra_cli_lid");
  fs::remove_all(cwd);
  fs::create_directories(cwd);
  auto write = [&](const std::string& name, const std::string& text) { std::ofstream(cwd / name) << text; };
  const std::string lid_gdf =
      "lid of the box\n1.0 9.81\n0 0\n2\n"
      "-1 -0.5 0\n0 -0.5 0\n0 0.5 0\n-1 0.5 0\n"
      "0 -0.5 0\n1 -0.5 0\n1 0.5 0\n0 0.5 0\n";
  write("lid.gdf", lid_gdf);
  std::string off = lid_gdf;
  off.replace(off.find("1 0.5 0\n0 0.5 0"), 15, "1 0.5 -0.2\n0 0.5 0");
  write("off.gdf", off);
  // Three panels across x in [-1, 1]: not symmetric about x = 0.
  write("lopsided.gdf",
        "lopsided lid\n1.0 9.81\n0 0\n3\n"
        "-1 -0.5 0\n0 -0.5 0\n0 0.5 0\n-1 0.5 0\n"
        "0 -0.5 0\n0.4 -0.5 0\n0.4 0.5 0\n0 0.5 0\n"
        "0.4 -0.5 0\n1 -0.5 0\n1 0.5 0\n0.4 0.5 0\n");
  auto config = [&](const std::string& lid, const std::string& symmetry = "") {
    return "bodies:\n  - mesh: {file: " + data + "/meshes/box.gdf}\n    fixed: true\n    lid: " + lid + symmetry +
           "\nfrequencies: {omega: [3.0]}\nheadings: [0]\noutputs: {directory: out, formats: [csv]}\n";
  };
  const std::string planes = "\n    symmetry: [x, y]";
  write("auto.yaml", config("true"));
  write("file.yaml", config("{file: lid.gdf}"));
  write("off.yaml", config("{file: off.gdf}"));
  write("auto_sym.yaml", config("true", planes));
  write("file_sym.yaml", config("{file: lid.gdf}", planes));
  write("lopsided_sym.yaml", config("{file: lopsided.gdf}", planes));
  auto r = run_hydra("run auto.yaml", cwd);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // The 2 x 1 box is slender (length twice the beam): the column lid, one
  // cell of the hull's mean panel size (1 m^2) on each quarter (lid.hpp).
  expect_contains(r, "lid of 4 panels");
  r = run_hydra("run file.yaml", cwd);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "lid of 2 panels");
  r = run_hydra("run off.yaml", cwd);
  expect_one_line_error(r);
  expect_contains(r, "off.gdf:");
  expect_contains(r, "a lid lies on the free surface z = 0");
  for (const char* run : {"run auto_sym.yaml", "run file_sym.yaml"}) {
    r = run_hydra(run, cwd);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    expect_contains(r, "symmetry about x = 0 and y = 0: 4 problems");
  }
  r = run_hydra("run lopsided_sym.yaml", cwd);
  expect_one_line_error(r);
  expect_contains(r, "lopsided.gdf");
  expect_contains(r, "the lid is not symmetric about x = 0 and y = 0 like the hull");
}

namespace {

std::vector<std::string> read_lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string s; std::getline(in, s);) lines.push_back(s);
  return lines;
}

// comparison.csv rows by "quantity i j": max_relative.
std::map<std::string, double> max_relative_by_row(const fs::path& csv) {
  std::map<std::string, double> out;
  const auto lines = read_lines(csv);
  EXPECT_FALSE(lines.empty()) << csv;
  if (lines.empty()) return out;
  EXPECT_EQ(lines[0], "quantity,i,j,points,max_absolute,reference_peak,max_relative,omega,period,heading_deg");
  for (std::size_t k = 1; k < lines.size(); ++k) {
    std::vector<std::string> cells;
    std::stringstream s(lines[k]);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    if (cells.size() < 7) {
      ADD_FAILURE() << lines[k];
      continue;
    }
    out[cells[0] + " " + cells[1] + " " + cells[2]] = std::stod(cells[6]);
  }
  return out;
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// --plots DIR: one well-formed SVG per row of `csv` with frequencies (not
// restoring), named <quantity>_<i>[_<j>].svg, and nothing else; parsed by name.
std::map<std::string, XmlElement> expect_plots_of_rows(const fs::path& dir, const fs::path& csv) {
  std::set<std::string> expected;
  for (const auto& [row, value] : max_relative_by_row(csv)) {
    std::string name = row;
    std::replace(name.begin(), name.end(), ' ', '_');
    if (name.back() == '_') name.pop_back();
    if (!row.starts_with("restoring")) expected.insert(name + ".svg");
  }
  std::map<std::string, XmlElement> out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(expected.count(name)) << "unexpected " << name;
    try {
      out[name] = parse_xml(read_file(entry.path()));
      EXPECT_EQ(out[name].name, "svg") << name;
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << " not well formed: " << e.what();
    }
  }
  for (const auto& name : expected) EXPECT_TRUE(out.count(name)) << "no " << name;
  return out;
}

}  // namespace

// A run writing wamit files, compared with itself (all zeros) and with a copy
// altered by hand (the reported largest difference is the alteration).
TEST(Cli, WamitFilesAndCompare) {
  const fs::path cwd = scratch_directory("hydra_cli_wamit");
  fs::remove_all(cwd);
  fs::create_directories(cwd / "ref");
  std::ofstream(cwd / "hemi.yaml") << R"(name: hemi
bodies:
  - mesh: {generator: hemisphere, radius: 1.0, panels: 64}
    mass: {mass: 2094.395, cog: [0, 0, -0.375], radii_of_gyration: [0.5093, 0.5093, 0.6325]}
frequencies: {omega: [0, 1.0, 2.0, infinite]}
headings: [0, 90]
drift: [near_field, far_field]
outputs: {directory: out, formats: [csv, {plugin: wamit, first_column: omega}]}
)";
  auto r = run_hydra("run hemi.yaml", cwd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* ext : {".1", ".3", ".3fk", ".3sc", ".4", ".hst", ".8", ".9"})
    EXPECT_TRUE(fs::exists(cwd / "out" / (std::string("hemi") + ext))) << ext;
  EXPECT_FALSE(fs::exists(cwd / "out/hemi.7"));  // no middle_field run

  const std::string columns = " --result-first-column omega --reference-first-column omega";
  r = run_hydra("compare out out/hemi" + columns + " --max-relative 0", cwd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "added_mass");
  expect_contains(r, "drift_far_field");
  const auto self = max_relative_by_row(cwd / "out/comparison.csv");
  for (const char* row : {"added_mass 3 3", "damping 1 1", "excitation 1 ", "froude_krylov 3 ", "diffraction 3 ",
                          "rao 5 ", "drift_near_field 1 ", "drift_far_field 2 ", "restoring 3 3"})
    EXPECT_TRUE(self.count(row)) << row;
  for (const auto& [row, value] : self) EXPECT_EQ(value, 0.0) << row;
  r = run_hydra("compare out out/hemi" + columns + " --output self.csv --plots plots/self", cwd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto self_plots = expect_plots_of_rows(cwd / "plots/self", cwd / "self.csv");
  for (const char* name : {"added_mass_3_3.svg", "damping_1_1.svg", "excitation_1.svg", "rao_5.svg",
                           "drift_near_field_1.svg", "drift_far_field_2.svg"})
    EXPECT_TRUE(self_plots.count(name)) << name;

  // A33 at omega = 1 rad/s up by 5 %: relative to A33's reference peak over the frequencies.
  auto lines = read_lines(cwd / "out/hemi.1");
  double peak = 0.0, old_value = 0.0, new_value = 0.0;
  for (auto& line : lines) {
    std::stringstream s(line);
    double first, a;
    int i, j;
    s >> first >> i >> j >> a;
    if (i != 3 || j != 3) continue;
    if (first == 1.0) {
      old_value = a;
      new_value = std::stod(fmt::format("{:13.6E}", 1.05 * a));
      line = line.substr(0, 26) + fmt::format(" {:13.6E}", new_value) + line.substr(40);
      a = new_value;
    }
    peak = std::max(peak, std::abs(a));
  }
  ASSERT_NE(old_value, 0.0);
  {
    std::ofstream out(cwd / "ref/hemi.1");
    for (const auto& line : lines) out << line << '\n';
  }
  r = run_hydra("compare out ref/hemi.1 out/hemi.3 --output altered.csv" + columns, cwd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto altered = max_relative_by_row(cwd / "altered.csv");
  ASSERT_TRUE(altered.count("added_mass 3 3"));
  EXPECT_NEAR(altered.at("added_mass 3 3"), std::abs(new_value - old_value) / peak, 1e-9);
  for (const auto& [row, value] : altered)
    if (row != "added_mass 3 3") {
      EXPECT_EQ(value, 0.0) << row;
    }
  // Its plot: result and reference at omega = 1 and 2 (not the limits), the difference in the title.
  r = run_hydra("compare out ref/hemi.1 out/hemi.3 --output altered.csv --plots plots/altered" + columns, cwd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto plots = expect_plots_of_rows(cwd / "plots/altered", cwd / "altered.csv");
  ASSERT_TRUE(plots.count("added_mass_3_3.svg"));
  const XmlElement& a33 = plots.at("added_mass_3_3.svg");
  std::string title;
  for (const auto* t : a33.all("text"))
    if (t->attribute("class") == "title") title += t->text + "\n";
  EXPECT_NE(title.find("added_mass, dofs 3, 3 (heave, heave): A33 [kg]"), std::string::npos) << title;
  EXPECT_NE(title.find(fmt::format("max difference {:.3g}% of the reference peak (at omega = 1 rad/s)",
                                   100.0 * altered.at("added_mass 3 3"))),
            std::string::npos)
      << title;
  std::vector<const XmlElement*> series;
  for (const auto* tag : {"path", "g"})
    for (const auto* e : a33.all(tag))
      if (e->attribute("class") == "series") series.push_back(e);
  ASSERT_EQ(series.size(), 2u);
  const std::string d = series[0]->attribute("d");
  EXPECT_EQ(std::count(d.begin(), d.end(), 'M') + std::count(d.begin(), d.end(), 'L'), 2) << d;
  EXPECT_EQ(series[1]->all("circle").size(), 2u);
  EXPECT_EQ(run_hydra("compare out ref/hemi.1" + columns + " --max-relative 0.01", cwd).exit_code, 1);
  EXPECT_EQ(run_hydra("compare out ref/hemi.1" + columns + " --max-relative 0.1", cwd).exit_code, 0);

  // Omegas read as periods: no frequency in common (.3 has no limiting rows).
  r = run_hydra("compare out out/hemi.3 --result-first-column omega", cwd);
  expect_one_line_error(r);
  expect_contains(r, "no frequency of the reference");
  r = run_hydra("compare out ref/nothing", cwd);
  expect_one_line_error(r);
  expect_contains(r, "nothing: no such file");
}

TEST(Cli, WamitWriterParametersAreValidated) {
  const fs::path dir = scratch_directory("hydra_cli_wamit_configs");
  fs::create_directories(dir);
  const std::string body = "bodies:\n  - mesh: {generator: hemisphere, panels: 64}\n    fixed: true\n";
  const std::vector<std::tuple<std::string, std::string, std::vector<std::string>>> cases = {
      {"key",
       body + "outputs: {formats: [csv, {plugin: wamit, first_colum: omega}]}\n",
       {"key.yaml:4:", "unknown key 'first_colum'", "did you mean 'first_column'"}},
      {"value",
       body + "outputs:\n  formats:\n    - {plugin: wamit, first_column: hertz}\n",
       {"value.yaml:6:", "'hertz' is not allowed"}},
      {"plugin", body + "outputs: {formats: [{plugin: wamitt}]}\n", {"plugin.yaml:4:", "wamit"}},
  };
  for (const auto& [name, text, fragments] : cases) {
    SCOPED_TRACE(name);
    std::ofstream(dir / (name + ".yaml")) << text;
    const auto r = run_hydra("check " + quote((dir / (name + ".yaml")).string()), dir);
    expect_one_line_error(r);
    for (const auto& f : fragments) expect_contains(r, f);
  }
  for (const char* formats : {"[csv, wamit]", "wamit", "[{plugin: wamit}, json]"}) {
    std::ofstream(dir / "good.yaml") << body + "outputs: {formats: " + formats + "}\n";
    const auto r = run_hydra("check good.yaml", dir);
    EXPECT_EQ(r.exit_code, 0) << formats << ": " << r.output;
  }
}

// hydra mesh-convert: GDF -> STL -> GDF keeps the volume and waterplane (each
// quadrilateral becomes two triangles); NEMOH, Gmsh and ASCII STL on the way.
TEST(Cli, MeshConvertRoundTripsThroughEveryFormat) {
  const fs::path cwd = scratch_directory("hydra_cli_convert");
  fs::remove_all(cwd);
  fs::create_directories(cwd);
  const std::string box = quote(data + "/meshes/box.gdf");
  auto r = run_hydra("mesh-convert " + box + " box.stl", cwd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "(gdf, 5 panels) -> box.stl (stl)");
  r = run_hydra("mesh-convert box.stl again.gdf", cwd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_hydra("mesh-info again.gdf", cwd);
  expect_contains(r, "panels (full):     10");
  expect_contains(r, "volume [m^3]:      1 ");
  expect_contains(r, "waterplane area [m^2]:  2\n");
  expect_contains(r, "waterline length [m]:   6\n");
  for (const char* step :
       {"again.gdf box.dat", "box.dat box.msh", "box.msh box.pnl", "box.pnl BOX.STL --out-format stl_ascii"}) {
    r = run_hydra(std::string("mesh-convert ") + step, cwd);
    EXPECT_EQ(r.exit_code, 0) << step << ": " << r.output;
  }
  std::ifstream ascii(cwd / "BOX.STL");
  std::string first;
  std::getline(ascii, first);
  EXPECT_EQ(first, "solid hydra");
  r = run_hydra("mesh-info BOX.STL", cwd);
  expect_contains(r, "format:            stl\n");
  expect_contains(r, "volume [m^3]:      1 ");
  // The mesh checks run before writing; errors name the file and line.
  r = run_hydra("mesh-convert " + quote(data + "/meshes/bad_zero_area.gdf") + " x.stl", cwd);
  expect_one_line_error(r);
  expect_contains(r, "bad_zero_area.gdf:9");
  EXPECT_FALSE(fs::exists(cwd / "x.stl"));
  r = run_hydra("mesh-convert box.stl box.obj", cwd);
  expect_one_line_error(r);
  expect_contains(r, "'.obj'; valid:");
}

// A closed STL box 2 x 1 x 1 centred on the waterline, clipped by the reader,
// gives the hydrostatics of the generated barge 2 x 1 x 0.5 through the run.
TEST(Cli, ClosedStlHullHasTheHydrostaticsOfTheGeneratedBox) {
  const fs::path cwd = scratch_directory("hydra_cli_stl_run");
  fs::remove_all(cwd);
  fs::create_directories(cwd);
  const double x[2] = {-1.0, 1.0}, y[2] = {-0.5, 0.5}, z[2] = {-0.5, 0.5};
  auto p = [&](int i) { return fmt::format("{} {} {}", x[(i & 1) ^ ((i >> 1) & 1)], y[(i >> 1) & 1], z[i >> 2]); };
  // Corners 0-3 anticlockwise at the bottom, 4-7 above them; faces outward.
  const int faces[6][4] = {{0, 3, 2, 1}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}};
  std::string stl = "solid box\n";
  for (const auto& f : faces)
    for (const auto& t : {std::array<int, 3>{f[0], f[1], f[2]}, std::array<int, 3>{f[0], f[2], f[3]}})
      stl += fmt::format("facet normal 0 0 0\nouter loop\nvertex {}\nvertex {}\nvertex {}\nendloop\nendfacet\n",
                         p(t[0]), p(t[1]), p(t[2]));
  std::ofstream(cwd / "box.stl") << stl + "endsolid box\n";
  auto config = [](const std::string& mesh) {
    return "bodies:\n  - name: b\n    mesh: " + mesh +
           "\n    fixed: true\n"
           "frequencies: {omega: [1.0]}\nheadings: [0]\noutputs: {directory: out, formats: [csv]}\n";
  };
  std::ofstream(cwd / "stl.yaml") << config("{file: box.stl}");
  std::ofstream(cwd / "barge.yaml") << config("{generator: barge, length: 2, beam: 1, draft: 0.5}");
  auto hydrostatics = [&](const std::string& yaml) {
    fs::remove_all(cwd / "out");
    const auto r = run_hydra("run " + yaml, cwd);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::map<std::string, double> values;
    std::ifstream csv(cwd / "out" / "hydrostatics.csv");
    std::string line;
    std::getline(csv, line);
    while (std::getline(csv, line)) {
      const auto a = line.find(','), b = line.rfind(',');
      values[line.substr(a + 1, b - a - 1)] = std::stod(line.substr(b + 1));
    }
    return values;
  };
  const auto from_stl = hydrostatics("stl.yaml");
  const auto generated = hydrostatics("barge.yaml");
  ASSERT_FALSE(generated.empty());
  EXPECT_NEAR(from_stl.at("volume"), 1.0, 1e-12);
  for (const auto& [quantity, value] : generated) {
    ASSERT_TRUE(from_stl.count(quantity)) << quantity;
    EXPECT_NEAR(from_stl.at(quantity), value, 1e-9 * (1.0 + std::abs(value))) << quantity;
  }
}

// ---- shaping a CAD surface (core/src/mesh/shaping.hpp) -------------------------

namespace {

// A closed box as CAD exports it in a z-down frame (keel at z = 0, top at
// z = -3): x in [-2, 2], y in [-1, 1]; ASCII STL, normals out.
fs::path z_down_box(const fs::path& dir) {
  const double x[2] = {-2, 2}, y[2] = {-1, 1}, z[2] = {-3, 0};
  const auto p = [&](int i) { return fmt::format("{} {} {}", x[i & 1], y[(i >> 1) & 1], z[(i >> 2) & 1]); };
  // Faces as corner indices (bit 0: x, bit 1: y, bit 2: z), anticlockwise seen from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::string stl = "solid zdown\n";
  for (const auto& f : faces)
    for (const auto& t : {std::array<int, 3>{f[0], f[1], f[2]}, std::array<int, 3>{f[0], f[2], f[3]}})
      stl += fmt::format("facet normal 0 0 0\nouter loop\nvertex {}\nvertex {}\nvertex {}\nendloop\nendfacet\n",
                         p(t[0]), p(t[1]), p(t[2]));
  const fs::path file = dir / "zdown.stl";
  std::ofstream(file) << stl + "endsolid zdown\n";
  return file;
}

}  // namespace

// Turned upright and put at its draft, the box is clipped at z = 0: the
// hydrostatics and the quality report of the 4 x 2 x 1.25 wetted box.
TEST(Cli, MeshInfoTurnsAndPutsACadSurfaceAtItsDraft) {
  const fs::path cwd = scratch_directory("hydra_cli_shaping");
  fs::create_directories(cwd);
  const fs::path box = z_down_box(cwd);
  auto r = run_hydra("mesh-info " + quote(box.string()) + " --rotate x:180 --draft 1.25 --wavelength 20", cwd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "closed surface of 12 panels clipped at z = 0");
  expect_contains(r, "volume [m^3]:      10 ");
  expect_contains(r, ", -0.625)\n");  // the centre of buoyancy, 0.625 m down
  expect_contains(r, "waterplane area [m^2]:  8\n");
  expect_contains(r, "wetted area [m^2]:      23\n");
  expect_contains(r, "panels:            ");
  expect_contains(r, "aspect ratio:      max ");
  expect_contains(r, "panel size [m]:    max 4.");  // the bottom triangles' diagonal, sqrt(20)
  expect_contains(r, "panels per wavelength: 4.47");
  // The steps apply in the order given: shifted down first, then turned, it is in the air.
  r = run_hydra("mesh-info " + quote(box.string()) + " --rotate x:180 --translate=0,0,-1.25", cwd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "volume [m^3]:      10 ");
  r = run_hydra("mesh-info " + quote(box.string()) + " --translate=0,0,-1.25 --rotate x:180", cwd);
  expect_one_line_error(r);
  expect_contains(r, "no part of the mesh lies below z = 0");
  // Mirrored in y = 0 it is the same box, its normals still out.
  r = run_hydra("mesh-info " + quote(box.string()) + " --mirror y --rotate x:180 --draft 1.25", cwd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "volume [m^3]:      10 ");
  // mesh-convert goes the same way, and its GDF reads back.
  r = run_hydra("mesh-convert " + quote(box.string()) + " wetted.gdf --rotate x:180 --draft 1.25", cwd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_hydra("mesh-info wetted.gdf", cwd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "volume [m^3]:      10 ");
  expect_contains(r, "waterplane area [m^2]:  8\n");
  // Bad options name themselves.
  r = run_hydra("mesh-info " + quote(box.string()) + " --rotate w:10", cwd);
  expect_one_line_error(r);
  expect_contains(r, "--rotate w:10: 'w' is not an axis: x, y or z");
  r = run_hydra("mesh-info " + quote(box.string()) + " --translate 1,2", cwd);
  expect_one_line_error(r);
  expect_contains(r, "expected DX,DY,DZ");
  r = run_hydra("mesh-info " + quote(box.string()) + " --repair --rotate x:180 --draft 1.25", cwd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "repair changed nothing");
  expect_contains(r, "volume [m^3]:      10 ");
  r = run_hydra("mesh-info " + quote(box.string()) + " --half-y", cwd);
  expect_one_line_error(r);
  expect_contains(r, "--half-y halves the hull for --remesh: give --remesh too");
  r = run_hydra("mesh-info " + quote(box.string()) + " --remesh '{tool: gmsh, panel: 10}'", cwd);
  expect_one_line_error(r);
  expect_contains(r, "--remesh '{tool: gmsh, panel: 10}'");
  expect_contains(r, "unknown key 'panel'");
}

// A GDF that reaches above z = 0 is clipped there like a CAD surface (the
// open box 2 x 1 of bad_above.gdf ends at z = 0.3: below, 2 x 1 x 0.5).
TEST(Cli, MeshAboveTheWaterIsClipped) {
  const auto r = run_hydra("mesh-info " + quote(data + "/meshes/bad_above.gdf"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "clipped at z = 0: 1 kept, 4 cut at the waterline");
  expect_contains(r, "volume [m^3]:      1 ");
}

// KCS.stl has 47 edges at its stern shaft boss run alike by both their
// triangles: refused, naming two triangles and the repair that would orient them.
TEST(Cli, KcsIsRefusedNamingTwoTrianglesAndTheRepair) {
  const std::string kcs = std::string(HYDRA_REFERENCE_DATA) + "/kcs/KCS.stl";
  const auto r = run_hydra("mesh-info " + quote(kcs) + " --rotate x:180 --draft 10.8");
  expect_one_line_error(r);
  expect_contains(r, "KCS.stl:");
  expect_contains(r, "share an edge run in the same direction");
  EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(panel \d+ \(line \d+\) and panel \d+ \(line \d+\))")))
      << r.output;
  expect_contains(r, "'repair: true'");
  expect_contains(r, "`--repair`");
}

// With --repair the same file is mended (the double walls where the
// mirrored halves meet at the shaft boss, the stray triangle at the stem:
// tests/unit/test_repair.cpp) and its wetted part at T = 10.8 m has the
// published hydrostatics (tests/data/reference/kcs/README.md): volume 52,030
// m^3 (the STL's own 52,002), LCB -1.48 % Lpp from midship (x = 111.59 m from
// the AP), waterplane 6,152 m^2, wetted area 9,547 m^2 (measured on the STL).
TEST(Cli, KcsRepairedHasThePublishedHydrostatics) {
  const std::string kcs = std::string(HYDRA_REFERENCE_DATA) + "/kcs/KCS.stl";
  const auto r = run_hydra("mesh-info " + quote(kcs) + " --repair --rotate x:180 --draft 10.8");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "repair removed double walls, pairs of coincident panels of opposite orientation: 15");
  expect_contains(r, "repair removed dangling panels hanging off an edge of three or more: 1");
  const auto number = [&](const std::string& pattern) {
    std::smatch m;
    EXPECT_TRUE(std::regex_search(r.output, m, std::regex(pattern))) << pattern << "\n" << r.output;
    return m.size() > 1 ? std::stod(m[1].str()) : 0.0;
  };
  EXPECT_NEAR(number(R"(volume \[m\^3\]: +([0-9.e+]+))"), 52030.0, 0.005 * 52030.0);
  const double lpp = 230.0, lcb = number(R"(centre of buoyancy \[m\]: \(([-0-9.e+]+),)");
  EXPECT_NEAR((lcb - lpp / 2) / lpp, -0.0148, 0.001);
  EXPECT_NEAR(number(R"(waterplane area \[m\^2\]: +([0-9.e+]+))"), 6152.0, 0.005 * 6152.0);
  EXPECT_NEAR(number(R"(wetted area \[m\^2\]: +([0-9.e+]+))"), 9547.0, 0.005 * 9547.0);
}

// The remeshed half hull of configs/examples/kcs.yaml (Gmsh after CGAL's
// conditioning, docs/meshing.md), mirrored: the published displaced volume
// within 0.5 % and LCB within 0.1 % Lpp (issue 19), the waterline closed at
// the stem and the stern on y = 0 (the automatic lid needs one loop), and
// the panels well inside the mesh checks.
TEST(Cli, KcsRemeshedHalfHasThePublishedHydrostatics) {
  const std::string kcs = std::string(HYDRA_REFERENCE_DATA) + "/kcs/KCS.stl";
  const auto r = run_hydra("mesh-info " + quote(kcs) +
                           " --repair --rotate x:180 --translate=-115,0,0 --draft 10.8 --half-y"
                           " --remesh '{tool: gmsh, panels: 1250, feature_angle: 90, quads: false}'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto number = [&](const std::string& pattern) {
    std::smatch m;
    EXPECT_TRUE(std::regex_search(r.output, m, std::regex(pattern))) << pattern << "\n" << r.output;
    return m.size() > 1 ? std::stod(m[1].str()) : 0.0;
  };
  const double stored = number(R"(panels stored: +([0-9]+))");
  EXPECT_NEAR(stored, 1250, 0.15 * 1250);
  EXPECT_EQ(number(R"(panels \(full\): +([0-9]+))"), 2 * stored);
  EXPECT_NEAR(number(R"(volume \[m\^3\]: +([0-9.e+]+))"), 52030.0, 0.005 * 52030.0);
  const double lpp = 230.0;  // the origin at midship
  EXPECT_NEAR(number(R"(centre of buoyancy \[m\]: \(([-0-9.e+]+),)") / lpp, -0.0148, 0.001);
  EXPECT_NEAR(number(R"(waterplane area \[m\^2\]: +([0-9.e+]+))"), 6152.0, 0.005 * 6152.0);
  EXPECT_NEAR(number(R"(wetted area \[m\^2\]: +([0-9.e+]+))"), 9547.0, 0.01 * 9547.0);
  // One waterline loop: its length is the hull's girth at z = 0, about 2 Lwl.
  EXPECT_NEAR(number(R"(waterline length \[m\]: +([0-9.e+]+))"), 2 * 232.45, 0.05 * 2 * 232.45);
}

// configs/examples/kcs.yaml as `hydra check` prepares it: repaired,
// remeshed, mirrored, its automatic lid built from one closed waterline loop.
TEST(Cli, KcsExampleIsValid) {
  const auto r = run_hydra("check " + quote(std::string(HYDRA_SOURCE_DIR) + "/configs/examples/kcs.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "valid (1 bodies, 24 frequencies, 12 headings)");
  expect_contains(r, "(the half y >= 0)");
}

// The paper's finer mesh (3,346 panels: the half remeshed to 1,650), written
// as a half GDF for other codes (ISY = 1) and read back with its automatic
// lid. Gmsh ended this mesh's waterline 0.047 m off y = 0 at the stem, so
// that the mirrored waterline did not close and the lid was refused, and the
// volume-keeping shift took 7 vertices of the thin stern skeg to y < 0, into
// their own mirror images (gmsh_remesh/engine.cpp, snap_cut_to_plane).
TEST(Cli, KcsFineHalfMeshIsWrittenAsGdfAndGetsItsLid) {
  const fs::path cwd = scratch_directory("hydra_cli_kcs_gdf");
  fs::create_directories(cwd);
  const std::string kcs = std::string(HYDRA_REFERENCE_DATA) + "/kcs/KCS.stl";
  auto r = run_hydra("mesh-convert " + quote(kcs) +
                         " kcs.gdf --repair --rotate x:180 --translate=-115,0,0 --draft 10.8 --half-y"
                         " --remesh '{tool: gmsh, panels: 1650, feature_angle: 90, quads: false}'",
                     cwd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream gdf(cwd / "kcs.gdf");
  std::string title, ulen_grav, isx_isy;
  std::getline(gdf, title), std::getline(gdf, ulen_grav), std::getline(gdf, isx_isy);
  EXPECT_EQ(isx_isy.rfind("0 1", 0), 0u) << isx_isy;  // ISX = 0, ISY = 1
  int panels = 0;
  gdf >> panels;
  gdf.ignore(1000, '\n');
  EXPECT_NEAR(panels, 1650, 0.15 * 1650);
  double lowest_y = 0.0, stem_y = 1.0, stem_x = -1e9;
  for (double x, y, z; gdf >> x >> y >> z;) {
    lowest_y = std::min(lowest_y, y);
    if (z == 0.0 && x > stem_x) stem_x = x, stem_y = y;  // the waterline's foremost vertex
  }
  EXPECT_EQ(lowest_y, 0.0);  // the half y >= 0
  EXPECT_EQ(stem_y, 0.0) << "stem at x = " << stem_x;
  std::ofstream(cwd / "kcs.yaml") << "bodies:\n  - mesh: {file: kcs.gdf}\n    symmetry: [y]\n    lid: true\n"
                                     "    fixed: true\nfrequencies: {omega: [0.5]}\n";
  r = run_hydra("check kcs.yaml", cwd);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "kcs.yaml: valid");
}

// A run warns (and goes on) when a body has fewer than 5 panels per
// wavelength at its highest frequency: the 24-panel unit hemisphere at
// omega = 5 rad/s (a 2.47 m wave) has 3.2; with 1000 panels there is no warning.
TEST(Cli, CoarsePanelsForTheShortestWaveAreAWarning) {
  const fs::path cwd = scratch_directory("hydra_cli_wavelength");
  fs::create_directories(cwd);
  for (const int panels : {24, 1000}) {
    SCOPED_TRACE(panels);
    std::ofstream(cwd / "w.yaml") << fmt::format(
        "bodies:\n  - mesh: {{generator: hemisphere, radius: 1, panels: {}}}\n    fixed: true\n"
        "frequencies: {{omega: [1, 5]}}\n",
        panels);
    const auto r = run_hydra("check w.yaml", cwd);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    if (panels == 24) {
      expect_contains(r, "hydra: warning: body 'body1': 3.22 panels per wavelength");
      expect_contains(r, "5 to 8 panels per wavelength");
      expect_contains(r, "refine the mesh or lower the highest frequency");
    } else {
      EXPECT_EQ(r.output.find("panels per wavelength"), std::string::npos) << r.output;
    }
  }
}
