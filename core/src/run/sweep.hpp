#pragma once
// The frequency sweep of one Green function: each pending frequency solved,
// post-processed and saved to the checkpoint, one at a time on all threads
// or several at once, one thread each (docs/performance.md, "Frequencies in
// parallel"); a frequency that fails at run time is logged and left out.

#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "bem/solver.hpp"
#include "config/config.hpp"
#include "run/checkpoint.hpp"
#include "run/memory.hpp"
#include "run/postprocess.hpp"

namespace hydra {

// How many frequencies a sweep solves at once, each on one thread (1: one at
// a time on all `threads`), for `mode` (config `parallel.frequencies`):
// automatic chooses several when the largest linear system has at most
// kConcurrentMaxUnknowns unknowns, where they were measured faster (above,
// a threaded LU is as good and the memory doubles); never more than
// `threads`, than `frequencies`, or than fit in kConcurrentMemoryFraction of
// `available_bytes` at `bytes_per_frequency` each (docs/performance.md,
// "Frequencies in parallel").
inline constexpr int kConcurrentMaxUnknowns = 1500;
inline constexpr double kConcurrentMemoryFraction = 0.5;
int concurrent_frequencies(ConcurrentFrequencies mode, int threads, std::size_t frequencies, int unknowns,
                           double bytes_per_frequency, double available_bytes);

// The run's threads: the config's, else OpenMP's default (OMP_NUM_THREADS,
// else the cores this process may run on).
int run_threads(const ParallelConfig& parallel);

// OpenMP's thread count (of the calling thread, which starts the parallel
// regions) and OpenBLAS's (process-wide), set for a scope and restored after.
class ThreadCounts {
 public:
  ThreadCounts(int openmp, int openblas);
  ~ThreadCounts();
  ThreadCounts(const ThreadCounts&) = delete;
  ThreadCounts& operator=(const ThreadCounts&) = delete;

 private:
  int openmp_, openblas_;
};

// A frequency of the config the sweep solves: its value and its place in
// config.omegas (for the messages).
struct PendingFrequency {
  double omega = 0.0;
  std::size_t index = 0, count = 0;
};

// The "[i/n]" progress lines, numbered in the order frequencies finish (one
// line at a time when several run at once), and the frequencies that failed.
class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total) {}
  void finished(const std::string& green, double omega, const SolveTimings& t);
  void failed(const std::string& green, const PendingFrequency& f, const std::string& why);
  std::vector<RunMetadata::FrequencyFailure> failures() const;

 private:
  mutable std::mutex mutex_;
  std::size_t done_ = 0, total_;
  std::vector<RunMetadata::FrequencyFailure> failures_;
};

// Everything the frequencies of one Green function share, read-only (but for
// the checkpoint, which takes concurrent saves): several frequencies may be
// solved from it at once.
struct Sweep {
  const FirstOrderSolver& solver;
  const std::vector<double>& headings;  // rad
  const Postprocessing& post;
  Checkpoint& checkpoint;
};

// The records of `pending` in its order: nullopt for a frequency that failed
// or was not started (the run was interrupted).
using SweepRecords = std::vector<std::optional<FrequencyRecord>>;

// Solves `pending`, `threads` the run's: with the workers chosen for all of
// the config's `frequencies` (not only those left: a resumed sweep runs as
// the uninterrupted one did), logged with why. An InputError found at a
// frequency (the config's, the same at every frequency) ends the run, the
// lowest such frequency named.
SweepRecords sweep(const Sweep& s, const std::vector<PendingFrequency>& pending, const ParallelConfig& parallel,
                   std::size_t frequencies, int threads, const FrequencySize& size, Progress& progress);

}  // namespace hydra
