#pragma once
// The topology of a panel surface: which panels share an edge and whether
// they run it in opposite directions (consistently oriented neighbours).
// Moved here from the STL reader so that a mesh is checked in core, after a
// future repair step and before it is clipped (shaping.hpp).

#include "hydra/mesh/mesh.hpp"

namespace hydra {

// Refuses (InputError at the second panel's line, naming both panels) two
// neighbouring panels that run their shared edge in the same direction: their
// normals point to opposite sides of the surface (or the surface folds onto
// itself), so no clip, volume or normal direction of it means anything.
// Vertices are shared by equal coordinates (an STL is welded when read).
// An edge of several closed surfaces (two boxes touching) is accepted when
// run as often one way as the other; panels lying on z = 0 (a lid, WAMIT's
// IRR = 1 layout, whose orientation does not matter) and a panel given twice
// (the mesh checks' duplicate) are not judged.
// Returns whether the surface is closed (every edge shared by two panels).
bool check_orientation(const Mesh& mesh);

}  // namespace hydra
