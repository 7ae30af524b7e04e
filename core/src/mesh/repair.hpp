#pragma once
// Repair of a closed surface as CAD programs export it (`repair: true` in a
// body's mesh, `--repair` of hydra mesh-info and mesh-convert): the defects
// their tessellations typically carry, fixed and reported, never silently.
// Without `repair` such a surface is refused by the orientation and
// closed-surface checks (docs/meshing.md, "Repair").

#include <string>
#include <vector>

#include "hydra/mesh/mesh.hpp"

namespace hydra {

struct RepairOptions {
  double weld_tolerance = 1e-6;  // of the characteristic length: vertices closer are one
  // A hole (a loop of open edges) is filled when it has at most this many
  // edges and its perimeter is at most hole_perimeter of the characteristic
  // length: a gap left by the CAD export, not where the surface really ends
  // (a waterline, the cut of a half hull), which is longer.
  int hole_edges = 16;
  double hole_perimeter = 0.02;
};

// What repair_surface changed, counted by kind, with the input line (STL:
// triangle number) of the first panel of each kind.
struct RepairReport {
  struct Change {
    int count = 0;
    int first_line = 0;
  };
  Change slivers;         // panels of no area once welded: removed
  Change opposite_pairs;  // coincident panels of opposite orientation (a double wall): both removed
  Change duplicates;      // coincident panels of the same orientation: all but one removed
  Change dangling;        // panels hanging off an edge of 3 or more panels by open edges: removed
  Change flipped;         // panels turned to agree with their neighbours and point out of the body
  Change holes;           // small holes closed (count: holes; the panels added are hole_panels)
  int hole_panels = 0;
  int holes_left = 0;         // holes too large to be a CAD gap, left open (the checks report them)
  int non_manifold_left = 0;  // edges still shared by more than two panels
  bool changed() const;
  // One line per kind of change, e.g. "flipped 47 panels (the first: triangle
  // 985) to agree with their neighbours"; empty when nothing changed.
  std::vector<std::string> lines() const;
};

// Repairs `mesh`, in this order: welds vertices, removes slivers, coincident
// panels and dangling fins, makes the orientation agree across every edge
// two panels share and point out of the body (each connected part's enclosed
// volume positive), closes small holes with a fan of triangles about the
// hole's centroid. Panels keep their source lines (new ones have 0); the
// mesh's metadata (source, symmetry, length scale) is kept.
Mesh repair_surface(const Mesh& mesh, RepairReport& report, const RepairOptions& options = {});

}  // namespace hydra
