// The conditioning pass of the gmsh_remesh plugin (condition.hpp): CGAL 5.5's
// Polygon Mesh Processing, isotropic_remeshing on a Surface_mesh. CGAL is
// header-only here (Epick: filtered predicates, no GMP number in use); this
// translation unit is the plugin's only one that includes it.

#include "condition.hpp"

#include <cmath>
#include <exception>
#include <numbers>
#include <stdexcept>
#include <string>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

namespace hydra_gmsh_remesh {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using Vertex = SurfaceMesh::Vertex_index;
using Edge = SurfaceMesh::Edge_index;
namespace PMP = CGAL::Polygon_mesh_processing;

}  // namespace

Soup condition(const Soup& input, const ConditionOptions& options, ConditionStats& stats) {
  stats = {};
  try {
    std::vector<Point> points;
    points.reserve(input.points.size());
    for (const auto& p : input.points) points.emplace_back(p[0], p[1], p[2]);
    std::vector<std::vector<std::size_t>> polygons;
    polygons.reserve(input.triangles.size());
    for (const auto& t : input.triangles)
      polygons.push_back(
          {static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2])});
    // Welded and consistently oriented already; a pinched vertex (two fans
    // meeting in a point) is duplicated by orient_polygon_soup.
    if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
      PMP::orient_polygon_soup(points, polygons);
      if (!PMP::is_polygon_soup_a_polygon_mesh(polygons))
        throw std::runtime_error("the triangles do not form a manifold surface");
    }
    SurfaceMesh mesh;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);

    auto constrained_edge = mesh.add_property_map<Edge, bool>("e:hydra_constrained", false).first;
    auto constrained_vertex = mesh.add_property_map<Vertex, bool>("v:hydra_constrained", false).first;
    // The border edges only. The sharp edges (PMP::detect_sharp_edges) are
    // not constrained: on a CAD tessellation they include its folded slivers
    // (KCS.stl's sternpost: dihedral angles of 150 to 180 deg between
    // triangles of 0.04 deg), which constrained could be neither flipped nor
    // collapsed away, and Gmsh then fails as before. Unconstrained, the
    // remeshing projects onto the input and keeps its real edges closely
    // enough for Gmsh to find them again at feature_angle.
    for (const Edge e : mesh.edges()) {
      const bool border = mesh.is_border(e);
      stats.border_edges += border;
      if (border) constrained_edge[e] = true;
    }
    // The border's corners: where it meets both planes (the waterline's end
    // on the cut plane), leaves a plane, or turns sharply.
    const double cos_turn = std::cos(options.feature_angle * std::numbers::pi / 180.0);
    const auto on_z0 = [&](const Point& p) { return std::abs(p.z()) <= options.plane_tol; };
    const auto on_y0 = [&](const Point& p) { return options.cut_at_y0 && std::abs(p.y()) <= options.plane_tol; };
    for (const Vertex v : mesh.vertices()) {
      SurfaceMesh::Halfedge_index h;  // the border halfedge into v, if any
      for (const auto g : mesh.halfedges_around_target(mesh.halfedge(v)))
        if (mesh.is_border(g)) {
          h = g;
          break;
        }
      if (!h.is_valid()) continue;
      const Point& p = mesh.point(v);
      const Point& prev = mesh.point(mesh.source(h));
      const Point& next = mesh.point(mesh.target(mesh.next(h)));
      bool fixed = on_z0(p) && on_y0(p);
      fixed = fixed || (on_z0(p) && !(on_z0(prev) && on_z0(next))) || (on_y0(p) && !(on_y0(prev) && on_y0(next)));
      const auto a = p - prev, b = next - p;
      const double la = std::sqrt(a.squared_length()), lb = std::sqrt(b.squared_length());
      fixed = fixed || (options.feature_angle > 0.0 && la > 0.0 && lb > 0.0 && (a * b) / (la * lb) < cos_turn);
      if (fixed) constrained_vertex[v] = true, ++stats.fixed_vertices;
    }

    PMP::isotropic_remeshing(faces(mesh), options.target_edge_length, mesh,
                             PMP::parameters::number_of_iterations(options.iterations)
                                 .edge_is_constrained_map(constrained_edge)
                                 .vertex_is_constrained_map(constrained_vertex)
                                 .protect_constraints(false)
                                 .collapse_constraints(true));
    mesh.collect_garbage();

    Soup out;
    out.points.reserve(mesh.number_of_vertices());
    for (const Vertex v : mesh.vertices()) {
      const Point& p = mesh.point(v);
      out.points.push_back({p.x(), p.y(), p.z()});
    }
    out.triangles.reserve(mesh.number_of_faces());
    for (const auto f : mesh.faces()) {
      std::array<int, 3> t{};
      int k = 0;
      for (const Vertex v : mesh.vertices_around_face(mesh.halfedge(f))) {
        if (k == 3) throw std::runtime_error("a face with more than three vertices");
        t[k++] = static_cast<int>(v.idx());
      }
      if (k != 3) throw std::runtime_error("a face with fewer than three vertices");
      out.triangles.push_back(t);
    }
    return out;
  } catch (const std::runtime_error&) {
    throw;
  } catch (const std::exception& e) {  // CGAL's failed preconditions and assertions
    throw std::runtime_error(e.what());
  }
}

}  // namespace hydra_gmsh_remesh
