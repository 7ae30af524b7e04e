// The netcdf result writer, loaded through the registry, its dataset read
// back with the netCDF C API: dimensions, coordinates, and every number equal
// to the RunResults written (complex amplitudes conjugated into Capytaine's
// e^{-i omega t}).
#include <netcdf.h>

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "hydra/error.hpp"
#include "hydra/io/result_io.hpp"
#include "hydra/testing/plugins.hpp"
#include "hydra/testing/scratch.hpp"

namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::shared_ptr<hydra::ResultWriter> writer() { return hydra::testing::result_writer("netcdf"); }

// Two bodies, two headings, two regular frequencies and the infinite one,
// with distinct numbers everywhere (a transposed or conjugated entry shows).
hydra::RunResults two_bodies() {
  hydra::RunResults r;
  r.name = "pair";
  r.environment.rho = 1000.0;
  r.environment.g = 9.81;
  for (const char* name : {"hull", "buoy"}) {
    hydra::BodyResults b;
    b.name = name;
    b.hydrostatics.mass_matrix = hydra::Mat6::Random();
    b.hydrostatics.restoring = hydra::Mat6::Random();
    r.bodies.push_back(b);
  }
  r.headings_deg = {0.0, 45.0};
  for (double omega : {0.5, 1.0, kInf}) {
    hydra::FrequencyResults f;
    f.green = "deep_water";
    f.omega = omega;
    f.added_mass = Eigen::MatrixXd::Random(12, 12);
    f.damping = Eigen::MatrixXd::Zero(12, 12);
    if (std::isfinite(omega)) f.damping = Eigen::MatrixXd::Random(12, 12);
    if (std::isfinite(omega)) {
      f.froude_krylov = Eigen::MatrixXcd::Random(12, 2);
      f.diffraction = Eigen::MatrixXcd::Random(12, 2);
      f.excitation = f.froude_krylov + f.diffraction;
      f.rao = Eigen::MatrixXcd::Random(12, 2);
    }
    r.frequencies.push_back(f);
  }
  hydra::FrequencyResults other = r.frequencies[0];
  other.green = "finite_depth";
  r.frequencies.push_back(other);
  r.drift.push_back({"deep_water", "near_field", 0.5, 45.0, 1, 0, "total", 3.5});
  r.drift.push_back({"deep_water", "near_field", 0.5, 45.0, 1, 0, "waterline", 99.0});  // a term: not written
  r.drift.push_back({"deep_water", "far_field", 1.0, 0.0, 0, 2, "total", -1.25});
  r.drift.push_back({"finite_depth", "far_field", 0.5, 0.0, 0, 2, "total", 7.0});  // the other dataset's
  return r;
}

class Nc {
 public:
  explicit Nc(const fs::path& file) { EXPECT_EQ(nc_open(file.c_str(), NC_NOWRITE, &id_), NC_NOERR) << file; }
  ~Nc() { nc_close(id_); }
  std::size_t dimension(const char* name) const {
    int dim = -1;
    std::size_t n = 0;
    EXPECT_EQ(nc_inq_dimid(id_, name, &dim), NC_NOERR) << name;
    nc_inq_dimlen(id_, dim, &n);
    return n;
  }
  int var(const char* name) const {
    int v = -1;
    EXPECT_EQ(nc_inq_varid(id_, name, &v), NC_NOERR) << name;
    return v;
  }
  bool has(const char* name) const {
    int v = -1;
    return nc_inq_varid(id_, name, &v) == NC_NOERR;
  }
  std::vector<std::string> dims_of(const char* name) const {
    int nd = 0, ids[NC_MAX_VAR_DIMS];
    nc_inq_varndims(id_, var(name), &nd);
    nc_inq_vardimid(id_, var(name), ids);
    std::vector<std::string> out;
    for (int i = 0; i < nd; ++i) {
      char s[NC_MAX_NAME + 1];
      nc_inq_dimname(id_, ids[i], s);
      out.emplace_back(s);
    }
    return out;
  }
  std::vector<double> doubles(const char* name, std::size_t count) const {
    std::vector<double> v(count);
    EXPECT_EQ(nc_get_var_double(id_, var(name), v.data()), NC_NOERR) << name;
    return v;
  }
  std::vector<std::string> strings(const char* name, std::size_t count) const {
    std::vector<char*> p(count);
    EXPECT_EQ(nc_get_var_string(id_, var(name), p.data()), NC_NOERR) << name;
    std::vector<std::string> out(p.begin(), p.end());
    nc_free_string(count, p.data());
    return out;
  }
  std::string text(int var, const char* name) const {
    std::size_t n = 0;
    if (nc_inq_attlen(id_, var, name, &n) != NC_NOERR) return "";
    std::string s(n, '\0');
    nc_get_att_text(id_, var, name, s.data());
    return s;
  }
  double real(int var, const char* name) const {
    double d = 0.0;
    EXPECT_EQ(nc_get_att_double(id_, var, name, &d), NC_NOERR) << name;
    return d;
  }

 private:
  int id_ = -1;
};

class NetcdfWriter : public ::testing::Test {
 protected:
  void SetUp() override {
    std::srand(7);  // Eigen's Random: the same numbers every run
    results = two_bodies();
    dir = hydra::testing::scratch_directory("hydra_test_netcdf");  // this process's: ctest -j runs the tests at once
    writer()->write(results, dir);
  }
  hydra::RunResults results;
  fs::path dir;
};

TEST_F(NetcdfWriter, HasCapytainesDimensionsAndCoordinates) {
  const Nc nc(dir / "pair.nc");
  EXPECT_EQ(nc.dimension("omega"), 3u);  // the first Green function's frequencies only
  EXPECT_EQ(nc.dimension("wave_direction"), 2u);
  EXPECT_EQ(nc.dimension("radiating_dof"), 12u);
  EXPECT_EQ(nc.dimension("influenced_dof"), 12u);
  EXPECT_EQ(nc.dimension("complex"), 2u);
  const auto dofs = nc.strings("radiating_dof", 12);
  EXPECT_EQ(dofs[0], "hull__Surge");
  EXPECT_EQ(dofs[8], "buoy__Heave");
  EXPECT_EQ(dofs[11], "buoy__Yaw");
  EXPECT_EQ(nc.strings("influenced_dof", 12), dofs);
  EXPECT_EQ(nc.strings("complex", 2), (std::vector<std::string>{"re", "im"}));
  EXPECT_EQ(nc.doubles("omega", 3), (std::vector<double>{0.5, 1.0, kInf}));
  EXPECT_EQ(nc.doubles("wave_direction", 2), (std::vector<double>{0.0, std::numbers::pi / 4}));
  const auto period = nc.doubles("period", 3), k = nc.doubles("wavenumber", 3), lambda = nc.doubles("wavelength", 3);
  EXPECT_DOUBLE_EQ(period[0], 4 * std::numbers::pi);
  EXPECT_EQ(period[2], 0.0);
  EXPECT_DOUBLE_EQ(k[1], 1.0 / 9.81);
  EXPECT_DOUBLE_EQ(lambda[1], 2 * std::numbers::pi * 9.81);
  EXPECT_EQ(nc.doubles("water_depth", 1)[0], kInf);
  EXPECT_EQ(nc.doubles("rho", 1)[0], 1000.0);
  EXPECT_EQ(nc.real(NC_GLOBAL, "water_depth"), kInf);
  EXPECT_EQ(nc.real(NC_GLOBAL, "g"), 9.81);
  EXPECT_NE(nc.text(NC_GLOBAL, "convention").find("exp(-i omega t)"), std::string::npos);
  EXPECT_EQ(nc.text(NC_GLOBAL, "green_function"), "deep_water");
  EXPECT_EQ(nc.text(nc.var("added_mass"), "coordinates"), "g rho water_depth");
  EXPECT_EQ(nc.dims_of("added_mass"), (std::vector<std::string>{"omega", "radiating_dof", "influenced_dof"}));
  EXPECT_EQ(nc.dims_of("excitation_force"),
            (std::vector<std::string>{"complex", "omega", "wave_direction", "influenced_dof"}));
  EXPECT_EQ(nc.dims_of("RAO"), (std::vector<std::string>{"complex", "omega", "wave_direction", "radiating_dof"}));
}

TEST_F(NetcdfWriter, RadiationAndHydrostaticsEqualTheResults) {
  const Nc nc(dir / "pair.nc");
  const auto A = nc.doubles("added_mass", 3 * 144), B = nc.doubles("radiation_damping", 3 * 144);
  for (std::size_t w = 0; w < 3; ++w)
    for (int j = 0; j < 12; ++j)      // radiating
      for (int i = 0; i < 12; ++i) {  // influenced
        ASSERT_EQ(A[(w * 12 + j) * 12 + i], results.frequencies[w].added_mass(i, j));
        ASSERT_EQ(B[(w * 12 + j) * 12 + i], results.frequencies[w].damping(i, j));
      }
  const auto C = nc.doubles("hydrostatic_stiffness", 144), M = nc.doubles("inertia_matrix", 144);
  EXPECT_EQ(C[(6 + 2) * 12 + 6 + 4], results.bodies[1].hydrostatics.restoring(2, 4));
  EXPECT_EQ(M[1 * 12 + 5], results.bodies[0].hydrostatics.mass_matrix(1, 5));
  EXPECT_EQ(C[1 * 12 + 7], 0.0);  // no coupling between bodies
}

TEST_F(NetcdfWriter, ComplexValuesAreConjugatedAndNaNAtTheLimitingFrequency) {
  const Nc nc(dir / "pair.nc");
  const std::size_t part = 3 * 2 * 12;  // omega x wave_direction x dof
  for (const auto& [name, get] : std::vector<std::pair<const char*, Eigen::MatrixXcd hydra::FrequencyResults::*>>{
           {"Froude_Krylov_force", &hydra::FrequencyResults::froude_krylov},
           {"diffraction_force", &hydra::FrequencyResults::diffraction},
           {"excitation_force", &hydra::FrequencyResults::excitation},
           {"RAO", &hydra::FrequencyResults::rao}}) {
    const auto v = nc.doubles(name, 2 * part);
    for (std::size_t w = 0; w < 2; ++w)
      for (int h = 0; h < 2; ++h)
        for (int d = 0; d < 12; ++d) {
          const std::complex<double> x = (results.frequencies[w].*get)(d, h);
          ASSERT_EQ(v[(w * 2 + h) * 12 + d], x.real()) << name;
          ASSERT_EQ(v[part + (w * 2 + h) * 12 + d], -x.imag()) << name;  // e^{-i omega t}
        }
    for (std::size_t i = 2 * 24; i < part; ++i) ASSERT_TRUE(std::isnan(v[i]) && std::isnan(v[part + i])) << name;
  }
}

TEST_F(NetcdfWriter, DriftTotalsOneVariablePerMethodNaNWhereNotComputed) {
  const Nc nc(dir / "pair.nc");
  EXPECT_EQ(nc.dims_of("drift_force_near_field"),
            (std::vector<std::string>{"omega", "wave_direction", "influenced_dof"}));
  const auto near = nc.doubles("drift_force_near_field", 3 * 2 * 12), far = nc.doubles("drift_force_far_field", 72);
  int values = 0;
  for (std::size_t i = 0; i < near.size(); ++i) values += !std::isnan(near[i]) + !std::isnan(far[i]);
  EXPECT_EQ(values, 2);
  EXPECT_EQ(near[(0 * 2 + 1) * 12 + 6], 3.5);   // omega 0.5, beta 45 deg, buoy surge
  EXPECT_EQ(far[(1 * 2 + 0) * 12 + 2], -1.25);  // omega 1, beta 0, hull heave
}

TEST_F(NetcdfWriter, WritesOneDatasetPerGreenFunction) {
  const Nc nc(dir / "pair_finite_depth.nc");
  EXPECT_EQ(nc.dimension("omega"), 1u);
  EXPECT_EQ(nc.text(NC_GLOBAL, "green_function"), "finite_depth");
  EXPECT_EQ(nc.doubles("drift_force_far_field", 24)[2], 7.0);
}

TEST(NetcdfWriterErrors, AnUnwritableFileIsAnErrorNamingIt) {
  hydra::RunResults r;
  r.name = "x";
  r.bodies.emplace_back();
  try {
    writer()->write(r, "/nonexistent_hydra_dir");
    FAIL() << "expected hydra::Error";
  } catch (const hydra::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_hydra_dir/x.nc"), std::string::npos) << e.what();
  }
}

}  // namespace
