#include "hydra/testing/first_order.hpp"

#include "bem/solver.hpp"

namespace hydra::testing {

Environment water() {
  Environment e;
  e.rho = 1000.0;
  e.g = 9.81;
  return e;
}

TestBody body(const std::string& name, Mesh mesh, const Vec3& reference_point) {
  return TestBody{name, std::move(mesh), reference_point, false};
}

struct FirstOrderFixture::Impl {
  FirstOrderSolver solver;
};

namespace {

std::vector<SolverBody> solver_bodies(const std::vector<TestBody>& bodies) {
  std::vector<SolverBody> out;
  for (const auto& b : bodies) out.push_back(SolverBody{b.name, b.mesh, b.reference_point, b.fixed, Mesh{}});
  return out;
}

}  // namespace

FirstOrderFixture::FirstOrderFixture(const std::vector<TestBody>& bodies, const Environment& environment,
                                     std::shared_ptr<GreenFunction> green, FirstOrderOptions options) {
  SolverOptions o;
  o.velocities = options.velocities;
  o.symmetry = options.symmetry;
  impl_ = std::make_shared<const Impl>(Impl{FirstOrderSolver(solver_bodies(bodies), environment, std::move(green), o)});
}

FirstOrderFixture::FirstOrderFixture(const std::vector<TestBody>& bodies, const Environment& environment,
                                     const std::string& green, FirstOrderOptions options, const PluginDirectories& dirs)
    : FirstOrderFixture(bodies, environment, green_function(green, {}, dirs), options) {}

FirstOrderSolution FirstOrderFixture::solve(double omega, const std::vector<double>& headings_rad) const {
  return impl_->solver.solve(omega, headings_rad);
}

const BemGeometry& FirstOrderFixture::geometry() const { return impl_->solver.geometry(); }

FirstOrderSolution solve_first_order(const Mesh& mesh, double omega, const FirstOrderCase& c,
                                     const PluginDirectories& dirs) {
  TestBody b{"body", mesh, c.reference_point, c.fixed};
  const FirstOrderFixture fixture({b}, c.environment, green_function(c.green, c.green_params, dirs),
                                  FirstOrderOptions{c.velocities, true});
  return fixture.solve(omega, c.headings_rad);
}

}  // namespace hydra::testing
