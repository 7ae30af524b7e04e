#pragma once
// The first-order solution at one frequency, and core's post-processing API
// that result code and drift plugins read it through.
//
// Problems are numbered: radiation of body b, dof d (0..5: surge..yaw) is
// problem 6 b + d, with potential per unit velocity (d phi/dn = n_d, the
// generalised normal about the body's reference point); diffraction for
// heading h is problem 6 B + h, with the scattered potential per unit wave
// amplitude (d phi/dn = -d phi_I/dn). Time dependence e^{i omega t}.

#include <array>
#include <complex>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "hydra/bem/waves.hpp"
#include "hydra/environment.hpp"
#include "hydra/greens/green_function.hpp"
#include "hydra/mesh/mesh.hpp"

namespace hydra {

// Geometry shared by every frequency: all bodies' panels in one list.
struct BemGeometry {
  std::vector<Panel> panels;
  std::vector<int> body_of_panel;
  std::vector<std::string> body_names;
  std::vector<Vec3> reference_points;       // per body
  std::vector<bool> fixed;                  // per body
  Eigen::MatrixXd generalised_normals;      // panels x 6B: (n, (x - r_b) x n) on body b's panels, 0 elsewhere
  std::vector<WaterlineSegment> waterline;  // every body's, WaterlineSegment::panel indexes `panels`
  int body_count() const { return static_cast<int>(body_names.size()); }
  int panel_count() const { return static_cast<int>(panels.size()); }
};

// Potential and velocity of every problem at a set of points (points x problems).
struct FlowValues {
  Eigen::MatrixXcd potential;
  std::array<Eigen::MatrixXcd, 3> velocity;  // x, y, z components of grad phi
};

// Which form of the Kochin function (FirstOrderSolution::kochin()).
enum class KochinForm { green_identity, sources };

class FirstOrderSolution {
 public:
  FirstOrderSolution(std::shared_ptr<const BemGeometry> geometry, Environment environment, double omega,
                     std::vector<double> headings_rad, Eigen::MatrixXcd potential, Eigen::MatrixXcd normal_velocity);

  double omega() const { return omega_; }
  double wavenumber() const { return k_; }
  bool limiting_frequency() const { return omega_ == 0.0 || !std::isfinite(omega_); }
  const Environment& environment() const { return environment_; }
  const BemGeometry& geometry() const { return *geometry_; }
  const std::vector<double>& headings() const { return headings_; }  // rad
  int body_count() const { return geometry_->body_count(); }
  int radiation_count() const { return 6 * body_count(); }
  int problem_count() const { return static_cast<int>(potential_.cols()); }
  int radiation_problem(int body, int dof) const { return 6 * body + dof; }
  int diffraction_problem(int heading) const { return radiation_count() + heading; }

  // Potential on the panels (panels x problems), at the panel centroids, and
  // the normal velocity dphi/dn it satisfies there (the boundary condition).
  const Eigen::MatrixXcd& panel_potential() const { return potential_; }
  const Eigen::MatrixXcd& panel_normal_velocity() const { return normal_velocity_; }
  // Incident wave potential and its normal derivative on the panels (panels x headings).
  Eigen::MatrixXcd incident_potential() const;
  Eigen::MatrixXcd incident_normal_velocity() const;

  // 6B x 6B added mass [SI] and radiation damping [SI] about each body's
  // reference point: A - i B / omega = -rho ∫ phi_j n_i dS.
  Eigen::MatrixXd added_mass() const;
  Eigen::MatrixXd damping() const;
  // 6B x headings exciting forces per unit amplitude: X = i omega rho ∫ phi n dS
  // (Froude-Krylov: phi_I; diffraction: the scattered phi_D; total: both).
  Eigen::MatrixXcd froude_krylov() const;
  Eigen::MatrixXcd diffraction_force() const;
  Eigen::MatrixXcd excitation() const { return froude_krylov() + diffraction_force(); }
  // The same total from the radiation potentials only (Haskind relation):
  // X_i = i omega rho ∫ (phi_I n_i - phi_i dphi_I/dn) dS.
  Eigen::MatrixXcd haskind_excitation() const;

  // Pressure -rho dPhi/dt = -i omega rho phi on the panels (panels x problems),
  // per unit velocity (radiation) or unit wave amplitude (diffraction).
  Eigen::MatrixXcd panel_pressure() const;

  // Fluid velocities need the source formulation (SolverOptions::velocities).
  // field_flow() evaluates the influence of every panel at every point (cost
  // ~ one assembly for as many points as panels); its results are kept with
  // the solution (and its copies) for the points asked, so that a drift
  // method called once per heading, or several methods, pay it once.
  bool has_velocities() const;
  // Source strengths (problems in columns): the hull's panels (geometry().panels),
  // then, with an irregular-frequency lid, the lid's panels (solver.hpp).
  const Eigen::MatrixXcd& panel_sources() const;
  // grad phi at the panel centroids (the limit from the fluid side).
  FlowValues panel_flow() const;
  // phi and grad phi at points in the fluid (off the hull).
  FlowValues field_flow(const std::vector<Vec3>& points) const;
  // phi and grad phi at the waterline segments' midpoints (geometry().waterline):
  // the velocity of the adjacent panel, phi extrapolated to the waterline from
  // its centroid with that velocity (second-order in the panel size).
  FlowValues waterline_flow() const;
  // The same from panel values already computed (panel_flow()), without
  // evaluating the influences again.
  FlowValues waterline_flow(const FlowValues& on_panels) const;

  // Combination weights w (problems) of the total disturbance potential for
  // heading h with motions `rao` (6B x headings): phi_D + sum_j i omega xi_j phi_j
  // = sum_p w_p phi_p. Add the incident wave (incident_flow) for the total.
  Eigen::VectorXcd total_weights(const Eigen::MatrixXcd& rao, int heading) const;
  // Incident wave potential and velocity at points for heading h (points x 1).
  FlowValues incident_flow(const std::vector<Vec3>& points, int heading) const;
  // Total flow (incident + diffracted + radiated by the motions) from values
  // of every problem at some points: combines `disturbance` with
  // total_weights() and adds incident_flow() at `points`.
  FlowValues total_flow(const FlowValues& disturbance, const std::vector<Vec3>& points, const Eigen::MatrixXcd& rao,
                        int heading) const;

  // Kochin function of problem p at directions theta [rad], k the wavenumber:
  //   H(theta) = ∫_S (phi d/dn - dphi/dn) f(zeta) e^{i k (xi cos theta + eta sin theta)} dS ,
  //   f(z) = cosh k(z + h) / cosh kh  (e^{k z} in deep water),
  // so that far away phi ~ -(i K_e / 2) sqrt(2 / (pi k R)) e^{-i (k R - pi/4)} f(z) H(theta)
  // (from Green's identity 4 pi phi = ∫ (phi dG/dn - G dphi/dn) dS and the far field
  // -2 pi i C0 cosh k(z+h) cosh k(zeta+h) H0^(2)(kR) of G, John 1950), with
  //   K_e = C0 cosh^2 kh = k / (2 n tanh kh),  n = (1/2)(1 + 2kh / sinh 2kh)   (K_e = K deep).
  // The mean power radiated by a unit velocity amplitude is (rho omega K_e / (8 pi)) ∫ |H|^2 dtheta.
  // Two forms (KochinForm), one far field for the exact solution:
  //  - green_identity: the integral above over the hull, phi constant on each panel (the
  //    potential formulation's), dphi/dn the body condition, at the panels' centroids;
  //  - sources (the source formulation, has_velocities()): H(theta) = 4 pi sum_j sigma_j
  //    ∫_{P_j} f(zeta) e^{i k (xi cos theta + eta sin theta)} dS over the hull's and the lid's
  //    panels, each by a degree-2 rule (panel_quadrature.hpp): the exact far field of the
  //    flow field_flow() evaluates, which near_field and middle_field integrate.
  // For the discrete solutions they differ by the discretisation error: on a hull with sharp
  // edges (the KCS's stem and stern) green_identity converges at first order in the panel
  // size, and the far-field drift, a near cancellation in short waves, was 75 % off the other
  // methods at lambda / L = 0.2 on 2,558 panels, sources 3 % (docs/validation.md, "kcs").
  Eigen::VectorXcd kochin(int problem, const std::vector<double>& thetas) const;  // green_identity
  // The Kochin function of the combination sum_p w_p phi_p of the problems
  // (`weights`: problem_count(), e.g. total_weights() for the total
  // disturbance): one pass over the panels whatever the number of problems.
  // KochinForm::sources needs the source solution (Error otherwise).
  Eigen::VectorXcd kochin(const Eigen::VectorXcd& weights, const std::vector<double>& thetas,
                          KochinForm form = KochinForm::green_identity) const;
  // K_e above [1/m] (K = omega^2/g in deep water).
  double kochin_factor() const;

 private:
  Eigen::MatrixXcd pressure_integral(const Eigen::MatrixXcd& potentials) const;  // ∫ phi n_i dS, 6B x cols
  std::shared_ptr<const BemGeometry> geometry_;
  Environment environment_;
  double omega_, k_;
  std::vector<double> headings_;
  Eigen::MatrixXcd potential_;
  Eigen::MatrixXcd normal_velocity_;
  // What the solver leaves beside the physics (source strengths, the Green
  // function they radiate through, symmetry orbits, timings): core-only
  // (core/src/bem/first_order_internal.hpp), so that a drift method or a
  // writer never compiles against solver bookkeeping.
  struct SolverState;
  friend struct FirstOrderAccess;
  std::shared_ptr<const SolverState> solver_;
  struct FlowCache;  // first_order.cpp: field_flow() results by their points
  std::shared_ptr<FlowCache> flow_cache_;
  FlowValues cached_flow(const std::vector<Vec3>& points, bool hull_centroids) const;
  FlowValues evaluate_field_flow(const std::vector<Vec3>& points) const;
  FlowValues evaluate_centroid_flow_by_symmetry() const;
};

}  // namespace hydra
