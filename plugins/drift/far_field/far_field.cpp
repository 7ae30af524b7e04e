// The "far_field" drift plugin: mean horizontal drift force and yaw moment
// from the conservation of momentum and angular momentum in the far field
// (Maruo 1960 for Fx, Fy; Newman 1967, "The drift force and moment on ships
// in waves", J. Ship Res. 11, 51-60, for Mz; Mei, Stiassnie & Yue 2005,
// "Theory and applications of ocean surface waves", Sec. 7.4), deep or
// finite depth, from the Kochin function of the total disturbance
//   H(theta) = sum_p w_p H_p(theta),  w = total_weights(rao, h)
// (diffraction + radiation by the motions; first_order.hpp for H_p).
//
// Derivation in OUR convention (e^{+i omega t}, phi_I = (i g / omega) e^{Kz} E,
// E = exp(-i K R cos(theta - beta))). With the far field of first_order.hpp,
//   phi = (i g / omega) e^{Kz} psi,  psi = E + S,  S = D(theta) sqrt(2/(pi K R)) e^{-i(KR - pi/4)},
//   D(theta) = -(omega K / (2 g)) H(theta)            (eta = psi on z = 0).      (1)
// The mean force on the body is minus the mean momentum flux out of a
// vertical cylinder of radius R -> infinity (formulas.md Sec. 5):
//   F = -∫ [ p2 n + rho (dphi/dn) grad phi ] dS - (rho g / 2) ∮ mean(eta^2) n dl ,   (2)
// and the yaw moment minus the flux of angular momentum, in which (x x n)_z = 0
// on the cylinder, so only  M_z = -rho R^2 ∫∫ mean(v_theta v_R) dz dtheta  is left. (3)
// Inserting psi and integrating e^{2Kz} over depth, the S-S products give
// the |D|^2 terms, E-E integrates to zero, and the E-S cross terms are
// evaluated by stationary phase at theta = beta, where
//   ∫ E conj(S) f dtheta -> f(beta) conj D(beta) 2/(K R)
// (the point theta = beta + pi drops out: its amplitude factor (cos theta +
// cos beta), resp. (1 + cos(theta - beta)), vanishes there). Result:
//   Fx = -(rho g/(2 pi K)) ∫ |D|^2 cos theta dtheta - (rho g/K) cos beta Re D(beta)
//   Fy = -(rho g/(2 pi K)) ∫ |D|^2 sin theta dtheta - (rho g/K) sin beta Re D(beta)
//   Mz =  (rho g/(2 pi K^2)) ∫ Im{D' conj D} dtheta + (rho g/K^2) Im D'(beta)
// and with (1), omega^2 = g K:
//   Fx = -(rho K^2/(8 pi)) ∫ |H|^2 cos theta dtheta + (rho omega/2) cos beta Re H(beta)   (4)
//   Fy = -(rho K^2/(8 pi)) ∫ |H|^2 sin theta dtheta + (rho omega/2) sin beta Re H(beta)   (5)
//   Mz =  (rho K/(8 pi))   ∫ Im{H' conj H} dtheta   - (rho omega/(2K)) Im H'(beta)        (6)
// about the origin of the global axes (the Kochin phase reference).
// Finite depth h (k tanh kh = K, f(z) = cosh k(z+h)/cosh kh for e^{Kz}, n =
// C_g/C): the same steps with ∫ f^2 dz = n tanh(kh)/k for 1/(2K) and the
// vertical velocity f' no longer equal to k f. The S-S and E-S terms of (2)
// then carry [k^2 ∫f^2 - ∫f'^2] (g/omega)^2 + 1 = 2kh/sinh 2kh + 1 = 2n where
// deep water has 1, so the D-forms above gain a factor 2n (1/K -> 1/k), and
// (3) the same factor through ∫ f^2 dz. With D = -(omega K_e/(2g)) H,
// K_e = k/(2n tanh kh) (first_order.hpp), they become
//   Fx = -(rho k K_e/(8 pi)) ∫ |H|^2 cos theta dtheta + (rho omega/(2 tanh kh)) cos beta Re H(beta)   (4')
//   Fy = -(rho k K_e/(8 pi)) ∫ |H|^2 sin theta dtheta + (rho omega/(2 tanh kh)) sin beta Re H(beta)   (5')
//   Mz =  (rho K_e/(8 pi))   ∫ Im{H' conj H} dtheta   - (rho omega/(2 k tanh kh)) Im H'(beta)         (6')
// which are (4)-(6) when kh -> infinity; for a fixed body, with the optical
// theorem, (4') is the energy form of formulas.md Sec. 2-3 (factor n). Checks:
// without absorption the optical theorem ∫|H|^2 = (4 pi omega/K^2) Re H(beta)
// turns (4) into the energy form of formulas.md Sec. 3 (n = 1/2); translating
// a body by (x0, y0) multiplies H by exp(iK(x0 (cos theta - cos beta) + y0 (sin theta
// - sin beta))) and (6) changes by exactly x0 Fy - y0 Fx. The interference
// terms are kept, so (4)-(6) hold for bodies that absorb power (external
// damping) too.
//
// Quadrature: H(theta) of a body within radius r of the origin is an entire
// periodic function whose Fourier coefficients c_m decay faster than
// exponentially beyond |m| ~ K r, so the N-point periodic trapezoidal rule
// (and the spectral derivative H') is exact to round-off once N > 2 K r + ~40.
// The plugin checks this from the computed spectrum.
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "hydra/drift/drift_method.hpp"
#include "hydra/error.hpp"

namespace {

using Cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;

// Largest fraction of sum |c_m|^2 allowed in |m| > N/4 before the angular
// grid is declared too coarse: the decay beyond |m| ~ K r is super-exponential,
// so a resolved spectrum is far below this.
constexpr double kSpectralTailTolerance = 1e-12;

std::vector<double> uniform_directions(int n) {
  std::vector<double> t(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) t[static_cast<std::size_t>(j)] = 2 * kPi * j / n;
  return t;
}

// Fourier coefficients c_m, m = -N/2 .. N/2 - 1 stored at index m + N/2, of
// H(theta_j) = sum_m c_m e^{i m theta_j} on the uniform grid: a plain DFT
// with the N roots of unity tabulated (N is a few hundred to a few thousand,
// once per heading).
std::vector<Cd> fourier_coefficients(const Eigen::VectorXcd& H) {
  const int n = static_cast<int>(H.size());
  std::vector<Cd> root(static_cast<std::size_t>(n));
  for (int q = 0; q < n; ++q) root[static_cast<std::size_t>(q)] = std::polar(1.0, -2 * kPi * q / n);
  std::vector<Cd> c(static_cast<std::size_t>(n), 0.0);
  for (int k = 0; k < n; ++k) {
    const long long m = k - n / 2;
    Cd sum = 0.0;
    for (int j = 0; j < n; ++j) sum += H[j] * root[static_cast<std::size_t>(((m * j) % n + n) % n)];
    c[static_cast<std::size_t>(k)] = sum / static_cast<double>(n);
  }
  return c;
}

// Whether the spectrum's energy beyond |m| = N/4 is negligible (the grid resolves H).
bool resolved(const std::vector<Cd>& c) {
  const int n = static_cast<int>(c.size());
  double all = 0.0, tail = 0.0;
  for (int k = 0; k < n; ++k) {
    const double e = std::norm(c[static_cast<std::size_t>(k)]);
    all += e;
    if (std::abs(k - n / 2) > n / 4) tail += e;
  }
  return tail <= kSpectralTailTolerance * all;
}

[[noreturn]] void fail_unresolved(int n, double K) {
  throw hydra::Error("far_field: the Kochin function at K = " + std::to_string(K) +
                     " rad/m is not resolved by `directions` = " + std::to_string(n) +
                     " (the body extends too far from the origin in wavelengths); increase `directions` "
                     "to more than 4 K r_max + 80, or set it to 0 (automatic)");
}

// The body's largest horizontal distance from the origin (Kochin functions
// vary on the angular scale 1 / (K r_max)).
double horizontal_extent(const hydra::FirstOrderSolution& s) {
  double r = 0.0;
  for (const auto& p : s.geometry().panels)
    for (int k = 0; k < p.vertex_count; ++k) r = std::max(r, std::hypot(p.vertices[k].x(), p.vertices[k].y()));
  return r;
}

// Directions for `directions` = 0: the spectrum of H(theta) ends near
// |m| = K r_max, so 4 K r_max + 80 (a multiple of 8, at least 64) resolves it;
// doubled while it does not.
constexpr int kAutomaticDoublings = 4;
int first_automatic_directions(double K, double r_max) {
  const double n = std::max(64.0, 4.0 * K * r_max + 80.0);
  return 8 * static_cast<int>(std::ceil(n / 8.0));
}

struct FarField {
  double fx, fy, mz;  // about the origin
};

// Equations (4)-(6) above from the samples H_j on the grid, H(beta), and the spectrum.
// `k` the wavenumber, `K_e` the Kochin factor (first_order.hpp), `tanh_kh` 1 in deep water.
FarField far_field_drift(const Eigen::VectorXcd& H, Cd H_beta, const std::vector<Cd>& c, double beta, double rho,
                         double omega, double k, double K_e, double tanh_kh) {
  const int n = static_cast<int>(H.size());
  double int_cos = 0.0, int_sin = 0.0;
  for (int j = 0; j < n; ++j) {
    const double t = 2 * kPi * j / n, h2 = std::norm(H[j]);
    int_cos += h2 * std::cos(t), int_sin += h2 * std::sin(t);
  }
  int_cos *= 2 * kPi / n, int_sin *= 2 * kPi / n;
  // ∫ Im{H' conj H} = 2 pi sum m |c_m|^2 (Parseval); H'(beta) = sum i m c_m e^{i m beta}.
  // The Nyquist term m = -N/2 is left out of both: its derivative is ambiguous and it is ~0 when resolved.
  double int_moment = 0.0;
  Cd dH_beta = 0.0;
  for (int k = 1; k < n; ++k) {
    const int m = k - n / 2;
    int_moment += m * std::norm(c[static_cast<std::size_t>(k)]);
    dH_beta += Cd(0.0, m) * c[static_cast<std::size_t>(k)] * std::polar(1.0, m * beta);
  }
  int_moment *= 2 * kPi;
  const double scattered = rho * k * K_e / (8 * kPi), interference = rho * omega / (2 * tanh_kh);  // (4')-(6')
  return {-scattered * int_cos + interference * std::cos(beta) * H_beta.real(),
          -scattered * int_sin + interference * std::sin(beta) * H_beta.real(),
          scattered / k * int_moment - interference / k * dH_beta.imag()};
}

class FarFieldDrift final : public hydra::DriftMethod {
 public:
  explicit FarFieldDrift(const hydra::ParamSet& p)
      : directions_(static_cast<int>(p.integer("directions"))),
        form_(p.string("kochin") == "sources" ? hydra::KochinForm::sources : hydra::KochinForm::green_identity) {}

  // kochin: sources needs the source solution (a second linear solve, which
  // near_field and middle_field need anyway); green_identity phi and dphi/dn
  // on the panels only.
  bool needs_velocities() const override { return form_ == hydra::KochinForm::sources; }

  std::vector<hydra::DriftValue> compute(const hydra::DriftInput& input, int heading) const override {
    const hydra::FirstOrderSolution& s = input.solution;
    check_applicable(s);
    const double beta = s.headings().at(static_cast<std::size_t>(heading));
    const double K = s.wavenumber(), omega = s.omega(), rho = s.environment().rho;
    const double tanh_kh = s.environment().deep() ? 1.0 : std::tanh(K * s.environment().depth);
    const Eigen::VectorXcd w = s.total_weights(input.rao, heading);
    int n = directions_ > 0 ? directions_ : first_automatic_directions(K, horizontal_extent(s));
    Eigen::VectorXcd H = s.kochin(w, uniform_directions(n), form_);
    std::vector<Cd> c = fourier_coefficients(H);
    for (int doubling = 0; directions_ == 0 && !resolved(c) && doubling < kAutomaticDoublings; ++doubling) {
      n *= 2;
      H = s.kochin(w, uniform_directions(n), form_);
      c = fourier_coefficients(H);
    }
    if (!resolved(c)) fail_unresolved(n, K);
    const Cd H_beta = s.kochin(w, {beta}, form_)[0];  // exact, not interpolated
    const FarField f = far_field_drift(H, H_beta, c, beta, rho, omega, K, s.kochin_factor(), tanh_kh);
    // About the body's reference point r: M_z(r) = M_z(0) - (x_r F_y - y_r F_x).
    const hydra::Vec3& r = s.geometry().reference_points.at(0);
    const double mz = f.mz - (r.x() * f.fy - r.y() * f.fx);
    return {{0, 0, "total", f.fx}, {0, 1, "total", f.fy}, {0, 5, "total", mz}};
  }

 private:
  static void check_applicable(const hydra::FirstOrderSolution& s) {
    if (s.body_count() != 1)
      throw hydra::Error(
          "far_field: the far field gives the total drift on all bodies together, not each body's; "
          "use it with a single body, or use the near_field drift method for several bodies");
    if (s.limiting_frequency())
      throw hydra::Error(
          "far_field: no waves at omega = 0 or infinity (no diffraction solution); "
          "the mean drift is computed at finite frequencies only");
  }
  int directions_;
  hydra::KochinForm form_;
};

const hydra::ParamSpec kDirections{
    "directions",
    hydra::ParamType::integer,
    "",
    0LL,
    0.0,
    100000.0,
    {},
    "number of wave directions of the periodic trapezoidal rule over theta in [0, 2 pi); 0: automatic, "
    "4 K r_max + 80 (r_max the body's horizontal extent from the origin), doubled until resolved"};

const hydra::ParamSpec kKochin{
    "kochin",
    hydra::ParamType::string,
    "",
    std::string("green_identity"),
    {},
    {},
    {"green_identity", "sources"},
    "the Kochin function: green_identity, Green's identity over the hull (within 0.4 % of MacCamy-Fuchs on a "
    "smooth cylinder); sources, the far field of the source solution near_field and middle_field integrate "
    "(converged on hulls with sharp stem and stern, where green_identity converges slowly: docs/drift.md)"};

}  // namespace

HYDRA_PLUGIN({.name = "far_field",
              .version = "1.1.0",
              .summary = "mean drift Fx, Fy, Mz from far-field momentum (Maruo 1960, Newman 1967), deep water, one "
                         "body"},
             hydra::entry<FarFieldDrift>({}, {kDirections, kKochin}))
