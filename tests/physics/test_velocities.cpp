// The post-processing API's velocities against the analytic flow of a
// translating sphere: a sphere of radius a deep below the surface (centre at
// 20a) at infinite frequency, where the free surface acts as phi = 0 and its
// image changes the flow by O((a/2d)^3) ~ 2e-5: the unbounded-fluid dipole
//   phi = -(a^3/2) (x - c)_x / r^3 per unit surge velocity,
//   grad phi = (a^3 / 2 r^3) (3 e_x e - x_hat),  A11 = rho (2/3) pi a^3.
#include <cstdio>

#include "first_order_support.hpp"

using namespace hydra;
using namespace hydra::test;

namespace {

const Vec3 centre(0, 0, -20);

Eigen::Vector3d dipole_velocity(const Vec3& x) {
  const Vec3 d = x - centre;
  const double r = d.norm();
  const Vec3 e = d / r;
  return 0.5 / (r * r * r) * (3.0 * e.x() * e - Vec3::UnitX());
}

FirstOrderSolver sphere_solver(long long panels) {
  const Mesh m = generate_mesh("sphere", {{"radius", 1.0}, {"centre_z", centre.z()}, {"panels", panels}});
  SolverOptions options;
  options.velocities = true;
  return FirstOrderSolver({body("sphere", m, centre)}, water(), deep_water(), options);
}

}  // namespace

// Surface velocity of the source formulation at the panel centroids: the
// collocation error is O(h) (Hess & Smith 1964): quadrupling the panel count
// must cut the error by 1.6x or more, and on ~1200 panels it must be within
// 3% of the peak velocity |U|.
TEST(Velocities, SurfaceVelocityOfATranslatingSphere) {
  double previous = 1.0;
  for (long long panels : {300LL, 1200LL}) {
    const auto solver = sphere_solver(panels);
    const auto sol = solver.solve(kInfiniteFrequency, {});
    const FlowValues flow = sol.panel_flow();
    double worst = 0;
    const auto& P = sol.geometry().panels;
    for (std::size_t i = 0; i < P.size(); ++i) {
      // The analytic value on the sphere at the centroid's direction.
      const Vec3 on_sphere = centre + (P[i].centroid - centre).normalized();
      const Vec3 exact = dipole_velocity(on_sphere);
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(flow.velocity[c](i, 0) - exact[c]));
    }
    std::printf("%lld panels: max |grad phi - exact| = %.4f (peak 1)\n", panels, worst);
    EXPECT_LT(worst, previous / 1.6);
    if (panels == 1200) {
      EXPECT_LT(worst, 0.03);
    }
    previous = worst;
  }
}

// Field points in the fluid, 1.5a-3a from the centre: the source
// formulation's centroid-collocation error is O(h), approached from above
// (measured 4.5%, 2.9%, 1.6% of |grad phi| on 300, 1200, 4800 panels, as
// other source-distribution codes are 1.4-2.7% high at 1000 panels): it must
// fall by 1.4x or more from 300 to 1200 panels and be within 3.5% at 1200. The added mass comes from the potential
// formulation: A11 = rho (2/3) pi a^3 within 1%.
TEST(Velocities, FieldPointsAndAddedMassOfATranslatingSphere) {
  const std::vector<Vec3> points = {centre + Vec3(1.5, 0, 0), centre + Vec3(0, 2, 0), centre + Vec3(1, 1, 1),
                                    centre + Vec3(0, 0, 3)};
  double previous = 1.0;
  for (long long panels : {300LL, 1200LL}) {
    const auto solver = sphere_solver(panels);
    const auto sol = solver.solve(kInfiniteFrequency, {});
    const double a11 = 1000.0 * 2.0 / 3.0 * std::numbers::pi;
    if (panels == 1200) {
      EXPECT_NEAR(sol.added_mass()(0, 0), a11, 0.01 * a11);
    }
    const FlowValues f = sol.field_flow(points);
    double worst = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Vec3 d = points[i] - centre;
      const double r = d.norm();
      const double scale = 0.5 / (r * r * r);  // the local velocity scale
      const double phi = -0.5 * d.x() / (r * r * r);
      worst = std::max(worst, std::abs(f.potential(i, 0) - phi) / std::max(std::abs(phi), scale * r));
      const Vec3 v = dipole_velocity(points[i]);
      const Eigen::Vector3cd vh(f.velocity[0](i, 0), f.velocity[1](i, 0), f.velocity[2](i, 0));
      worst = std::max(worst, (vh - v.cast<std::complex<double>>()).norm() / v.norm());
    }
    std::printf("%lld panels: field points, max relative error %.4f\n", panels, worst);
    EXPECT_LT(worst, previous / 1.4);
    previous = worst;
    if (panels == 1200) {
      EXPECT_LT(worst, 0.035);
    }
  }
}

// At a finite frequency the free surface matters and there is no closed
// form: check the velocity field against finite differences of the
// potential field at the same points (consistency of phi and grad phi), and
// that the velocity at the panels satisfies the body condition dphi/dn = q.
TEST(Velocities, GradientIsTheDerivativeOfThePotential) {
  const Mesh m = generate_mesh("hemisphere", {{"panels", 600LL}});
  SolverOptions options;
  options.velocities = true;
  const FirstOrderSolver solver({body("hemi", m)}, water(), deep_water(), options);
  const auto sol = solver.solve(3.0, {0.5});
  const double h = 1e-4;
  const Vec3 x(1.6, 0.4, -0.5);
  std::vector<Vec3> pts = {x};
  for (int c = 0; c < 3; ++c) {
    Vec3 e = Vec3::Zero();
    e[c] = h;
    pts.push_back(x + e);
    pts.push_back(x - e);
  }
  const FlowValues f = sol.field_flow(pts);
  for (int p = 0; p < sol.problem_count(); ++p) {
    // Central differences err by h^2 |phi'''| ~ 1e-8 of the velocity; 1e-10 absolute
    // floor for problems (roll about the axis of a hemisphere) whose flow is zero.
    const double scale =
        std::abs(f.velocity[0](0, p)) + std::abs(f.velocity[1](0, p)) + std::abs(f.velocity[2](0, p)) + 1e-5;
    for (int c = 0; c < 3; ++c) {
      const std::complex<double> fd = (f.potential(1 + 2 * c, p) - f.potential(2 + 2 * c, p)) / (2 * h);
      EXPECT_LT(std::abs(fd - f.velocity[c](0, p)), 1e-5 * scale) << "problem " << p << " component " << c;
    }
  }
  const FlowValues on = sol.panel_flow();
  const auto& P = sol.geometry().panels;
  for (int p = 0; p < sol.problem_count(); ++p)
    for (std::size_t i = 0; i < P.size(); i += 37) {
      const std::complex<double> vn = on.velocity[0](i, p) * P[i].normal.x() + on.velocity[1](i, p) * P[i].normal.y() +
                                      on.velocity[2](i, p) * P[i].normal.z();  // the collocation equation itself
      EXPECT_LT(std::abs(vn - sol.panel_normal_velocity()(i, p)), 1e-8 * (1 + std::abs(vn)));
    }
  const FlowValues wl = sol.waterline_flow();
  EXPECT_EQ(wl.potential.rows(), static_cast<Eigen::Index>(sol.geometry().waterline.size()));
  EXPECT_GT(wl.potential.rows(), 0);
}

// field_flow() keeps its results with the solution (drift methods ask once
// per heading): asking again for the same points gives the same values; other
// points are evaluated anew; new sources (set_sources) drop what was kept, so
// doubled sources give doubled flows, not the kept ones.
TEST(Velocities, FieldFlowIsKeptPerPointsAndDroppedWithNewSources) {
  const Mesh m = generate_mesh("sphere", {{"radius", 1.0}, {"centre_z", centre.z()}, {"panels", 300LL}});
  SolverOptions options;
  options.velocities = true;
  const auto green = deep_water();
  const FirstOrderSolver solver({body("sphere", m, centre)}, water(), green, options);
  auto sol = solver.solve(kInfiniteFrequency, {});
  const std::vector<Vec3> a = {centre + Vec3(1.5, 0, 0), centre + Vec3(0, 2, 0.5)}, b = {centre + Vec3(0, 0, 3)};
  const FlowValues fa = sol.field_flow(a), fb = sol.field_flow(b);
  EXPECT_EQ(sol.field_flow(a).velocity[0], fa.velocity[0]);
  EXPECT_NE(fa.velocity[0](0, 0), fb.velocity[0](0, 0));
  EXPECT_NEAR(fa.velocity[0](0, 0).real(), dipole_velocity(a[0]).x(), 0.03);
  FirstOrderAccess::set_sources(sol, 2.0 * sol.panel_sources(), solver.kernel());
  const FlowValues doubled = sol.field_flow(a);
  for (int c = 0; c < 3; ++c) EXPECT_TRUE(doubled.velocity[c].isApprox(2.0 * fa.velocity[c], 1e-14));
}
