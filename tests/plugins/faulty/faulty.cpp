// A drift plugin that fails on purpose, for the tests of runs that lose no
// finished work (tests/cli/test_resume.cpp): at the frequencies it is told it
// returns NaN, throws, or aborts the process; at every frequency it can take
// its time, so that a test can stop a run between two frequencies. Its one
// value (surge, "total") is omega itself, so that the files tell which
// frequencies it saw.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <thread>

#include "hydra/drift/drift_method.hpp"
#include "hydra/error.hpp"

namespace {

class Faulty final : public hydra::DriftMethod {
 public:
  explicit Faulty(const hydra::ParamSet& p)
      : fail_omegas_(p.real_list("fail_omegas")), failure_(p.string("failure")), delay_(p.real("delay")) {}
  bool needs_velocities() const override { return false; }

  std::vector<hydra::DriftValue> compute(const hydra::DriftInput& input, int) const override {
    const double omega = input.solution.omega();
    std::this_thread::sleep_for(std::chrono::duration<double>(delay_));
    for (double f : fail_omegas_)
      if (std::abs(omega - f) <= 1e-9 * f) {
        if (failure_ == "abort") std::abort();
        if (failure_ == "error") throw hydra::Error("the faulty drift plugin fails here as it was told");
        return {hydra::DriftValue{0, 0, "total", std::nan("")}};
      }
    return {hydra::DriftValue{0, 0, "total", omega}};
  }

 private:
  std::vector<double> fail_omegas_;
  std::string failure_;
  double delay_;
};

std::vector<hydra::ParamSpec> params() {
  using hydra::ParamSpec;
  using hydra::ParamType;
  return {
      ParamSpec{"fail_omegas", ParamType::real_list, "rad/s", std::vector<double>{}, 0.0, {}, {}, "where to fail"},
      ParamSpec{"failure",
                ParamType::string,
                "",
                std::string("error"),
                {},
                {},
                {"nan", "error", "abort"},
                "how: a NaN value, a hydra::Error, or std::abort()"},
      ParamSpec{"delay", ParamType::real, "s", 0.0, 0.0, 60.0, {}, "time taken per heading"},
  };
}

}  // namespace

HYDRA_PLUGIN({.name = "faulty",
              .version = "0.1.0",
              .summary = "test fixture: fails at the frequencies it is told (NaN, error or abort)"},
             hydra::entry<Faulty>({}, params()))
