// The gmsh_remesh plugin: a remesher (hydra/mesh/remesher.hpp) built on
// Gmsh's C++ API and CGAL (docs/meshing.md). This library describes the
// plugin and reads its parameters; the remeshing itself is in the engine
// library beside it (engine.cpp), loaded on the first remesh, so that the
// rest of HydRA never loads Gmsh (0.4 s and 40 MB with its OpenCASCADE and
// FLTK) to list or describe plugins or to run a case that does not remesh.
#include <memory>
#include <mutex>
#include <string>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include "engine.hpp"
#include "hydra/error.hpp"
#include "hydra/mesh/remesher.hpp"

namespace {

// The engine, loaded once per process from the plugin's own directory and
// kept loaded (Gmsh's global state lives in it).
GmshRemeshEntry& engine() {
  static std::once_flag once;
  static std::unique_ptr<boost::dll::shared_library> library;
  static GmshRemeshEntry* entry = nullptr;
  std::call_once(once, [] {
    const boost::dll::fs::path file = boost::dll::this_line_location().parent_path() / kGmshRemeshEngineFile;
    boost::dll::fs::error_code error;
    library = std::make_unique<boost::dll::shared_library>(file, boost::dll::load_mode::rtld_now, error);
    if (error)
      throw hydra::Error("gmsh_remesh: cannot load its engine " + file.string() + ": " + error.message() +
                         "; reinstall HydRA's gmsh_remesh plugin (the engine is built and installed beside it)");
    entry = &library->get<GmshRemeshEntry>(kGmshRemeshEntry);
  });
  if (!entry) throw hydra::Error("gmsh_remesh: its engine failed to load before (see the first error)");
  return *entry;
}

class GmshRemesher final : public hydra::MeshRemesher {
 public:
  explicit GmshRemesher(const hydra::ParamSet& p) {
    o_.panels = p.integer("panels");
    o_.quads = p.boolean("quads");
    o_.waterline_refinement = p.real("waterline_refinement");
    o_.ends_refinement = p.real("ends_refinement");
    o_.ends_length = p.real("ends_length");
    o_.feature_angle = p.real("feature_angle");
    o_.panels_per_wavelength = p.real("panels_per_wavelength");
    o_.keep_volume = p.boolean("keep_volume");
    o_.condition = p.boolean("condition");
  }

  hydra::Mesh remesh(const hydra::Mesh& surface, const hydra::RemeshContext& context) const override {
    hydra::Mesh result;
    engine()(o_, surface, context, result);
    return result;
  }

 private:
  GmshRemeshOptions o_;
};

}  // namespace

HYDRA_PLUGIN(
    {.name = "gmsh_remesh",
     .version = "1.0.0",
     .summary = "remesher of a wetted surface (a CAD STL's) with Gmsh: quadrilateral panels graded to the waterline "
                "and the ends"},
    hydra::entry<GmshRemesher>(
        {.tool = "gmsh",
         .summary = "Gmsh (classifySurfaces, createGeometry, Frontal-Delaunay, Blossom quads): about `panels` "
                    "panels, finer at z = 0 and at the ends"},
        {{"panels",
          hydra::ParamType::integer,
          "",
          2000LL,
          10.0,
          1e6,
          {},
          "target number of panels of the surface given (the result is within about 10 %)"},
         {"quads",
          hydra::ParamType::boolean,
          "",
          true,
          {},
          {},
          {},
          "recombine the triangles into quadrilaterals (Blossom); false: triangles only"},
         {"waterline_refinement",
          hydra::ParamType::real,
          "",
          2.0,
          1.0,
          10.0,
          {},
          "panels at the waterline z = 0 are this many times smaller than the mean (linear over a quarter draft)"},
         {"ends_refinement",
          hydra::ParamType::real,
          "",
          2.0,
          1.0,
          10.0,
          {},
          "panels at the ends of the x extent (bow, stern) are this many times smaller than the mean"},
         {"ends_length",
          hydra::ParamType::real,
          "",
          0.15,
          0.0,
          0.5,
          {},
          "fraction of the x extent over which the size grades from each end to the mean",
          true},
         {"feature_angle",
          hydra::ParamType::real,
          "deg",
          60.0,
          1.0,
          90.0,
          {},
          "edges sharper than this are kept as patch edges (Gmsh classifySurfaces)"},
         {"panels_per_wavelength",
          hydra::ParamType::real,
          "",
          6.0,
          1.0,
          100.0,
          {},
          "the largest panel is at most the run's shortest wavelength over this (when known)"},
         {"keep_volume",
          hydra::ParamType::boolean,
          "",
          true,
          {},
          {},
          {},
          "move the vertices off the surface by their panels' mean chordal gap, along the normal, so that the "
          "panels keep its volume and area; false: every vertex on the surface given"},
         {"condition",
          hydra::ParamType::boolean,
          "",
          true,
          {},
          {},
          {},
          "regularise the input tessellation with CGAL's isotropic remeshing before Gmsh parametrises it (CAD "
          "slivers break Gmsh's reparametrisation)"}}))
