#include "compare/compare.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <tuple>

#include <fmt/format.h>

#include "hydra/error.hpp"

namespace hydra {

namespace {

using Complex = std::complex<double>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Order of the rows: as the quantities are listed in docs/results.md.
int quantity_rank(const std::string& q) {
  static const char* order[] = {"added_mass", "damping", "excitation", "froude_krylov", "diffraction", "rao"};
  for (int k = 0; k < 6; ++k)
    if (q == order[k]) return k;
  return q == "restoring" ? 100 : 50;  // drift_<method> between rao and restoring
}

std::vector<const FrequencyResults*> first_green(const RunResults& r) {
  std::vector<const FrequencyResults*> out;
  for (const auto& f : r.frequencies)
    if (f.green == r.frequencies.front().green) out.push_back(&f);
  return out;
}

bool same_omega(double a, double b, double tolerance) {
  if (std::isinf(a) || std::isinf(b) || a == 0.0 || b == 0.0) return a == b;
  return std::abs(a - b) <= tolerance * std::abs(b);
}

bool same_heading(double a, double b, double tolerance) { return std::abs(std::remainder(a - b, 360.0)) <= tolerance; }

struct Accumulator {
  int points = 0;
  double max_absolute = -1.0, peak = 0.0, omega = kNaN, heading = 0.0;
};

// Entries judged together: a matrix's by the number of rotation dofs among
// i, j (A11 with A33, not with A55); a vector's as horizontal forces, vertical
// force and moments (a horizontal drift is much smaller than the vertical one).
int unit_class(int i, int j) {
  const int di = (i - 1) % 6, dj = (j - 1) % 6;
  if (j > 0) return (di >= 3) + (dj >= 3);
  return di <= 1 ? 10 : di == 2 ? 11 : 12;
}

class Comparison {
 public:
  void add(const std::string& q, int i, int j, double omega, double heading, Complex result, Complex reference) {
    if (!std::isfinite(std::abs(result)) || !std::isfinite(std::abs(reference))) return;
    Accumulator& a = rows_[{q, i, j}];
    ++a.points;
    const double d = std::abs(result - reference);
    if (d > a.max_absolute) {
      a.max_absolute = d;
      a.omega = omega;
      a.heading = heading;
    }
    a.peak = std::max(a.peak, std::abs(reference));
  }

  // A reference value whether or not the result has its frequency: the peak
  // is the reference's over its whole range, so that a subset of the
  // frequencies is judged against the same scale as the full sweep.
  void reference(const std::string& q, int i, int j, Complex value) {
    if (!std::isfinite(std::abs(value))) return;
    Accumulator& a = rows_[{q, i, j}];
    a.peak = std::max(a.peak, std::abs(value));
  }

  std::vector<ComparisonRow> rows(double significance) const {
    std::map<std::pair<std::string, int>, double> largest;
    for (const auto& [key, a] : rows_) {
      const auto& [q, i, j] = key;
      if (a.points == 0) continue;  // a quantity the result does not have: no scale
      double& m = largest[{q, unit_class(i, j)}];
      m = std::max(m, a.peak);
    }
    auto peak = [&](const std::string& q, int i, int j) {
      const auto it = rows_.find({q, i, j});
      return it == rows_.end() ? 0.0 : it->second.peak;
    };
    std::vector<ComparisonRow> out;
    for (const auto& [key, a] : rows_) {
      const auto& [q, i, j] = key;
      // An off-diagonal entry against its diagonal ones (C34 against C33 and
      // C44), unless one is zero; the rest against its unit class.
      const double diagonal = j > 0 && i != j ? std::sqrt(peak(q, i, i) * peak(q, j, j)) : 0.0;
      const double scale = diagonal > 0.0 ? diagonal : largest.at({q, unit_class(i, j)});
      if (a.points == 0 || a.peak <= 0.0 || a.peak <= significance * scale) continue;
      out.push_back(
          ComparisonRow{q, i, j, a.points, a.max_absolute, a.peak, a.max_absolute / a.peak, a.omega, a.heading});
    }
    std::stable_sort(out.begin(), out.end(), [](const ComparisonRow& x, const ComparisonRow& y) {
      return std::tuple(quantity_rank(x.quantity), x.quantity, x.i, x.j) <
             std::tuple(quantity_rank(y.quantity), y.quantity, y.i, y.j);
    });
    return out;
  }

 private:
  std::map<std::tuple<std::string, int, int>, Accumulator> rows_;
};

std::string omega_range(const std::vector<const FrequencyResults*>& fs) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const auto* f : fs) {
    lo = std::min(lo, f->omega);
    hi = std::max(hi, f->omega);
  }
  return fmt::format("[{:.6g}, {:.6g}] rad/s", lo, hi);
}

// Every reference value, frequency by frequency and heading by heading, into
// the peaks (Comparison::reference).
void add_reference_peaks(Comparison& c, const RunResults& reference, const std::vector<const FrequencyResults*>& ff) {
  for (const FrequencyResults* f : ff) {
    for (auto [name, member] :
         {std::pair{"added_mass", &FrequencyResults::added_mass}, std::pair{"damping", &FrequencyResults::damping}}) {
      const Eigen::MatrixXd& b = f->*member;
      for (Eigen::Index i = 0; i < b.rows(); ++i)
        for (Eigen::Index j = 0; j < b.cols(); ++j)
          c.reference(name, static_cast<int>(i + 1), static_cast<int>(j + 1), b(i, j));
    }
    for (auto [name, member] :
         {std::pair{"excitation", &FrequencyResults::excitation},
          std::pair{"froude_krylov", &FrequencyResults::froude_krylov},
          std::pair{"diffraction", &FrequencyResults::diffraction}, std::pair{"rao", &FrequencyResults::rao}}) {
      const Eigen::MatrixXcd& b = f->*member;
      for (Eigen::Index h = 0; h < b.cols(); ++h)
        for (Eigen::Index i = 0; i < b.rows(); ++i) c.reference(name, static_cast<int>(i + 1), 0, b(i, h));
    }
  }
  const std::string fg = ff.empty() ? "" : ff.front()->green;
  for (const auto& d : reference.drift)
    if (d.term == "total" && (ff.empty() || d.green == fg))
      c.reference("drift_" + d.method, 6 * d.body + d.dof + 1, 0, d.value);
}

// The quantities by name, as FrequencyResults holds them (nullptr: not that kind).
const Eigen::MatrixXd FrequencyResults::*real_member(const std::string& q) {
  if (q == "added_mass") return &FrequencyResults::added_mass;
  if (q == "damping") return &FrequencyResults::damping;
  return nullptr;
}

const Eigen::MatrixXcd FrequencyResults::*complex_member(const std::string& q) {
  if (q == "excitation") return &FrequencyResults::excitation;
  if (q == "froude_krylov") return &FrequencyResults::froude_krylov;
  if (q == "diffraction") return &FrequencyResults::diffraction;
  if (q == "rao") return &FrequencyResults::rao;
  return nullptr;
}

int heading_index(const std::vector<double>& headings, double deg, double tolerance) {
  for (std::size_t k = 0; k < headings.size(); ++k)
    if (same_heading(headings[k], deg, tolerance)) return static_cast<int>(k);
  return -1;
}

// Row `row`'s value at one frequency (heading column h for vectors); none
// where that side does not have it (no columns at the limiting frequencies).
std::optional<Complex> value_at(const FrequencyResults& f, const ComparisonRow& row, int h) {
  if (const auto m = real_member(row.quantity)) {
    const Eigen::MatrixXd& a = f.*m;
    if (row.i > a.rows() || row.j > a.cols()) return std::nullopt;
    return a(row.i - 1, row.j - 1);
  }
  const Eigen::MatrixXcd& a = f.*complex_member(row.quantity);
  if (h < 0 || h >= a.cols() || row.i > a.rows()) return std::nullopt;
  return a(row.i - 1, h);
}

void sort_by_omega(std::vector<double>& omega, std::vector<Complex>& value) {
  std::vector<std::size_t> order(omega.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return omega[a] < omega[b]; });
  std::vector<double> o;
  std::vector<Complex> v;
  for (std::size_t k : order) {
    o.push_back(omega[k]);
    v.push_back(value[k]);
  }
  omega = std::move(o);
  value = std::move(v);
}

// Drift curves: totals of the row's method, body and dof at its heading; the
// result's where compare_results pairs them with a reference value.
void drift_series(ComparisonSeries& s, const RunResults& result, const RunResults& reference,
                  const ComparisonOptions& options) {
  const auto rf = first_green(result), ff = first_green(reference);
  const std::string method = s.quantity.substr(std::string("drift_").size());
  auto of_row = [&](const DriftResult& d, const std::vector<const FrequencyResults*>& fs) {
    return d.term == "total" && d.method == method && 6 * d.body + d.dof + 1 == s.i &&
           (fs.empty() || d.green == fs.front()->green) &&
           same_heading(d.heading_deg, s.heading_deg, options.heading_tolerance_deg);
  };
  for (const auto& d : reference.drift) {
    if (!of_row(d, ff)) continue;
    s.reference_omega.push_back(d.omega);
    s.reference_value.push_back(d.value);
    for (const auto& r : result.drift)
      if (of_row(r, rf) && same_omega(r.omega, d.omega, options.omega_tolerance)) {
        s.result_omega.push_back(r.omega);
        s.result_value.push_back(r.value);
        break;
      }
  }
}

}  // namespace

ComparisonSeries comparison_series(const RunResults& result, const RunResults& reference, const ComparisonRow& row,
                                   const ComparisonOptions& options) {
  ComparisonSeries s{row.quantity, row.i, row.j, complex_member(row.quantity) != nullptr, 0.0, {}, {}, {}, {}};
  const bool drift = row.quantity.starts_with("drift_");
  if (!drift && !s.complex && !real_member(row.quantity)) return s;  // restoring: no frequency
  if (row.quantity != "added_mass" && row.quantity != "damping") s.heading_deg = row.heading_deg;
  if (drift) {
    drift_series(s, result, reference, options);
  } else {
    const auto rf = first_green(result), ff = first_green(reference);
    const int hr = heading_index(result.headings_deg, s.heading_deg, options.heading_tolerance_deg);
    const int hf = heading_index(reference.headings_deg, s.heading_deg, options.heading_tolerance_deg);
    for (const FrequencyResults* f : ff) {
      const auto b = value_at(*f, row, hf);
      if (!b) continue;
      s.reference_omega.push_back(f->omega);
      s.reference_value.push_back(*b);
      const auto r = std::find_if(rf.begin(), rf.end(), [&](const FrequencyResults* x) {
        return same_omega(x->omega, f->omega, options.omega_tolerance);
      });
      if (r == rf.end()) continue;
      if (const auto a = value_at(**r, row, hr)) {
        s.result_omega.push_back((*r)->omega);
        s.result_value.push_back(*a);
      }
    }
  }
  sort_by_omega(s.result_omega, s.result_value);
  sort_by_omega(s.reference_omega, s.reference_value);
  return s;
}

std::vector<ComparisonRow> compare_results(const RunResults& result, const RunResults& reference,
                                           const ComparisonOptions& options) {
  Comparison c;
  const auto rf = first_green(result), ff = first_green(reference);
  // Reference heading index -> result heading index (-1: none).
  std::vector<int> heading_match(reference.headings_deg.size(), -1);
  for (std::size_t h = 0; h < reference.headings_deg.size(); ++h)
    for (std::size_t k = 0; k < result.headings_deg.size(); ++k)
      if (same_heading(result.headings_deg[k], reference.headings_deg[h], options.heading_tolerance_deg)) {
        heading_match[h] = static_cast<int>(k);
        break;
      }

  add_reference_peaks(c, reference, ff);
  int matched = 0;
  for (const FrequencyResults* f : ff) {
    const auto r = std::find_if(rf.begin(), rf.end(), [&](const FrequencyResults* x) {
      return same_omega(x->omega, f->omega, options.omega_tolerance);
    });
    if (r == rf.end()) continue;
    ++matched;
    const FrequencyResults& R = **r;
    const double omega = f->omega;
    for (auto [name, member] :
         {std::pair{"added_mass", &FrequencyResults::added_mass}, std::pair{"damping", &FrequencyResults::damping}}) {
      const Eigen::MatrixXd &a = R.*member, &b = f->*member;
      const Eigen::Index n = std::min(a.rows(), b.rows());
      if (a.size() == 0 || b.size() == 0) continue;
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j)
          c.add(name, static_cast<int>(i + 1), static_cast<int>(j + 1), omega, 0.0, a(i, j), b(i, j));
    }
    for (auto [name, member] :
         {std::pair{"excitation", &FrequencyResults::excitation},
          std::pair{"froude_krylov", &FrequencyResults::froude_krylov},
          std::pair{"diffraction", &FrequencyResults::diffraction}, std::pair{"rao", &FrequencyResults::rao}}) {
      const Eigen::MatrixXcd &a = R.*member, &b = f->*member;
      if (a.size() == 0 || b.size() == 0) continue;
      const Eigen::Index n = std::min(a.rows(), b.rows());
      for (Eigen::Index h = 0; h < b.cols() && h < static_cast<Eigen::Index>(heading_match.size()); ++h) {
        const int k = heading_match[h];
        if (k < 0 || k >= a.cols()) continue;
        for (Eigen::Index i = 0; i < n; ++i)
          c.add(name, static_cast<int>(i + 1), 0, omega, reference.headings_deg[h], a(i, k), b(i, h));
      }
    }
  }

  // Mean drift: totals of the first Green function, by method, body and dof.
  const std::string rg = rf.empty() ? "" : rf.front()->green, fg = ff.empty() ? "" : ff.front()->green;
  std::map<std::tuple<std::string, int, int>, std::vector<const DriftResult*>> by_dof;
  for (const auto& d : result.drift)
    if (d.term == "total" && (rf.empty() || d.green == rg)) by_dof[{d.method, d.body, d.dof}].push_back(&d);
  for (const auto& d : reference.drift) {
    if (d.term != "total" || (!ff.empty() && d.green != fg)) continue;
    const auto it = by_dof.find({d.method, d.body, d.dof});
    if (it == by_dof.end()) continue;
    for (const DriftResult* r : it->second)
      if (same_omega(r->omega, d.omega, options.omega_tolerance) &&
          same_heading(r->heading_deg, d.heading_deg, options.heading_tolerance_deg)) {
        c.add("drift_" + d.method, 6 * d.body + d.dof + 1, 0, d.omega, d.heading_deg, r->value, d.value);
        ++matched;
        break;
      }
  }
  if (matched == 0 && !ff.empty())
    throw InputError(fmt::format(
        "no frequency of the reference ({} frequencies in {}) matches one of the result ({} in {}) within a "
        "relative {:g}: are both first columns read right (period, omega or wavenumber)?",
        ff.size(), omega_range(ff), rf.size(), rf.empty() ? std::string("none") : omega_range(rf),
        options.omega_tolerance));

  for (std::size_t b = 0; b < std::min(result.bodies.size(), reference.bodies.size()); ++b)
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        c.add("restoring", static_cast<int>(6 * b) + i + 1, static_cast<int>(6 * b) + j + 1, kNaN, 0.0,
              result.bodies[b].hydrostatics.restoring(i, j), reference.bodies[b].hydrostatics.restoring(i, j));
  return c.rows(options.significance);
}

RunResults up_to_omega(RunResults results, double max_omega) {
  const auto beyond = [&](double omega) { return std::isfinite(omega) && omega > max_omega; };
  std::erase_if(results.frequencies, [&](const FrequencyResults& f) { return beyond(f.omega); });
  std::erase_if(results.drift, [&](const DriftResult& d) { return beyond(d.omega); });
  return results;
}

Table comparison_table(const std::vector<ComparisonRow>& rows) {
  Table t{"comparison",
          {"quantity", "i", "j", "points", "max_absolute", "reference_peak", "max_relative", "omega", "period",
           "heading_deg"},
          {}};
  for (const auto& r : rows) {
    std::vector<Cell> row = {r.quantity, static_cast<long long>(r.i)};
    row.push_back(r.j > 0 ? Cell{static_cast<long long>(r.j)} : Cell{std::string()});
    row.push_back(static_cast<long long>(r.points));
    row.push_back(r.max_absolute);
    row.push_back(r.reference_peak);
    row.push_back(r.max_relative);
    if (std::isnan(r.omega)) {  // hydrostatics: no frequency, no heading
      row.insert(row.end(), 3, Cell{std::string()});
    } else {
      row.push_back(r.omega);
      row.push_back(r.omega == 0.0 ? std::numeric_limits<double>::infinity() : 2.0 * std::numbers::pi / r.omega);
      const bool headed = r.quantity != "added_mass" && r.quantity != "damping";
      row.push_back(headed ? Cell{r.heading_deg} : Cell{std::string()});
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace hydra
