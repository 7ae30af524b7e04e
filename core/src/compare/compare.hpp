#pragma once
// Comparison of one run's results with a reference (another code's, read back
// by an I/O plugin): `hydra compare` (docs/results.md).

#include <complex>
#include <string>
#include <vector>

#include "hydra/results.hpp"

namespace hydra {

// For one quantity and dof (or matrix entry), the largest difference between
// result and reference over the matched frequencies (and headings), relative
// to the reference's peak magnitude for that quantity and dof over ALL its
// frequencies and headings (a run of a few frequencies is judged on the
// scale of the full sweep). Dofs are
// numbered as WAMIT's I = 6 (body - 1) + dof, 1-based; j = 0 for a vector.
struct ComparisonRow {
  std::string quantity;  // added_mass, damping, excitation, froude_krylov, diffraction, rao,
                         // drift_<method>, restoring
  int i = 0, j = 0;
  int points = 0;               // values compared
  double max_absolute = 0.0;    // SI
  double reference_peak = 0.0;  // largest reference magnitude over all its frequencies and headings
  double max_relative = 0.0;    // max_absolute / reference_peak
  double omega = 0.0;           // where the largest difference is (rad/s; 0 and infinity: the limits)
  double heading_deg = 0.0;     // idem (0 for quantities without heading)
};

struct ComparisonOptions {
  double omega_tolerance = 1e-4;  // relative: periods are printed with 6-7 significant digits
  double heading_tolerance_deg = 1e-3;
  // An entry (i, j) or dof is compared when its reference peak is above this
  // fraction of the largest reference peak of the same quantity and kind:
  // matrices by units (A11 against A33, A15 against A35, ...; off-diagonal
  // entries against sqrt(peak_ii peak_jj) when both are nonzero), vectors as
  // horizontal forces, vertical force and moments. Below: round-off or zero
  // by symmetry.
  double significance = 1e-3;
};

// Frequencies are matched by omega (each reference frequency with a result
// frequency within omega_tolerance, the limits 0 and infinity with
// themselves), headings within heading_tolerance_deg (modulo 360). The first
// Green function of each side is used. Throws InputError when both sides have
// frequencies and none matches.
std::vector<ComparisonRow> compare_results(const RunResults& result, const RunResults& reference,
                                           const ComparisonOptions& options = {});

// The curves behind one row (plots of `hydra compare --plots`, reports):
// result and reference against omega, ordered by omega, limiting frequencies
// (0, infinity) included. The result only at the frequencies matched with
// the reference's, the reference at all of its frequencies. Complex
// quantities and drift at the row's heading (where its largest difference
// is); real ones (matrices, drift) with zero imaginary parts. Empty for
// restoring (no frequency). Same matching as compare_results.
struct ComparisonSeries {
  std::string quantity;
  int i = 0, j = 0;
  bool complex = false;      // excitation, froude_krylov, diffraction, rao: plotted by modulus
  double heading_deg = 0.0;  // of the values (0 for added mass and damping)
  std::vector<double> result_omega, reference_omega;
  std::vector<std::complex<double>> result_value, reference_value;
};
ComparisonSeries comparison_series(const RunResults& result, const RunResults& reference, const ComparisonRow& row,
                                   const ComparisonOptions& options = {});

// `results` without its wave frequencies above `max_omega` (frequencies and
// drift; the limits omega = 0 and infinity stay: they have no wavelength to
// resolve). hydra compare --max-omega applies it to both sides.
RunResults up_to_omega(RunResults results, double max_omega);

// comparison.csv: the rows as a table (columns in docs/results.md).
Table comparison_table(const std::vector<ComparisonRow>& rows);

}  // namespace hydra
