// The defaults and one-entry helpers of hydra::GreenKernel (green_function.hpp).
#include <fmt/format.h>

#include "hydra/error.hpp"
#include "hydra/greens/green_function.hpp"

namespace hydra {

GreenKernel::~GreenKernel() = default;

double GreenKernel::centroid_weight(int, const Vec3&, const WaveFrequency&) const { return 0.0; }

KernelPoint GreenKernel::centroid_point(int panel, const Vec3&, const WaveFrequency&) const {
  throw Error(
      fmt::format("green kernel: centroid_point() asked for panel {}, but this kernel integrates no panel by "
                  "its centroid alone (centroid_weight() is 0)",
                  panel));
}

void GreenKernel::waterline_block(const WaterlineRequest&, const WaveFrequency&, WaveBlock&) const {
  throw Error(
      "green kernel: waterline integrals belong to the forward-speed problem, and this Green function has "
      "none (KernelProperties::forward_speed is false)");
}

PanelInfluence GreenKernel::rankine_influence(int panel, const Vec3& x) const {
  Eigen::MatrixXd single(1, 1), dipole(1, 1), gx(1, 1), gy(1, 1), gz(1, 1);
  RankineBlock block{single, dipole, gx, gy, gz};
  const int panels[] = {panel};
  const Vec3 points[] = {x};
  rankine_block({panels, points}, block);
  return {single(0, 0), dipole(0, 0), Eigen::Vector3cd(gx(0, 0), gy(0, 0), gz(0, 0))};
}

PanelInfluence GreenKernel::wave_influence(int panel, const Vec3& x, const WaveFrequency& frequency) const {
  Eigen::MatrixXcd single(1, 1), dipole(1, 1), gx(1, 1), gy(1, 1), gz(1, 1);
  WaveBlock block{single, dipole, gx, gy, gz};
  const int panels[] = {panel};
  const Vec3 points[] = {x};
  wave_block({panels, points}, frequency, block);
  return {single(0, 0), dipole(0, 0), Eigen::Vector3cd(gx(0, 0), gy(0, 0), gz(0, 0))};
}

void refuse_forward_speed(const WaveFrequency& frequency, const char* who) {
  if (frequency.speed != 0.0)
    throw Error(
        fmt::format("{}: asked at forward speed {} m/s; this Green function is the source at rest (no "
                    "KernelProperties::forward_speed)",
                    who, frequency.speed));
}

}  // namespace hydra
