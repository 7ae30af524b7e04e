// The curves behind a comparison row (comparison_series) and their plot, on
// results built by hand: the result at the matched frequencies only, the
// reference at all of its own, at the heading of the row's largest difference.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "compare/compare.hpp"
#include "compare/comparison_plot.hpp"

using namespace hydra;
using Complex = std::complex<double>;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double a33(double omega) { return std::isinf(omega) ? 90.0 : 100.0 + omega; }
Complex x1(double omega, double heading) { return Complex(omega, 1.0 + heading / 100.0); }
double f1(double omega, double heading) { return -omega * (1.0 + heading); }

FrequencyResults frequency(const std::string& green, double omega, const std::vector<double>& headings) {
  FrequencyResults f;
  f.green = green;
  f.omega = omega;
  f.added_mass = Eigen::MatrixXd::Identity(6, 6);
  f.added_mass(2, 2) = a33(omega);
  f.damping = Eigen::MatrixXd::Identity(6, 6);
  const bool limit = omega == 0.0 || std::isinf(omega);
  const auto columns = static_cast<Eigen::Index>(limit ? 0 : headings.size());  // none at the limits
  f.excitation = Eigen::MatrixXcd::Constant(6, columns, Complex(1.0, 1.0));
  for (Eigen::Index h = 0; h < columns; ++h) f.excitation(0, h) = x1(omega, headings[h]);
  return f;
}

RunResults results(const std::vector<double>& omegas, const std::vector<double>& headings,
                   const std::vector<double>& drift_omegas) {
  RunResults r;
  r.bodies.push_back(BodyResults{"hull", false, {}});
  r.bodies[0].hydrostatics.restoring(2, 2) = 1e4;
  r.headings_deg = headings;
  for (double omega : omegas) r.frequencies.push_back(frequency("deep_water", omega, headings));
  for (double omega : drift_omegas)
    for (double heading : headings)
      r.drift.push_back(DriftResult{"deep_water", "near_field", omega, heading, 0, 0, "total", f1(omega, heading)});
  return r;
}

const ComparisonRow& find(const std::vector<ComparisonRow>& rows, const std::string& q, int i, int j) {
  for (const auto& r : rows)
    if (r.quantity == q && r.i == i && r.j == j) return r;
  throw std::runtime_error("no row " + q);
}

// The result: some of the reference's frequencies, its headings in another
// order, a second Green function (ignored: the first is compared), one value
// off in each of A33, X1 (at 150 deg) and the surge drift (at 150 deg).
struct Pair {
  RunResults reference = results({0.0, 0.5, 0.75, 1.0, 2.0, kInf}, {0.0, 150.0}, {0.5, 0.75, 1.0});
  RunResults result = results({0.0, 1.0, 0.5, kInf}, {150.0, 0.0}, {0.5, 1.0, 2.5});
  Pair() {
    result.frequencies[1].added_mass(2, 2) += 5.0;  // omega = 1
    result.frequencies[2].excitation(0, 0) += 0.5;  // omega = 0.5, 150 deg
    for (auto& d : result.drift)
      if (d.omega == 1.0 && d.heading_deg == 150.0) d.value += 20.0;
    auto other = result.frequencies;
    for (auto& f : other) {
      f.green = "finite_depth";
      f.added_mass *= 3.0;
    }
    result.frequencies.insert(result.frequencies.end(), other.begin(), other.end());
  }
};

}  // namespace

TEST(ComparisonSeries, MatrixEntryAtTheMatchedFrequencies) {
  const Pair p;
  const auto rows = compare_results(p.result, p.reference);
  const auto& row = find(rows, "added_mass", 3, 3);
  EXPECT_EQ(row.omega, 1.0);
  const auto s = comparison_series(p.result, p.reference, row);
  EXPECT_FALSE(s.complex);
  EXPECT_EQ(s.result_omega, (std::vector<double>{0.0, 0.5, 1.0, kInf}));
  EXPECT_EQ(s.reference_omega, (std::vector<double>{0.0, 0.5, 0.75, 1.0, 2.0, kInf}));
  ASSERT_EQ(s.result_value.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_EQ(s.result_value[k], a33(s.result_omega[k]) + (s.result_omega[k] == 1.0 ? 5.0 : 0.0)) << k;
  for (std::size_t k = 0; k < s.reference_omega.size(); ++k) EXPECT_EQ(s.reference_value[k], a33(s.reference_omega[k]));
  // Its largest difference is that of the curves.
  double largest = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    const auto ref = std::find(s.reference_omega.begin(), s.reference_omega.end(), s.result_omega[k]);
    largest = std::max(largest, std::abs(s.result_value[k] - s.reference_value[ref - s.reference_omega.begin()]));
  }
  EXPECT_EQ(largest, row.max_absolute);
}

TEST(ComparisonSeries, ComplexQuantityAtTheHeadingOfTheLargestDifference) {
  const Pair p;
  const auto rows = compare_results(p.result, p.reference);  // find() returns a reference into it
  const auto& row = find(rows, "excitation", 1, 0);
  EXPECT_EQ(row.heading_deg, 150.0);
  const auto s = comparison_series(p.result, p.reference, row);
  EXPECT_TRUE(s.complex);
  EXPECT_EQ(s.heading_deg, 150.0);
  EXPECT_EQ(s.result_omega, (std::vector<double>{0.5, 1.0}));  // no excitation at the limits
  EXPECT_EQ(s.reference_omega, (std::vector<double>{0.5, 0.75, 1.0, 2.0}));
  ASSERT_EQ(s.result_value.size(), 2u);
  EXPECT_EQ(s.result_value[0], x1(0.5, 150.0) + 0.5);  // the result's 150 deg is its first column
  EXPECT_EQ(s.result_value[1], x1(1.0, 150.0));
  for (std::size_t k = 0; k < s.reference_omega.size(); ++k)
    EXPECT_EQ(s.reference_value[k], x1(s.reference_omega[k], 150.0));
}

TEST(ComparisonSeries, DriftAtTheRowsHeading) {
  const Pair p;
  const auto rows = compare_results(p.result, p.reference);
  const auto& row = find(rows, "drift_near_field", 1, 0);
  EXPECT_EQ(row.heading_deg, 150.0);
  const auto s = comparison_series(p.result, p.reference, row);
  EXPECT_FALSE(s.complex);
  EXPECT_EQ(s.result_omega, (std::vector<double>{0.5, 1.0}));  // not 2.5: the reference has no such frequency
  EXPECT_EQ(s.reference_omega, (std::vector<double>{0.5, 0.75, 1.0}));
  ASSERT_EQ(s.result_value.size(), 2u);
  EXPECT_EQ(s.result_value[0], f1(0.5, 150.0));
  EXPECT_EQ(s.result_value[1], f1(1.0, 150.0) + 20.0);
  EXPECT_EQ(s.reference_value[1], f1(0.75, 150.0));
  // Restoring has no frequency: no curve.
  const auto r = comparison_series(p.result, p.reference, find(rows, "restoring", 3, 3));
  EXPECT_TRUE(r.result_omega.empty());
  EXPECT_TRUE(r.reference_omega.empty());
}

TEST(ComparisonPlot, TitleUnitsAndCurvesWithoutTheLimits) {
  const Pair p;
  const auto rows = compare_results(p.result, p.reference);
  const auto& x = find(rows, "excitation", 1, 0);
  const plot::Plot px = plot::comparison_plot(x, comparison_series(p.result, p.reference, x));
  EXPECT_NE(px.title.find("excitation, dof 1 (surge), beta = 150 deg: |X1| [N/m]"), std::string::npos) << px.title;
  EXPECT_NE(px.title.find(fmt::format("max difference {:.3g}% of the reference peak", 100 * x.max_relative)),
            std::string::npos)
      << px.title;
  EXPECT_EQ(px.y_label, "|X1| [N/m]");
  ASSERT_EQ(px.series.size(), 2u);
  EXPECT_EQ(px.series[0].style, plot::Series::Style::line);
  EXPECT_EQ(px.series[1].style, plot::Series::Style::markers);
  EXPECT_EQ(px.series[0].y, (std::vector<double>{std::abs(x1(0.5, 150.0) + 0.5), std::abs(x1(1.0, 150.0))}));
  EXPECT_EQ(plot::comparison_plot_name(x), "excitation_1");

  const auto& a = find(rows, "added_mass", 3, 3);
  const plot::Plot pa = plot::comparison_plot(a, comparison_series(p.result, p.reference, a));
  EXPECT_EQ(pa.series[0].x, (std::vector<double>{0.5, 1.0}));  // 0 and infinity left out
  EXPECT_EQ(pa.series[1].x, (std::vector<double>{0.5, 0.75, 1.0, 2.0}));
  EXPECT_EQ(pa.y_label, "A33 [kg]");
  EXPECT_EQ(pa.title.find("beta"), std::string::npos);
  EXPECT_EQ(plot::comparison_plot_name(a), "added_mass_3_3");

  const auto& d = find(rows, "drift_near_field", 1, 0);
  EXPECT_EQ(plot::comparison_plot(d, comparison_series(p.result, p.reference, d)).y_label, "F1 [N/m^2]");
  EXPECT_EQ(plot::comparison_plot_name(d), "drift_near_field_1");
  // Units by dofs: A15 in kg m, B55 in kg m^2/s, X5 in N m/m.
  ComparisonRow r{"added_mass", 1, 5};
  EXPECT_EQ(plot::comparison_plot(r, {}).y_label, "A15 [kg m]");
  r = {"damping", 5, 5};
  EXPECT_EQ(plot::comparison_plot(r, {}).y_label, "B55 [kg m^2/s]");
  r = {"rao", 4, 0};
  EXPECT_EQ(plot::comparison_plot(r, {}).y_label, "|RAO4| [rad/m]");
  r = {"excitation", 11, 0};
  EXPECT_NE(plot::comparison_plot(r, {}).title.find("dof 11 (body 2 pitch)"), std::string::npos);
}
