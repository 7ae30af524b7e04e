// No finished work lost (docs/errors.md, "Incomplete runs"): a run killed
// mid-sweep keeps every finished frequency in OUTDIR/checkpoint, and
// `hydra run --resume` solves only the others and writes the files of an
// uninterrupted run byte for byte; SIGINT/SIGTERM stop after the frequencies
// in progress with the finished ones written; a frequency that fails (NaN,
// an error) is named, the others are written, the exit code is 3. The
// `faulty` test plugin (tests/plugins/faulty) takes its time and fails where
// it is told.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cli_support.hpp"
#include "hydra/testing/scratch.hpp"

using hydra::testing::scratch_directory;

namespace fs = std::filesystem;

namespace {

const std::string kFaulty = std::string(HYDRA_TEST_PLUGIN_DIR) + "/faulty";

// The hemisphere of the example over seven frequencies (both limits among
// them), two headings, far_field drift and the Kochin function, plus the
// faulty plugin with `faulty` as its parameters.
std::string config(const std::string& faulty, const std::string& parallel = "{threads: 2, frequencies: false}") {
  return R"(name: resume
bodies:
  - name: hemi
    mesh: {generator: hemisphere, radius: 1.0, panels: 256}
    mass: {mass: 2063.53, cog: [0, 0, -0.375], radii_of_gyration: [0.5093, 0.5093, 0.6325]}
frequencies: {omega: [0, 0.5, 1.0, 1.5, 2.0, 2.5, infinite]}
headings: [0, 90]
drift: [far_field, {plugin: faulty, )" +
         faulty + R"(}]
plugins: {paths: [)" +
         kFaulty + R"(]}
outputs: {directory: out, formats: [csv, json], kochin_directions: 12}
parallel: )" +
         parallel + "\n";
}

fs::path fresh(const std::string& name) {
  const fs::path dir = scratch_directory("hydra_resume") / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path write(const fs::path& dir, const std::string& text) {
  std::ofstream(dir / "run.yaml") << text;
  return dir / "run.yaml";
}

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t records(const fs::path& out) {
  const fs::path dir = out / "checkpoint" / "deep_water";
  if (!fs::exists(dir)) return 0;
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".json";
  return n;
}

// `hydra run CONFIG` in the background, its output to DIR/log.
pid_t start(const fs::path& dir) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string command =
        "cd " + quote(dir.string()) + " && exec " + quote(HYDRA_EXE) + " run run.yaml > log 2>&1";
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Waits until `n` frequencies are in the checkpoint (at most 60 s).
void wait_for_records(const fs::path& out, std::size_t n) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (records(out) < n && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_GE(records(out), n);
}

int wait_status(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

// The data files of a finished run (metadata.json holds times and dates).
std::vector<std::string> data_files(const fs::path& out) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(out))
    if (e.is_regular_file() && e.path().filename() != "metadata.json") files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

void expect_identical_files(const fs::path& expected, const fs::path& actual) {
  const auto files = data_files(expected);
  EXPECT_EQ(files.size(), 18u);  // 9 tables in csv and json
  EXPECT_EQ(data_files(actual), files);
  for (const auto& f : files) EXPECT_TRUE(read(expected / f) == read(actual / f)) << f << " differs";
}

// The reference: the same inputs run in one go.
const fs::path& uninterrupted() {
  static const fs::path dir = [] {
    const fs::path d = fresh("uninterrupted");
    const Result r = run_hydra("run " + quote(write(d, config("delay: 0.05")).string()), d);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d;
  }();
  return dir;
}

std::size_t progress_lines(const std::string& log) {
  std::size_t n = 0;
  for (std::size_t at = log.find("] deep_water"); at != std::string::npos; at = log.find("] deep_water", at + 1)) ++n;
  return n;
}

std::string last_line(const std::string& log) {
  const auto end = log.find_last_not_of('\n');
  return log.substr(log.rfind('\n', end) + 1, end - log.rfind('\n', end));
}

}  // namespace

// SIGKILL (as a crash or the machine's end would) after three frequencies, in
// a serial and a concurrent sweep: the checkpoint keeps them, --resume solves
// the other four (or fewer) only, and every data file is byte for byte the
// uninterrupted run's.
TEST(Resume, KilledRunResumesToTheUninterruptedFiles) {
  for (const std::string parallel : {"{threads: 2, frequencies: false}", "{threads: 2, frequencies: true}"}) {
    SCOPED_TRACE(parallel);
    const fs::path dir = fresh("killed");
    write(dir, config("delay: 0.05", parallel));
    const pid_t pid = start(dir);
    wait_for_records(dir / "out", 3);
    kill(pid, SIGKILL);
    const int status = wait_status(pid);
    ASSERT_TRUE(WIFSIGNALED(status));
    const std::size_t kept = records(dir / "out");
    ASSERT_LT(kept, 7u) << "the run finished before it was killed: nothing tested";
    const Result r = run_hydra("run run.yaml --resume", dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    expect_contains(r, "resuming from out/checkpoint: " + std::to_string(kept) + " finished frequencies read");
    EXPECT_EQ(progress_lines(r.output), 7 - kept) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out" / "checkpoint"));  // complete: deleted
    EXPECT_FALSE(fs::exists(dir / "out" / ".hydra-writing"));
    expect_identical_files(uninterrupted() / "out", dir / "out");
  }
}

// The first SIGINT (SIGTERM) lets the frequency in progress finish, writes
// the outputs of the finished ones and exits 130 (143) with one line saying
// how to resume; --resume then completes the uninterrupted files.
TEST(Resume, InterruptedRunWritesTheFinishedFrequenciesAndExits128PlusTheSignal) {
  for (const int signal : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(signal);
    const fs::path dir = fresh("interrupted");
    write(dir, config("delay: 0.1"));
    const pid_t pid = start(dir);
    wait_for_records(dir / "out", 2);
    kill(pid, signal);
    const int status = wait_status(pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 128 + signal);
    const std::string log = read(dir / "log");
    const std::size_t kept = records(dir / "out");
    EXPECT_LT(kept, 7u);
    const std::string name = signal == SIGINT ? "SIGINT" : "SIGTERM";
    EXPECT_EQ(last_line(log), "hydra: error: interrupted by " + name + ": out holds the " + std::to_string(kept) +
                                  " of 7 frequencies finished; `hydra run run.yaml --resume` solves the others")
        << log;
    // The written tables hold exactly the finished frequencies.
    std::set<std::string> omegas;
    std::ifstream in(dir / "out" / "damping.csv");
    std::string line;
    std::getline(in, line);
    for (; std::getline(in, line);)
      omegas.insert(line.substr(line.find(',') + 1, line.find(',', line.find(',') + 1) - line.find(',') - 1));
    EXPECT_EQ(omegas.size(), kept) << read(dir / "out" / "damping.csv").substr(0, 300);
    const Result r = run_hydra("run run.yaml --resume", dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(progress_lines(r.output), 7 - kept);
    expect_identical_files(uninterrupted() / "out", dir / "out");
  }
}

// A frequency whose results are NaN, or that throws, is named with its
// frequency; the other six are written; exit 3. --resume tries only it again.
TEST(Resume, FailedFrequencyIsNamedAndTheOthersWritten) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"nan", "faulty: the mean drift (total of body 0, heading 0 deg) is not finite (NaN or infinity)"},
      {"error", "the faulty drift plugin fails here as it was told"}};
  for (const auto& [failure, why] : cases) {
    SCOPED_TRACE(failure);
    const fs::path dir = fresh("failed");
    write(dir, config("fail_omegas: [1.5], failure: " + failure));
    const Result r = run_hydra("run run.yaml", dir);
    EXPECT_EQ(r.exit_code, 3) << r.output;
    expect_contains(r, "hydra: error: [4/7] deep_water at omega = 1.5 rad/s (frequency 4 of 7): " + why);
    EXPECT_EQ(last_line(r.output),
              "hydra: error: 1 of 7 frequencies failed (logged above); out holds the other 6; fix "
              "the cause, then `hydra run run.yaml --resume` solves only the failed ones");
    EXPECT_EQ(records(dir / "out"), 6u);
    const std::string damping = read(dir / "out" / "damping.csv");
    EXPECT_EQ(damping.find(",1.5,"), std::string::npos);
    EXPECT_NE(damping.find(",2.5,"), std::string::npos);
    const Result again = run_hydra("run run.yaml --resume", dir);
    EXPECT_EQ(again.exit_code, 3);
    EXPECT_EQ(progress_lines(again.output), 1u) << again.output;
  }
}

// A crash (abort) in one frequency ends the process, but every frequency
// finished before it is in the checkpoint as a complete JSON record.
TEST(Resume, CrashInOneFrequencyKeepsTheFinishedOnes) {
  const fs::path dir = fresh("crash");
  write(dir, config("fail_omegas: [1.5], failure: abort"));
  const int status = wait_status(start(dir));
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGABRT);
  EXPECT_EQ(records(dir / "out"), 3u);  // 0, 0.5, 1 (serial sweep)
  for (const char* f : {"omega_0.json", "omega_0.5.json", "omega_1.json"}) {
    const std::string text = read(dir / "out" / "checkpoint" / "deep_water" / f);
    EXPECT_EQ(text.rfind("{\n \"added_mass\"", 0), 0u) << f;
    EXPECT_EQ(text.back(), '\n') << f;
  }
  // The processor the records were solved on (resumed elsewhere with a warning: docs/config.md).
  EXPECT_NE(read(dir / "out" / "checkpoint" / "run.json").find("\"processor\": {\n  \"kernels\": \"x86-64"),
            std::string::npos);
}

// What --resume refuses, and what it allows: a checkpoint is never
// overwritten by a run without --resume, one of other inputs is refused
// naming the part that differs, and added frequencies are solved alone.
TEST(Resume, RefusesOtherInputsAndSolvesAddedFrequencies) {
  const fs::path dir = fresh("refuse");
  write(dir, config("fail_omegas: [1.5], failure: error"));
  ASSERT_EQ(run_hydra("run run.yaml", dir).exit_code, 3);
  const Result again = run_hydra("run run.yaml", dir);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_EQ(last_line(again.output),
            "hydra: error: out/checkpoint/run.json: an unfinished run left 6 finished frequencies here; continue it "
            "with `hydra run CONFIG --resume`, or delete out/checkpoint to start over");
  const Result other = run_hydra("run run.yaml --resume --set headings=[0,45]", dir);
  EXPECT_EQ(other.exit_code, 2);
  expect_contains(other,
                  "out/checkpoint/run.json: the checkpoint was written for other inputs: 'headings_deg' "
                  "differs from the config's");
  // The same inputs with 1.5 rad/s left out and 3 rad/s added: only 3 is solved.
  const Result added = run_hydra("run run.yaml --resume --set frequencies.omega=[0,0.5,1.0,2.0,2.5,3.0,infinite]", dir);
  EXPECT_EQ(added.exit_code, 0) << added.output;
  EXPECT_EQ(progress_lines(added.output), 1u) << added.output;
  expect_contains(added, "omega = 3 rad/s");
  EXPECT_FALSE(fs::exists(dir / "out" / "checkpoint"));
}
