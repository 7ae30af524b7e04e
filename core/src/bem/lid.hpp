#pragma once
// Interior free-surface lids for the removal of irregular frequencies
// (solver.hpp, the extended boundary-integral equation).
//
// A lid is a set of flat panels on z = 0 covering the body's waterplane (the
// part of the mean free surface inside the waterline). make_lid() builds one
// from the waterline of a hull: rings scaled from the waterline polygon
// towards its centroid, radially spaced like the hull panels at the
// waterline (or the hull's mean panel size where that is coarser), with the
// angular count halved inwards wherever the ring is short enough (as the
// primitives' bodies of revolution), so that lid panels stay near-square and
// about the size of the adjacent hull panels. A slender waterplane (length
// at least twice the beam, a ship's) gets columns along x instead, cut
// across y into cells of the hull's mean panel size: rings along rays from
// the centroid would be length / beam times finer across the beam. A
// waterline symmetric about x = 0 or y = 0 gets a lid built on its
// fundamental part and reflected, so that the lid's panels are exact mirror
// images like a symmetric hull's (the solver's symmetry classes use both).

#include "hydra/mesh/mesh.hpp"

namespace hydra {

// The automatic lid of `hull` (a full mesh, normals into the fluid). The
// waterline must be one closed loop, star-shaped about its centroid
// (every edge seen anticlockwise from it); otherwise InputError naming
// `body` and asking for a lid mesh. Lid normals point up (+z).
Mesh make_lid(const Mesh& hull, const std::string& body);

// Checks a given lid: every panel on z = 0 (within 1e-6 of the hull's size)
// and inside the hull's horizontal extent; InputError otherwise.
void check_lid(const Mesh& lid, const Mesh& hull, const std::string& body);

}  // namespace hydra
