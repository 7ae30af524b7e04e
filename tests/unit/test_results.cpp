// The comparisons a run prints and writes: between drift methods and between
// Green functions, on results built by hand.
#include <gtest/gtest.h>

#include "hydra/results.hpp"

using namespace hydra;

namespace {

FrequencyResults frequency(const std::string& green, double omega, double scale) {
  FrequencyResults f;
  f.green = green;
  f.omega = omega;
  f.added_mass = scale * Eigen::MatrixXd::Identity(6, 6);
  f.added_mass(1, 1) = 0.0;  // a dof that is zero in both: no relative difference
  f.damping = 2.0 * scale * Eigen::MatrixXd::Identity(6, 6);
  f.excitation = Eigen::MatrixXcd::Constant(6, 2, std::complex<double>(scale, scale));
  f.froude_krylov = f.diffraction = 0.5 * f.excitation;
  f.rao = Eigen::MatrixXcd::Constant(6, 2, std::complex<double>(0.0, scale));
  return f;
}

RunResults two_greens() {
  RunResults r;
  r.bodies.push_back(BodyResults{"hull", false, {}});
  r.headings_deg = {0, 90};
  for (double omega : {1.0, 2.0}) {
    r.frequencies.push_back(frequency("deep_water", omega, omega));
    r.frequencies.push_back(frequency("finite_depth", omega, omega * (omega == 2.0 ? 1.01 : 1.0)));
  }
  return r;
}

const GreenComparison& find(const std::vector<GreenComparison>& rows, const std::string& q, int dof) {
  for (const auto& c : rows)
    if (c.quantity == q && c.dof == dof) return c;
  throw std::runtime_error("no row " + q);
}

}  // namespace

TEST(Results, GreenComparisonIsTheLargestDifferenceOverFrequency) {
  const auto rows = compare_greens(two_greens());
  ASSERT_EQ(rows.size(), 4u * 6u);  // 4 quantities x 6 dofs, one pair
  // At omega = 2 the second is 1% larger: A_00 = 2 vs 2.02.
  const auto& a = find(rows, "added_mass", 0);
  EXPECT_EQ(a.green_a, "deep_water");
  EXPECT_EQ(a.green_b, "finite_depth");
  EXPECT_NEAR(a.max_absolute, 0.02, 1e-12);
  EXPECT_NEAR(a.max_relative, 0.02 / 2.02, 1e-12);
  EXPECT_EQ(find(rows, "added_mass", 1).max_relative, 0.0);  // zero in both
  EXPECT_NEAR(find(rows, "excitation", 3).max_absolute, std::abs(std::complex<double>(0.02, 0.02)), 1e-12);
  EXPECT_NEAR(find(rows, "rao", 5).max_relative, 0.02 / 2.02, 1e-12);
}

TEST(Results, NoGreenComparisonForOneGreen) {
  RunResults r = two_greens();
  std::erase_if(r.frequencies, [](const FrequencyResults& f) { return f.green == "finite_depth"; });
  EXPECT_TRUE(compare_greens(r).empty());
  for (const auto& t : tidy_tables(r)) EXPECT_NE(t.name, "green_comparison");
  bool written = false;
  for (const auto& t : tidy_tables(two_greens())) written = written || t.name == "green_comparison";
  EXPECT_TRUE(written);
}
