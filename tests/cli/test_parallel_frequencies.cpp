// Frequencies in parallel (config `parallel`, docs/performance.md): the
// concurrent sweep writes the serial sweep's files bit for bit, a failing
// frequency is reported alike in both, the thread count follows the config or
// OMP_NUM_THREADS, and bad values are refused at their line and column.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "cli_support.hpp"
#include "hydra/testing/scratch.hpp"

using hydra::testing::scratch_directory;

namespace fs = std::filesystem;

namespace {

// A directory of this process and test only (hydra::testing::scratch_directory), emptied first and removed after.
class Scratch {
 public:
  explicit Scratch(const std::string& name) : dir_(scratch_directory("hydra_parallel_" + name)) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~Scratch() { fs::remove_all(dir_); }
  const fs::path& dir() const { return dir_; }
  fs::path write(const std::string& file, const std::string& text) const {
    std::ofstream(dir_ / file) << text;
    return dir_ / file;
  }

 private:
  fs::path dir_;
};

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The floating hemisphere of the example: a sweep of `omegas` with two
// headings, the `drift` methods and the Kochin function, with `extra` (e.g.
// symmetry) added to the body.
struct Sweep {
  std::string extra;
  int panels = 256;
  std::string omegas = "[0, 0.8, 1.6, 2.4, infinite]";
  // middle_field on a coarse control surface: the files are compared with
  // each other, not with physics, and the default one (64 points round, 10
  // per wavelength) took 80 % of a run under ASan (8 of 10.5 s).
  std::string drift =
      "[near_field, far_field, {plugin: middle_field, min_circumference: 16, panels_per_wavelength: 4}]";

  std::string config(const std::string& parallel) const {
    return R"(name: sweep
bodies:
  - name: hemi
    mesh: {generator: hemisphere, radius: 1.0, panels: )" +
           std::to_string(panels) + R"(}
    mass: {mass: 2094.395, cog: [0, 0, -0.375], radii_of_gyration: [0.5093, 0.5093, 0.6325]}
)" + extra +
           "frequencies: {omega: " + omegas + "}\nheadings: [0, 90]\ndrift: " + drift +
           "\noutputs: {directory: out, formats: [csv], kochin_directions: 12}\nparallel: " + parallel + "\n";
  }
};

// The floating 256-panel hemisphere of Sweep writing CSV to out/, with
// `rest` (frequencies, drift methods, ...) after it.
std::string hemisphere_run(const std::string& rest) {
  return R"(bodies:
  - name: hemi
    mesh: {generator: hemisphere, radius: 1.0, panels: 256}
    mass: {mass: 2094.395, cog: [0, 0, -0.375], radii_of_gyration: [0.5093, 0.5093, 0.6325]}
outputs: {directory: out, formats: [csv]}
)" + rest;
}

// The CSV files a run wrote, sorted.
std::vector<std::string> csv_files(const fs::path& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir / "out")) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

// Two CSV files with the same rows: each numeric column's largest difference
// and the file's largest magnitude. Coordinates (omega, heading, theta) must
// match exactly; phases are left out (the phase of a value at round-off is
// itself noise); text cells must match.
struct CsvDifference {
  std::map<std::string, double> column;  // largest |a - b|
  double peak = 0.0;                     // largest |a| over the compared columns
  double largest() const {
    double d = 0.0;
    for (const auto& [name, v] : column) d = std::max(d, v);
    return d;
  }
};

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> c;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) c.push_back(f);
  return c;
}

CsvDifference csv_difference(const fs::path& a, const fs::path& b) {
  std::ifstream fa(a), fb(b);
  std::string la, lb;
  std::getline(fa, la);
  std::getline(fb, lb);
  EXPECT_EQ(la, lb);
  const auto columns = cells(la);
  const std::set<std::string> coordinates = {"omega", "heading_deg", "theta_deg"};
  CsvDifference d;
  while (std::getline(fa, la)) {
    EXPECT_TRUE(static_cast<bool>(std::getline(fb, lb))) << b << " has fewer rows";
    const auto ca = cells(la), cb = cells(lb);
    EXPECT_EQ(ca.size(), columns.size());
    EXPECT_EQ(cb.size(), columns.size());
    for (std::size_t k = 0; k < std::min({ca.size(), cb.size(), columns.size()}); ++k) {
      char* end = nullptr;
      const double x = std::strtod(ca[k].c_str(), &end);
      if (end == ca[k].c_str() || *end != '\0' || coordinates.count(columns[k])) {
        EXPECT_EQ(ca[k], cb[k]) << columns[k];
        continue;
      }
      if (columns[k] == "phase_deg") continue;
      d.column[columns[k]] = std::max(d.column[columns[k]], std::abs(x - std::stod(cb[k])));
      d.peak = std::max(d.peak, std::abs(x));
    }
  }
  EXPECT_FALSE(static_cast<bool>(std::getline(fb, lb))) << b << " has more rows";
  return d;
}

// The run's "hydra: error: " line (the progress lines come before it).
std::string error_line(const Result& r) {
  const auto at = r.output.find("hydra: error: ");
  if (at == std::string::npos) return "";
  return r.output.substr(at, r.output.find('\n', at) - at);
}

}  // namespace

// Three workers (more than the machine's two cores, so that frequencies finish
// out of order) against one frequency at a time on three threads, and on one
// thread: every CSV file identical byte for byte, in full, by symmetry planes
// and with a lid (the solver's three paths).
TEST(CliParallelFrequencies, ConcurrentSweepWritesTheSerialFilesBitForBit) {
  const std::vector<std::pair<std::string, std::string>> variants = {
      {"full", ""}, {"symmetry", "    symmetry: [x, y]\n"}, {"lid", "    lid: true\n"}};
  for (const auto& [name, extra] : variants) {
    SCOPED_TRACE(name);
    const Sweep sweep{extra};
    const Scratch serial("serial"), concurrent("concurrent"), one("one");
    const auto s =
        run_hydra("run " + quote(serial.write("sweep.yaml", sweep.config("{threads: 3, frequencies: false}")).string()),
                  serial.dir());
    const auto c = run_hydra(
        "run " + quote(concurrent.write("sweep.yaml", sweep.config("{threads: 3, frequencies: true}")).string()),
        concurrent.dir());
    ASSERT_EQ(s.exit_code, 0) << s.output;
    ASSERT_EQ(c.exit_code, 0) << c.output;
    expect_contains(s, "deep_water: one frequency at a time on 3 threads, OpenBLAS on 1");
    expect_contains(c, "deep_water: 3 frequencies at a time, 1 thread each");
    expect_contains(c, "[5/5] deep_water");
    std::vector<fs::path> others = {concurrent.dir()};
    if (name == "full") {  // and the thread count does not matter either
      const auto o =
          run_hydra("run " + quote(one.write("sweep.yaml", sweep.config("{threads: 1}")).string()), one.dir());
      ASSERT_EQ(o.exit_code, 0) << o.output;
      others.push_back(one.dir());
    }
    const auto files = csv_files(serial.dir());
    for (const char* expected : {"added_mass.csv", "drift.csv", "drift_terms.csv", "kochin.csv", "rao.csv"})
      EXPECT_TRUE(std::binary_search(files.begin(), files.end(), expected)) << expected;
    for (const auto& dir : others)
      for (const auto& f : files) {
        SCOPED_TRACE(dir.filename().string() + "/out/" + f);
        ASSERT_TRUE(fs::exists(dir / "out" / f));
        EXPECT_TRUE(read(serial.dir() / "out" / f) == read(dir / "out" / f)) << "the files differ";
      }
  }
}

// Above kConcurrentMaxUnknowns the serial sweep's OpenBLAS runs on all
// threads, and its products and factorisations round differently from the
// one-thread ones of a forced concurrent sweep: the files agree to
// round-off. Measured (docs/performance.md; 1572 unknowns: mixed precision,
// one refinement step), relative to each file's largest value: first-order
// quantities 2.2e-15, drift 2.3e-13 (the near-field terms cancel), Kochin
// function 1.1e-13; 1e-11 here. drift_comparison.csv holds differences
// between methods: its absolute differences against drift.csv's peak, its
// relative ones (ratios) measured 1.4e-10 apart, 1e-9 here.
TEST(CliParallelFrequencies, ForcedConcurrencyAboveTheCrossoverAgreesToRoundOff) {
  Sweep sweep;
  sweep.panels = 1536;  // 1572 unknowns
  sweep.omegas = "[0.8, 1.6]";
  sweep.drift = "[near_field, far_field]";
  const Scratch serial("serial_large"), concurrent("concurrent_large");
  const auto s =
      run_hydra("run " + quote(serial.write("sweep.yaml", sweep.config("{threads: 2, frequencies: false}")).string()),
                serial.dir());
  const auto c = run_hydra(
      "run " + quote(concurrent.write("sweep.yaml", sweep.config("{threads: 2, frequencies: true}")).string()),
      concurrent.dir());
  ASSERT_EQ(s.exit_code, 0) << s.output;
  ASSERT_EQ(c.exit_code, 0) << c.output;
  expect_contains(s, "deep_water: one frequency at a time on 2 threads, OpenBLAS on 2 (1572 unknowns per system");
  expect_contains(c, "deep_water: 2 frequencies at a time, 1 thread each (1572 unknowns per system");
  const auto out_s = serial.dir() / "out", out_c = concurrent.dir() / "out";
  for (const auto& f : csv_files(serial.dir())) {
    SCOPED_TRACE(f);
    const CsvDifference d = csv_difference(out_s / f, out_c / f);
    if (f != "drift_comparison.csv") {
      EXPECT_LE(d.largest(), 1e-11 * d.peak);
      continue;
    }
    EXPECT_LE(d.column.at("max_absolute_difference"),
              1e-11 * csv_difference(out_s / "drift.csv", out_c / "drift.csv").peak);
    EXPECT_LE(d.column.at("max_relative_difference"), 1e-9);
  }
}

// far_field with 16 directions cannot resolve the Kochin function from
// omega = 3.5 rad/s on (K r = 1.25): the third, fourth and sixth frequencies
// fail (Error). Both modes name the same three, write the other three
// frequencies' files bit for bit alike, and exit 3 (docs/errors.md).
TEST(CliParallelFrequencies, FailingFrequenciesAreReportedAsInTheSerialSweep) {
  const std::string sweep = hemisphere_run(
      "frequencies: {omega: [0.5, 1.0, 3.5, 4.0, 1.5, 5.0]}\n"
      "drift: [{plugin: far_field, directions: 16}]\n");
  // The error lines without their "[i/n]" (the order frequencies finish in).
  const auto failures = [](const Result& r) {
    std::set<std::string> lines;
    std::istringstream in(r.output);
    for (std::string line; std::getline(in, line);)
      if (line.rfind("hydra: error: [", 0) == 0) lines.insert(line.substr(line.find("] ") + 2));
    return lines;
  };
  const std::set<std::string> expected = {
      "deep_water at omega = 3.5 rad/s (frequency 3 of 6): far_field: the Kochin function",
      "deep_water at omega = 4 rad/s (frequency 4 of 6): far_field: the Kochin function",
      "deep_water at omega = 5 rad/s (frequency 6 of 6): far_field: the Kochin function"};
  const Scratch serial("failing_serial"), concurrent("failing_concurrent");
  for (const auto* dir : {&serial, &concurrent}) {
    const std::string parallel =
        dir == &serial ? "{threads: 3, frequencies: false}" : "{threads: 3, frequencies: true}";
    SCOPED_TRACE(parallel);
    const auto r = run_hydra(
        "run " + quote(dir->write("failing.yaml", sweep + "parallel: " + parallel + "\n").string()), dir->dir());
    EXPECT_EQ(r.exit_code, 3) << r.output;
    std::set<std::string> named;
    for (const auto& line : failures(r)) named.insert(line.substr(0, line.find(" function") + 9));
    EXPECT_EQ(named, expected) << r.output;
    expect_contains(r, "hydra: error: 3 of 6 frequencies failed (logged above); out holds the other 3");
  }
  EXPECT_EQ(failures(run_hydra("run failing.yaml --resume", serial.dir())).size(), 3u);  // only those tried again
  ASSERT_EQ(csv_files(serial.dir()), csv_files(concurrent.dir()));
  for (const auto& f : csv_files(serial.dir())) {
    if (f == "checkpoint") continue;
    EXPECT_TRUE(read(serial.dir() / "out" / f) == read(concurrent.dir() / "out" / f)) << f;
  }
}

// A middle_field control surface inside the body fails at every frequency
// (InputError, the config's fault): both modes stop with the serial sweep's
// error, the lowest frequency named, exit 2, and write nothing.
TEST(CliParallelFrequencies, AnInputErrorAtAFrequencyStopsTheRunAsInTheSerialSweep) {
  const std::string config = hemisphere_run(
      "frequencies: {omega: [0.5, 1.0, 1.5, 2.0]}\n"
      "drift: [{plugin: middle_field, radius: 0.9}]\n");
  // At the drift's place in the config (line 7, column 9: `{plugin: middle_field, ...}`).
  const std::string error =
      "failing.yaml:7:9: deep_water at omega = 0.5 rad/s (frequency 1 of 4): middle_field: body "
      "'hemi': the control surface";
  std::string first;
  for (const std::string parallel : {"{threads: 3, frequencies: false}", "{threads: 3, frequencies: true}"}) {
    SCOPED_TRACE(parallel);
    const Scratch dir("failing");
    const auto r = run_hydra(
        "run " + quote(dir.write("failing.yaml", config + "parallel: " + parallel + "\n").string()), dir.dir());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(error_line(r).find(error), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir.dir() / "out"));
    if (first.empty()) first = error_line(r);
    EXPECT_EQ(error_line(r), first);
  }
}

// `threads: automatic` is OpenMP's default, OMP_NUM_THREADS when set; the
// config's number wins over it. A 256-panel sweep of several frequencies
// runs them concurrently, one per thread, by the automatic rule.
TEST(CliParallelFrequencies, ThreadsFollowTheConfigElseOmpNumThreads) {
  const Scratch dir("threads");
  const std::string body = hemisphere_run("frequencies: {omega: [0.5, 1.0, 1.5, 2.0]}\n");
  const auto automatic = dir.write("automatic.yaml", body);
  auto r = run_hydra("run " + quote(automatic.string()), dir.dir(), "OMP_NUM_THREADS=1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r,
                  "deep_water: one frequency at a time on 1 thread, OpenBLAS on 1 (256 unknowns per system; "
                  "parallel.frequencies: automatic)");
  r = run_hydra("run " + quote(automatic.string()), dir.dir(), "OMP_NUM_THREADS=3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "deep_water: 3 frequencies at a time, 1 thread each (256 unknowns per system");
  r = run_hydra("run " + quote(dir.write("two.yaml", body + "parallel: {threads: 2}\n").string()), dir.dir(),
                "OMP_NUM_THREADS=1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "deep_water: 2 frequencies at a time, 1 thread each");
  // Never more workers than frequencies.
  r = run_hydra("run " + quote(dir.write("few.yaml", body + "parallel: {threads: 8, frequencies: true}\n").string()),
                dir.dir());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_contains(r, "deep_water: 4 frequencies at a time, 1 thread each");
}

TEST(CliParallelFrequencies, BadValuesGiveOneLineErrorsWithFileLineColumn) {
  const Scratch dir("configs");
  const std::string body = "bodies:\n  - mesh: {generator: hemisphere}\n    fixed: true\n";
  const std::vector<std::tuple<std::string, std::string, std::vector<std::string>>> cases = {
      {"key",
       body + "parallel: {frequncies: true}\n",
       {"key.yaml:4:12", "unknown key 'frequncies'", "did you mean 'frequencies'"}},
      {"scalar", body + "parallel: true\n", {"scalar.yaml:4:11", "parallel: expected a mapping"}},
      {"mode",
       body + "parallel: {frequencies: sometimes}\n",
       {"mode.yaml:4:25", "parallel.frequencies: 'sometimes' is not allowed", "automatic", "true", "false"}},
      {"zero", body + "parallel: {threads: 0}\n", {"zero.yaml:4:21", "parallel.threads: 0 is out of range"}},
      {"word",
       body + "parallel: {threads: many}\n",
       {"word.yaml:4:21",
        "parallel.threads: 'many' is not a number of threads: expected automatic or an integer >= 1"}},
      {"list", body + "parallel: {threads: [2]}\n", {"list.yaml:4:21", "expected a single value"}},
  };
  for (const auto& [name, text, fragments] : cases) {
    SCOPED_TRACE(name);
    const auto r = run_hydra("check " + quote(dir.write(name + ".yaml", text).string()), dir.dir());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(r.output.rfind("hydra: error: ", 0), 0u) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    for (const auto& f : fragments) expect_contains(r, f);
  }
  // Valid values pass the check.
  const auto r = run_hydra(
      "check " +
          quote(dir.write("ok.yaml", body + "parallel: {threads: automatic, frequencies: automatic}\n").string()),
      dir.dir());
  EXPECT_EQ(r.exit_code, 0) << r.output;
}
