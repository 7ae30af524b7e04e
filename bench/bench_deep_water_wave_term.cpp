// Benchmark of the deep-water wave term: 10^7 evaluations of F with its gradient for
// several distributions of (X, Y), single thread.  Usage: bench_deep_water_wave_term [n]
// Rates are per core: evaluations divided by the CPU time of the calling thread
// (insensitive to other load on the machine); wall-clock rates are printed alongside.
#include "hydra/greens/deep_water_wave_term.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace dw = hydra::greens::deep_water;

namespace {

struct Sample {
  double X, Y;
};

double thread_cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

struct Rate {
  double cpu, wall;  // evaluations per second
};

// Times `n` calls cycling through `pts` (inputs precomputed so RNG cost is excluded).
template <class Fn>
Rate evaluations_per_second(const std::vector<Sample>& pts, long n, Fn fn) {
  double sink = 0.0;
  const double c0 = thread_cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < n; ++k) sink += fn(pts[static_cast<size_t>(k) % pts.size()]);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = thread_cpu_seconds() - c0;
  if (sink == 42.0) std::puts("");  // keeps the loop alive
  return {n / cpu, n / wall};
}

std::vector<Sample> make(const std::string& kind, size_t m) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<Sample> v(m);
  for (auto& s : v) {
    if (kind == "uniform") {  // the tested domain [0,100] x [0,50]
      s = {100 * u01(rng), 50 * u01(rng)};
    } else if (kind == "near") {  // tabulated region only, rho < 27
      do s = {27 * u01(rng), 27 * u01(rng)};
      while (std::hypot(s.X, s.Y) >= 27);
    } else {  // "log": rho log-uniform in [1e-3, 100], angle uniform (panel-mesh like)
      const double rho = std::pow(10.0, -3 + 5 * u01(rng)), th = std::numbers::pi / 2 * u01(rng);
      s = {rho * std::sin(th), rho * std::cos(th)};
    }
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  const long n = argc > 1 ? std::atol(argv[1]) : 10000000L;
  std::printf("pv_wave_term (F, dF/dX, dF/dY), %ld evaluations per case, 1 thread\n", n);
  for (const char* kind : {"uniform", "log", "near"}) {
    const auto pts = make(kind, 1 << 18);
    const Rate r = evaluations_per_second(pts, n, [](const Sample& s) {
      const auto w = dw::pv_wave_term(s.X, s.Y);
      return w.F + w.dF_dX + w.dF_dY;
    });
    std::printf("  %-8s %6.2f M/s per core (%5.1f ns each)   [wall clock: %6.2f M/s]\n", kind, r.cpu / 1e6, 1e9 / r.cpu,
                r.wall / 1e6);
  }
  const auto pts = make("log", 1 << 18);
  const Rate r = evaluations_per_second(pts, n / 4, [](const Sample& s) {
    const Eigen::Vector3d xi(0.0, 0.0, -0.5 * s.Y), x(s.X, 0.0, -0.5 * s.Y);
    const auto g = dw::green(x, xi, 1.0);
    return g.G.real() + g.grad.x().imag();
  });
  std::printf("green() complex G + gradient incl. 1/r, 1/r' (log): %6.2f M/s per core (%5.1f ns each)\n", r.cpu / 1e6,
              1e9 / r.cpu);
  return 0;
}
