// Identities any correct radiation-diffraction solution satisfies, whatever
// the body: reciprocity, the Haskind relation, energy conservation between
// the damping and the far-field (Kochin) flux, symmetry, limits.
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "bem/lid.hpp"
#include "bem/motions.hpp"
#include "first_order_support.hpp"
#include "hydra/error.hpp"
#include "hydra/hydrostatics/hydrostatics.hpp"

using namespace hydra;
using namespace hydra::test;

namespace {

// A body without symmetry about its reference point: a cylinder off the
// origin, reference point elsewhere, so every coupling is nonzero.
FirstOrderSolver asymmetric_solver() {
  Mesh m =
      generate_mesh("cylinder", {{"radius", 1.0}, {"draft", 0.8}, {"panels", 800LL}}).translated(Vec3(0.4, -0.3, 0));
  return FirstOrderSolver({body("cyl", m, Vec3(-0.2, 0.1, -0.3))}, water(), deep_water());
}

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

}  // namespace

// Reciprocity A_ij = A_ji, B_ij = B_ji (Newman 1977, 6.13). The discrete
// potential formulation does not enforce it; its violation is discretisation
// error, which on 800 panels is well below 1% of the largest coefficient.
TEST(Identities, ReciprocityOfAddedMassAndDamping) {
  const auto solver = asymmetric_solver();
  for (double omega : {0.8, 1.5, 2.5}) {
    const auto sol = solver.solve(omega, {});
    const Eigen::MatrixXd A = sol.added_mass(), B = sol.damping();
    const double ea = max_abs(A - A.transpose()) / max_abs(A), eb = max_abs(B - B.transpose()) / max_abs(B);
    std::printf("omega %.2f: reciprocity |A-At|/max|A| %.2e, |B-Bt|/max|B| %.2e\n", omega, ea, eb);
    EXPECT_LT(ea, 0.01);
    EXPECT_LT(eb, 0.01);
    EXPECT_GT(std::abs(A(0, 4)), 1e-3 * max_abs(A));  // the couplings are really there
  }
}

// Haskind relation (Newman 1962): the exciting force from the radiation
// potentials equals the one from the diffraction solution; 1% of the largest.
TEST(Identities, HaskindRelation) {
  const auto solver = asymmetric_solver();
  for (double omega : {0.8, 1.5, 2.5}) {
    const auto sol = solver.solve(omega, {0.0, 0.7, 2.0});
    const Eigen::MatrixXcd X = sol.excitation(), Xh = sol.haskind_excitation();
    for (int h = 0; h < 3; ++h) {
      const double scale = X.col(h).cwiseAbs().maxCoeff();
      const double e = (X.col(h) - Xh.col(h)).cwiseAbs().maxCoeff() / scale;
      EXPECT_LT(e, 0.01) << "omega " << omega << " heading " << h;
    }
  }
}

// Energy: the damping equals the mean power radiated to infinity by a unit
// velocity, B_jj = 2 P = (rho omega K / (4 pi)) ∫ |H_j|^2 dtheta (Kochin
// function, first_order.hpp). Quadrature of the smooth periodic integrand in
// theta is spectrally accurate; the 1% is the panel discretisation.
TEST(Identities, DampingEqualsRadiatedEnergyFlux) {
  const auto solver = asymmetric_solver();
  const int nt = 180;
  std::vector<double> thetas;
  for (int t = 0; t < nt; ++t) thetas.push_back(2 * std::numbers::pi * t / nt);
  for (double omega : {0.8, 1.5, 2.5}) {
    const auto sol = solver.solve(omega, {});
    const Eigen::MatrixXd B = sol.damping();
    for (int j = 0; j < 6; ++j) {
      const Eigen::VectorXcd H = sol.kochin(j, thetas);
      const double flux =
          1000.0 * omega * sol.wavenumber() / (4 * std::numbers::pi) * H.squaredNorm() * (2 * std::numbers::pi / nt);
      if (j == 5) {  // yaw of a vertical cylinder radiates only through its offset: tiny, check absolute
        EXPECT_NEAR(B(j, j), flux, 0.01 * B.diagonal().head(3).maxCoeff());
        continue;
      }
      EXPECT_NEAR(B(j, j), flux, 0.01 * B(j, j)) << "omega " << omega << " dof " << j;
    }
  }
}

// A body symmetric about x = 0 and y = 0 (the hemisphere, reference point on
// its axis) cannot couple modes of opposite symmetry: those coefficients are
// zero to round-off relative to the diagonal (1e-6 allows for quadrature
// point sets that are not exactly mirror-symmetric).
TEST(Identities, SymmetryForbiddenCouplingsVanish) {
  const FirstOrderSolver solver({body("hemi", generate_mesh("hemisphere", {{"panels", 512LL}}), Vec3(0, 0, -0.3))},
                                water(), deep_water());
  const auto sol = solver.solve(2.0, {});
  const Eigen::MatrixXd A = sol.added_mass(), B = sol.damping();
  const double sa = A.diagonal().head(3).maxCoeff(), sb = B.diagonal().head(3).maxCoeff();
  for (auto [i, j] : {std::pair{0, 1}, {0, 2}, {1, 2}, {0, 3}, {1, 4}, {2, 3}, {2, 4}, {0, 5}, {1, 5}, {2, 5}}) {
    EXPECT_LT(std::abs(A(i, j)), 1e-6 * sa) << i << "," << j;
    EXPECT_LT(std::abs(B(i, j)), 1e-6 * sb) << i << "," << j;
  }
  EXPECT_GT(std::abs(A(0, 4)), 0.1 * sa);  // surge-pitch is allowed: -z_ref A11 about the axis point
}

// Two hemispheres d = 40 radii apart. At infinite frequency (phi = 0 on the
// free surface) each body's far field is a dipole and the interaction decays
// like (a/d)^3 ~ 2e-5: each body's coefficients equal the single body's to
// 1e-3. At zero frequency (rigid lid) a heaving body is a source of strength
// A_wp and the heave-heave coupling is the monopole's, A_39 = rho A_wp^2 /
// (2 pi d) (1 + O(a/d)^2): within 1%.
TEST(Identities, DistantBodiesReproduceTheSingleBody) {
  const double d = 40.0, rho = 1000.0;
  const Mesh m = generate_mesh("hemisphere", {{"panels", 400LL}});
  const FirstOrderSolver single({body("a", m)}, water(), deep_water());
  const FirstOrderSolver pair({body("a", m), body("b", m.translated(Vec3(d, 0, 0)), Vec3(d, 0, 0))}, water(),
                              deep_water());
  const Eigen::MatrixXd A1 = single.solve(kInfiniteFrequency, {}).added_mass();
  const Eigen::MatrixXd A2 = pair.solve(kInfiniteFrequency, {}).added_mass();
  const double scale = max_abs(A1);
  EXPECT_LT(max_abs(A2.topLeftCorner(6, 6) - A1), 1e-3 * scale);
  EXPECT_LT(max_abs(A2.bottomRightCorner(6, 6) - A1), 1e-3 * scale);
  EXPECT_LT(max_abs(A2.topRightCorner(6, 6)), 1e-3 * scale);

  double waterplane = 0;
  for (const auto& p : m.panels()) waterplane -= p.normal.z() * p.area;
  const Eigen::MatrixXd A0 = pair.solve(0.0, {}).added_mass();
  EXPECT_NEAR(A0(2, 8), rho * waterplane * waterplane / (2 * std::numbers::pi * d), 0.01 * A0(2, 8));
  EXPECT_NEAR(A0(8, 2), A0(2, 8), 1e-3 * A0(2, 8));
}

// A freely floating hemisphere follows long waves: |heave RAO| -> 1 as
// omega -> 0 (the hydrostatic limit, Newman 1977 6.20). At omega = 0.1 rad/s
// (ka = 0.001) the dynamic terms are O(ka): within 1%.
TEST(Identities, HeaveRaoTendsToOneInLongWaves) {
  const double a = 1.0, rho = 1000.0, V = 2.0 / 3.0 * std::numbers::pi;
  const Mesh m = generate_mesh("hemisphere", {{"radius", a}, {"panels", 512LL}});
  MassProperties mp;
  mp.mass = rho * V;
  mp.cog = Vec3(0, 0, -0.2);
  mp.inertia = mp.mass * Vec3(0.26, 0.26, 0.4).asDiagonal();
  const Hydrostatics hs = compute_hydrostatics(m, mp, rho, 9.81, mp.cog);
  const FirstOrderSolver solver({body("hemi", m, mp.cog)}, water(), deep_water());
  const auto sol = solver.solve(0.1, {0.0});
  const auto rao = solve_motions(0.1, {BodyDynamics{hs.mass_matrix, hs.restoring, Mat6::Zero(), Mat6::Zero(), false}},
                                 sol.added_mass(), sol.damping(), sol.excitation());
  EXPECT_NEAR(std::abs(rao(2, 0)), 1.0, 0.01);
}

// Exciting force against the damping, for an axisymmetric body in deep water
// (Newman 1962; Newman 1977, eq. 6.183): B33 = omega^3 |X3|^2 / (2 rho g^3),
// independent of the heading. This ties the diffraction solution (X3 from
// phi_I + phi_D) to the radiation solution (B33): 1% as for Haskind.
TEST(Identities, HeaveExcitationFromDampingForAnAxisymmetricBody) {
  const FirstOrderSolver solver({body("hemi", generate_mesh("hemisphere", {{"panels", 800LL}}))}, water(),
                                deep_water());
  const double rho = 1000.0, g = 9.81;
  for (double omega : {1.0, 2.5, 4.0}) {
    const auto sol = solver.solve(omega, {0.0, 1.0});
    const double B33 = sol.damping()(2, 2);
    for (int h = 0; h < 2; ++h) {
      const double X3 = std::abs(sol.excitation()(2, h));
      EXPECT_NEAR(omega * omega * omega * X3 * X3 / (2 * rho * g * g * g), B33, 0.01 * B33) << omega;
    }
  }
}

// Long waves: the heave exciting force tends to the hydrostatic rho g A_wp
// (the body rides the wave, Newman 1977 6.20); at ka = 0.001 within 0.5%.
TEST(Identities, HeaveExcitationTendsToHydrostaticInLongWaves) {
  const Mesh m = generate_mesh("hemisphere", {{"panels", 512LL}});
  double waterplane = 0;
  for (const auto& p : m.panels()) waterplane -= p.normal.z() * p.area;
  const FirstOrderSolver solver({body("hemi", m)}, water(), deep_water());
  const auto sol = solver.solve(0.1, {0.0});
  EXPECT_NEAR(std::abs(sol.excitation()(2, 0)), 1000.0 * 9.81 * waterplane, 0.005 * 1000.0 * 9.81 * waterplane);
  EXPECT_LT(std::abs(std::arg(sol.excitation()(2, 0))), 0.01);  // in phase with the elevation at the origin
}

// Misuse of the post-processing API is an error naming the shapes, not a crash:
// a fixed body still has its 6 (zero) RAO rows.
TEST(FirstOrderApi, TotalWeightsCheckTheRaoShape) {
  const FirstOrderSolver solver({body("hemi", generate_mesh("hemisphere", {{"panels", 100LL}}))}, water(),
                                deep_water());
  const auto sol = solver.solve(2.0, {0.0, 0.5});
  EXPECT_NO_THROW(sol.total_weights(Eigen::MatrixXcd::Zero(6, 2), 1));
  for (const auto& bad :
       {Eigen::MatrixXcd(Eigen::MatrixXcd::Zero(0, 2)), Eigen::MatrixXcd(Eigen::MatrixXcd::Zero(6, 1))}) {
    try {
      sol.total_weights(bad, 0);
      ADD_FAILURE() << "accepted a " << bad.rows() << " x " << bad.cols() << " RAO";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("needs 6 x 2"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(sol.total_weights(Eigen::MatrixXcd::Zero(6, 2), 2), Error);
}

// The Kochin function of the source solution is the far field of the flow
// the solution evaluates (first_order.hpp): at R = 2000 m (K R = 815) the
// potential is -(i K / 2) sqrt(2 / (pi K R)) e^{-i(K R - pi/4)} e^{K z} H(theta)
// to within the asymptotic remainders, 1 / (8 K R) = 1.5e-4 of the Hankel
// function and K a^2 / (2 R) = 2e-4 of the body's extent a = 1.4 m: 2e-3 of
// max |H| bounds them. On the off-centre cylinder (no symmetry) with a lid,
// whose sources radiate too, for the six radiation problems and diffraction.
// And the Kochin function of a combination is the combination of theirs.
TEST(Identities, KochinFunctionOfTheSourcesIsTheFarFieldOfTheFlow) {
  const Mesh m =
      generate_mesh("cylinder", {{"radius", 1.0}, {"draft", 0.8}, {"panels", 800LL}}).translated(Vec3(0.4, -0.3, 0));
  SolverBody b = body("cyl", m, Vec3(-0.2, 0.1, -0.3));
  b.lid = make_lid(m, "cyl");
  SolverOptions options;
  options.velocities = true;
  const FirstOrderSolver solver({b}, water(), deep_water(), options);
  const double omega = 2.0, K = omega * omega / water().g, R = 2000.0, z = -0.5;
  const auto sol = solver.solve(omega, {0.3});
  ASSERT_GT(sol.panel_sources().rows(), static_cast<Eigen::Index>(m.size()));  // the lid's sources too
  std::vector<double> thetas;
  std::vector<Vec3> points;
  for (int j = 0; j < 12; ++j) {
    thetas.push_back(2 * std::numbers::pi * (j + 0.25) / 12);
    points.emplace_back(R * std::cos(thetas.back()), R * std::sin(thetas.back()), z);
  }
  const FlowValues far = sol.field_flow(points);
  const std::complex<double> factor = std::complex<double>(0.0, -K / 2) * std::sqrt(2 / (std::numbers::pi * K * R)) *
                                      std::polar(1.0, -(K * R - std::numbers::pi / 4)) * std::exp(K * z);
  for (int p = 0; p < sol.problem_count(); ++p) {
    const Eigen::VectorXcd H = sol.kochin(Eigen::VectorXcd::Unit(sol.problem_count(), p), thetas, KochinForm::sources);
    const double scale = H.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0) << p;
    for (std::size_t j = 0; j < thetas.size(); ++j)
      EXPECT_LT(std::abs(far.potential(static_cast<Eigen::Index>(j), p) - factor * H[static_cast<Eigen::Index>(j)]),
                2e-3 * std::abs(factor) * scale)
          << "problem " << p << ", theta " << thetas[j];
  }
  Eigen::VectorXcd w(sol.problem_count()), sum = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(thetas.size()));
  for (int p = 0; p < sol.problem_count(); ++p) {
    w[p] = std::complex<double>(1.0 + p, 0.5 - p);
    sum += w[p] * sol.kochin(Eigen::VectorXcd::Unit(sol.problem_count(), p), thetas, KochinForm::sources);
  }
  EXPECT_LT((sol.kochin(w, thetas, KochinForm::sources) - sum).norm(), 1e-12 * sum.norm());
  // And the default form, Green's identity, the combination of its problems'.
  sum.setZero();
  for (int p = 0; p < sol.problem_count(); ++p) sum += w[p] * sol.kochin(p, thetas);
  EXPECT_LT((sol.kochin(w, thetas) - sum).norm(), 1e-12 * sum.norm());
  // The sources' form needs the source solution.
  const FirstOrderSolver potential_only({b}, water(), deep_water(), SolverOptions{});
  EXPECT_THROW(potential_only.solve(omega, {0.3}).kochin(w, thetas, KochinForm::sources), Error);
}
