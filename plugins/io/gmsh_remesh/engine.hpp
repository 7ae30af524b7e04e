#pragma once
// The boundary between the gmsh_remesh plugin and its engine: the plugin
// (gmsh_remesh.cpp) describes itself and reads its parameters without Gmsh,
// and loads the engine library (engine.cpp, libhydra_gmsh_remesh_engine.so,
// beside the plugin) on its first remesh; the engine links Gmsh and CGAL.
// Both are built together, so C++ types cross the boundary.
#include "hydra/mesh/mesh.hpp"
#include "hydra/mesh/remesher.hpp"

struct GmshRemeshOptions {
  long long panels = 2000;
  bool quads = true;
  double waterline_refinement = 2.0, ends_refinement = 2.0, ends_length = 0.15, feature_angle = 60.0,
         panels_per_wavelength = 6.0;
  bool keep_volume = true, condition = true;
};

// The engine's one entry point, exported by name: remeshes `surface` into
// `result` (the contract of hydra::MeshRemesher::remesh; errors thrown).
using GmshRemeshEntry = void(const GmshRemeshOptions&, const hydra::Mesh& surface, const hydra::RemeshContext&,
                             hydra::Mesh& result);
inline constexpr const char* kGmshRemeshEntry = "hydra_gmsh_remesh_run";
inline constexpr const char* kGmshRemeshEngineFile = "libhydra_gmsh_remesh_engine.so";
