// The linear solvers (linear_solve.hpp) on real boundary-integral systems:
// mixed precision, GMRES and `automatic` must give the LU's solution to
// 1e-6 relative (panel potentials and sources column by column, added mass,
// damping and excitation against their largest entry), on a smooth body
// (hemisphere), a sharp-edged one (barge), two bodies, with the source
// formulation for velocities, with symmetry planes (class systems), with a
// lid (the extended system, whose lid block is of the first kind), and at
// the truncated cylinder's first irregular frequency without a lid (nearly
// singular). Each comparison also checks that the method asked for really
// ran (or, where it may not converge, that it fell back to the LU).
#include <cstdio>

#include "bem/lid.hpp"
#include "first_order_support.hpp"
#include "hydra/util/log.hpp"

using namespace hydra;
using namespace hydra::test;

namespace {

constexpr double kAgreement = 1e-6;  // the brief's bound; measured differences are 1e-9 or less
constexpr double kDeg = std::numbers::pi / 180.0;

// max_j ||a_j - b_j|| / ||b_j|| over the columns with ||b_j|| > 0.
double column_difference(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  double worst = 0.0;
  for (Eigen::Index j = 0; j < b.cols(); ++j) {
    const double scale = b.col(j).norm();
    if (scale > 0.0) worst = std::max(worst, (a.col(j) - b.col(j)).norm() / scale);
  }
  return worst;
}

// max |a - b| / max |b|.
template <class M>
double entry_difference(const M& a, const M& b) {
  if (b.size() == 0) return 0.0;  // no headings: no excitation
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

struct Case {
  std::string name;
  std::vector<SolverBody> bodies;
  std::vector<double> omegas;
  std::vector<double> headings = {0.0, 45 * kDeg};
  bool velocities = false;
  bool symmetry = false;
};

struct Outcome {
  double difference = 0.0;  // the largest of all compared quantities
  std::vector<LinearSolveStats> solves;
};

// Solves `c` with `method` and with the LU; returns the largest relative
// difference of potentials, sources (velocities), added mass, damping and
// excitation over the frequencies, and every system's statistics.
Outcome compare_with_lu(const Case& c, LinearMethod method, double tolerance = 1e-10, int max_iterations = 0) {
  SolverOptions options, reference_options;
  options.velocities = reference_options.velocities = c.velocities;
  options.symmetry = reference_options.symmetry = c.symmetry;
  options.linear.method = method;
  options.linear.tolerance = tolerance;
  options.linear.max_iterations = max_iterations;
  reference_options.linear.method = LinearMethod::lu;
  const FirstOrderSolver solver(c.bodies, water(), deep_water(), options);
  const FirstOrderSolver reference(c.bodies, water(), deep_water(), reference_options);
  Outcome out;
  double lu_seconds = 0.0;
  for (double omega : c.omegas) {
    const auto s = solver.solve(omega, c.headings), r = reference.solve(omega, c.headings);
    for (const auto& t : FirstOrderAccess::timings(r).linear_solves) {
      EXPECT_EQ(t.method, LinearMethod::lu);
      lu_seconds += t.seconds;
    }
    const auto& stats = FirstOrderAccess::timings(s).linear_solves;
    out.solves.insert(out.solves.end(), stats.begin(), stats.end());
    double d = column_difference(s.panel_potential(), r.panel_potential());
    d = std::max(d, entry_difference(s.added_mass(), r.added_mass()));
    if (!s.limiting_frequency()) {
      d = std::max(d, entry_difference(s.damping(), r.damping()));
      d = std::max(d, entry_difference(s.excitation(), r.excitation()));
    }
    if (c.velocities) d = std::max(d, column_difference(s.panel_sources(), r.panel_sources()));
    out.difference = std::max(out.difference, d);
  }
  double seconds = 0.0;
  for (const auto& t : out.solves) seconds += t.seconds;
  std::printf("%-28s %-9s: difference from the LU %.1e; %s in %.3f s (lu %.3f s)\n", c.name.c_str(),
              linear_method_name(method), out.difference, describe(out.solves).c_str(), seconds, lu_seconds);
  return out;
}

// The method really ran on every system (no silent LU, no fallback).
void expect_ran(const Outcome& o, LinearMethod method) {
  ASSERT_FALSE(o.solves.empty());
  for (const auto& s : o.solves) {
    EXPECT_EQ(s.attempted, method);
    EXPECT_EQ(s.method, method);
    EXPECT_FALSE(s.fallback);
    if (method != LinearMethod::lu) {
      EXPECT_GT(s.iterations, 0);
      EXPECT_LE(s.residual, 1e-10);
    }
  }
}

// Every method agrees with the LU; mixed and GMRES ran as asked, automatic
// ran what automatic_method() says for the size.
void expect_all_methods_agree(const Case& c) {
  for (LinearMethod m : {LinearMethod::mixed, LinearMethod::gmres}) {
    const Outcome o = compare_with_lu(c, m);
    EXPECT_LT(o.difference, kAgreement) << c.name << " " << linear_method_name(m);
    expect_ran(o, m);
  }
  const Outcome a = compare_with_lu(c, LinearMethod::automatic);
  EXPECT_LT(a.difference, kAgreement) << c.name << " automatic";
  for (const auto& s : a.solves) {
    EXPECT_EQ(s.attempted, automatic_method(s.size, s.columns));
    EXPECT_FALSE(s.fallback);
  }
}

Mesh hemisphere(long long panels, double x = 0.0) {
  return generate_mesh("hemisphere", {{"radius", 1.0}, {"panels", panels}, {"centre_x", x}});
}

Mesh barge(long long panels, double x = 0.0) {
  return generate_mesh("barge", {{"length", 3.0}, {"beam", 1.2}, {"draft", 0.6}, {"panels", panels}, {"centre_x", x}});
}

Mesh cylinder(long long panels) {
  return generate_mesh("cylinder", {{"radius", 1.0}, {"draft", 1.0}, {"panels", panels}});
}

// omega^2 a / g = ka for a body of size a = 1.
double omega_of(double ka) { return std::sqrt(9.81 * ka); }

}  // namespace

TEST(LinearSolvers, Hemisphere) {
  expect_all_methods_agree({"hemisphere 1024",
                            {body("hemi", hemisphere(1024))},
                            {0.0, omega_of(0.5), omega_of(1.0), omega_of(3.0), kInfiniteFrequency}});
}

// Sharp edges: the double layer between panels across a 90-degree edge is
// large, the spectrum of D less clustered than on a smooth body.
TEST(LinearSolvers, SharpEdgedBarge) {
  expect_all_methods_agree({"barge 1000", {body("barge", barge(1000))}, {omega_of(0.5), omega_of(2.0)}});
}

TEST(LinearSolvers, TwoBodies) {
  expect_all_methods_agree({"hemisphere + barge",
                            {body("hemi", hemisphere(500)), body("barge", barge(500, 3.5), Vec3(3.5, 0, 0))},
                            {omega_of(1.0)}});
}

// The source formulation's system (-2 pi I + K) sigma = q beside the potential one.
TEST(LinearSolvers, VelocitiesSourceFormulation) {
  Case c{"hemisphere, velocities", {body("hemi", hemisphere(1024))}, {omega_of(1.0)}};
  c.velocities = true;
  expect_all_methods_agree(c);
}

// Both planes: four class systems of about N / 4 each (two per class with velocities).
TEST(LinearSolvers, SymmetryPlanes) {
  Mesh m = hemisphere(2048);
  m.set_symmetry({true, true});
  Case c{"hemisphere 2048, x and y", {body("hemi", m)}, {omega_of(1.0)}, {0.0, 30 * kDeg}};
  c.symmetry = true;
  c.velocities = true;
  expect_all_methods_agree(c);
}

// The extended system with a lid: hull rows of the second kind, lid rows of
// the first (S mu), the hardest for GMRES.
TEST(LinearSolvers, WithALid) {
  SolverBody b = body("cylinder", cylinder(800));
  b.lid = make_lid(b.mesh, b.name);
  expect_all_methods_agree({"cylinder 800 + lid", {b}, {2.0, 4.897}});
}

// At the first irregular frequency without a lid the system is nearly
// singular (kappa_1 = 1e3 at 840 panels, 3.5e3 at 2532). Whatever each
// method does (it may converge or fall back), the result must be the LU's.
// At 2532 panels automatic chooses GMRES; with its iterations cut to 5 it
// must fall back to the LU, say so, and give the LU's result exactly.
TEST(LinearSolvers, IrregularFrequencyWithoutALid) {
  const double w0 = std::sqrt(9.81 * 2.404825557695773 / std::tanh(2.404825557695773));
  const Case coarse{"cylinder 800 at omega 4.897", {body("cylinder", cylinder(800))}, {w0}};
  for (LinearMethod m : {LinearMethod::mixed, LinearMethod::gmres, LinearMethod::automatic}) {
    const Outcome o = compare_with_lu(coarse, m);
    EXPECT_LT(o.difference, kAgreement) << linear_method_name(m);
    for (const auto& s : o.solves) EXPECT_TRUE(s.fallback || s.residual <= 1e-10);
  }
  // 2532 panels, radiation only (6 right-hand sides): automatic's GMRES
  // (lu_equivalent_iterations 42 >= 40).
  const Case fine{"cylinder 2500 at omega 4.897", {body("cylinder", cylinder(2500))}, {w0}, {}};
  ASSERT_EQ(automatic_method(2532, 6), LinearMethod::gmres);
  const Outcome automatic = compare_with_lu(fine, LinearMethod::automatic);
  EXPECT_LT(automatic.difference, kAgreement);
  ASSERT_EQ(automatic.solves.size(), 1u);
  EXPECT_EQ(automatic.solves[0].attempted, LinearMethod::gmres);
  EXPECT_TRUE(automatic.solves[0].fallback || automatic.solves[0].residual <= 1e-10);

  std::vector<std::string> warnings;
  const auto previous = log::set_sink([&](log::Level level, const std::string& m) {
    if (level == log::Level::warning) warnings.push_back(m);
  });
  const Outcome cut = compare_with_lu(fine, LinearMethod::automatic, 1e-10, 5);
  log::set_sink(previous);
  EXPECT_EQ(cut.difference, 0.0) << "the fallback is the LU itself";
  ASSERT_EQ(cut.solves.size(), 1u);
  EXPECT_TRUE(cut.solves[0].fallback);
  EXPECT_EQ(cut.solves[0].method, LinearMethod::lu);
  EXPECT_EQ(cut.solves[0].iterations, 5);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("gmres did not converge in 5 iterations"), std::string::npos) << warnings[0];
}

// The comparisons above can fail: GMRES stopped at a relative residual of
// 1e-4 is visibly not the LU's solution.
TEST(LinearSolvers, ComparisonDetectsALooseTolerance) {
  const Outcome o = compare_with_lu({"hemisphere, tolerance 1e-4", {body("hemi", hemisphere(1024))}, {omega_of(1.0)}},
                                    LinearMethod::gmres, 1e-4);
  EXPECT_GT(o.difference, 1e-6);
  EXPECT_LT(o.difference, 1e-2);
}
