#pragma once
// Panel mesh of a body's mean wetted surface.
//
// Conventions (docs/conventions.md): z up, mean free surface z = 0, fluid in
// z < 0. Panels are flat triangles or quadrilaterals whose vertices are
// ordered anticlockwise when seen from the fluid (WAMIT GDF convention), so
// the unit normal points out of the body, into the fluid.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products are used with every panel

namespace hydra {

using Vec3 = Eigen::Vector3d;

struct Panel {
  std::array<Vec3, 4> vertices;  // a triangle repeats no vertex: only the first 3 are used
  int vertex_count = 4;          // 3 or 4
  Vec3 centroid = Vec3::Zero();
  Vec3 normal = Vec3::Zero();  // unit, into the fluid
  double area = 0.0;
  double non_planarity = 0.0;  // largest distance of a vertex from the panel's mean plane [m]
  int source_line = 0;         // line of the input file where the panel starts (0: generated)
};

// Planes of geometric symmetry (WAMIT ISX / ISY): x_plane means the body is
// symmetric about x = 0, y_plane about y = 0.
struct Symmetry {
  bool x_plane = false;
  bool y_plane = false;
};

// A piece of the mean waterline (panel edge lying on z = 0).
struct WaterlineSegment {
  Vec3 start = Vec3::Zero();
  Vec3 end = Vec3::Zero();
  int panel = -1;              // index of the panel the edge belongs to
  Vec3 normal = Vec3::Zero();  // unit horizontal normal, out of the body
  double length() const { return (end - start).norm(); }
};

class Mesh {
 public:
  Mesh() = default;

  // Builds panels from vertex quadruples (triangles: one vertex repeated, as
  // in GDF). Computes centroid, normal, area and non-planarity of each.
  // `source_lines`, if not empty, gives the input line of each panel.
  static Mesh from_quads(const std::vector<std::array<Vec3, 4>>& quads, const std::vector<int>& source_lines = {});

  const std::vector<Panel>& panels() const { return panels_; }
  std::size_t size() const { return panels_.size(); }

  // Symmetry planes the stored panels describe only half/quarter of.
  // Set by readers of half meshes (GDF ISX/ISY = 1); reflect() clears it.
  const Symmetry& stored_symmetry() const { return stored_symmetry_; }
  void set_stored_symmetry(const Symmetry& s) { stored_symmetry_ = s; }

  // Symmetry the full body has (kept after reflect() for later use by the solver).
  const Symmetry& symmetry() const { return symmetry_; }
  void set_symmetry(const Symmetry& s) { symmetry_ = s; }

  // Reflects a half/quarter mesh about its stored symmetry planes into the
  // full body, reversing vertex order so normals keep pointing into the fluid.
  Mesh reflected() const;

  // Scales every coordinate by `factor` (e.g. a mesh drawn in mm).
  Mesh scaled(double factor) const;

  // Translates every vertex by `offset`.
  Mesh translated(const Vec3& offset) const;

  // Panel edges lying on z = 0 within `tolerance` (m).
  std::vector<WaterlineSegment> waterline(double tolerance) const;

  // Largest extent of the mesh (bounding-box diagonal), the length scale of tolerances.
  double characteristic_length() const;

  // WAMIT's ULEN: the length that non-dimensional outputs are scaled by
  // (coordinates are dimensional, in metres). 1 unless a reader sets it.
  double length_scale() const { return length_scale_; }
  void set_length_scale(double ulen) { length_scale_ = ulen; }

  // Where the mesh came from, for error messages ("meshes/hemi.gdf", "generator hemisphere").
  const std::string& source() const { return source_; }
  void set_source(std::string s) { source_ = std::move(s); }

 private:
  std::vector<Panel> panels_;
  Symmetry stored_symmetry_;
  Symmetry symmetry_;
  std::string source_;
  double length_scale_ = 1.0;
};

// Geometry of one flat panel from its vertices (vertex_count 3 or 4).
Panel make_panel(const std::array<Vec3, 4>& vertices, int vertex_count, int source_line = 0);

// Reflections in the vertical symmetry planes, as bit masks: bit 0 reflects
// in x = 0, bit 1 in y = 0 (3: both, a rotation by pi about the z axis).
inline constexpr int kReflectX = 1, kReflectY = 2;
inline int reflection_mask(const Symmetry& s) { return (s.x_plane ? kReflectX : 0) | (s.y_plane ? kReflectY : 0); }
inline Vec3 reflect(Vec3 p, int reflection) {
  if (reflection & kReflectX) p.x() = -p.x();
  if (reflection & kReflectY) p.y() = -p.y();
  return p;
}

// A mesh symmetric about some vertical planes as its fundamental panels
// (centroid x > 0 for the x plane, y > 0 for the y plane, or lying across the
// plane) and their mirror images: images[g][f] is the panel that reflection g
// (a mask within `reflection_mask(planes)`) makes of fundamental panel f;
// images[0] lists the fundamental panels. A panel lying across a plane is its
// own image in it (generated meshes of revolution have such panels). Every
// panel is in exactly one orbit {images[g][f]}.
struct SymmetryImages {
  Symmetry planes;
  std::array<std::vector<int>, 4> images;
  std::size_t fundamental_count() const { return images[0].size(); }
};

// Pairs every panel with its mirror images: centroids and vertices within
// `tolerance` [m], normals and areas agreeing to 1e-6 relative. Returns "" and
// fills `out` when the mesh is symmetric about `planes`, otherwise says which
// panel has no image.
std::string match_symmetry_images(const Mesh& mesh, const Symmetry& planes, double tolerance, SymmetryImages& out);

}  // namespace hydra
