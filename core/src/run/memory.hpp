#pragma once
// What the dense matrices of a run hold, and the memory there is: the sizes
// prepare_run refuses a run by (it cannot solve one frequency) and the sweep
// chooses how many frequencies to solve at once by (sweep.hpp).

namespace hydra {

struct Symmetry;

// The size of one frequency's problem: unknowns of its largest system (hull
// and lid panels, per symmetry class) and the bytes it holds while solved
// (solver.cpp: per class S and the potential system, with velocities also
// the source system, N x N complex each at most; linear_solve.hpp: half a
// system more for mixed precision's single copy or GMRES's bases), with a
// quarter more for the right-hand sides and LAPACK's workspace
// (docs/performance.md); and the bytes of the solver's frequency-independent
// Rankine matrices, held for the whole sweep (solver.cpp: per class S, D
// and, with velocities, n . grad S, real).
struct FrequencySize {
  int unknowns = 0;
  double bytes = 0.0;
  double rankine_bytes = 0.0;
};

// For `hull_panels` and `lid_panels` (all bodies) solved about `planes` (the
// solver's: those every body has), with velocities for a drift method or not.
FrequencySize frequency_size(int hull_panels, int lid_panels, const Symmetry& planes, bool velocities);

// Memory that can still be allocated without swapping: MemAvailable, within a
// cgroup (v2) limit when there is one (containers); 0 if unknown.
double available_memory_bytes();

}  // namespace hydra
