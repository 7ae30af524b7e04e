#pragma once
// First-order solutions for tests of drift methods, Green functions and
// writers: bodies, water and a Green function solved by core's
// boundary-element solver, as in a hydra run, without a config.
//
//   const auto s = solve_first_order(hemisphere_mesh(1.0, 512), 1.2, {.velocities = true});
//   drift_method("near_field")->compute(DriftInput{s, ...}, 0);
#include <memory>
#include <string>
#include <vector>

#include "hydra/bem/first_order.hpp"
#include "hydra/greens/green_function.hpp"
#include "hydra/mesh/mesh.hpp"
#include "hydra/results.hpp"
#include "hydra/testing/plugins.hpp"

namespace hydra::testing {

// The tests' water: rho = 1000 kg/m^3, g = 9.81 m/s^2, infinite depth.
Environment water();

struct TestBody {
  std::string name;
  Mesh mesh;  // the full body, normals into the fluid (mesh.hpp)
  Vec3 reference_point = Vec3::Zero();
  bool fixed = false;
};
TestBody body(const std::string& name, Mesh mesh, const Vec3& reference_point = Vec3::Zero());

struct FirstOrderOptions {
  bool velocities = false;  // also the source formulation: panel_flow(), field_flow() (first_order.hpp)
  bool symmetry = true;     // use the symmetry planes every body's mesh has
};

// Bodies, environment and Green function solved at any frequency: the
// frequency-independent parts are assembled once (in the constructor).
class FirstOrderFixture {
 public:
  FirstOrderFixture(const std::vector<TestBody>& bodies, const Environment& environment,
                    std::shared_ptr<GreenFunction> green, FirstOrderOptions options = {});
  // The Green-function plugin `green` with its defaults.
  FirstOrderFixture(const std::vector<TestBody>& bodies, const Environment& environment, const std::string& green,
                    FirstOrderOptions options = {}, const PluginDirectories& dirs = plugin_directories());

  // Radiation and diffraction at omega [rad/s] (0 and infinity: radiation only).
  FirstOrderSolution solve(double omega, const std::vector<double>& headings_rad) const;
  const BemGeometry& geometry() const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

// One body at one frequency.
struct FirstOrderCase {
  std::string green = "deep_water";  // Green-function plugin
  ParamValues green_params = {};     // over its defaults
  Environment environment = water();
  std::vector<double> headings_rad = {0.0};
  Vec3 reference_point = Vec3::Zero();
  bool fixed = false;
  bool velocities = false;
};
FirstOrderSolution solve_first_order(const Mesh& mesh, double omega, const FirstOrderCase& c = {},
                                     const PluginDirectories& dirs = plugin_directories());

}  // namespace hydra::testing
