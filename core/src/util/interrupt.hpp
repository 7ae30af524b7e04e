#pragma once
// SIGINT and SIGTERM during a run (hydra run): the first one asks the run to
// stop once the frequencies being solved are finished, so that they are kept
// (checkpoint.hpp) and the outputs are written for every finished frequency;
// the second ends the process at once (the signal's default action), which
// loses nothing either: each finished frequency is already on disk.

namespace hydra {

// Installs the handlers (the command-line app does, before a run; a library
// caller that wants Ctrl-C to end its process at once does not).
void catch_interrupts();

// The signal that asked the run to stop (SIGINT, SIGTERM), 0 if none did.
int interrupt_signal();

}  // namespace hydra
