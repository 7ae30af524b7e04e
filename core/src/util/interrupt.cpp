#include "util/interrupt.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>

namespace hydra {

namespace {

std::atomic<int> requested{0};
static_assert(std::atomic<int>::is_always_lock_free, "read and written from a signal handler");

// Only async-signal-safe calls here: an atomic store, signal(), write().
extern "C" void on_interrupt(int signal) {
  requested.store(signal);
  std::signal(signal, SIG_DFL);  // the second one ends the process
  constexpr char message[] =
      "hydra: warning: interrupted: finishing the frequencies being solved, then writing the results; "
      "interrupt again to stop at once (finished frequencies are kept either way)\n";
  [[maybe_unused]] const auto written = ::write(STDERR_FILENO, message, sizeof message - 1);
}

}  // namespace

void catch_interrupts() {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
}

int interrupt_signal() { return requested.load(); }

}  // namespace hydra
