#pragma once
// Interface of a remesher plugin: it turns a body's wetted surface as a CAD
// program exports it (a tessellation with slivers, edges from 1e-4 m to
// tens of metres) into a panel mesh fit for the BEM, with the size it is
// given. Config: bodies[i].mesh.remesh: {tool: NAME, PARAM: VALUE, ...};
// the parameters are the plugin's own (hydra describe NAME), given to
// create().

#include <boost/config.hpp>

#include "hydra/mesh/mesh.hpp"
#include "hydra/plugin/plugin.hpp"

namespace hydra {

// What the run knows that the remesher needs beside its parameters.
struct RemeshContext {
  // The shortest wavelength of the run [m] (deep water 2 pi g / omega_max^2,
  // or the finite-depth root), 0 when unknown (`hydra mesh-convert`). A
  // remesher keeps its panels well below it (docs/meshing.md).
  double shortest_wavelength = 0.0;
};

class BOOST_SYMBOL_VISIBLE MeshRemesher : public Plugin {
 public:
  using Spec = RemesherSpec;
  static constexpr PluginRole kRole = PluginRole::mesh_remesher;
  ~MeshRemesher() override;

  // `surface`: the wetted surface after the config's transforms, repair and
  // the clip at z = 0 (and at y = 0 for a half body, `symmetry: [y]`):
  // triangles and planar quadrilaterals, normals into the fluid, open only
  // at z = 0 (the waterline) and on the cut plane y = 0. Returns a new panel
  // mesh of the same surface, normals into the fluid, whose boundary lies
  // on the same planes (every waterline vertex on z = 0 exactly, every cut
  // vertex on y = 0 exactly), with stored_symmetry() and source() copied
  // from `surface`. Errors are hydra::InputError naming surface.source().
  virtual Mesh remesh(const Mesh& surface, const RemeshContext& context) const = 0;
};

}  // namespace hydra
