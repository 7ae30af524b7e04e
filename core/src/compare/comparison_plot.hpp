#pragma once
// The plot of one row of `hydra compare` (docs/results.md, "hydra compare"):
// result and reference against omega, for --plots and reports.

#include <string>

#include "compare/compare.hpp"
#include "hydra/plot/svg_plot.hpp"

namespace hydra::plot {

// Result as a solid line, reference as markers, against omega [rad/s]
// (without the limiting frequencies 0 and infinity, which have no place on
// a frequency axis); complex quantities by modulus. The title names the
// quantity, dof(s), the heading where there is one, the symbol and SI unit
// (also the y label), and the row's max_relative in % of the reference peak.
Plot comparison_plot(const ComparisonRow& row, const ComparisonSeries& series);

// The file stem: <quantity>_<i>[_<j>] (added_mass_3_3, excitation_1).
std::string comparison_plot_name(const ComparisonRow& row);

}  // namespace hydra::plot
