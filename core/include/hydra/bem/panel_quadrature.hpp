#pragma once
// Quadrature rules over one flat panel, for Green-function plugins that
// integrate a smooth (wave) part of G numerically: a tensor Gauss-Legendre rule
// on the bilinear map of a quadrilateral, symmetric rules on a triangle.
// Weights carry the Jacobian, so they sum to the panel's area.
#include <array>
#include <vector>

#include "hydra/mesh/mesh.hpp"

namespace hydra::bem {

struct QuadraturePoint {
  Vec3 x;
  double weight;
};

// medium: 2x2 Gauss (quadrilateral) or 3 points (triangle, degree 2);
// fine:   4x4 Gauss (quadrilateral) or 6 points (triangle, degree 4).
enum class QuadratureLevel { medium, fine };

namespace detail {

constexpr std::array<double, 2> kGauss2x = {-0.5773502691896257, 0.5773502691896257};
constexpr std::array<double, 2> kGauss2w = {1.0, 1.0};
constexpr std::array<double, 4> kGauss4x = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                            0.8611363115940526};
constexpr std::array<double, 4> kGauss4w = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                            0.3478548451374538};

template <std::size_t N>
std::vector<QuadraturePoint> quadrilateral_rule(const Panel& p, const std::array<double, N>& xs,
                                                const std::array<double, N>& ws) {
  std::vector<QuadraturePoint> q;
  const auto& v = p.vertices;
  for (std::size_t a = 0; a < N; ++a)
    for (std::size_t b = 0; b < N; ++b) {
      const double s = xs[a], t = xs[b];
      const Vec3 x = 0.25 * ((1 - s) * (1 - t) * v[0] + (1 + s) * (1 - t) * v[1] + (1 + s) * (1 + t) * v[2] +
                             (1 - s) * (1 + t) * v[3]);
      const Vec3 ds = 0.25 * ((1 - t) * (v[1] - v[0]) + (1 + t) * (v[2] - v[3]));
      const Vec3 dt = 0.25 * ((1 - s) * (v[3] - v[0]) + (1 + s) * (v[2] - v[1]));
      q.push_back({x, ws[a] * ws[b] * ds.cross(dt).norm()});
    }
  return q;
}

// Symmetric triangle rules (Strang & Fix 1973): 3 points (degree 2), 6 points (degree 4).
inline std::vector<QuadraturePoint> triangle_rule(const Panel& p, bool fine) {
  const auto& v = p.vertices;
  std::vector<QuadraturePoint> q;
  auto add = [&](double l0, double l1, double w) {
    q.push_back({l0 * v[0] + l1 * v[1] + (1 - l0 - l1) * v[2], w * p.area});
  };
  if (!fine) {
    add(2.0 / 3, 1.0 / 6, 1.0 / 3);
    add(1.0 / 6, 2.0 / 3, 1.0 / 3);
    add(1.0 / 6, 1.0 / 6, 1.0 / 3);
    return q;
  }
  const double a = 0.445948490915965, wa = 0.223381589678011;
  const double b = 0.091576213509771, wb = 0.109951743655322;
  add(a, a, wa), add(1 - 2 * a, a, wa), add(a, 1 - 2 * a, wa);
  add(b, b, wb), add(1 - 2 * b, b, wb), add(b, 1 - 2 * b, wb);
  return q;
}

}  // namespace detail

inline std::vector<QuadraturePoint> panel_rule(const Panel& p, QuadratureLevel level) {
  const bool fine = level == QuadratureLevel::fine;
  if (p.vertex_count == 3) return detail::triangle_rule(p, fine);
  return fine ? detail::quadrilateral_rule(p, detail::kGauss4x, detail::kGauss4w)
              : detail::quadrilateral_rule(p, detail::kGauss2x, detail::kGauss2w);
}

}  // namespace hydra::bem
