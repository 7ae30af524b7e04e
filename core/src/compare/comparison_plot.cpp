#include "compare/comparison_plot.hpp"

#include <cmath>

#include <fmt/format.h>

#include "hydra/dofs.hpp"

namespace hydra::plot {

namespace {

bool rotation(int dof) { return (dof - 1) % 6 >= 3; }

// "heave", or "body 2 heave" past the first body (WAMIT numbering I = 6 (body - 1) + dof).
std::string wamit_dof_name(int dof) {
  const std::string name = hydra::dof_name(dof - 1);
  return dof <= 6 ? name : fmt::format("body {} {}", (dof - 1) / 6 + 1, name);
}

// Symbol with indices and SI unit, as in docs/results.md: "A33 [kg]".
std::string symbol_and_unit(const ComparisonRow& row) {
  const std::string q = row.quantity;
  if (q == "added_mass" || q == "damping") {
    static const char* mass[] = {"kg", "kg m", "kg m^2"};
    const int rotations = rotation(row.i) + rotation(row.j);
    return fmt::format("{}{}{} [{}{}]", q == "added_mass" ? "A" : "B", row.i, row.j, mass[rotations],
                       q == "damping" ? "/s" : "");
  }
  const char* force = rotation(row.i) ? "N m" : "N";
  if (q == "excitation") return fmt::format("|X{}| [{}/m]", row.i, force);
  if (q == "froude_krylov") return fmt::format("|X{} FK| [{}/m]", row.i, force);
  if (q == "diffraction") return fmt::format("|X{} diffraction| [{}/m]", row.i, force);
  if (q == "rao") return fmt::format("|RAO{}| [{}/m]", row.i, rotation(row.i) ? "rad" : "m");
  return fmt::format("F{} [{}/m^2]", row.i, force);  // drift_<method>
}

std::string omega_text(double omega) { return std::isinf(omega) ? "infinity" : fmt::format("{:.4g}", omega); }

// Points on a frequency axis: finite, nonzero omega; moduli of complex values.
Series curve(const std::string& label, const std::vector<double>& omega, const std::vector<std::complex<double>>& value,
             bool complex, Series::Style style) {
  Series s{label, {}, {}, style};
  for (std::size_t k = 0; k < omega.size(); ++k) {
    if (!std::isfinite(omega[k]) || omega[k] == 0.0) continue;
    s.x.push_back(omega[k]);
    s.y.push_back(complex ? std::abs(value[k]) : value[k].real());
  }
  return s;
}

}  // namespace

Plot comparison_plot(const ComparisonRow& row, const ComparisonSeries& series) {
  const bool matrix = row.j > 0;
  const bool headed = row.quantity != "added_mass" && row.quantity != "damping";
  std::string title = matrix ? fmt::format("{}, dofs {}, {} ({}, {})", row.quantity, row.i, row.j,
                                           wamit_dof_name(row.i), wamit_dof_name(row.j))
                             : fmt::format("{}, dof {} ({})", row.quantity, row.i, wamit_dof_name(row.i));
  if (headed) title += fmt::format(", beta = {:g} deg", series.heading_deg);
  const std::string symbol = symbol_and_unit(row);
  title += ": " + symbol;
  title += fmt::format("\nmax difference {:.3g}% of the reference peak", 100.0 * row.max_relative);
  if (row.max_absolute > 0.0) title += fmt::format(" (at omega = {} rad/s)", omega_text(row.omega));  // else: anywhere
  Plot p{title, "omega [rad/s]", symbol, {}, false};
  p.series.push_back(curve("result", series.result_omega, series.result_value, series.complex, Series::Style::line));
  p.series.push_back(
      curve("reference", series.reference_omega, series.reference_value, series.complex, Series::Style::markers));
  return p;
}

std::string comparison_plot_name(const ComparisonRow& row) {
  return row.j > 0 ? fmt::format("{}_{}_{}", row.quantity, row.i, row.j) : fmt::format("{}_{}", row.quantity, row.i);
}

}  // namespace hydra::plot
