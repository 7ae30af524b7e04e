#pragma once
// What a Green-function plugin keeps per source panel to integrate G over it
// (deep_water, finite_depth): the exact-integration geometry of the panel and
// of its mirror in the free surface (rankine.hpp), and Gauss rules for the
// smooth wave part (panel_quadrature.hpp), with the choice between them by
// distance. The rule (Newman 1985-style distance switching, WAMIT's low-order
// practice): the centroid alone beyond `near_ratio` panel diameters D where
// the wave's scale allows it (kappa D <= single_point_kd, kappa the largest
// wavenumber the kernel varies on), 2x2 / 3-point Gauss from one diameter,
// 4x4 / 6-point nearer. The midpoint rule errs by about
// ((D/R)^2 + (kappa D)^2) / 24.
#include <vector>

#include "hydra/bem/panel_quadrature.hpp"
#include "hydra/bem/rankine.hpp"
#include "hydra/greens/green_function.hpp"

namespace hydra::greens {

struct PanelIntegration {
  bem::PanelGeometry geometry, surface_image;  // the panel and its mirror in z = 0
  Vec3 centroid = Vec3::Zero(), normal = Vec3::UnitZ();
  double diameter = 0.0;
  std::vector<bem::QuadraturePoint> medium, fine;

  // The one-point (centroid) rule applies at x.
  bool one_point(const Vec3& x, double kappa, double near_ratio, double single_point_kd) const {
    return (x - centroid).norm() / diameter >= near_ratio && kappa * diameter <= single_point_kd;
  }
  // The Gauss rule at x where one_point() does not hold.
  const std::vector<bem::QuadraturePoint>& gauss_rule(const Vec3& x) const {
    return (x - centroid).norm() / diameter >= 1.0 ? medium : fine;
  }
};

PanelIntegration make_panel_integration(const Panel& panel);

}  // namespace hydra::greens
