#include "hydra/results.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstring>
#include <map>
#include <numbers>
#include <tuple>

#include <fmt/format.h>

#include "hydra/dofs.hpp"

namespace hydra {

namespace {

// hydrostatics.csv: body,quantity,value (SI units; docs/config.md lists the quantities).
Table hydrostatics_table(const RunResults& results) {
  Table t{"hydrostatics", {"body", "quantity", "value"}, {}};
  for (const auto& b : results.bodies) {
    const Hydrostatics& h = b.hydrostatics;
    auto add = [&](const std::string& q, double v) { t.rows.push_back({b.name, q, v}); };
    add("volume", h.volume);
    add("volume_x", h.volume_estimates.x());
    add("volume_y", h.volume_estimates.y());
    add("volume_z", h.volume_estimates.z());
    add("cob_x", h.cob.x());
    add("cob_y", h.cob.y());
    add("cob_z", h.cob.z());
    add("waterplane_area", h.waterplane_area);
    add("cof_x", h.waterplane_centroid.x());
    add("cof_y", h.waterplane_centroid.y());
    add("reference_x", h.reference_point.x());
    add("reference_y", h.reference_point.y());
    add("reference_z", h.reference_point.z());
    add("mass", h.mass);
    for (auto [i, j] : {std::pair{3, 3}, {3, 4}, {3, 5}, {4, 4}, {4, 5}, {4, 6}, {5, 5}, {5, 6}})
      add(fmt::format("C{}{}", i, j), h.restoring(i - 1, j - 1));
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) add(fmt::format("M{}{}", i + 1, j + 1), h.mass_matrix(i, j));
  }
  return t;
}

// added_mass.csv / damping.csv: green,omega,body_i,dof_i,body_j,dof_j,value.
Table coefficient_table(const RunResults& results, const std::string& name, Eigen::MatrixXd FrequencyResults::*matrix) {
  Table t{name, {"green", "omega", "body_i", "dof_i", "body_j", "dof_j", "value"}, {}};
  for (const auto& f : results.frequencies) {
    const Eigen::MatrixXd& m = f.*matrix;
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      for (Eigen::Index j = 0; j < m.cols(); ++j)
        t.rows.push_back({f.green, f.omega, results.bodies[i / 6].name, dof_name(i % 6), results.bodies[j / 6].name,
                          dof_name(j % 6), m(i, j)});
  }
  return t;
}

std::vector<Cell> complex_cells(std::complex<double> z) {
  return {z.real(), z.imag(), std::abs(z), std::arg(z) * 180.0 / std::numbers::pi};
}

// excitation.csv: green,omega,heading_deg,body,dof,component,re,im,abs,phase_deg.
Table excitation_table(const RunResults& results) {
  Table t{
      "excitation", {"green", "omega", "heading_deg", "body", "dof", "component", "re", "im", "abs", "phase_deg"}, {}};
  const std::pair<const char*, Eigen::MatrixXcd FrequencyResults::*> parts[] = {
      {"froude_krylov", &FrequencyResults::froude_krylov},
      {"diffraction", &FrequencyResults::diffraction},
      {"total", &FrequencyResults::excitation}};
  for (const auto& f : results.frequencies)
    for (Eigen::Index h = 0; h < f.excitation.cols(); ++h)
      for (Eigen::Index i = 0; i < f.excitation.rows(); ++i)
        for (const auto& [component, member] : parts) {
          std::vector<Cell> row = {f.green,
                                   f.omega,
                                   results.headings_deg[h],
                                   results.bodies[i / 6].name,
                                   dof_name(i % 6),
                                   std::string(component)};
          for (auto& c : complex_cells((f.*member)(i, h))) row.push_back(c);
          t.rows.push_back(std::move(row));
        }
  return t;
}

// rao.csv: green,omega,heading_deg,body,dof,re,im,abs,phase_deg (rotations in rad/m).
Table rao_table(const RunResults& results) {
  Table t{"rao", {"green", "omega", "heading_deg", "body", "dof", "re", "im", "abs", "phase_deg"}, {}};
  for (const auto& f : results.frequencies)
    for (Eigen::Index h = 0; h < f.rao.cols(); ++h)
      for (Eigen::Index i = 0; i < f.rao.rows(); ++i) {
        std::vector<Cell> row = {f.green, f.omega, results.headings_deg[h], results.bodies[i / 6].name,
                                 dof_name(i % 6)};
        for (auto& c : complex_cells(f.rao(i, h))) row.push_back(c);
        t.rows.push_back(std::move(row));
      }
  return t;
}

// kochin.csv: green,omega,heading_deg,theta_deg,re,im.
Table kochin_table(const RunResults& results) {
  Table t{"kochin", {"green", "omega", "heading_deg", "theta_deg", "re", "im"}, {}};
  for (const auto& f : results.frequencies)
    for (Eigen::Index h = 0; h < f.kochin.cols(); ++h)
      for (Eigen::Index d = 0; d < f.kochin.rows(); ++d)
        t.rows.push_back({f.green, f.omega, results.headings_deg[h], 360.0 * d / f.kochin.rows(), f.kochin(d, h).real(),
                          f.kochin(d, h).imag()});
  return t;
}

// drift.csv: green,method,omega,heading_deg,body,dof,value (totals);
// drift_terms.csv: green,omega,heading_deg,body,dof,term,value (breakdowns).
Table drift_table(const RunResults& results) {
  Table t{"drift", {"green", "method", "omega", "heading_deg", "body", "dof", "value"}, {}};
  for (const auto& d : results.drift)
    if (d.term == "total")
      t.rows.push_back(
          {d.green, d.method, d.omega, d.heading_deg, results.bodies[d.body].name, dof_name(d.dof), d.value});
  return t;
}

Table drift_terms_table(const RunResults& results) {
  Table t{"drift_terms", {"green", "omega", "heading_deg", "body", "dof", "term", "value"}, {}};
  for (const auto& d : results.drift)
    if (d.term != "total")
      t.rows.push_back(
          {d.green, d.omega, d.heading_deg, results.bodies[d.body].name, dof_name(d.dof), d.term, d.value});
  return t;
}

Table drift_comparison_table(const RunResults& results) {
  Table t{"drift_comparison",
          {"green", "body", "dof", "method_a", "method_b", "max_absolute_difference", "max_relative_difference"},
          {}};
  for (const auto& c : compare_drift(results))
    t.rows.push_back({c.green, results.bodies[c.body].name, dof_name(c.dof), c.method_a, c.method_b, c.max_absolute,
                      c.max_relative});
  return t;
}

}  // namespace

std::vector<DriftComparison> compare_drift(const RunResults& results) {
  // (green, body, dof, method) -> values keyed by (omega, heading).
  using Key = std::tuple<std::string, int, int>;
  std::map<Key, std::map<std::string, std::map<std::pair<double, double>, double>>> by_dof;
  for (const auto& d : results.drift)
    if (d.term == "total") by_dof[{d.green, d.body, d.dof}][d.method][{d.omega, d.heading_deg}] = d.value;
  // Largest magnitude per (green, body, forces | moments): a dof whose values
  // are round-off next to it (zero by symmetry) has no meaningful relative difference.
  std::map<std::tuple<std::string, int, bool>, double> scale;
  for (const auto& d : results.drift)
    if (d.term == "total") {
      double& s = scale[{d.green, d.body, d.dof >= 3}];
      s = std::max(s, std::abs(d.value));
    }
  std::vector<DriftComparison> out;
  for (const auto& [key, methods] : by_dof)
    for (auto a = methods.begin(); a != methods.end(); ++a)
      for (auto b = std::next(a); b != methods.end(); ++b) {
        DriftComparison c{std::get<0>(key), std::get<1>(key), std::get<2>(key), a->first, b->first, 0.0, 0.0};
        double peak = 0.0;
        for (const auto& [at, va] : a->second) {
          const auto it = b->second.find(at);
          if (it == b->second.end()) continue;
          c.max_absolute = std::max(c.max_absolute, std::abs(va - it->second));
          peak = std::max({peak, std::abs(va), std::abs(it->second)});
        }
        // Round-off of a sum of large terms (e.g. the yaw moment of an axisymmetric body) reaches ~1e-8.
        const double floor = 1e-6 * scale[{c.green, c.body, c.dof >= 3}];
        c.max_relative = peak > floor ? c.max_absolute / peak : 0.0;
        out.push_back(c);
      }
  return out;
}

namespace {

// Values of one quantity-dof at one frequency, for the comparison: the
// diagonal term of a 6B x 6B matrix, or every heading of a 6B x H one.
std::vector<std::complex<double>> comparable_values(const FrequencyResults& f, const std::string& quantity, int row) {
  if (quantity == "added_mass") return {f.added_mass(row, row)};
  if (quantity == "damping") return {f.damping(row, row)};
  const Eigen::MatrixXcd& m = quantity == "excitation" ? f.excitation : f.rao;
  std::vector<std::complex<double>> v;
  for (Eigen::Index h = 0; h < m.cols(); ++h) v.push_back(m(row, h));
  return v;
}

Table green_comparison_table(const RunResults& results) {
  Table t{"green_comparison",
          {"quantity", "body", "dof", "green_a", "green_b", "max_absolute_difference", "max_relative_difference"},
          {}};
  for (const auto& c : compare_greens(results))
    t.rows.push_back({c.quantity, results.bodies[c.body].name, dof_name(c.dof), c.green_a, c.green_b, c.max_absolute,
                      c.max_relative});
  return t;
}

}  // namespace

std::vector<GreenComparison> compare_greens(const RunResults& results) {
  std::map<std::string, std::map<double, const FrequencyResults*>> by_green;  // green -> omega -> results
  for (const auto& f : results.frequencies) by_green[f.green][f.omega] = &f;
  std::vector<GreenComparison> out;
  if (by_green.size() < 2) return out;
  const int rows = 6 * static_cast<int>(results.bodies.size());
  for (const char* quantity : {"added_mass", "damping", "excitation", "rao"})
    for (auto a = by_green.begin(); a != by_green.end(); ++a)
      for (auto b = std::next(a); b != by_green.end(); ++b) {
        std::vector<GreenComparison> dofs;
        double largest = 0.0;  // over every dof: the round-off floor
        std::vector<double> peaks(static_cast<std::size_t>(rows), 0.0);
        for (int r = 0; r < rows; ++r) {
          GreenComparison c{quantity, r / 6, r % 6, a->first, b->first, 0.0, 0.0};
          for (const auto& [omega, fa] : a->second) {
            const auto it = b->second.find(omega);
            if (it == b->second.end() || fa->added_mass.rows() != rows) continue;
            const auto va = comparable_values(*fa, quantity, r), vb = comparable_values(*it->second, quantity, r);
            for (std::size_t k = 0; k < std::min(va.size(), vb.size()); ++k) {
              c.max_absolute = std::max(c.max_absolute, std::abs(va[k] - vb[k]));
              peaks[r] = std::max({peaks[r], std::abs(va[k]), std::abs(vb[k])});
            }
          }
          largest = std::max(largest, peaks[r]);
          dofs.push_back(c);
        }
        for (int r = 0; r < rows; ++r) {
          auto& c = dofs[static_cast<std::size_t>(r)];
          c.max_relative = peaks[r] > 1e-9 * largest ? c.max_absolute / peaks[r] : 0.0;
          out.push_back(c);
        }
      }
  return out;
}

std::vector<Table> tidy_tables(const RunResults& results) {
  std::vector<Table> tables = {hydrostatics_table(results)};
  if (results.frequencies.empty()) return tables;
  tables.push_back(coefficient_table(results, "added_mass", &FrequencyResults::added_mass));
  tables.push_back(coefficient_table(results, "damping", &FrequencyResults::damping));
  tables.push_back(excitation_table(results));
  tables.push_back(rao_table(results));
  if (std::any_of(results.frequencies.begin(), results.frequencies.end(),
                  [](const FrequencyResults& f) { return f.kochin.size() > 0; }))
    tables.push_back(kochin_table(results));
  if (!compare_greens(results).empty()) tables.push_back(green_comparison_table(results));
  if (results.drift.empty()) return tables;
  tables.push_back(drift_table(results));
  tables.push_back(drift_terms_table(results));
  tables.push_back(drift_comparison_table(results));
  return tables;
}

namespace {

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

struct CsvCell {
  std::string operator()(const std::string& s) const { return csv_cell(s); }
  std::string operator()(double d) const { return fmt::format("{}", d); }
  std::string operator()(long long i) const { return std::to_string(i); }
};

}  // namespace

std::string signal_name(int signal) {
  const char* abbreviation = sigabbrev_np(signal);
  return abbreviation ? fmt::format("SIG{}", abbreviation) : fmt::format("signal {}", signal);
}

std::string resume_command(const RunMetadata& metadata) {
  std::string command = "`hydra run " + (metadata.config_file.empty() ? std::string("CONFIG") : metadata.config_file);
  for (const auto& o : metadata.overrides) command += " --set " + o;
  return command + " --resume`";
}

std::string csv_text(const Table& table) {
  std::string out;
  for (std::size_t i = 0; i < table.columns.size(); ++i) out += (i ? "," : "") + csv_cell(table.columns[i]);
  out += '\n';
  for (const auto& row : table.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) out += (i ? "," : "") + std::visit(CsvCell{}, row[i]);
    out += '\n';
  }
  return out;
}

}  // namespace hydra
