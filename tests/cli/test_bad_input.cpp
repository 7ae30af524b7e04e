// Bad input, one row per case of docs/errors.md: every one exits with code 2
// and prints one line, "hydra: error: FILE[:LINE[:COLUMN]]: what is wrong;
// what to do" (warnings before it are allowed), never a crash or a hang.
// `hydra check` validates the config and reads and checks the meshes
// without solving, so the whole table runs in a few seconds.
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include "cli_support.hpp"
#include "hydra/testing/scratch.hpp"

using hydra::testing::scratch_directory;

namespace fs = std::filesystem;

namespace {

// The open box of tests/data/meshes/box.gdf (2 x 1 x 0.5 m, 5 panels), its
// panels from line 5 on, every vertex shifted by dz in z.
std::string box_gdf(const std::string& title = "open box", double dz = 0.0, int extra_copies_of_last = 0) {
  const double v[5][4][3] = {
      {{-1, -0.5, -0.5}, {-1, 0.5, -0.5}, {1, 0.5, -0.5}, {1, -0.5, -0.5}},
      {{1, -0.5, -0.5}, {1, 0.5, -0.5}, {1, 0.5, 0}, {1, -0.5, 0}},
      {{-1, -0.5, -0.5}, {-1, -0.5, 0}, {-1, 0.5, 0}, {-1, 0.5, -0.5}},
      {{-1, 0.5, -0.5}, {-1, 0.5, 0}, {1, 0.5, 0}, {1, 0.5, -0.5}},
      {{-1, -0.5, -0.5}, {1, -0.5, -0.5}, {1, -0.5, 0}, {-1, -0.5, 0}},
  };
  std::ostringstream s;
  s << title << "\n1.0 9.81\n0 0\n" << 5 + extra_copies_of_last << "\n";
  for (int p = 0; p < 5 + extra_copies_of_last; ++p)
    for (const auto& vertex : v[std::min(p, 4)]) s << vertex[0] << " " << vertex[1] << " " << vertex[2] + dz << "\n";
  return s.str();
}

// `gdf` with the vertex order of panel `panel` (from 1) reversed: its normal
// points into the box, against its neighbours'.
std::string reversed_panel(const std::string& gdf, int panel) {
  std::vector<std::string> lines;
  std::istringstream in(gdf);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  const std::size_t first = 4 + 4 * static_cast<std::size_t>(panel - 1);
  std::swap(lines[first + 1], lines[first + 3]);
  std::string out;
  for (const auto& line : lines) out += line + "\n";
  return out;
}

// A fixed generated hemisphere body whose mesh mapping also holds `keys`.
std::string generated_with(const std::string& keys) {
  return "bodies:\n  - mesh: {generator: hemisphere, radius: 1, panels: 64, " + keys + "}\n    fixed: true\n";
}

std::string test_mesh(const std::string& name) {
  std::ifstream in(std::string(HYDRA_TEST_DATA) + "/meshes/" + name);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A body of the box above, in `mesh.gdf` next to the config.
const std::string box_body = "bodies:\n  - mesh: {file: mesh.gdf}\n    fixed: true\n";
// A floating unit hemisphere; `mass` is its mass mapping.
std::string hemisphere(const std::string& mass) {
  return "bodies:\n  - mesh: {generator: hemisphere, radius: 1.0, panels: 64}\n    mass: " + mass + "\n";
}
const std::string hemisphere_mass = "{mass: 2094.395, cog: [0, 0, -0.375], radii_of_gyration: [0.5, 0.5, 0.6]}";

struct Case {
  std::string name;
  std::map<std::string, std::string> files;  // written into the case's directory
  std::string args;                          // hydra's arguments, run in that directory
  std::vector<std::string> fragments;        // each must be in the error line
};

// The start of an executable, NUL bytes and all: a binary file given as a GDF.
constexpr char elf_header[] =
    "\x7f"
    "ELF\x02\x01\x01\0\0\0\0\0\0\0\0\0\x03\0>\0\x01\0\0\0\n\xff\xfe\x01\n";

std::vector<Case> cases() {
  const std::string fixture = std::string(HYDRA_TEST_PLUGIN_DIR);
  return {
      // --- meshes ----------------------------------------------------------
      {"truncated_gdf",
       {{"mesh.gdf", box_gdf().substr(0, box_gdf().rfind("\n-1 0.5 -0.5"))}, {"c.yaml", box_body}},
       "check c.yaml",
       {"mesh.gdf:16", "file ends after 3 of the 5 panels declared by NPAN", "must match"}},
      {"garbage_gdf",
       {{"mesh.gdf", std::string(std::begin(elf_header), std::end(elf_header) - 1)}, {"c.yaml", box_body}},
       "check c.yaml",
       {"mesh.gdf:1:1", "byte 0x7f is not text: a GDF is a text file"}},
      {"empty_gdf", {{"mesh.gdf", ""}, {"c.yaml", box_body}}, "check c.yaml", {"mesh.gdf:1", "file is empty"}},
      {"gdf_header_cut_short",
       {{"mesh.gdf", "x\n1 9.81\n0 0\n"}, {"c.yaml", box_body}},
       "check c.yaml",
       {"mesh.gdf:3", "file ends after line 3, before line 4 (NPAN)"}},
      {"npan_as_text",
       {{"mesh.gdf", "x\n1 9.81\n0 0\nfive\n"}, {"c.yaml", box_body}},
       "check c.yaml",
       {"mesh.gdf:4:1", "NPAN is 'five', expected a panel count (positive integer)"}},
      {"text_among_coordinates",
       {{"mesh.gdf", test_mesh("bad_token.gdf")}, {"c.yaml", box_body}},
       "check c.yaml",
       {"mesh.gdf:10:5", "y of vertex 2 of panel 2 is 'abc', not a number"}},
      {"nan_coordinate",
       {{"mesh.gdf",
         [] {
           auto s = box_gdf();
           s.replace(s.find("1 0.5 -0.5"), 10, "1 nan -0.5");
           return s;
         }()},
        {"c.yaml", box_body}},
       "check c.yaml",
       {"mesh.gdf:6:4", "y of vertex 2 of panel 1 is 'nan', not a finite number"}},
      {"huge_coordinate",
       {{"mesh.gdf",
         [] {
           auto s = box_gdf();
           s.replace(s.find("1 0.5 -0.5"), 10, "1e300 0.5 -0.5");
           return s;
         }()},
        {"c.yaml", box_body}},
       "check c.yaml",
       {"mesh.gdf:5", "panel 1 has a vertex coordinate of 1e+300 m", "check its units"}},
      {"duplicate_panel",
       {{"mesh.gdf", box_gdf("open box", 0.0, 1)}, {"c.yaml", box_body}},
       "check c.yaml",
       {"mesh.gdf:25", "panel 6 duplicates panel 5 (line 21)", "remove one of them"}},
      {"zero_area_panel",
       {{"mesh.gdf", test_mesh("bad_zero_area.gdf")}, {"c.yaml", box_body}},
       "check c.yaml",
       {"mesh.gdf:9", "panel 2 has zero area (0 m^2); remove it or fix its vertices"}},
      // All four vertices at the origin: it was taken for a lid panel ("1
      // panels lie on the free surface z = 0 ... set 'lid: true'").
      {"degenerate_panel",
       {{"mesh.gdf", "degenerate\n1 9.81\n0 0\n1\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n"}, {"c.yaml", box_body}},
       "check c.yaml",
       {"mesh.gdf:5", "panel 1 has zero area (0 m^2); remove it or fix its vertices"}},
      // One flat panel at z = -1: reported as "the normals point into the body".
      {"open_wetted_surface",
       {{"mesh.gdf", "flat\n1 9.81\n0 0\n1\n-1 -1 -1\n1 -1 -1\n1 1 -1\n-1 1 -1\n"}, {"c.yaml", box_body}},
       "check c.yaml",
       {"mesh.gdf:5",
        "panel 1 has an open edge, from (-1, -1, -1) to (1, -1, -1), that no other panel shares: the "
        "wetted surface is open below the free surface (the mesh has no waterline",
        "a wetted surface may end only at the waterline z = 0: close it"}},
      {"normals_into_the_body",
       {{"mesh.gdf", test_mesh("bad_inverted.gdf")}, {"c.yaml", box_body}},
       "check c.yaml",
       {"mesh.gdf: the normals point into the body (enclosed volume -1 m^3 is negative)", "reverse the vertex order"}},
      {"mesh_above_water",
       {{"mesh.gdf", box_gdf("open box", 2.0)}, {"c.yaml", box_body}},
       "check c.yaml",
       {"mesh.gdf: body 'body1': no part of the mesh lies below z = 0", "place the body in the water", "draft"}},
      {"mesh_inconsistently_oriented",
       {{"mesh.gdf", reversed_panel(box_gdf(), 2)}, {"c.yaml", box_body}},
       "check c.yaml",
       {"mesh.gdf:", "share an edge run in the same direction", "(line 9)", "'repair: true'"}},
      {"mesh_transform_axis",
       {{"c.yaml", generated_with("transform: [{rotate: {axis: w, degrees: 10}}]")}},
       "check c.yaml",
       {"c.yaml:2:", "bodies[0].mesh.transform[0].rotate.axis: 'w' is not an axis: x, y or z"}},
      {"mesh_transform_unknown_step",
       {{"c.yaml", generated_with("transform: [{rotat: {axis: x, degrees: 10}}]")}},
       "check c.yaml",
       {"c.yaml:2:", "bodies[0].mesh.transform[0]: unknown key 'rotat'; did you mean 'rotate'?"}},
      {"mesh_draft_negative",
       {{"c.yaml", generated_with("draft: -1")}},
       "check c.yaml",
       {"c.yaml:2:", "bodies[0].mesh.draft: -1 is out of range: expected a value > 0"}},
      {"mesh_remesh_unknown_tool",
       {{"c.yaml", generated_with("remesh: {tool: gmesh, panels: 200}")}},
       "check c.yaml",
       {"c.yaml:2:", "gmesh", "did you mean 'gmsh'?"}},
      {"mesh_remesh_unknown_parameter",
       {{"c.yaml", generated_with("remesh: {tool: gmsh, size: 0.2}")}},
       "check c.yaml",
       {"c.yaml:2:", "unknown key 'size'", "panels"}},
      {"mesh_remesh_not_a_mapping",
       {{"c.yaml", generated_with("remesh: gmsh")}},
       "check c.yaml",
       {"c.yaml:2:", "expected {tool: NAME, PARAM: VALUE, ...}"}},
      {"generated_mesh_above_water",
       {{"c.yaml", "bodies:\n  - mesh: {generator: sphere, radius: 1, centre_z: 3, panels: 64}\n    fixed: true\n"}},
       "check c.yaml",
       {"c.yaml:2:11", "centre_z = 3 m with radius = 1 m puts the sphere above the free surface",
        "give centre_z < radius"}},
      {"missing_mesh_file",
       {{"c.yaml", "bodies:\n  - mesh: {file: nowhere.gdf}\n    fixed: true\n"}},
       "check c.yaml",
       {"c.yaml:2:18", "nowhere.gdf' does not exist"}},
      // --- bodies ----------------------------------------------------------
      {"negative_mass",
       {{"c.yaml", hemisphere("{mass: -5, cog: [0, 0, -0.375], radii_of_gyration: [0.5, 0.5, 0.6]}")}},
       "check c.yaml",
       {"c.yaml:3:18", "bodies[0].mass.mass: -5 is out of range: expected a value > 0"}},
      {"inertia_not_positive_definite",
       {{"c.yaml",
         hemisphere("{mass: 2094.395, cog: [0, 0, -0.375], inertia: [[500, 0, 0], [0, -500, 0], [0, 0, 700]]}")}},
       "check c.yaml",
       {"c.yaml:3:58",
        "bodies[0].mass.inertia: the inertia matrix must be positive semi-definite, its smallest principal moment is "
        "-500 kg m^2"}},
      {"mesh_below_sea_bed",
       {{"c.yaml", "environment: {depth: 0.5}\n" + hemisphere(hemisphere_mass)}},
       "check c.yaml",
       {"c.yaml:3:11", "generator hemisphere: body 'body1' reaches z = -1 m, below the sea bed at z = -0.5 m",
        "increase environment.depth"}},
      {"inertia_not_symmetric",
       {{"c.yaml",
         hemisphere("{mass: 2094.395, cog: [0, 0, -0.375], inertia: [[500, 1, 0], [0, 500, 0], [0, 0, 700]]}")}},
       "check c.yaml",
       {"c.yaml:3:58", "bodies[0].mass.inertia: the inertia matrix must be symmetric"}},
      {"free_body_without_mass",
       {{"c.yaml", "bodies:\n  - mesh: {generator: hemisphere, panels: 64}\n"}},
       "check c.yaml",
       {"c.yaml:2:5", "bodies[0]: body 'body1' needs 'mass'", "unless it is 'fixed: true'"}},
      // --- environment, frequencies, headings ------------------------------
      {"depth_zero",
       {{"c.yaml", "environment: {depth: 0}\n" + hemisphere(hemisphere_mass)}},
       "check c.yaml",
       {"c.yaml:1:22", "environment.depth: 0 is out of range: expected a value > 0"}},
      {"depth_negative",
       {{"c.yaml", "environment: {depth: -20}\n" + hemisphere(hemisphere_mass)}},
       "check c.yaml",
       {"c.yaml:1:22", "environment.depth: -20 is out of range: expected a value > 0"}},
      {"negative_omega",
       {{"c.yaml", hemisphere(hemisphere_mass) + "frequencies: {omega: [1.0, -0.5]}\n"}},
       "check c.yaml",
       {"c.yaml:4:28", "frequencies.omega[1]: -0.5 is out of range: expected a value >= 0"}},
      {"negative_period",
       {{"c.yaml", hemisphere(hemisphere_mass) + "frequencies: {period: {from: -2, to: 10, count: 5}}\n"}},
       "check c.yaml",
       {"c.yaml:4:30", "frequencies.period.from: -2 is out of range: expected a value >= 0"}},
      {"frequency_twice",
       {{"c.yaml", hemisphere(hemisphere_mass) + "frequencies: {omega: [0.5, 1.0, 0.5]}\n"}},
       "check c.yaml",
       {"c.yaml:4:33", "frequencies.omega[2]: 0.5 is the frequency of entry [0] too; list each frequency once"}},
      {"period_twice_infinite_frequency",
       {{"c.yaml", hemisphere(hemisphere_mass) + "frequencies: {period: [0, 6, 0]}\n"}},
       "check c.yaml",
       {"c.yaml:4:30", "frequencies.period[2]: 0 is the frequency of entry [0] too; list each frequency once"}},
      // It ran hydrostatics only, without a word.
      {"empty_frequency_list",
       {{"c.yaml", hemisphere(hemisphere_mass) + "frequencies: {omega: []}\n"}},
       "check c.yaml",
       {"c.yaml:4:22",
        "frequencies.omega: the list is empty; give at least one frequency, or leave out "
        "'frequencies' for hydrostatics only"}},
      {"deep_water_green_in_shallow_water",
       {{"c.yaml", "environment: {depth: 10}\n" + hemisphere(hemisphere_mass) +
                       "green: deep_water\nfrequencies: {omega: [1.0, 2.0]}\n"}},
       "check c.yaml",
       {"c.yaml:5:8", "deep_water: at omega = 1 rad/s the depth 10 m is 0.16 wavelengths",
        "use the finite_depth Green function, or depth: infinite"}},
      // Deep enough for the wave (K h = 20 >= 6 pi), not for the body (10 m
      // across): hydra check passed it, the run refused it inside the sweep
      // without a place.
      {"deep_water_green_body_large_against_depth",
       {{"c.yaml",
         "environment: {depth: 50}\nbodies:\n  - mesh: {generator: hemisphere, radius: 5, panels: 64}\n"
         "    fixed: true\ngreen: deep_water\nfrequencies: {omega: [2.0]}\n"}},
       "check c.yaml",
       {"c.yaml:5:8", "deep_water: the depth 50 m is 5.0 times the bodies' size 10 m",
        "use the finite_depth Green function, or depth: infinite"}},
      {"headings_as_text",
       {{"c.yaml", hemisphere(hemisphere_mass) + "headings: [0, ninety]\n"}},
       "check c.yaml",
       {"c.yaml:4:15", "headings[1]: 'ninety' is not a number"}},
      {"headings_empty",
       {{"c.yaml", hemisphere(hemisphere_mass) + "headings: []\n"}},
       "check c.yaml",
       {"c.yaml:4:11", "headings: the list is empty; give at least one heading [deg]"}},
      {"heading_twice",
       {{"c.yaml", hemisphere(hemisphere_mass) + "headings: [0, 90, 90]\n"}},
       "check c.yaml",
       {"c.yaml:4:19", "headings[2]: 90 deg is the heading of entry [1] too; list each heading once"}},
      // --- the YAML itself, keys and types ---------------------------------
      {"yaml_syntax",
       {{"c.yaml", hemisphere(hemisphere_mass) + "headings: [0, 90\n"}},
       "check c.yaml",
       {"c.yaml:5:1", "YAML syntax error: end of sequence flow not found"}},
      // Found by tests/fuzz: an anchor where a key belongs made yaml-cpp's
      // BadConversion escape, "hydra: error: yaml-cpp: ... bad conversion".
      {"key_not_a_name",
       {{"c.yaml", hemisphere("{mass: 2094.395,&cog: [0, 0, -0.375], radii_of_gyration: [0.5, 0.5, 0.6]}")}},
       "check c.yaml",
       {"c.yaml:3:27", "bodies[0].mass: a key must be a name, not a list, a mapping or empty"}},
      {"unknown_key",
       {{"c.yaml", hemisphere(hemisphere_mass) + "heading: [0]\n"}},
       "check c.yaml",
       {"c.yaml:4:1", "unknown key 'heading'; did you mean 'headings'?"}},
      {"wrong_type",
       {{"c.yaml", "environment: {rho: heavy}\n" + hemisphere(hemisphere_mass)}},
       "check c.yaml",
       {"c.yaml:1:20", "environment.rho: 'heavy' is not a number"}},
      {"value_out_of_range",
       {{"c.yaml", hemisphere(hemisphere_mass) + "solver: {tolerance: 1}\n"}},
       "check c.yaml",
       {"c.yaml:4:21", "solver.tolerance: 1 is out of range: expected a value in [1e-14, 0.001]"}},
      {"set_without_value",
       {{"c.yaml", hemisphere(hemisphere_mass)}},
       "check c.yaml --set headings",
       {"c.yaml: --set headings: expected KEY=VALUE"}},
      // --- plugins ---------------------------------------------------------
      {"unknown_plugin",
       {{"c.yaml", hemisphere(hemisphere_mass) + "frequencies: {omega: [1.0]}\ngreen: deep_watr\n"}},
       "check c.yaml",
       {"c.yaml:5:8", "unknown green plugin 'deep_watr'", "did you mean 'deep_water'"}},
      {"unknown_output_format",
       {{"c.yaml", hemisphere(hemisphere_mass) + "outputs: {formats: [csv, jsn]}\n"}},
       "check c.yaml",
       {"c.yaml:4:26", "outputs.formats[1]: no I/O plugin provides the output format 'jsn'; did you mean 'json'?"}},
      {"unknown_generator",
       {{"c.yaml", "bodies:\n  - mesh: {generator: box}\n    fixed: true\n"}},
       "check c.yaml",
       {"c.yaml:2:23", "bodies[0].mesh.generator: no I/O plugin provides the mesh generator 'box'; valid: hemisphere"}},
      {"plugin_parameter_out_of_range",
       {{"c.yaml", "bodies:\n  - mesh: {generator: hemisphere, radius: -1, panels: 64}\n    fixed: true\n"}},
       "check c.yaml",
       {"c.yaml:2:43", "bodies[0].mesh.radius: -1 is out of range: expected a value > 0"}},
      {"plugin_parameter_zero_length",
       {{"c.yaml", "bodies:\n  - mesh: {generator: cylinder, radius: 1, draft: 0, panels: 64}\n    fixed: true\n"}},
       "check c.yaml",
       {"c.yaml:2:", "bodies[0].mesh.draft: 0 is out of range: expected a value > 0"}},
      {"plugin_parameter_too_many_panels",
       {{"c.yaml", "bodies:\n  - mesh: {generator: hemisphere, panels: 100000000}\n    fixed: true\n"}},
       "check c.yaml",
       {"c.yaml:2:43", "bodies[0].mesh.panels: 100000000 is out of range: expected a value in [8, 1000000]"}},
      // It ended in "hydra: error: std::bad_alloc" (exit 1) after the
      // hydrostatics; the sizes depend on the machine's memory (2.5 TB here:
      // 2 x 10^5 panels, whose mesh checks take 6 s under ASan, 10^6 took 31 s).
      {"dense_matrices_beyond_the_memory",
       {{"c.yaml",
         "bodies:\n  - mesh: {generator: hemisphere, panels: 200000}\n    fixed: true\n"
         "frequencies: {omega: [1.0]}\n"}},
       "check c.yaml",
       {"c.yaml:2:11", "body 'body1': the dense matrices of 195424 panels need ", " TB (",
        " of memory are available: about ",
        " panels fit; give fewer panels (the memory grows as their square) or declare the symmetry planes"}},
      {"abi_mismatched_plugin",
       {},
       "--plugin-path " + quote(fixture + "/abi_mismatch") + " plugins",
       {"abi_mismatch/libhydra_plugin_testabi.so: plugin was built against HydRA plugin ABI", "rebuild the plugin"}},
      {"plugin_built_with_other_eigen_alignment",
       {},
       "--plugin-path " + quote(fixture + "/align_mismatch") + " plugins",
       {"align_mismatch/libhydra_plugin_testalign.so: plugin was built with EIGEN_MAX_ALIGN_BYTES = 64 but this "
        "hydra with ",
        "rebuild the plugin with the compiler, Eigen and flags this hydra was built with"}},
      {"missing_config", {}, "check nowhere.yaml", {"nowhere.yaml", "config file not found"}},
  };
}

// The one error line of an input error, the last line (warnings may come before it).
void expect_one_error_line(const Result& r, const std::vector<std::string>& fragments) {
  EXPECT_EQ(r.exit_code, 2) << r.output;
  std::vector<std::string> lines;
  std::istringstream in(r.output);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  const auto errors = std::count_if(lines.begin(), lines.end(),
                                    [](const std::string& l) { return l.find("hydra: error: ") != std::string::npos; });
  EXPECT_EQ(errors, 1) << r.output;
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back().rfind("hydra: error: ", 0), 0u) << r.output;
  for (const auto& f : fragments)
    EXPECT_NE(lines.back().find(f), std::string::npos) << "'" << f << "' not in:\n" << r.output;
}

}  // namespace

TEST(BadInput, EveryCaseExitsWithCode2AndOneLineNamingFileAndPosition) {
  const fs::path root = scratch_directory("hydra_bad_input");
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const fs::path dir = root / c.name;
    fs::create_directories(dir);
    for (const auto& [name, text] : c.files) std::ofstream(dir / name, std::ios::binary) << text;
    // A hang fails the row (exit 124); HYDRA_HANG_SECONDS: tests/CMakeLists.txt.
    const Result r = run_hydra(c.args, dir, "timeout " + std::to_string(HYDRA_HANG_SECONDS));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    // Exactly one error line, the last one; warnings may come before it.
    std::vector<std::string> lines;
    std::istringstream in(r.output);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    const auto errors = std::count_if(
        lines.begin(), lines.end(), [](const std::string& l) { return l.find("hydra: error: ") != std::string::npos; });
    EXPECT_EQ(errors, 1) << r.output;
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines.back().rfind("hydra: error: ", 0), 0u) << r.output;
    for (const auto& f : c.fragments)
      EXPECT_NE(lines.back().find(f), std::string::npos) << "'" << f << "' not in:\n" << r.output;
  }
}

// A default writer (json) missing from an installation, here hydra with its
// defaults file and the primitives and csv plugins beside it only: `hydra
// check` passed, `hydra run` refused it without a place ("no I/O plugin
// provides the output format 'json'; valid: csv").
TEST(BadInput, MissingDefaultWriterIsRefusedByCheck) {
  const fs::path dir = scratch_directory("hydra_bad_input_default_writer"), bin = dir / "bin";
  fs::create_directories(bin);
  fs::copy_file(HYDRA_EXE, bin / "hydra", fs::copy_options::overwrite_existing);
  for (const std::string file : {"libhydra_plugin_primitives.so", "libhydra_plugin_csv.so", "defaults.yaml"})
    fs::copy_file(fs::path(HYDRA_PLUGIN_DIR) / file, bin / file, fs::copy_options::overwrite_existing);
  std::ofstream(dir / "c.yaml") << hemisphere(hemisphere_mass);
  std::ofstream(dir / "d.yaml") << hemisphere(hemisphere_mass) + "outputs: {directory: out}\n";
  std::ofstream(dir / "e.yaml") << hemisphere(hemisphere_mass) + "outputs: {formats: [csv]}\n";
  const auto installed = [&](const std::string& args) {
    Result r{-1, ""};
    FILE* pipe = popen(
        ("cd " + quote(dir.string()) + " && " + quote((bin / "hydra").string()) + " " + args + " 2>&1").c_str(), "r");
    if (!pipe) return r;
    char buffer[4096];
    while (fgets(buffer, sizeof buffer, pipe)) r.output += buffer;
    const int status = pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
  };
  for (const char* command : {"check c.yaml", "run c.yaml"}) {
    SCOPED_TRACE(command);
    expect_one_error_line(installed(command), {"c.yaml: outputs: no I/O plugin provides the default output format "
                                               "'json' (",
                                               "bin/defaults.yaml:",
                                               "install its plugin, or list the "
                                               "formats to write in outputs.formats"});
  }
  expect_one_error_line(installed("check d.yaml"), {"d.yaml:4:10: outputs: no I/O plugin provides the default output "
                                                    "format 'json'"});
  const Result listed = installed("check e.yaml");
  EXPECT_EQ(listed.exit_code, 0) << listed.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}
