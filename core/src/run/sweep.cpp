#include "run/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <thread>

#include <fmt/format.h>
#include <omp.h>
#include <spdlog/spdlog.h>

#include "bem/first_order_internal.hpp"
#include "hydra/error.hpp"
#include "util/interrupt.hpp"

// OpenBLAS's thread count is process-wide (not per calling thread).
extern "C" {
void openblas_set_num_threads(int threads);
int openblas_get_num_threads(void);
}

namespace hydra {

int concurrent_frequencies(ConcurrentFrequencies mode, int threads, std::size_t frequencies, int unknowns,
                           double bytes_per_frequency, double available_bytes) {
  if (mode == ConcurrentFrequencies::no) return 1;
  if (mode == ConcurrentFrequencies::automatic && unknowns > kConcurrentMaxUnknowns) return 1;
  const double fit = std::floor(kConcurrentMemoryFraction * available_bytes / std::max(bytes_per_frequency, 1.0));
  const double workers = std::min({static_cast<double>(threads), static_cast<double>(frequencies), fit});
  return std::max(1, static_cast<int>(workers));
}

int run_threads(const ParallelConfig& parallel) {
  return parallel.threads > 0 ? parallel.threads : omp_get_max_threads();
}

ThreadCounts::ThreadCounts(int openmp, int openblas)
    : openmp_(omp_get_max_threads()), openblas_(openblas_get_num_threads()) {
  omp_set_num_threads(openmp);
  openblas_set_num_threads(openblas);
}

ThreadCounts::~ThreadCounts() {
  omp_set_num_threads(openmp_);
  openblas_set_num_threads(openblas_);
}

namespace {

std::string frequency_name(const std::string& green, const PendingFrequency& f) {
  return fmt::format("{} at omega = {:.6g} rad/s (frequency {} of {})", green, f.omega, f.index + 1, f.count);
}

}  // namespace

void Progress::finished(const std::string& green, double omega, const SolveTimings& t) {
  const std::lock_guard<std::mutex> lock(mutex_);
  spdlog::info("[{}/{}] {} omega = {:.5g} rad/s: assembly {:.2f} s, {} {:.2f} s, solve {:.2f} s", ++done_, total_,
               green, omega, t.assembly, describe(t.linear_solves), t.factorization, t.solve);
}

void Progress::failed(const std::string& green, const PendingFrequency& f, const std::string& why) {
  const std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  spdlog::error("[{}/{}] {}: {}; the other frequencies go on", done_, total_, frequency_name(green, f), why);
  failures_.push_back({green, f.omega, why});
}

std::vector<RunMetadata::FrequencyFailure> Progress::failures() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return failures_;
}

namespace {

struct FrequencyOutcome {
  FrequencyRecord record;
  SolveTimings timings;
};

FrequencyOutcome solve_frequency(const Sweep& s, double omega) {
  const FirstOrderSolution solution = s.solver.solve(omega, s.headings);
  const SolveTimings& t = FirstOrderAccess::timings(solution);
  return {postprocess(solution, s.post, {s.post.green, omega, t.assembly, t.factorization, t.solve}), t};
}

// Rethrows the InputError being handled with its frequency named, so that it
// reads the same whichever way the frequencies were run.
[[noreturn]] void rethrow_at_frequency(const std::string& green, const PendingFrequency& f) {
  try {
    throw;
  } catch (const InputError& e) {
    std::string what = e.what();
    const std::string where = e.where().str() + ": ";
    if (!e.where().empty() && what.rfind(where, 0) == 0) what.erase(0, where.size());
    throw InputError(e.where(), frequency_name(green, f) + ": " + what);
  }
}

// One frequency, solved and saved to the checkpoint; nullopt if it failed at
// run time (logged, the sweep goes on). An InputError is the config's, the
// same at every frequency: it ends the run.
std::optional<FrequencyRecord> attempt(const Sweep& s, const PendingFrequency& f, Progress& progress) {
  try {
    FrequencyOutcome o = solve_frequency(s, f.omega);
    s.checkpoint.save(o.record);
    progress.finished(s.post.green, f.omega, o.timings);
    return std::move(o.record);
  } catch (const InputError&) {
    rethrow_at_frequency(s.post.green, f);
  } catch (const std::exception& e) {  // Error, std::bad_alloc, a plugin's own
    progress.failed(s.post.green, f, e.what());
  }
  return std::nullopt;
}

SweepRecords sweep_serially(const Sweep& s, const std::vector<PendingFrequency>& pending, Progress& progress) {
  SweepRecords out(pending.size());
  for (std::size_t i = 0; i < pending.size() && !interrupt_signal(); ++i) out[i] = attempt(s, pending[i], progress);
  return out;
}

// `workers` threads each solve whole frequencies on one thread: OpenMP set
// to one thread in each worker, OpenBLAS to one for the process while they
// run (several threads calling a one-thread OpenBLAS is its documented use in
// multithreaded programs). Frequencies are handed out in increasing order, so
// when one gives an InputError every lower one has started: those finish, no
// new one starts, and the lowest is rethrown, the error the serial sweep gives.
SweepRecords sweep_concurrently(const Sweep& s, const std::vector<PendingFrequency>& pending, int workers,
                                Progress& progress) {
  const std::size_t n = pending.size();
  SweepRecords out(n);
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  auto work = [&] {
    omp_set_num_threads(1);
    for (std::size_t i = next++; i < n && !stop && !interrupt_signal(); i = next++) {
      try {
        out[i] = attempt(s, pending[i], progress);
      } catch (...) {
        errors[i] = std::current_exception();
        stop = true;
      }
    }
  };
  {
    const ThreadCounts one_blas_thread(omp_get_max_threads(), 1);  // this thread's OpenMP count unchanged
    std::vector<std::jthread> pool;
    for (int w = 0; w < workers; ++w) pool.emplace_back(work);
  }  // joined
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return out;
}

// OpenBLAS's threads in a serial sweep. Its products and LU round
// differently on several threads than on one (they split the work
// differently), while everything else gives the same bits on any number of
// threads (docs/performance.md); so up to the size where frequencies run
// concurrently by default (one OpenBLAS thread each), the serial sweep's
// OpenBLAS runs on one thread too, and the results depend neither on the
// mode nor on the thread count.
int serial_blas_threads(int threads, int unknowns) { return unknowns <= kConcurrentMaxUnknowns ? 1 : threads; }

std::string frequencies_mode_name(ConcurrentFrequencies mode) {
  return mode == ConcurrentFrequencies::automatic ? "automatic" : mode == ConcurrentFrequencies::yes ? "true" : "false";
}

void log_concurrency(const std::string& green, int workers, int threads, std::size_t frequencies,
                     const FrequencySize& size, ConcurrentFrequencies mode, double available) {
  if (workers > 1) {
    spdlog::info(
        "{}: {} frequencies at a time, 1 thread each ({} unknowns per system, {:.0f} MB each of {:.0f} MB "
        "available; parallel.frequencies: {})",
        green, workers, size.unknowns, size.bytes / 1e6, available / 1e6, frequencies_mode_name(mode));
    return;
  }
  spdlog::info(
      "{}: one frequency at a time on {} thread{}, OpenBLAS on {} ({} unknowns per system; parallel.frequencies: "
      "{})",
      green, threads, threads == 1 ? "" : "s", serial_blas_threads(threads, size.unknowns), size.unknowns,
      frequencies_mode_name(mode));
  if (mode == ConcurrentFrequencies::yes && threads > 1 && frequencies > 1)
    spdlog::warn(
        "{}: parallel.frequencies is true, but {} MB per frequency leave room for only one in {:.0f}% of "
        "the {:.0f} MB available",
        green, size.bytes / 1e6, 100 * kConcurrentMemoryFraction, available / 1e6);
}

}  // namespace

SweepRecords sweep(const Sweep& s, const std::vector<PendingFrequency>& pending, const ParallelConfig& parallel,
                   std::size_t frequencies, int threads, const FrequencySize& size, Progress& progress) {
  const double available = available_memory_bytes();
  const int workers =
      concurrent_frequencies(parallel.frequencies, threads, frequencies, size.unknowns, size.bytes, available);
  log_concurrency(s.post.green, workers, threads, frequencies, size, parallel.frequencies, available);
  const ThreadCounts blas(threads, serial_blas_threads(threads, size.unknowns));
  return workers > 1 ? sweep_concurrently(s, pending, std::min(workers, static_cast<int>(pending.size())), progress)
                     : sweep_serially(s, pending, progress);
}

}  // namespace hydra
