#pragma once
// The run as one prepared object: everything a run makes and checks before
// any frequency is solved, so that a run fails after it only by frequency,
// at run time (docs/errors.md, "Incomplete runs"). `hydra check` is
// prepare_run and nothing else: a config it accepts is a config `hydra run`
// accepts (docs/architecture.md, "The path of data through one run").

#include <memory>
#include <string>
#include <vector>

#include "bem/motions.hpp"
#include "bem/solver.hpp"
#include "config/config.hpp"
#include "hydra/drift/drift_method.hpp"
#include "hydra/hydrostatics/hydrostatics.hpp"
#include "hydra/io/result_io.hpp"
#include "hydra/mesh/mesh.hpp"
#include "plugin/registry.hpp"
#include "run/memory.hpp"

namespace hydra {

// A plugin object made for the run, with its parameters and where the config
// chose it.
template <class Interface>
struct Instance {
  const LoadedPlugin* plugin = nullptr;  // its descriptor and library
  std::shared_ptr<Interface> object;
  std::string name;  // the plugin's name; a writer's: the output format it writes
  ParamSet params;
  SourceLocation where;
};

// One body, ready to solve: one record of what the solver, the equations of
// motion, the drift methods and the writers take of it.
struct PreparedBody {
  std::string name;
  bool fixed = false;
  SourceLocation mesh_where;  // the config's `mesh` of the body
  Mesh hull;                  // the full body (a half mesh reflected), checked, with its symmetry planes
  Mesh lid;                   // interior lid (irregular frequencies); empty: none
  // The mirror images of the hull's and the lid's panels about the run's
  // planes (PreparedRun::symmetry), matched once with the checks; the solver
  // takes them. Empty without planes.
  SymmetryImages hull_images, lid_images;
  MassProperties mass;  // zero for a fixed body without one
  ExternalForces external;
  Hydrostatics hydrostatics;  // about the reference point (the CoG by default)

  BodyDynamics dynamics() const {
    return {hydrostatics.mass_matrix, hydrostatics.restoring, external.stiffness, external.damping, fixed};
  }
  SolverBody solver_body() const {
    return {name, hull, hydrostatics.reference_point, fixed, lid, hull_images, lid_images};
  }
};

struct PreparedRun {
  explicit PreparedRun(const RunConfig& c) : config(c) {}
  const RunConfig& config;
  std::vector<PreparedBody> bodies;
  Symmetry symmetry;                            // the planes every body has: those the solver uses
  std::vector<Instance<GreenFunction>> greens;  // validated; none for hydrostatics only
  std::vector<Instance<DriftMethod>> drifts;    // none for hydrostatics only
  std::vector<Instance<ResultWriter>> writers;  // one per outputs.formats entry, in its order
  bool panel_fields = false;                    // a writer reads RunResults::panel_fields (panel pressures)
  bool velocities = false;                      // a drift method needs the fluid velocities (source formulation)
  FrequencySize size;                           // of one frequency (memory.hpp); zero for hydrostatics only
};

// Makes and checks, in this order, before any work: the Green functions
// against the environment and the frequencies; each body's mesh (read or
// generated, the mesh checks, its surface closed but where a wetted surface
// ends, a half mesh reflected, its symmetry planes),
// its lid, the sea bed; the Green functions against the panels; the drift
// methods and the writers; the hydrostatics (warnings: equilibrium). Every
// refusal is an InputError naming the file and line of the value at fault
// (or the config's node): the first one found.
PreparedRun prepare_run(const RunConfig& config, const PluginRegistry& registry);

// Reads or generates the body's mesh, checks it (InputError on failure),
// reflects a half/quarter mesh into the full body. Warnings go to the log.
// Panels lying on z = 0 (an interior lid, as in WAMIT IRR = 1 GDFs) are
// split off: into `*file_lid` (reflected like the hull) if the body has
// `lid: true` without a lid file, an InputError naming their line otherwise.
// The surface must be closed but at z = 0, on a half mesh's planes and, in
// finite depth (`environment`), on the sea bed (MeshCheckOptions::closed_surface).
// `omegas`: the frequencies whose shortest wavelength a remesher is told (none: not told).
Mesh load_body_mesh(const BodyConfig& body, const PluginRegistry& registry, Mesh* file_lid = nullptr,
                    const Environment& environment = {}, const std::vector<double>& omegas = {});

// "x = 0", "y = 0", "x = 0 and y = 0" or "no plane", for messages.
std::string symmetry_name(const Symmetry& s);

}  // namespace hydra
