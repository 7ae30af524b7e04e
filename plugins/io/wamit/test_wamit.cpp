// The wamit plugin through the registry: our files read back to print
// precision, the public WAMIT/HAMS files read with their normalisation, bad
// files refused with file and line.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <limits>

#include "compare/compare.hpp"
#include "hydra/error.hpp"
#include "hydra/io/result_io.hpp"
#include "plugin/registry.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Seven significant digits are printed (ES13.6): half a unit of the last is
// 5e-7 of the value at most; B also carries the rounding of the period.
constexpr double kPrint = 5e-7;

struct Fixture {
  hydra::PluginRegistry registry;
  const hydra::LoadedPlugin* plugin = nullptr;  // the reader
  Fixture() {
    registry.add_search_path(HYDRA_PLUGIN_DIR);
    registry.load_all();
    plugin = &registry.result_reader("wamit");
  }
  std::shared_ptr<hydra::ResultWriter> writer(const std::string& first_column) const {
    const hydra::LoadedPlugin& w = registry.result_format("wamit");
    hydra::ParamSet p = hydra::ParamSet::defaults(w.descriptor.params);
    p.set("first_column", first_column);
    return registry.create_as<hydra::ResultWriter>(w, p);
  }
  hydra::RunResults read(const std::vector<fs::path>& paths, hydra::ParamSet p) const {
    return registry.create_as<hydra::ResultReader>(*plugin, hydra::ParamSet{})->read(paths, p);
  }
  hydra::ParamSet reader_params() const {
    return hydra::ParamSet::defaults(std::get<hydra::ResultReaderSpec>(plugin->descriptor.spec).params);
  }
};

fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Two bodies (12 dofs), two headings, both limiting frequencies and two wave
// frequencies; values of every sign and of magnitudes that differ by dof.
hydra::RunResults sample() {
  hydra::RunResults r;
  r.name = "pair";
  r.environment = hydra::Environment{1000.0, 9.81, kInf};
  r.length_scale = 2.5;  // every power of L shows
  r.headings_deg = {0.0, 135.0};
  for (int b = 0; b < 2; ++b) {
    hydra::BodyResults body;
    body.name = b == 0 ? "float" : "buoy";
    for (int i = 2; i < 6; ++i)
      for (int j = 2; j < 6; ++j)
        body.hydrostatics.restoring(i, j) = (i == j ? 1e4 : -321.5) * (b + 1) * (i + 1) * (j + 1);
    r.bodies.push_back(body);
  }
  for (double omega : {0.0, kInf, 0.5, 1.3}) {
    hydra::FrequencyResults f;
    f.green = "deep_water";
    f.omega = omega;
    const bool limit = omega == 0.0 || std::isinf(omega);
    f.added_mass.resize(12, 12);
    f.damping.resize(12, 12);
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < 12; ++j) {
        const double scale = std::pow(10.0, 3 + (i % 6 >= 3) + (j % 6 >= 3));
        f.added_mass(i, j) = scale * (2.0 + 0.37 * i + 0.11 * j * j) / (1.0 + (std::isinf(omega) ? 2.0 : omega));
        f.damping(i, j) = limit ? 0.0 : scale * std::sin(1.0 + i + 2.0 * j) * omega;
      }
    if (!limit) {
      f.excitation.resize(12, 2);
      f.froude_krylov.resize(12, 2);
      f.diffraction.resize(12, 2);
      f.rao.resize(12, 2);
      for (int i = 0; i < 12; ++i)
        for (int h = 0; h < 2; ++h) {
          const std::complex<double> z(std::cos(i + 3.0 * h + omega), -std::sin(2.0 * i - h));
          f.froude_krylov(i, h) = 1e5 * (i % 6 >= 3 ? 30.0 : 1.0) * z;
          f.diffraction(i, h) = 2e4 * std::conj(z) * (i + 1.0);
          f.excitation(i, h) = f.froude_krylov(i, h) + f.diffraction(i, h);
          f.rao(i, h) = (i % 6 >= 3 ? 0.05 : 1.0) * z * z;
        }
    }
    r.frequencies.push_back(f);
  }
  const std::vector<std::pair<std::string, std::vector<int>>> methods = {
      {"near_field", {0, 1, 2, 3, 4, 5}}, {"far_field", {0, 1, 5}}, {"middle_field", {0, 1, 2, 3, 4, 5}}};
  for (const auto& [method, dofs] : methods)
    for (double omega : {0.5, 1.3})
      for (double beta : r.headings_deg)
        for (int b = 0; b < 2; ++b)
          for (int d : dofs)
            r.drift.push_back(hydra::DriftResult{"deep_water", method, omega, beta, b, d, "total",
                                                 (d >= 3 ? 5e5 : 2e3) * std::cos(omega * (d + 1) + beta + b)});
  return r;
}

void expect_close(double read, double written, double relative, const std::string& what) {
  EXPECT_LE(std::abs(read - written), relative * std::abs(written) + 1e-300)
      << what << ": " << read << " vs " << written;
}

void expect_close(std::complex<double> read, std::complex<double> written, const std::string& what) {
  expect_close(read.real(), written.real(), kPrint, what + " (re)");
  expect_close(read.imag(), written.imag(), kPrint, what + " (im)");
}

void expect_round_trip(const hydra::RunResults& in, const hydra::RunResults& out) {
  ASSERT_EQ(out.frequencies.size(), in.frequencies.size());
  ASSERT_EQ(out.bodies.size(), 2u);
  ASSERT_EQ(out.headings_deg, in.headings_deg);
  for (std::size_t k = 0; k < in.frequencies.size(); ++k) {
    const auto &a = in.frequencies[k], &b = out.frequencies[k];
    if (std::isinf(a.omega) || a.omega == 0.0)
      EXPECT_EQ(b.omega, a.omega);
    else
      expect_close(b.omega, a.omega, kPrint, "omega");
    ASSERT_EQ(b.added_mass.rows(), 12);
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < 12; ++j) {
        expect_close(b.added_mass(i, j), a.added_mass(i, j), kPrint, "A");
        expect_close(b.damping(i, j), a.damping(i, j), 2 * kPrint, "B");
      }
    ASSERT_EQ(b.excitation.cols(), a.excitation.cols());
    for (int i = 0; i < a.excitation.rows(); ++i)
      for (int h = 0; h < a.excitation.cols(); ++h) {
        expect_close(b.excitation(i, h), a.excitation(i, h), "X");
        expect_close(b.froude_krylov(i, h), a.froude_krylov(i, h), "FK");
        expect_close(b.diffraction(i, h), a.diffraction(i, h), "SC");
        expect_close(b.rao(i, h), a.rao(i, h), "RAO");
      }
  }
  for (int b = 0; b < 2; ++b)
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        expect_close(out.bodies[b].hydrostatics.restoring(i, j), in.bodies[b].hydrostatics.restoring(i, j), kPrint,
                     "C");
  ASSERT_EQ(out.drift.size(), in.drift.size());
  for (const auto& d : in.drift) {
    int found = 0;
    for (const auto& e : out.drift)
      if (e.method == d.method && e.body == d.body && e.dof == d.dof && e.heading_deg == d.heading_deg &&
          std::abs(e.omega - d.omega) <= kPrint * d.omega) {
        ++found;
        expect_close(e.value, d.value, kPrint, "drift " + d.method);
      }
    EXPECT_EQ(found, 1) << d.method << " omega " << d.omega << " dof " << d.dof;
  }
}

hydra::ParamSet reading(const Fixture& f, const std::string& column) {
  auto p = f.reader_params();
  p.set("rho", 1000.0);
  p.set("g", 9.81);
  p.set("ULEN", 2.5);
  p.set("first_column", column);
  return p;
}

TEST(Wamit, RoundTripToPrintPrecisionWithPeriodsAndOmegas) {
  const Fixture f;
  const auto in = sample();
  for (const std::string column : {"period", "omega"}) {
    const auto dir = scratch("hydra_test_wamit_" + column);
    f.writer(column)->write(in, dir);
    for (const char* ext : {".1", ".3", ".3fk", ".3sc", ".4", ".hst", ".7", ".8", ".9"})
      EXPECT_TRUE(fs::exists(dir / (std::string("pair") + ext))) << ext;
    expect_round_trip(in, f.read({dir / "pair"}, reading(f, column)));
    expect_round_trip(in, f.read({dir}, reading(f, column)));  // the directory's one stem
    fs::remove_all(dir);
  }
}

TEST(Wamit, WritesWamitColumnsAndLimitingRows) {
  const Fixture f;
  const auto dir = scratch("hydra_test_wamit_columns");
  hydra::RunResults in = sample();
  f.writer("omega")->write(in, dir);
  std::ifstream one(dir / "pair.1");
  std::string line;
  std::getline(one, line);
  // Zero frequency first (as given), omega = 0 in the first column, no damping.
  const double a11 = in.frequencies[0].added_mass(0, 0) / (1000.0 * std::pow(2.5, 3));
  EXPECT_EQ(line, fmt::format("  0.000000E+00     1     1 {:13.6E}", a11));
  for (int k = 0; k < 144; ++k) std::getline(one, line);
  EXPECT_EQ(line.substr(0, 26), " -1.000000E+00     1     1");  // infinite frequency, as HAMS flags it
  EXPECT_EQ(line.size(), 40u);
  for (int k = 0; k < 144; ++k) std::getline(one, line);
  EXPECT_EQ(line.substr(0, 26), "  5.000000E-01     1     1");  // omega, with damping
  EXPECT_EQ(line.size(), 54u);
  std::ifstream nine(dir / "pair.9");
  std::getline(nine, line);
  EXPECT_EQ(line.substr(0, 48), "  5.000000E-01  0.000000E+00  0.000000E+00     1");
  fs::remove_all(dir);
}

// The numbers of one row of a written file whose leading columns are `key`.
std::vector<double> row(const fs::path& file, const std::vector<double>& key) {
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::stringstream s(line);
    std::vector<double> v;
    for (double x; s >> x;) v.push_back(x);
    bool match = v.size() >= key.size();
    for (std::size_t k = 0; match && k < key.size(); ++k) match = std::abs(v[k] - key[k]) <= 1e-6 * std::abs(key[k]);
    if (match) return v;
  }
  ADD_FAILURE() << file << ": no row " << ::testing::PrintToString(key);
  return std::vector<double>(9, 0.0);
}

// Each file's normalisation, on the non-dimensional numbers themselves
// (formulas.md Sec. 6): a power of L wrong in both writer and reader would
// still read back.
TEST(Wamit, NormalisationOfEachFile) {
  const Fixture f;
  const auto dir = scratch("hydra_test_wamit_norm");
  const auto in = sample();
  f.writer("omega")->write(in, dir);
  const double rho = 1000.0, g = 9.81, L = 2.5, w = 0.5;
  const auto& fr = in.frequencies[2];
  auto v = row(dir / "pair.1", {w, 1, 5});
  expect_close(v[3], fr.added_mass(0, 4) / (rho * std::pow(L, 4)), kPrint, "A15");
  expect_close(v[4], fr.damping(0, 4) / (rho * w * std::pow(L, 4)), kPrint, "B15");
  v = row(dir / "pair.1", {w, 10, 11});  // second body's roll-pitch
  expect_close(v[3], fr.added_mass(9, 10) / (rho * std::pow(L, 5)), kPrint, "A(10,11)");
  v = row(dir / "pair.1", {w, 7, 9});
  expect_close(v[3], fr.added_mass(6, 8) / (rho * std::pow(L, 3)), kPrint, "A(7,9)");
  v = row(dir / "pair.3", {w, 135, 4});
  expect_close(v[5], fr.excitation(3, 1).real() / (rho * g * std::pow(L, 3)), kPrint, "X4 re");
  expect_close(v[6], fr.excitation(3, 1).imag() / (rho * g * std::pow(L, 3)), kPrint, "X4 im");
  expect_close(v[3], std::abs(fr.excitation(3, 1)) / (rho * g * std::pow(L, 3)), kPrint, "|X4|");
  expect_close(v[4], std::arg(fr.excitation(3, 1)) * 180.0 / kPi, kPrint, "phase X4");
  v = row(dir / "pair.3fk", {w, 0, 2});
  expect_close(v[5], fr.froude_krylov(1, 0).real() / (rho * g * L * L), kPrint, "FK2");
  v = row(dir / "pair.3sc", {w, 0, 8});
  expect_close(v[6], fr.diffraction(7, 0).imag() / (rho * g * L * L), kPrint, "SC8");
  v = row(dir / "pair.4", {w, 0, 5});
  expect_close(v[5], fr.rao(4, 0).real() * L, kPrint, "RAO5");
  v = row(dir / "pair.4", {w, 0, 3});
  expect_close(v[6], fr.rao(2, 0).imag(), kPrint, "RAO3");
  v = row(dir / "pair.hst", {4, 4});
  expect_close(v[2], in.bodies[0].hydrostatics.restoring(3, 3) / (rho * g * std::pow(L, 4)), kPrint, "C44");
  v = row(dir / "pair.hst", {9, 11});
  expect_close(v[2], in.bodies[1].hydrostatics.restoring(2, 4) / (rho * g * std::pow(L, 3)), kPrint, "C35 body 2");
  v = row(dir / "pair.hst", {9, 9});
  expect_close(v[2], in.bodies[1].hydrostatics.restoring(2, 2) / (rho * g * L * L), kPrint, "C33 body 2");
  for (const auto& [ext, method] : {std::pair{".9", "near_field"}, {".8", "far_field"}, {".7", "middle_field"}})
    for (const auto& d : in.drift)
      if (d.method == method && d.omega == w && d.heading_deg == 135.0 && d.body == 1 && (d.dof == 0 || d.dof == 5)) {
        v = row(dir / ("pair" + std::string(ext)), {w, 135, 135, 7.0 + d.dof});
        expect_close(v[6], d.value / (rho * g * std::pow(L, d.dof == 5 ? 2 : 1)), kPrint, method);
        EXPECT_EQ(v[7], 0.0);
      }
  fs::remove_all(dir);
}

TEST(Wamit, MalformedFilesNameFileAndLine) {
  const Fixture f;
  const auto dir = scratch("hydra_test_wamit_bad");
  auto expect_error = [&](const std::string& name, const std::string& text, const std::string& fragment) {
    std::ofstream(dir / name) << text;
    try {
      f.read({dir / name}, f.reader_params());
      ADD_FAILURE() << name << ": no error";
    } catch (const hydra::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
    fs::remove(dir / name);
  };
  const std::string row = "  0.105000E+01     1     1  1.431618E+03  2.959514E+01\n";
  expect_error("a.1", row + "  0.105000E+01     1  1.431618E+03\n", "a.1:2: expected 5 columns");
  expect_error("b.1", row + row + "  0.105000E+01     1     x  1.0  2.0\n", "b.1:3: 'x' is not a finite number");
  expect_error("c.1", "  0.105000E+01     0     1  1.0  2.0\n", "c.1:1: '0' is not a dof number");
  expect_error("d.3", "  1.0  0.0     1  1.0  0.0  1.0  nan\n", "d.3:1: 'nan' is not a finite number");
  expect_error("e.hst", "\n\n", "e.hst: no data rows");
  expect_error("f.9", "  1.0  0.0  0.0     1  1.0  0.0  1.0\n", "f.9:1: expected 8 columns");
  expect_error("g.out", " Wave period (sec) =  1.0\n nothing here\n", "g.out: no mean drift table");
  expect_error("h.out", " SURGE DRIFT FORCES (Pressure Integration)\n", "h.out:1: a drift table before");
  expect_error("i.txt", "1 2 3\n", "i.txt: not a WAMIT file");
  try {
    f.read({dir / "missing"}, f.reader_params());
    ADD_FAILURE() << "no error for a missing stem";
  } catch (const hydra::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing: no such file, and no WAMIT file with this stem"), std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

// ---- the public reference files (tests/data/reference, README there) ----------

const fs::path refdata = HYDRA_REFERENCE_DATA;

#define NEED_REFDATA(path) \
  if (!fs::exists(refdata / path)) FAIL() << (refdata / path) << " not found"

const hydra::FrequencyResults& at(const hydra::RunResults& r, double omega) {
  for (const auto& f : r.frequencies)
    if (f.omega == omega || (std::isfinite(omega) && std::abs(f.omega - omega) <= 1e-6 * omega)) return f;
  throw std::runtime_error(fmt::format("no frequency {}", omega));
}

int heading(const hydra::RunResults& r, double beta) {
  for (std::size_t h = 0; h < r.headings_deg.size(); ++h)
    if (r.headings_deg[h] == beta) return static_cast<int>(h);
  throw std::runtime_error(fmt::format("no heading {}", beta));
}

TEST(WamitRefdata, TankerCoefficientsExcitationRaosAndOutDrift) {
  NEED_REFDATA("mss_tanker/tanker.1");
  const Fixture f;
  const auto t = f.read({refdata / "mss_tanker/tanker"}, f.reader_params());  // every file of the stem
  const double rho = 1025.0, g = 9.80665;                                     // from tanker.out
  EXPECT_EQ(t.environment.g, g);
  EXPECT_EQ(t.bodies.size(), 1u);
  EXPECT_EQ(t.headings_deg.size(), 19u);
  EXPECT_EQ(t.frequencies.size(), 60u);  // -1, 0 and 58 periods
  EXPECT_NEAR(at(t, 0.0).added_mass(2, 2), 3.810922e5 * rho, 1e-6 * 3.810922e5 * rho);
  EXPECT_NEAR(at(t, kInf).added_mass(2, 2), 1.893987e5 * rho, 1e-6 * 1.893987e5 * rho);
  EXPECT_EQ(at(t, 0.0).added_mass(0, 1), 0.0);  // omitted by WAMIT (zero by symmetry)
  const double w = 2.0 * kPi / 1.05;
  const auto& f105 = at(t, w);
  EXPECT_NEAR(f105.damping(0, 0), 2.959514e1 * rho * w, 1e-6 * 2.959514e1 * rho * w);
  EXPECT_NEAR(f105.added_mass(0, 4), 4.636964e5 * rho, 1e-6 * 4.636964e5 * rho);  // k = 4
  const int h0 = heading(t, 0.0);
  EXPECT_NEAR(f105.excitation(0, h0).real(), 2.813553e-1 * rho * g, 1e-6 * rho * g);
  EXPECT_NEAR(f105.excitation(0, h0).imag(), 4.975805 * rho * g, 1e-5 * rho * g);
  EXPECT_NEAR(f105.excitation(4, h0).imag(), 1.186086e3 * rho * g, 1e-3 * rho * g);  // a moment: L^3
  // Phase convention e^{+i omega t}, heading towards +x (as HydRA): in long
  // waves surge follows the orbital motion, a quarter period behind the
  // elevation at the origin, with unit amplitude; heave follows the elevation.
  const auto& lw = at(t, 2.0 * kPi / 163.88);
  EXPECT_NEAR(std::arg(lw.rao(0, h0)) * 180.0 / kPi, -90.0, 10.0);
  EXPECT_NEAR(std::abs(lw.rao(0, h0)), 1.0, 0.02);
  EXPECT_NEAR(std::abs(lw.rao(2, h0)), 1.0, 1e-3);
  EXPECT_NEAR(std::arg(lw.rao(2, h0)), 0.0, 1e-3);
  EXPECT_NEAR(t.bodies[0].hydrostatics.restoring(2, 2), 1.022150e4 * rho * g, 1e-6 * 1.022150e4 * rho * g);
  EXPECT_NEAR(t.bodies[0].hydrostatics.restoring(3, 5), 3.746070e2 * rho * g, 1e-3 * rho * g);
  // Drift from the .out (tanker.9 is another ship's, README): T = 1.05 s, beta = 0, surge 27.4033.
  int found = 0;
  for (const auto& d : t.drift)
    if (d.method == "near_field" && d.dof == 0 && d.heading_deg == 0.0 && std::abs(d.omega - w) < 1e-9 * w) {
      ++found;
      if (std::abs(d.value - 3.245239 * rho * g) < 1e-3 * rho * g) continue;  // the .9 row
      EXPECT_NEAR(d.value, 27.4033 * rho * g, 1e-4 * rho * g);
    }
  EXPECT_EQ(found, 2);  // the .out's and the (wrong) .9's
  const auto out_only = f.read({refdata / "mss_tanker/tanker.out"}, f.reader_params());
  EXPECT_EQ(out_only.drift.size(), 58u * 19u * 6u);
  for (const auto& d : out_only.drift)
    if (d.dof == 4 && d.heading_deg == 10.0 && std::abs(d.omega - w) < 1e-9 * w) {
      EXPECT_NEAR(d.value, -2.16085e4 * rho * g, 1.0 * rho * g);  // pitch: phase -180
    }
}

TEST(WamitRefdata, IeaSemiFiniteDepthAndSecondOrderListing) {
  NEED_REFDATA("iea15_umaine_semi/IEA-15-240-RWT-UMaineSemi.1");
  const Fixture f;
  const fs::path dir = refdata / "iea15_umaine_semi";
  // IPERIN = 2 is the input's unit: the files hold periods (IPERIO = 1), with
  // the limits -1 and 0 as the tanker's.
  const auto r = f.read({dir / "IEA-15-240-RWT-UMaineSemi"}, f.reader_params());
  EXPECT_EQ(r.headings_deg.size(), 37u);
  EXPECT_EQ(r.frequencies.size(), 102u);  // NPER = -102 from -0.05 by 0.05: both limits and 0.05 .. 5 rad/s
  EXPECT_NEAR(at(r, 0.0).added_mass(0, 0), 1.233416e4 * 1025.0, 0.1 * 1025.0);
  EXPECT_NEAR(at(r, kInf).added_mass(5, 5), 1.964636e7 * 1025.0, 10.0 * 1025.0);
  const auto& f005 = at(r, 0.05);  // 1.256637E+02 s
  EXPECT_NEAR(f005.damping(0, 0), 8.817627e-1 * 1025.0 * 0.05, 1e-6 * 1025.0 * 0.05);
  EXPECT_NEAR(f005.excitation(2, heading(r, 0.0)).real(), 4.314278e2 * 1025.0 * 9.80665, 1e-3 * 1025.0 * 9.80665);
  EXPECT_NEAR(r.bodies[0].hydrostatics.restoring(4, 4), 2.182166e5 * 1025.0 * 9.80665, 1025.0 * 9.80665);
  // Read as omega, the same file puts 125.66 rad/s where 0.05 rad/s was.
  auto p = f.reader_params();
  p.set("first_column", std::string("omega"));
  const auto as_omega = f.read({dir / "IEA-15-240-RWT-UMaineSemi.1"}, p);
  EXPECT_NEAR(at(as_omega, 1.256637e2).damping(0, 0), 8.817627e-1 * 1025.0 * 1.256637e2, 1e-3);
  // and reads the limit rows by omega's flags: its 0 row (the period file's
  // infinite frequency) as zero frequency.
  EXPECT_EQ(at(as_omega, 0.0).added_mass(0, 0), at(r, kInf).added_mass(0, 0));
  // Second-order run: mean drift by pressure integration at 46 frequencies, beta = 0.
  const auto second = f.read({dir / "IEA-15-240-RWT-UMaineSemi_2ndOrder.out.wamit"}, f.reader_params());
  EXPECT_EQ(second.environment.depth, 200.0);
  EXPECT_EQ(second.drift.size(), 46u * 6u);
  const auto& d = second.drift.front();
  EXPECT_EQ(d.method, "near_field");
  EXPECT_NEAR(d.omega, 0.25, 1e-6);
  EXPECT_NEAR(d.value, 4.01130e-1 * 1025.0 * 9.80665, 1e-5 * 1025.0 * 9.80665);
}

TEST(WamitRefdata, HamsBuoyWithFiniteDepthWavenumbers) {
  NEED_REFDATA("hams_oc4_semi/Output_Benchmark_Wamit_format/Buoy.1");
  const Fixture f;
  auto p = f.reader_params();
  p.set("first_column", std::string("wavenumber"));
  p.set("depth", 200.0);
  const auto r = f.read({refdata / "hams_oc4_semi/Output_Benchmark_Wamit_format/Buoy"}, p);
  const double g = 9.80665, k = 0.5;
  const double w = std::sqrt(g * k * std::tanh(k * 200.0));
  EXPECT_EQ(r.frequencies.size(), 5u);  // 0, infinite, k = 0.5, 1.0, 1.5
  const auto& f05 = at(r, w);
  EXPECT_NEAR(f05.added_mass(0, 0), 5.535496e3 * 1025.0, 1e-3 * 1025.0);
  EXPECT_NEAR(f05.damping(0, 0), 6.156909e2 * 1025.0 * w, 1e-3 * 1025.0 * w);
  EXPECT_NEAR(f05.excitation(0, heading(r, 0.0)).imag(), 6.909926e1 * 1025.0 * g, 1e-3 * 1025.0 * g);
  // k = 0 is zero frequency; the -1 row infinite frequency: its A11 continues
  // the rise of 5535, 5956, 6067 at k = 0.5, 1, 1.5.
  EXPECT_NEAR(at(r, 0.0).added_mass(0, 0), 8.560912e3 * 1025.0, 1e-3 * 1025.0);
  EXPECT_NEAR(at(r, std::numeric_limits<double>::infinity()).added_mass(0, 0), 6.397363e3 * 1025.0, 1e-3 * 1025.0);
  EXPECT_EQ(r.headings_deg.size(), 5u);
}

// compare_results on files read back: itself gives zeros; one value changed
// by a known fraction gives that fraction where it was changed.
TEST(WamitCompare, SelfIsZeroAndAnAlterationIsFoundWhereItIs) {
  const Fixture f;
  const auto dir = scratch("hydra_test_wamit_compare");
  const auto in = sample();
  f.writer("period")->write(in, dir);
  const auto a = f.read({dir / "pair"}, reading(f, "period"));
  auto b = a;
  for (const auto& row : hydra::compare_results(a, b)) {
    EXPECT_EQ(row.max_relative, 0.0) << row.quantity;
    EXPECT_GT(row.points, 0);
  }
  const auto rows = hydra::compare_results(a, a);
  EXPECT_EQ(std::count_if(rows.begin(), rows.end(), [](const auto& r) { return r.quantity == "added_mass"; }), 144);
  for (const char* q : {"damping", "excitation", "froude_krylov", "diffraction", "rao", "drift_near_field",
                        "drift_far_field", "drift_middle_field", "restoring"})
    EXPECT_TRUE(std::any_of(rows.begin(), rows.end(), [&](const auto& r) { return r.quantity == q; })) << q;
  // A33 at omega = 1.3 up by 3 % of A33's peak (its zero-frequency value).
  const double peak = a.frequencies[0].added_mass(2, 2);
  b.frequencies[3].added_mass(2, 2) += 0.03 * peak;
  for (const auto& row : hydra::compare_results(a, b)) {
    if (row.quantity == "added_mass" && row.i == 3 && row.j == 3) {
      EXPECT_NEAR(row.max_relative, 0.03, 1e-12);
      EXPECT_EQ(row.omega, a.frequencies[3].omega);
      EXPECT_EQ(row.points, 4);
    } else {
      EXPECT_EQ(row.max_relative, 0.0) << row.quantity << " " << row.i << " " << row.j;
    }
  }
  // No common frequency: an input error.
  auto c = a;
  for (auto& fr : c.frequencies) fr.omega *= 1.01;
  for (auto& d : c.drift) d.omega *= 1.01;
  c.frequencies.erase(c.frequencies.begin(), c.frequencies.begin() + 2);  // the limits match themselves
  EXPECT_THROW(hydra::compare_results(a, c), hydra::InputError);
  fs::remove_all(dir);
}

// A result with only some of the reference's frequencies is judged against
// the reference's peak over all of them: the same difference gives the same
// relative figure in a subset run as in the full sweep.
TEST(WamitCompare, PeakIsTheReferencesOverAllItsFrequencies) {
  const Fixture f;
  const auto dir = scratch("hydra_test_wamit_subset");
  f.writer("period")->write(sample(), dir);
  const auto reference = f.read({dir / "pair"}, reading(f, "period"));
  auto subset = reference;
  subset.frequencies.erase(subset.frequencies.begin(), subset.frequencies.begin() + 3);  // limits and the first wave
  ASSERT_FALSE(subset.frequencies.empty());
  const double peak = reference.frequencies[0].added_mass(2, 2);  // zero frequency: not in the subset
  subset.frequencies[0].added_mass(2, 2) += 0.01 * peak;
  bool found = false;
  for (const auto& row : hydra::compare_results(subset, reference))
    if (row.quantity == "added_mass" && row.i == 3 && row.j == 3) {
      found = true;
      EXPECT_EQ(row.reference_peak, std::abs(peak));
      EXPECT_NEAR(row.max_relative, 0.01, 1e-12);
      EXPECT_EQ(row.points, static_cast<int>(subset.frequencies.size()));
    }
  EXPECT_TRUE(found);
  fs::remove_all(dir);
}

}  // namespace

namespace {

// up_to_omega keeps the limits and the waves up to max_omega: the rows and
// the reference peak then come from that range only.
TEST(WamitCompare, UpToOmegaLeavesOutShortWavesOnBothSides) {
  const Fixture f;
  const auto dir = scratch("hydra_test_wamit_upto");
  f.writer("period")->write(sample(), dir);
  const auto all = f.read({dir / "pair"}, reading(f, "period"));
  double top = 0.0;
  for (const auto& fr : all.frequencies)
    if (std::isfinite(fr.omega)) top = std::max(top, fr.omega);
  const auto cut = hydra::up_to_omega(all, 0.999 * top);
  EXPECT_EQ(cut.frequencies.size(), all.frequencies.size() - 1);
  for (const auto& fr : cut.frequencies) EXPECT_TRUE(fr.omega == 0.0 || std::isinf(fr.omega) || fr.omega < top);
  for (const auto& d : cut.drift) EXPECT_LT(d.omega, top);
  EXPECT_LT(cut.drift.size(), all.drift.size());
  fs::remove_all(dir);
}

}  // namespace
