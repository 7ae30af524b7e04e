// Panel geometry, reflection, waterline and mesh checks.
#include <cmath>
#include <functional>
#include <limits>

#include <gtest/gtest.h>

#include "hydra/testing/errors.hpp"
#include "hydra/testing/meshes.hpp"
#include "mesh/checks.hpp"
#include "test_support.hpp"

using hydra::Mesh;
using hydra::Vec3;
using hydra::testing::box_mesh;
using hydra::testing::expect_input_error;

TEST(Panel, UnitSquareHasUnitAreaAndRightHandNormal) {
  const auto p = hydra::make_panel({Vec3(0, 0, -1), Vec3(1, 0, -1), Vec3(1, 1, -1), Vec3(0, 1, -1)}, 4);
  EXPECT_DOUBLE_EQ(p.area, 1.0);
  EXPECT_TRUE(p.normal.isApprox(Vec3(0, 0, 1)));
  EXPECT_TRUE(p.centroid.isApprox(Vec3(0.5, 0.5, -1)));
  EXPECT_EQ(p.non_planarity, 0.0);
}

TEST(Panel, RepeatedVertexMakesATriangle) {
  // GDF stores triangles as quadrilaterals with one vertex repeated.
  const Mesh m = Mesh::from_quads({{Vec3(0, 0, -1), Vec3(2, 0, -1), Vec3(0, 2, -1), Vec3(0, 2, -1)}});
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m.panels()[0].vertex_count, 3);
  EXPECT_DOUBLE_EQ(m.panels()[0].area, 2.0);
  EXPECT_TRUE(m.panels()[0].centroid.isApprox(Vec3(2.0 / 3, 2.0 / 3, -1)));
}

TEST(Panel, TrapezoidCentroidIsAreaWeighted) {
  // Trapezoid with parallel sides 2 (y=0) and 1 (y=1): area 1.5, centroid y = (2*1+1)/(3*(2+1)) * 1 = 4/9.
  const auto p = hydra::make_panel({Vec3(0, 0, -1), Vec3(2, 0, -1), Vec3(1.5, 1, -1), Vec3(0.5, 1, -1)}, 4);
  EXPECT_DOUBLE_EQ(p.area, 1.5);
  EXPECT_NEAR(p.centroid.y(), 4.0 / 9.0, 1e-15);
}

TEST(Panel, NonPlanarQuadReportsItsWarp) {
  const auto p = hydra::make_panel({Vec3(0, 0, -1), Vec3(1, 0, -1), Vec3(1, 1, -0.9), Vec3(0, 1, -1)}, 4);
  EXPECT_NEAR(p.non_planarity, 0.025, 2e-3);  // each vertex ~ a quarter of the 0.1 warp off the mean plane
}

TEST(Mesh, ReflectionRebuildsTheFullBodyWithOutwardNormals) {
  Mesh half = box_mesh(2.0, 1.0, 0.5, 4, 0.5);  // y >= 0 half of the box
  half.set_stored_symmetry({false, true});
  const Mesh full = half.reflected();
  const Mesh reference = box_mesh(2.0, 1.0, 0.5, 4);
  EXPECT_EQ(full.size(), 2 * half.size());
  EXPECT_TRUE(full.symmetry().y_plane);
  EXPECT_FALSE(full.stored_symmetry().y_plane);
  double v_full = 0, v_ref = 0;
  for (const auto& p : full.panels()) v_full += p.centroid.y() * p.normal.y() * p.area;
  for (const auto& p : reference.panels()) v_ref += p.centroid.y() * p.normal.y() * p.area;
  EXPECT_NEAR(v_full, v_ref, 1e-12);
  EXPECT_NEAR(v_full, 1.0, 1e-12);
}

TEST(Mesh, WaterlineOfABoxIsItsPerimeterWithOutwardNormals) {
  const Mesh m = box_mesh(2.0, 1.0, 0.5, 3);
  double length = 0;
  for (const auto& s : m.waterline(1e-9)) {
    length += s.length();
    const Vec3 mid = 0.5 * (s.start + s.end);
    EXPECT_GT(s.normal.dot(mid), 0.0);  // points away from the box centre
    EXPECT_NEAR(s.normal.norm(), 1.0, 1e-14);
    EXPECT_EQ(s.normal.z(), 0.0);
  }
  EXPECT_NEAR(length, 6.0, 1e-12);
}

TEST(Mesh, ScaleAndTranslate) {
  const Mesh m = box_mesh(1.0, 1.0, 1.0, 1).scaled(2.0).translated(Vec3(1, 0, 0));
  double area = 0;
  for (const auto& p : m.panels()) area += p.area;
  EXPECT_NEAR(area, 5 * 4.0, 1e-12);
  EXPECT_NEAR(m.characteristic_length(), 2 * std::sqrt(3.0), 1e-12);
}

namespace {
Mesh with_source(Mesh m) {
  m.set_source("meshes/test.gdf");
  return m;
}
}  // namespace

TEST(MeshChecks, AcceptsAValidBox) { EXPECT_TRUE(hydra::check_mesh(box_mesh(2, 1, 0.5, 2)).empty()); }

TEST(MeshChecks, ZeroAreaPanelNamesFileAndLine) {
  Mesh m = with_source(Mesh::from_quads({{Vec3(0, 0, -1), Vec3(1, 0, -1), Vec3(1, 1, -1), Vec3(0, 1, -1)},
                                         {Vec3(0, 0, -1), Vec3(1, 0, -1), Vec3(2, 0, -1), Vec3(3, 0, -1)}},
                                        {5, 9}));
  expect_input_error([&] { hydra::check_mesh(m); }, {"meshes/test.gdf:9", "panel 2", "zero area"});
}

TEST(MeshChecks, PanelAboveTheFreeSurface) {
  Mesh m = with_source(Mesh::from_quads({{Vec3(0, 0, -1), Vec3(1, 0, -1), Vec3(1, 0, 0.5), Vec3(0, 0, 0.5)}}, {7}));
  expect_input_error([&] { hydra::check_mesh(m); }, {"meshes/test.gdf:7", "above the free surface", "z <= 0"});
}

TEST(MeshChecks, InwardNormalsAreDetectedFromTheVolumeSign) {
  Mesh box = box_mesh(2, 1, 0.5, 2);
  std::vector<std::array<Vec3, 4>> flipped;
  for (const auto& p : box.panels()) flipped.push_back({p.vertices[3], p.vertices[2], p.vertices[1], p.vertices[0]});
  Mesh m = with_source(Mesh::from_quads(flipped));
  expect_input_error([&] { hydra::check_mesh(m); }, {"meshes/test.gdf", "normals point into the body", "reverse"});
}

TEST(MeshChecks, NonFiniteCoordinate) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Mesh m = with_source(Mesh::from_quads({{Vec3(0, 0, -1), Vec3(1, 0, -1), Vec3(1, nan, -1), Vec3(0, 1, -1)}}, {3}));
  expect_input_error([&] { hydra::check_mesh(m); }, {"meshes/test.gdf:3", "non-finite"});
}

TEST(MeshChecks, EmptyMesh) {
  expect_input_error([&] { hydra::check_mesh(with_source(Mesh{})); }, {"meshes/test.gdf", "no panels"});
}

TEST(MeshChecks, WarpedPanelsGiveAWarningNotAnError) {
  std::vector<std::array<Vec3, 4>> quads;
  const Mesh box = box_mesh(2, 1, 0.5, 2);
  for (const auto& p : box.panels()) quads.push_back(p.vertices);
  quads[0][0].x() += 0.05;  // warp one side panel out of its plane
  const auto warnings = hydra::check_mesh(with_source(Mesh::from_quads(quads)));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("not planar"), std::string::npos);
}

// ---- a wetted surface closes but at z = 0 (MeshCheckOptions::closed_surface) ----

namespace {

hydra::MeshCheckOptions closed(double sea_bed_depth = std::numeric_limits<double>::infinity()) {
  hydra::MeshCheckOptions o;
  o.closed_surface = true;
  o.sea_bed_depth = sea_bed_depth;
  return o;
}

// The panels of `m` as quadrilaterals, each on "line" 10 + its index, but
// those `drop` rejects; `shift` moves every vertex.
Mesh rebuilt(const Mesh& m, const std::function<bool(const hydra::Panel&)>& drop = nullptr,
             const Vec3& shift = Vec3::Zero()) {
  std::vector<std::array<Vec3, 4>> quads;
  std::vector<int> lines;
  for (const auto& p : m.panels()) {
    if (drop && drop(p)) continue;
    quads.push_back({p.vertices[0] + shift, p.vertices[1] + shift, p.vertices[2] + shift, p.vertices[3] + shift});
    lines.push_back(10 + static_cast<int>(lines.size()));
  }
  return with_source(Mesh::from_quads(quads, lines));
}

}  // namespace

// Closed but at z = 0 (the open box), at y = 0 where the stored panels are a
// half (ISY), at the sea bed of a bottom-mounted box in finite depth.
TEST(MeshChecks, ClosedSurfaceEndsAtTheWaterlineTheHalfPlaneAndTheSeaBed) {
  EXPECT_NO_THROW(hydra::check_mesh(rebuilt(box_mesh(2, 1, 0.5, 3)), closed()));
  Mesh half = rebuilt(box_mesh(2, 1, 0.5, 3, 0.5));  // y >= 0, no face at y = 0
  expect_input_error([&] { hydra::check_mesh(half, closed()); }, {"meshes/test.gdf:", "open edge", ", 0, "});
  half.set_stored_symmetry({false, true});
  EXPECT_NO_THROW(hydra::check_mesh(half, closed()));
  const Mesh bottomless = rebuilt(box_mesh(2, 1, 0.5, 3), [](const hydra::Panel& p) { return p.normal.z() < -0.5; });
  EXPECT_NO_THROW(hydra::check_mesh(bottomless, closed(0.5)));
  expect_input_error([&] { hydra::check_mesh(bottomless, closed(0.6)); }, {"open edge", "-0.5)", "sea bed z = -0.6 m"});
  expect_input_error([&] { hydra::check_mesh(bottomless, closed()); }, {"open edge", "-0.5)"});
  EXPECT_NO_THROW(hydra::check_mesh(bottomless));  // mesh-info, mesh-convert: not asked
}

// Meshes that do not conform: the end faces of a box in 2 x 2 panels, its
// sides and bottom in 3 x 3 (T-junctions along the four vertical edges),
// and a face tiled by panels whose edges cross each other's.
TEST(MeshChecks, ClosedSurfaceWithPanelsThatDoNotConform) {
  const Mesh coarse = box_mesh(2, 1, 0.5, 2), fine = box_mesh(2, 1, 0.5, 3);
  std::vector<std::array<Vec3, 4>> quads;
  for (const auto& p : coarse.panels())
    if (std::abs(p.normal.x()) > 0.5) quads.push_back(p.vertices);
  for (const auto& p : fine.panels())
    if (std::abs(p.normal.x()) <= 0.5) quads.push_back(p.vertices);
  EXPECT_NO_THROW(hydra::check_mesh(with_source(Mesh::from_quads(quads)), closed()));
}

// A box with one side panel missing (its volumes by x, y, z differ by 6%),
// cut off below z = 0, a single panel: open, the last two without a
// waterline, which the message says.
TEST(MeshChecks, OpenSurfaceNamesThePanelBesideTheHole) {
  const Mesh box = box_mesh(2, 1, 0.5, 3);
  int dropped = -1;
  const Mesh holed = rebuilt(box, [&, i = 0](const hydra::Panel& p) mutable {
    const bool drop = dropped < 0 && p.normal.y() > 0.5 && std::abs(p.centroid.x()) < 1e-9 && p.centroid.z() < -0.2;
    if (drop) dropped = i;
    ++i;
    return drop;
  });
  ASSERT_GE(dropped, 0);
  expect_input_error([&] { hydra::check_mesh(holed, closed()); },
                     {"meshes/test.gdf:", "open edge", "that no other panel shares", "close it"});
  const Mesh sunk = rebuilt(box, nullptr, Vec3(0, 0, -0.1));
  expect_input_error([&] { hydra::check_mesh(sunk, closed()); },
                     {"meshes/test.gdf:", "has an open edge", "no waterline, its highest vertex is at z = -0.1 m"});
  const Mesh flat =
      with_source(Mesh::from_quads({{Vec3(-1, -1, -1), Vec3(1, -1, -1), Vec3(1, 1, -1), Vec3(-1, 1, -1)}}, {5}));
  expect_input_error([&] { hydra::check_mesh(flat, closed()); },
                     {"meshes/test.gdf:5", "panel 1 has an open edge", "may end only at the waterline z = 0"});
}
