#pragma once
// From a surface as read (a closed CAD solid in its own frame, or a wetted
// hull) to the wetted panel mesh a run solves (docs/config.md, "Mesh
// shaping"): in order
//   read -> [repair] -> transforms -> draft -> orientation check -> clip at z = 0
//   -> [half cut at y = 0 -> remesh] -> (the mesh checks, run/prepare.cpp)
// One MeshShaping drives both a run (bodies[i].mesh: transform, draft,
// repair, remesh) and `hydra mesh-info` / `mesh-convert` (--rotate,
// --translate, --mirror, --draft, --repair): one code path.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hydra/error.hpp"
#include "hydra/mesh/mesh.hpp"
#include "hydra/mesh/remesher.hpp"
#include "hydra/plugin/params.hpp"

namespace hydra {

// One step of `transform`, about the origin, in metres and degrees.
struct MeshTransform {
  enum class Kind { rotate, translate, mirror, scale };
  Kind kind = Kind::translate;
  int axis = 0;                // rotate, mirror: 0 x, 1 y, 2 z
  double degrees = 0.0;        // rotate: right-handed about `axis`
  Vec3 offset = Vec3::Zero();  // translate [m]
  double factor = 1.0;         // scale, > 0
  SourceLocation where;
};

// `remesh: {tool: NAME, PARAM: VALUE, ...}`: the remesher plugin that
// provides the tool (docs/meshing.md) and its parameters, validated against
// the plugin's description when the config is read.
struct RemeshRequest {
  std::string tool;
  ParamSet params;
  SourceLocation where;
};

// The remesher a run or `hydra mesh-info`/`mesh-convert` made for a
// RemeshRequest, and what the run tells it (its shortest wavelength).
struct RemeshStep {
  const MeshRemesher* remesher = nullptr;
  RemeshContext context;
};

struct MeshShaping {
  bool repair = false;  // mend what CAD exports break before anything else (mesh/repair.hpp)
  SourceLocation repair_where;
  bool check_orientation = true;  // neighbours oriented alike (a file's surface; generators are by construction)
  std::vector<MeshTransform> transforms;
  std::optional<double> draft;  // [m] > 0: the lowest point moved to z = -draft
  SourceLocation draft_where;
  bool half_y = false;  // keep y >= 0 before remeshing (a body with `symmetry: [y]`)
  std::optional<RemeshRequest> remesh;
};

// The whole pipeline: `read` shaped by `spec`. A mesh entirely at z <= 0 (within
// 1e-6 of its size) without transforms, draft, repair or remesh comes out
// bit for bit as it went in. `name` names the body in messages ("" outside a
// run). `remesh` is required when spec.remesh is set.
Mesh shape_mesh(Mesh read, const MeshShaping& spec, const std::string& name = "", const RemeshStep& remesh = {});

// Each transform applied to every vertex (a half mesh is made whole first
// unless its planes stay: a shift in z, a scale, a mirror in z = 0). A mirror
// reverses every panel's vertex order so that the normals still point out of
// the body.
Mesh apply_transform(const Mesh& mesh, const MeshTransform& t);

// Translated in z so that its lowest vertex (the keel) is at z = -draft.
Mesh put_at_draft(const Mesh& mesh, double draft);

// What clip_at_waterline did, for its log line and tests.
struct ClipReport {
  std::size_t kept = 0, cut = 0, above = 0, deck = 0, pieces = 0;
  bool clipped() const { return cut + above + deck > 0; }
};

// The part of `mesh` below z = 0, cut exactly at z = 0. Only a mesh that
// reaches above z = 0 beyond 1e-6 of its size (the mesh checks' tolerance)
// is clipped; another is returned as it is. Clipping first puts vertices
// within 1e-3 of the median edge of z = 0 onto it (no slivers), drops panels
// above and panels lying on z = 0 (a deck), and cuts those across: a
// triangle gives a triangle or a planar quadrilateral, a quadrilateral up to
// a pentagon, split into a quadrilateral and a triangle along its shorter
// diagonal. The cut points are computed from the edge's lexicographically
// lower end, so both panels of an edge get the same bits and the cut edges
// make the waterline Mesh::waterline finds.
Mesh clip_at_waterline(const Mesh& mesh, ClipReport* report = nullptr);

// The part of `mesh` at y >= 0, cut exactly at y = 0 (the same algorithm in
// y): the half of a hull symmetric about y = 0, remeshed and mirrored by the
// solver's symmetry, so the new panels are symmetric by construction.
Mesh cut_at_plane_y0(const Mesh& mesh, ClipReport* report = nullptr);

}  // namespace hydra
