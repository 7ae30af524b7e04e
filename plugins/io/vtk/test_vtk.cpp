// The vtk result writer in a real run of a generated hemisphere, written with
// csv, wamit, netcdf and html in the same run: the .vtp files parsed back (XML),
// their panels against the mesh, their pressures against an independent
// solve of the same body and integrated into the run's forces.
#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "bem/solver.hpp"
#include "config/config.hpp"
#include "hydra/io/result_io.hpp"
#include "hydra/testing/scratch.hpp"
#include "run/pipeline.hpp"
#include "xml_check.hpp"

namespace {

namespace fs = std::filesystem;
using hydra::testing::scratch_directory;
using cd = std::complex<double>;

const char* kConfig = R"(name: hemisphere
environment: {rho: 1000, g: 9.81, depth: infinite}
bodies:
  - name: hemi
    mesh: {generator: hemisphere, radius: 1.0, panels: 256}
    symmetry: [x, y]
    mass: {mass: 2094.395, cog: [0, 0, -0.375], radii_of_gyration: [0.5093, 0.5093, 0.6325]}
frequencies: {omega: [0, 1.0, 2.0, infinite]}
headings: [0, 90]
green: deep_water
)";

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct RunOutcome {
  hydra::PluginRegistry registry;
  hydra::RunConfig config;
  hydra::RunResults results;
};

// Runs kConfig with `outputs` into this process's scratch directory `name`.
std::unique_ptr<RunOutcome> run(const std::string& name, const std::string& outputs) {
  const fs::path dir = scratch_directory("hydra_test_vtk_" + name);
  std::ofstream(dir / "run.yaml") << kConfig << "outputs: {directory: " << (dir / "out").string() << ", " << outputs
                                  << "}\n";
  auto r = std::make_unique<RunOutcome>();
  r->registry.add_search_path(HYDRA_PLUGIN_DIR);
  r->config = hydra::load_config(dir / "run.yaml", r->registry);
  r->results = hydra::run_pipeline(r->config, r->registry);
  return r;
}

std::vector<double> numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> v;
  for (double d; in >> d;) v.push_back(d);
  return v;
}

// The values of the DataArray named `name` under `root`.
std::vector<double> array(const XmlElement& root, const std::string& name) {
  for (const XmlElement* a : root.all("DataArray"))
    if (a->attribute("Name") == name) return numbers(a->text);
  ADD_FAILURE() << "no DataArray " << name;
  return {};
}

// The run every VtkWriter test reads, made by the first that asks (made in
// a test body, its failure fails that test: SetUpTestSuite's would skip them).
class VtkWriter : public ::testing::Test {
 protected:
  void SetUp() override {
    static RunOutcome* shared =
        run("all", "formats: [csv, wamit, netcdf, vtk, html]").release();  // lives for the process
    run_all = shared;
  }
  fs::path out() const { return run_all->config.outputs.directory; }
  XmlElement vtp(const std::string& file) const { return XmlParser(read_text(out() / file)).document(); }
  RunOutcome* run_all = nullptr;
};

TEST_F(VtkWriter, EveryFormatOfTheRunIsWritten) {
  EXPECT_TRUE(fs::exists(out() / "added_mass.csv"));
  EXPECT_TRUE(fs::exists(out() / "hemisphere.1"));
  EXPECT_EQ(read_text(out() / "hemisphere.nc").substr(0, 4), "\x89HDF");  // NetCDF-4 is HDF5
  EXPECT_TRUE(fs::exists(out() / "hemisphere_hemi.vtp"));
  EXPECT_TRUE(fs::exists(out() / "hemisphere_hemi/001.vtp"));
  EXPECT_NE(read_text(out() / "report.html").find("<svg"), std::string::npos);  // every writer in one run
  EXPECT_FALSE(fs::exists(out() / "hemisphere_hemi/002.vtp"));  // omega = 0 and infinity have no pressures
}

TEST_F(VtkWriter, CollectionIndexesTheRegularFrequenciesByOmega) {
  const XmlElement pvd = XmlParser(read_text(out() / "hemisphere_hemi.pvd")).document();
  const auto sets = pvd.all("DataSet");
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0]->attribute("timestep"), "1");
  EXPECT_EQ(sets[1]->attribute("timestep"), "2");
  EXPECT_EQ(sets[1]->attribute("file"), "hemisphere_hemi/001.vtp");
  EXPECT_EQ(array(vtp("hemisphere_hemi/001.vtp"), "omega"), std::vector<double>{2.0});
}

TEST_F(VtkWriter, PanelsAreTheSolvedMeshWithItsNormalsAndAreas) {
  const hydra::Mesh mesh = hydra::load_body_mesh(run_all->config.bodies[0], run_all->registry);
  const XmlElement doc = vtp("hemisphere_hemi/000.vtp");
  const XmlElement* piece = doc.all("Piece").at(0);
  std::set<std::array<double, 3>> distinct;
  double wetted = 0.0;
  for (const auto& p : mesh.panels()) {
    for (int k = 0; k < p.vertex_count; ++k) distinct.insert({p.vertices[k].x(), p.vertices[k].y(), p.vertices[k].z()});
    wetted += p.area;
  }
  ASSERT_EQ(piece->attribute("NumberOfPolys"), std::to_string(mesh.size()));
  EXPECT_EQ(piece->attribute("NumberOfPoints"), std::to_string(distinct.size()));
  const auto points = array(doc, "Points"), connectivity = array(doc, "connectivity"), offsets = array(doc, "offsets");
  const auto normal = array(doc, "normal"), area = array(doc, "area");
  ASSERT_EQ(offsets.size(), mesh.size());
  ASSERT_EQ(area.size(), mesh.size());
  double sum = 0.0;
  for (std::size_t c = 0, k = 0; c < mesh.size(); ++c) {
    const hydra::Panel& p = mesh.panels()[c];
    ASSERT_EQ(offsets[c] - k, static_cast<double>(p.vertex_count));
    for (int v = 0; v < p.vertex_count; ++v, ++k)
      for (int i = 0; i < 3; ++i)
        ASSERT_EQ(points[3 * static_cast<std::size_t>(connectivity[k]) + i], p.vertices[v][i]);
    for (int i = 0; i < 3; ++i) ASSERT_EQ(normal[3 * c + i], p.normal[i]);
    ASSERT_EQ(area[c], p.area);
    sum += area[c];
  }
  EXPECT_NEAR(sum, wetted, 1e-12 * wetted);
  EXPECT_NEAR(sum, 2 * std::numbers::pi, 0.02 * 2 * std::numbers::pi);  // the hemisphere's 2 pi a^2, meshed
}

// Pressure at panel `row` from the file's amplitude and phase.
cd pressure(const XmlElement& doc, const std::string& field, std::size_t row) {
  return std::polar(array(doc, field + "_abs").at(row),
                    array(doc, field + "_phase_deg").at(row) * std::numbers::pi / 180);
}

TEST_F(VtkWriter, PressuresEqualAnIndependentSolveOfTheSameBody) {
  const auto& body = run_all->config.bodies[0];
  const hydra::Mesh mesh = hydra::load_body_mesh(body, run_all->registry);
  const auto& choice = run_all->config.greens[0];
  auto green = run_all->registry.create_as<hydra::GreenFunction>(
      run_all->registry.get(choice.plugin, hydra::PluginKind::green), choice.params);
  const hydra::Vec3 reference = run_all->results.bodies[0].hydrostatics.reference_point;
  const hydra::FirstOrderSolver solver({hydra::SolverBody{body.name, mesh, reference, false, {}}},
                                       run_all->config.environment, green);
  const double omega = 1.0, rho = run_all->config.environment.rho;
  const hydra::FirstOrderSolution s = solver.solve(omega, {0.0, std::numbers::pi / 2});
  std::size_t bottom = 0;  // the panel at the pole
  for (std::size_t p = 0; p < mesh.size(); ++p)
    if (mesh.panels()[p].centroid.z() < mesh.panels()[bottom].centroid.z()) bottom = p;
  const XmlElement doc = vtp("hemisphere_hemi/000.vtp");
  // Per unit motion amplitude: i omega times the pressure per unit velocity.
  const cd heave = cd(0, omega) * s.panel_pressure()(bottom, 2);
  EXPECT_NEAR(std::abs(pressure(doc, "pressure_radiation_heave", bottom) - heave), 0.0, 1e-9 * std::abs(heave));
  const cd beta90 = s.panel_pressure()(bottom, 6 + 1) + cd(0, -omega * rho) * s.incident_potential()(bottom, 1);
  EXPECT_NEAR(std::abs(pressure(doc, "pressure_diffraction_beta_90", bottom) - beta90), 0.0, 1e-9 * std::abs(beta90));
  EXPECT_GT(std::abs(heave), 100.0);  // not a zero compared with a zero
}

TEST_F(VtkWriter, PressuresIntegrateToTheRunsForces) {
  const XmlElement doc = vtp("hemisphere_hemi/000.vtp");
  const auto& f = run_all->results.frequencies[1];
  ASSERT_EQ(f.omega, 1.0);
  const auto normal = array(doc, "normal"), area = array(doc, "area");
  const auto force = [&](const std::string& field, int axis) {
    cd F = 0.0;
    for (std::size_t c = 0; c < area.size(); ++c) F -= pressure(doc, field, c) * normal[3 * c + axis] * area[c];
    return F;
  };
  const cd radiation = f.omega * f.omega * f.added_mass(2, 2) - cd(0, f.omega) * f.damping(2, 2);
  EXPECT_NEAR(std::abs(force("pressure_radiation_heave", 2) - radiation), 0.0, 1e-9 * std::abs(radiation));
  const cd surge = f.excitation(0, 0), heave = f.excitation(2, 1);
  EXPECT_NEAR(std::abs(force("pressure_diffraction_beta_0", 0) - surge), 0.0, 1e-9 * std::abs(surge));
  EXPECT_NEAR(std::abs(force("pressure_diffraction_beta_90", 2) - heave), 0.0, 1e-9 * std::abs(heave));
}

// Two bodies by hand: each file has its own body's rows of the pressure
// matrices, and the modes of both bodies (they all press on every panel).
TEST(VtkTwoBodies, EachFileHasItsOwnPanelsAndEveryBodysModes) {
  hydra::RunResults r;
  r.name = "pair";
  r.headings_deg = {22.5};
  const auto square = [](double x) {
    return hydra::make_panel(
        {hydra::Vec3(x, 0, -1), hydra::Vec3(x + 1, 0, -1), hydra::Vec3(x + 1, 1, -1), hydra::Vec3(x, 1, -1)}, 4);
  };
  r.panel_fields.bodies = {{"a", {square(0)}}, {"b", {square(5), square(6)}}};
  hydra::PanelPressures p;
  p.green = "deep_water";
  p.omega = 0.75;
  p.radiation = Eigen::MatrixXcd::Zero(3, 12);
  p.diffraction = Eigen::MatrixXcd::Zero(3, 1);
  p.radiation(2, 8) = cd(0, -3);   // body b's second panel, b's heave
  p.diffraction(1, 0) = cd(2, 0);  // body b's first panel
  r.panel_fields.frequencies = {p};
  hydra::PluginRegistry registry;
  registry.add_search_path(HYDRA_PLUGIN_DIR);
  registry.load_all();
  const fs::path dir = scratch_directory("hydra_test_vtk_pair");
  registry.create_as<hydra::ResultWriter>(registry.result_format("vtk"), hydra::ParamSet{})->write(r, dir);
  const XmlElement a = XmlParser(read_text(dir / "pair_a/000.vtp")).document();
  const XmlElement b = XmlParser(read_text(dir / "pair_b/000.vtp")).document();
  EXPECT_EQ(a.all("Piece").at(0)->attribute("NumberOfPolys"), "1");
  EXPECT_EQ(b.all("Piece").at(0)->attribute("NumberOfPolys"), "2");
  EXPECT_EQ(b.all("Piece").at(0)->attribute("NumberOfPoints"), "6");  // the shared edge once
  EXPECT_EQ(array(b, "pressure_radiation_b_heave_abs"), (std::vector<double>{0.0, 3.0}));
  EXPECT_EQ(array(b, "pressure_radiation_b_heave_phase_deg"), (std::vector<double>{0.0, -90.0}));
  EXPECT_EQ(array(a, "pressure_radiation_b_heave_abs"), std::vector<double>{0.0});
  EXPECT_EQ(array(b, "pressure_diffraction_beta_22.5_abs"), (std::vector<double>{2.0, 0.0}));
  EXPECT_EQ(array(b, "Points").at(3 * 5), 7.0);  // x of b's last new vertex
}

TEST(VtkPipeline, PanelFieldsAreKeptOnlyWhenAWriterNeedsThem) {
  const auto csv = run("csv", "formats: [csv]");
  EXPECT_TRUE(csv->results.panel_fields.bodies.empty());
  EXPECT_TRUE(csv->results.panel_fields.frequencies.empty());
}

}  // namespace
