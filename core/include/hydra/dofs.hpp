#pragma once
// The six rigid-body degrees of freedom of a body, in HydRA's order (WAMIT's:
// modes 1-6), about its reference point (docs/conventions.md).

#include <array>
#include <string>

namespace hydra {

inline constexpr std::array<const char*, 6> kDofNames = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

// The name of dof `dof` of its body; a dof index over several bodies (6 b + d)
// names d.
inline std::string dof_name(int dof) { return kDofNames[static_cast<std::size_t>(dof % 6)]; }

}  // namespace hydra
