// Validation against real runs of other codes (docs/validation.md): each case
// runs its configs/validation config on a few of the reference's frequencies
// (scripts/validate runs the full sweeps), compares with `hydra compare`
// and checks every row against the target docs/validation.md states for its
// quantity. The reference peak is taken over the reference's whole sweep
// (compare.hpp), so a subset is judged on the full sweep's scale.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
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

const fs::path kRoot = HYDRA_SOURCE_DIR;
const fs::path kRefdata = HYDRA_REFERENCE_DATA;

struct Row {
  std::string quantity;
  int i = 0, j = 0;
  double max_relative = 0.0, omega = 0.0, heading = 0.0;
  std::string name() const {
    return quantity + " " + std::to_string(i) + (j ? " " + std::to_string(j) : "") + " (omega " +
           std::to_string(omega) + ", heading " + std::to_string(heading) + ")";
  }
};

std::vector<Row> read_comparison(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // quantity,i,j,points,max_absolute,reference_peak,max_relative,omega,period,heading_deg
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) f.push_back(cell);
    f.resize(10);
    Row r;
    r.quantity = f[0];
    r.i = std::stoi(f[1]);
    r.j = f[2].empty() ? 0 : std::stoi(f[2]);
    r.max_relative = std::stod(f[6]);
    r.omega = f[7].empty() ? 0.0 : std::stod(f[7]);
    r.heading = f[9].empty() ? 0.0 : std::stod(f[9]);
    rows.push_back(r);
  }
  return rows;
}

// Runs configs/validation/NAME.yaml with `sets` (--set KEY=VALUE) and
// compares its WAMIT files with `references` (files under tests/data/reference)
// given `options` for hydra compare. Returns the rows of comparison.csv (none,
// and a failure naming the file, if a reference is missing).
std::vector<Row> validate(const std::string& name, const std::vector<std::string>& sets,
                          const std::vector<std::string>& references, const std::string& options = "") {
  for (const auto& r : references)
    if (!fs::exists(kRefdata / r)) {
      ADD_FAILURE() << (kRefdata / r) << " not found";
      return {};
    }
  const fs::path out = scratch_directory("hydra_validation") / name;
  std::string args = "-q run " + quote((kRoot / "configs" / "validation" / (name + ".yaml")).string());
  for (const auto& s : sets) args += " --set " + quote(s);
  args += " --set " + quote("outputs.directory=" + out.string()) + " --set 'outputs.formats=[wamit]'";
  const Result run = run_hydra(args, kRoot);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  std::string refs;
  for (const auto& r : references) refs += " " + quote((kRefdata / r).string());
  const Result compare = run_hydra("-q compare " + quote(out.string()) + refs + " " + options + " --output " +
                                       quote((out / "comparison.csv").string()),
                                   kRoot);
  EXPECT_EQ(compare.exit_code, 0) << compare.output;
  return read_comparison(out / "comparison.csv");
}

// A row whose target docs/validation.md reports as missed, bounded by the
// figure measured there (a regression guard, not a target).
struct Missed {
  std::string quantity;
  int i = 0, j = 0;
  double measured_bound = 0.0;
};

// Every row of a quantity in `targets` within its target (or, for a `missed`
// row, its measured bound); `required` quantities must appear.
void expect_within(const std::vector<Row>& rows, const std::map<std::string, double>& targets,
                   const std::vector<std::string>& required, const std::vector<Missed>& missed = {}) {
  for (const auto& q : required)
    EXPECT_TRUE(std::any_of(rows.begin(), rows.end(), [&](const Row& r) { return r.quantity == q; }))
        << q << " not compared";
  for (const auto& r : rows) {
    const auto t = targets.find(r.quantity);
    if (t == targets.end()) continue;
    double bound = t->second;
    for (const auto& m : missed)
      if (m.quantity == r.quantity && m.i == r.i && m.j == r.j) bound = m.measured_bound;
    EXPECT_LE(r.max_relative, bound) << r.name();
  }
}

}  // namespace

// MSS tanker (WAMIT 6.314 low order, the same GDF, lid against WAMIT's
// IRR = 3) at T = 8.63 s, every 30 deg: first order within the targets of
// docs/validation.md (measured over the resolved sweep, T >= 3.15 s: A, B
// 1.9%, X 1.6%, RAO 4.8% at the roll resonance). The mean drift misses its
// target (docs/validation.md: WAMIT's long-wave surge bias, its beam-sea sway
// below the reflection limit at short waves, where HydRA's two methods agree
// with that limit); it is compared, not bounded.
TEST(Validation, MssTankerAgainstWamit) {
  const auto rows = validate("mss_tanker", {"frequencies.period=[8.63]", "headings={from: 0, to: 180, count: 7}"},
                             {"mss_tanker/tanker.1", "mss_tanker/tanker.3", "mss_tanker/tanker.4",
                              "mss_tanker/tanker.hst", "mss_tanker/tanker.out"},
                             "--max-omega 1.99");
  expect_within(rows, {{"added_mass", 0.02}, {"damping", 0.02}, {"excitation", 0.02}, {"rao", 0.05}},
                {"added_mass", "damping", "excitation", "rao", "drift_near_field"});
}

// MSS FPSO: HydRA on WAMIT's low-order export against WAMIT 6.314 higher
// order on the exact hull, neither with a lid: compared below the first
// irregular frequency (omega 1.01 rad/s) by 10%. At T = 10.44 s: diagonal
// added mass and damping, excitation and RAOs within the targets; the
// couplings A35, B13, ... differ by up to 7% of their peak and the roll
// excitation by 2.7% (the exported panels facet the bilge and the transom,
// which these weigh by their lever arms): bounded by those measured figures.
TEST(Validation, MssFpsoAgainstWamitHigherOrder) {
  const auto rows =
      validate("mss_fpso", {"frequencies.period=[10.44]", "headings={from: 0, to: 180, count: 7}"},
               {"mss_fpso/fpso.1", "mss_fpso/fpso.3", "mss_fpso/fpso.4", "mss_fpso/fpso.hst", "mss_fpso/fpso.9"},
               "--max-omega 0.9");
  std::vector<Row> diagonal, coupling;
  for (const auto& r : rows) ((r.j == 0 || r.i == r.j) ? diagonal : coupling).push_back(r);
  expect_within(diagonal, {{"added_mass", 0.02}, {"damping", 0.02}, {"excitation", 0.02}, {"rao", 0.05}},
                {"added_mass", "damping", "excitation", "rao"}, {{"excitation", 4, 0, 0.03}});
  expect_within(coupling, {{"added_mass", 0.08}, {"damping", 0.08}}, {"added_mass", "damping"});
}

// OC4 DeepCwind semi against HAMS's certification benchmark (its mesh and
// lid) at k = 0.5 rad/m and infinite frequency: added mass within the target.
// Damping and excitation at these wavenumbers (4 to 13 m waves on 1.9 m
// panels) are discussed in docs/validation.md; Buoy.4 is off by rho g.
TEST(Validation, Oc4SemiAgainstHams) {
  const std::string d = "hams_oc4_semi/Output_Benchmark_Wamit_format/";
  const auto rows = validate("hams_oc4_semi", {"frequencies.omega=[2.2143452756966333, infinite]"},
                             {d + "Buoy.1", d + "Buoy.3"}, "--reference-first-column wavenumber --depth 200");
  expect_within(rows, {{"added_mass", 0.02}}, {"added_mass", "damping", "excitation"});
}

// IEA-15 VolturnUS-S at 200 m depth, omega = 0.45 and 1.0 rad/s, heading 0:
// added mass, damping and excitation against WAMIT 7.311's first-order run
// (the same GDF and lid panels; measured over 12 frequencies: 1.2%), mean
// drift against the pressure integration of WAMIT 6.1S's second-order run
// (higher order, same hull) with its mass, damping and moorings: surge and
// heave within the target (5.2% and 2.3% over 0.25 to 2.5 rad/s). The pitch
// moment misses it (docs/validation.md: 15.9% over the sweep, 5.8% at 0.45
// rad/s, where it was 24% before near_field's term VI, the rotation of the
// external forces): bounded by the measured 5.8%.
TEST(Validation, Iea15SemiAgainstWamit) {
  const std::string s = "iea15_umaine_semi/IEA-15-240-RWT-UMaineSemi";
  const auto rows = validate("iea15_umaine_semi_drift", {"frequencies.omega=[0.45, 1.0]", "drift=[near_field]"},
                             {s + ".1", s + ".3", s + "_2ndOrder.out.wamit"}, "--depth 200");
  expect_within(rows, {{"added_mass", 0.02}, {"damping", 0.02}, {"excitation", 0.02}, {"drift_near_field", 0.05}},
                {"added_mass", "damping", "excitation", "drift_near_field"}, {{"drift_near_field", 5, 0, 0.06}});
}
