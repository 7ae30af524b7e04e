// From a CAD surface to a wetted mesh (core/src/mesh/shaping.hpp): the
// transforms, the draft, the clip at z = 0, the cut at y = 0, the orientation
// check, the config keys and their errors; and the quality report
// (core/src/mesh/quality.hpp) with its panels-per-wavelength warning.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "config/config.hpp"
#include "hydra/bem/waves.hpp"
#include "hydra/hydrostatics/hydrostatics.hpp"
#include "hydra/testing/errors.hpp"
#include "hydra/testing/meshes.hpp"
#include "hydra/testing/scratch.hpp"
#include "mesh/checks.hpp"
#include "mesh/quality.hpp"
#include "mesh/shaping.hpp"
#include "mesh/surface_topology.hpp"
#include "plugin/registry.hpp"

namespace fs = std::filesystem;
using hydra::Mesh;
using hydra::MeshShaping;
using hydra::MeshTransform;
using hydra::Vec3;
using hydra::testing::expect_input_error;

namespace {

// The closed box [lo, hi] of n x n quadrilaterals per face, normals out.
Mesh closed_box(const Vec3& lo, const Vec3& hi, int n) {
  const Vec3 centre = 0.5 * (lo + hi);
  std::vector<std::array<Vec3, 4>> quads;
  for (int axis = 0; axis < 3; ++axis)
    for (double value : {lo[axis], hi[axis]}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          std::array<Vec3, 4> q;
          const double us[2] = {lo[u] + (hi[u] - lo[u]) * i / n, lo[u] + (hi[u] - lo[u]) * (i + 1) / n};
          const double vs[2] = {lo[v] + (hi[v] - lo[v]) * j / n, lo[v] + (hi[v] - lo[v]) * (j + 1) / n};
          const int order[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
          for (int k = 0; k < 4; ++k) q[k][axis] = value, q[k][u] = us[order[k][0]], q[k][v] = vs[order[k][1]];
          const Vec3 normal = (q[2] - q[0]).cross(q[3] - q[1]);
          if (normal.dot(0.25 * (q[0] + q[1] + q[2] + q[3]) - centre) < 0) std::swap(q[1], q[3]);
          quads.push_back(q);
        }
    }
  Mesh m = Mesh::from_quads(quads);
  m.set_source("box");
  return m;
}

// Enclosed volume of a closed surface, (1/3) sum x.n dS: positive with normals out.
double enclosed_volume(const Mesh& m) {
  double v = 0.0;
  for (const auto& p : m.panels()) v += p.centroid.dot(p.normal) * p.area / 3.0;
  return v;
}

double total_area(const Mesh& m) {
  double a = 0.0;
  for (const auto& p : m.panels()) a += p.area;
  return a;
}

MeshTransform rotation(int axis, double degrees) {
  MeshTransform t;
  t.kind = MeshTransform::Kind::rotate;
  t.axis = axis;
  t.degrees = degrees;
  return t;
}

MeshTransform mirror(int axis) {
  MeshTransform t;
  t.kind = MeshTransform::Kind::mirror;
  t.axis = axis;
  return t;
}

MeshTransform translation(const Vec3& d) {
  MeshTransform t;
  t.offset = d;
  return t;
}

double lowest(const Mesh& m) {
  double z = 1e300;
  for (const auto& p : m.panels())
    for (int k = 0; k < p.vertex_count; ++k) z = std::min(z, p.vertices[k].z());
  return z;
}

}  // namespace

TEST(Shaping, RotationMovesVerticesAndKeepsNormalsOut) {
  const Mesh box = closed_box(Vec3(0, 0, 0), Vec3(4, 2, 1), 2);  // 4 x 2 x 1, z down frame, keel at z = 0
  const Mesh turned = hydra::apply_transform(box, rotation(0, 180));
  ASSERT_EQ(turned.size(), box.size());
  // About x by 180 degrees: (x, y, z) -> (x, -y, -z), exactly.
  EXPECT_EQ(turned.panels()[5].vertices[2],
            Vec3(box.panels()[5].vertices[2].x(), -box.panels()[5].vertices[2].y(), -box.panels()[5].vertices[2].z()));
  EXPECT_NEAR(enclosed_volume(turned), 8.0, 1e-12);
  for (std::size_t i = 0; i < box.size(); ++i)
    EXPECT_NEAR((turned.panels()[i].normal -
                 Vec3(box.panels()[i].normal.x(), -box.panels()[i].normal.y(), -box.panels()[i].normal.z()))
                    .norm(),
                0.0, 1e-15);
  // About z by 90 degrees, right-handed: x -> y.
  const Mesh quarter = hydra::apply_transform(box, rotation(2, 90));
  const Vec3 v = box.panels()[0].vertices[1], w = quarter.panels()[0].vertices[1];
  EXPECT_EQ(w, Vec3(-v.y(), v.x(), v.z()));
  EXPECT_NEAR(enclosed_volume(quarter), 8.0, 1e-12);
  // An angle off the right ones: cos and sin.
  const Mesh tilted = hydra::apply_transform(box, rotation(1, 30));
  const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
  const Vec3 t = tilted.panels()[3].vertices[2], u = box.panels()[3].vertices[2];
  EXPECT_NEAR((t - Vec3(c * u.x() + s * u.z(), u.y(), -s * u.x() + c * u.z())).norm(), 0.0, 1e-14);
  EXPECT_NEAR(enclosed_volume(tilted), 8.0, 1e-12);
}

TEST(Shaping, MirrorReversesTheVertexOrderSoNormalsStayOut) {
  const Mesh box = closed_box(Vec3(1, 0.5, -2), Vec3(3, 1.5, -1), 2);
  for (int axis = 0; axis < 3; ++axis) {
    SCOPED_TRACE(axis);
    const Mesh m = hydra::apply_transform(box, mirror(axis));
    EXPECT_NEAR(enclosed_volume(m), 2.0, 1e-12);  // positive: normals out
    for (std::size_t i = 0; i < box.size(); ++i) {
      Vec3 image = box.panels()[i].centroid, normal = box.panels()[i].normal;
      image[axis] = -image[axis];
      normal[axis] = -normal[axis];
      EXPECT_NEAR((m.panels()[i].centroid - image).norm(), 0.0, 1e-14);
      EXPECT_NEAR((m.panels()[i].normal - normal).norm(), 0.0, 1e-14);
    }
    EXPECT_NO_THROW(hydra::check_orientation(m));
  }
}

TEST(Shaping, TranslationScaleAndDraft) {
  const Mesh box = closed_box(Vec3(0, 0, 0), Vec3(4, 2, 1), 2);
  const Mesh moved = hydra::apply_transform(box, translation(Vec3(1, -2, 3)));
  EXPECT_EQ(moved.panels()[7].vertices[3], box.panels()[7].vertices[3] + Vec3(1, -2, 3));
  EXPECT_NEAR(enclosed_volume(moved), 8.0, 1e-12);
  MeshTransform scale;
  scale.kind = MeshTransform::Kind::scale;
  scale.factor = 0.5;
  EXPECT_NEAR(enclosed_volume(hydra::apply_transform(box, scale)), 1.0, 1e-12);
  const Mesh drafted = hydra::put_at_draft(moved, 0.25);
  EXPECT_EQ(lowest(drafted), -0.25);
  EXPECT_NEAR(enclosed_volume(drafted), 8.0, 1e-12);
}

// A half mesh (GDF ISY = 1) keeps its plane through a shift in z; a rotation
// makes it whole first.
TEST(Shaping, HalfMeshIsMadeWholeOnlyWhenItsPlaneMoves) {
  Mesh half = hydra::testing::box_mesh(2.0, 2.0, 1.0, 2, 0.5);
  half.set_stored_symmetry(hydra::Symmetry{false, true});
  const Mesh lowered = hydra::put_at_draft(half, 2.0);
  EXPECT_TRUE(lowered.stored_symmetry().y_plane);
  EXPECT_EQ(lowered.size(), half.size());
  const Mesh turned = hydra::apply_transform(half, rotation(2, 90));
  EXPECT_FALSE(turned.stored_symmetry().y_plane);
  EXPECT_EQ(turned.size(), 2 * half.size());
}

// A CAD box in its own frame (z down, keel at z = 0), turned upright and put
// at its draft: the wetted box below z = 0, exact, and passing the checks.
TEST(Shaping, PipelineTurnsPutsAtDraftAndClips) {
  const Mesh cad = closed_box(Vec3(-2, -1, 0), Vec3(2, 1, 1.5), 3);
  MeshShaping spec;
  spec.transforms = {rotation(0, 180)};
  spec.draft = 0.6;
  const Mesh wetted = hydra::shape_mesh(cad, spec, "box");
  hydra::MeshCheckOptions closed;
  closed.closed_surface = true;
  EXPECT_TRUE(hydra::check_mesh(wetted, closed).empty());
  const auto h = hydra::compute_hydrostatics(wetted, {}, 1000.0, 9.81, Vec3::Zero());
  EXPECT_NEAR(h.volume, 4.0 * 2.0 * 0.6, 1e-12);
  EXPECT_NEAR(h.waterplane_area, 8.0, 1e-12);
  EXPECT_NEAR(h.cob.z(), -0.3, 1e-12);
  EXPECT_EQ(lowest(wetted), -0.6);
}

// Half out of the water: the part below z = 0, exactly; the deck dropped.
TEST(Shaping, ClipOfABoxHalfAboveTheWater) {
  const Mesh box = closed_box(Vec3(-1, -1, -1), Vec3(1, 1, 1), 3);  // the sides' middle row crosses z = 0
  hydra::ClipReport report;
  const Mesh m = hydra::clip_at_waterline(box, &report);
  EXPECT_EQ(report.above, 9u + 12u);  // the top, the sides' upper rows
  EXPECT_EQ(report.cut, 12u);
  EXPECT_EQ(report.kept, 9u + 12u);
  const auto h = hydra::compute_hydrostatics(m, {}, 1000.0, 9.81, Vec3::Zero());
  EXPECT_NEAR(h.volume, 4.0, 1e-12);
  EXPECT_LT(h.volume_spread(), 1e-12);
  EXPECT_NEAR(h.waterplane_area, 4.0, 1e-12);
  double waterline = 0.0;
  for (const auto& s : m.waterline(1e-9)) waterline += s.length();
  EXPECT_NEAR(waterline, 8.0, 1e-12);
  hydra::MeshCheckOptions closed;
  closed.closed_surface = true;
  EXPECT_TRUE(hydra::check_mesh(m, closed).empty());
  // A box whose top is 1e-5 above z = 0: within the snap (1e-3 of the median
  // edge) it is put on z = 0 and is a deck, dropped.
  const Mesh decked = closed_box(Vec3(-1, -1, -1), Vec3(1, 1, 1e-5), 2);
  const Mesh d = hydra::clip_at_waterline(decked, &report);
  EXPECT_EQ(report.deck, 4u);
  EXPECT_EQ(d.size(), decked.size() - 4);
  EXPECT_NEAR(hydra::compute_hydrostatics(d, {}, 1000.0, 9.81, Vec3::Zero()).volume, 4.0, 1e-12);
}

// A planar quadrilateral z = x + y - 1.5 over the unit square: its corner
// (1, 1) is above; the part below is a pentagon, a quadrilateral and a triangle.
TEST(Shaping, QuadCrossingTheWaterlineDiagonally) {
  const Mesh quad = Mesh::from_quads({{Vec3(0, 0, -1.5), Vec3(1, 0, -0.5), Vec3(1, 1, 0.5), Vec3(0, 1, -0.5)}}, {7});
  hydra::ClipReport report;
  const Mesh m = hydra::clip_at_waterline(quad, &report);
  EXPECT_EQ(report.cut, 1u);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m.panels()[0].vertex_count + m.panels()[1].vertex_count, 7);
  EXPECT_NEAR(total_area(m), 0.875 * std::sqrt(3.0), 1e-12);  // the square less the corner, on the slope
  int on_surface = 0;
  for (const auto& p : m.panels()) {
    EXPECT_EQ(p.source_line, 7);
    EXPECT_NEAR((p.normal - quad.panels()[0].normal).norm(), 0.0, 1e-12);
    EXPECT_LT(p.non_planarity, 1e-12);
    for (int k = 0; k < p.vertex_count; ++k) {
      EXPECT_LE(p.vertices[k].z(), 0.0);
      on_surface += p.vertices[k] == Vec3(1, 0.5, 0) || p.vertices[k] == Vec3(0.5, 1, 0);
    }
  }
  EXPECT_GE(on_surface, 2);
}

TEST(Shaping, AWettedMeshComesOutBitForBit) {
  const Mesh hemi = hydra::testing::hemisphere_mesh(1.0, 300);
  MeshShaping spec;  // orientation checked, no transform
  const Mesh same = hydra::shape_mesh(hemi, spec);
  ASSERT_EQ(same.size(), hemi.size());
  for (std::size_t i = 0; i < hemi.size(); ++i) {
    ASSERT_EQ(same.panels()[i].vertex_count, hemi.panels()[i].vertex_count);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(same.panels()[i].vertices[k], hemi.panels()[i].vertices[k]);
    EXPECT_EQ(same.panels()[i].normal, hemi.panels()[i].normal);
  }
}

TEST(Shaping, CutAtY0KeepsTheHalf) {
  const Mesh box = closed_box(Vec3(-1, -1, -1), Vec3(1, 1, 0), 3);  // 3 panels a side: the plane y = 0 cuts panels
  const Mesh half = hydra::cut_at_plane_y0(box);
  double a = 0.0;
  for (const auto& p : half.panels()) {
    for (int k = 0; k < p.vertex_count; ++k) EXPECT_GE(p.vertices[k].y(), 0.0);
    a += p.area;
  }
  EXPECT_NEAR(a, 0.5 * total_area(box) - 0.0, 1e-12);
}

TEST(Shaping, InconsistentOrientationNamesBothPanelsAndTheRepair) {
  Mesh box = closed_box(Vec3(-1, -1, -1), Vec3(1, 1, 1), 1);
  std::vector<std::array<Vec3, 4>> quads;
  std::vector<int> lines;
  for (std::size_t i = 0; i < box.size(); ++i) {
    auto v = box.panels()[i].vertices;
    if (i == 2) std::swap(v[1], v[3]);
    quads.push_back(v);
    lines.push_back(static_cast<int>(10 + i));
  }
  Mesh flipped = Mesh::from_quads(quads, lines);
  flipped.set_source("flipped.stl");
  expect_input_error([&] { hydra::shape_mesh(flipped, MeshShaping{}); },
                     {"share an edge run in the same direction", "(line 12)", "panel 3", "repair: true", "--repair"});
  MeshShaping repair;
  repair.repair = true;
  repair.repair_where = hydra::SourceLocation{"c.yaml", 4, 5};
  // Repair turns the panel to agree with its neighbours: the box's wetted part again.
  const Mesh mended = hydra::shape_mesh(flipped, repair), wetted = hydra::shape_mesh(box, MeshShaping{});
  ASSERT_EQ(mended.size(), wetted.size());
  for (std::size_t i = 0; i < wetted.size(); ++i)
    EXPECT_NEAR(mended.panels()[i].normal.dot(wetted.panels()[i].normal), 1.0, 1e-12) << "panel " << i + 1;
  MeshShaping generated;
  generated.check_orientation = false;
  EXPECT_NO_THROW(hydra::shape_mesh(flipped, generated));
}

// A lid in the hull's file (WAMIT's IRR = 1 layout) may face either way, and
// two closed bodies may touch along an edge: neither is an orientation error.
TEST(Shaping, OrientationCheckLeavesLidsAndTouchingBodiesAlone) {
  const Mesh hull = hydra::testing::box_mesh(2.0, 2.0, 1.0, 2);
  for (double up : {1.0, -1.0}) {
    std::vector<std::array<Vec3, 4>> quads;
    for (const auto& p : hull.panels()) quads.push_back(p.vertices);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        const double x0 = -1.0 + i, y0 = -1.0 + j;
        std::array<Vec3, 4> q = {Vec3(x0, y0, 0), Vec3(x0 + 1, y0, 0), Vec3(x0 + 1, y0 + 1, 0), Vec3(x0, y0 + 1, 0)};
        if (up < 0) std::swap(q[1], q[3]);
        quads.push_back(q);
      }
    EXPECT_NO_THROW(hydra::check_orientation(Mesh::from_quads(quads))) << up;
  }
  const Mesh a = closed_box(Vec3(0, 0, -3), Vec3(1, 1, -2), 1), b = closed_box(Vec3(1, 1, -3), Vec3(2, 2, -2), 1);
  std::vector<std::array<Vec3, 4>> both;
  for (const Mesh* m : {&a, &b})
    for (const auto& p : m->panels()) both.push_back(p.vertices);
  EXPECT_NO_THROW(hydra::check_orientation(Mesh::from_quads(both)));
}

TEST(Shaping, NothingBelowTheWaterIsRefused) {
  expect_input_error([] { hydra::shape_mesh(closed_box(Vec3(-1, -1, 1), Vec3(1, 1, 2), 1), MeshShaping{}); },
                     {"no part of the mesh lies below z = 0", "draft"});
}

// ---- the config keys -------------------------------------------------------------

namespace {

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path file = hydra::testing::scratch_directory("hydra_test_shaping") / name;
  std::ofstream(file) << text;
  return file;
}

hydra::RunConfig load(const std::string& name, const std::string& mesh_keys) {
  hydra::PluginRegistry registry;
  registry.add_search_path(HYDRA_PLUGIN_DIR);
  return hydra::load_config(write_file(name + ".yaml", "bodies:\n  - mesh: {generator: hemisphere, radius: 1.0, " +
                                                           mesh_keys + "}\n    fixed: true\n"),
                            registry);
}

}  // namespace

TEST(Shaping, ConfigKeysAreParsedInOrder) {
  const auto c = load("keys",
                      "transform: [{rotate: {axis: x, degrees: 180}}, {translate: [1, 2, 3]}, {mirror: y}, "
                      "{scale: 2}], draft: 0.5, repair: false");
  const auto& s = c.bodies[0].mesh.shaping;
  ASSERT_EQ(s.transforms.size(), 4u);
  EXPECT_EQ(s.transforms[0].kind, MeshTransform::Kind::rotate);
  EXPECT_EQ(s.transforms[0].axis, 0);
  EXPECT_EQ(s.transforms[0].degrees, 180.0);
  EXPECT_EQ(s.transforms[1].offset, Vec3(1, 2, 3));
  EXPECT_EQ(s.transforms[2].kind, MeshTransform::Kind::mirror);
  EXPECT_EQ(s.transforms[2].axis, 1);
  EXPECT_EQ(s.transforms[3].factor, 2.0);
  EXPECT_EQ(s.draft, 0.5);
  EXPECT_FALSE(s.repair);
  EXPECT_FALSE(s.check_orientation);  // a generated mesh
  EXPECT_EQ(c.bodies[0].mesh.generator_params.real("radius"), 1.0);
  const auto r = load("remesh", "remesh: {tool: gmsh, panels: 300}, repair: true");
  ASSERT_TRUE(r.bodies[0].mesh.shaping.remesh);
  EXPECT_EQ(r.bodies[0].mesh.shaping.remesh->tool, "gmsh");
  EXPECT_EQ(r.bodies[0].mesh.shaping.remesh->params.integer("panels"), 300);
  EXPECT_TRUE(r.bodies[0].mesh.shaping.remesh->params.boolean("quads"));  // the plugin's default
  EXPECT_TRUE(r.bodies[0].mesh.shaping.repair);
  EXPECT_EQ(r.bodies[0].mesh.shaping.repair_where.line, 2);
}

TEST(Shaping, ConfigErrorsNameTheLine) {
  expect_input_error([] { load("axis", "transform: [{rotate: {axis: w, degrees: 10}}]"); },
                     {"axis.yaml:2:", "bodies[0].mesh.transform[0].rotate.axis", "'w' is not an axis: x, y or z"});
  expect_input_error([] { load("draft", "draft: -1"); }, {"draft.yaml:2:", "mesh.draft", "out of range", "> 0"});
  expect_input_error([] { load("unknown", "transform: [{rotat: {axis: x, degrees: 10}}]"); },
                     {"unknown.yaml:2:", "unknown key 'rotat'", "did you mean 'rotate'"});
  expect_input_error([] { load("two", "transform: [{rotate: {axis: x, degrees: 10}, scale: 2}]"); },
                     {"two.yaml:2:", "expected one step"});
  expect_input_error([] { load("mirror", "transform: [{mirror: q}]"); }, {"mirror.yaml:2:", "'q' is not"});
  expect_input_error([] { load("scale", "transform: [{scale: 0}]"); }, {"scale.yaml:2:", "out of range"});
}

// ---- quality -----------------------------------------------------------------------

TEST(Quality, UnitSquareInKnownPanels) {
  // One square: aspect 1, size 1.
  auto q = hydra::mesh_quality(Mesh::from_quads({{Vec3(0, 0, -1), Vec3(1, 0, -1), Vec3(1, 1, -1), Vec3(0, 1, -1)}}));
  EXPECT_EQ(q.panels, 1u);
  EXPECT_EQ(q.quadrilaterals, 1u);
  EXPECT_DOUBLE_EQ(q.area_mean, 1.0);
  EXPECT_DOUBLE_EQ(q.aspect_max, 1.0);
  EXPECT_DOUBLE_EQ(q.size_max, 1.0);
  // Two right isosceles triangles: aspect 2, size sqrt(2), area 1/2.
  q = hydra::mesh_quality(Mesh::from_quads({{Vec3(0, 0, -1), Vec3(1, 0, -1), Vec3(1, 1, -1), Vec3(1, 1, -1)},
                                            {Vec3(0, 0, -1), Vec3(1, 1, -1), Vec3(0, 1, -1), Vec3(0, 1, -1)}}));
  EXPECT_EQ(q.triangles, 2u);
  EXPECT_DOUBLE_EQ(q.area_min, 0.5);
  EXPECT_DOUBLE_EQ(q.area_max, 0.5);
  EXPECT_NEAR(q.aspect_max, 2.0, 1e-15);
  EXPECT_NEAR(q.size_max, std::sqrt(2.0), 1e-15);
  // Twenty strips 1 x 0.05 and one square 1 x 1 beside them: aspect 20 for
  // the 95th percentile and the maximum; the square is the largest panel.
  std::vector<std::array<Vec3, 4>> quads;
  for (int i = 0; i < 20; ++i)
    quads.push_back(
        {Vec3(0, 0.05 * i, -1), Vec3(1, 0.05 * i, -1), Vec3(1, 0.05 * (i + 1), -1), Vec3(0, 0.05 * (i + 1), -1)});
  quads.push_back({Vec3(1, 0, -1), Vec3(2, 0, -1), Vec3(2, 1, -1), Vec3(1, 1, -1)});
  q = hydra::mesh_quality(Mesh::from_quads(quads));
  EXPECT_NEAR(q.aspect_max, 20.0, 1e-9);
  EXPECT_NEAR(q.aspect_p95, 20.0, 1e-9);
  EXPECT_NEAR(q.area_min, 0.05, 1e-15);
  EXPECT_DOUBLE_EQ(q.size_max, 1.0);
  EXPECT_DOUBLE_EQ(hydra::panels_per_wavelength(q, 7.0), 7.0);
}

TEST(Quality, WaterlineGradingOfABox) {
  const Mesh box = hydra::testing::box_mesh(2.0, 2.0, 1.0, 4);
  const auto q = hydra::mesh_quality(box);
  EXPECT_GT(q.size_waterline, 0.0);
  EXPECT_NEAR(q.waterline_grading, q.size_waterline / q.size_mean, 1e-15);
}

TEST(Quality, ShortestWavelengthDeepAndFinite) {
  hydra::Environment deep;
  const double g = deep.g;
  EXPECT_NEAR(hydra::shortest_wavelength({0.0, 1.0, 2.0, std::numeric_limits<double>::infinity()}, deep),
              2.0 * std::numbers::pi * g / 4.0, 1e-12);
  hydra::Environment shallow;
  shallow.depth = 5.0;
  EXPECT_NEAR(hydra::shortest_wavelength({0.5}, shallow), 2.0 * std::numbers::pi / hydra::wavenumber(0.5, shallow),
              1e-12);
  EXPECT_GT(hydra::shortest_wavelength({0.5}, deep), hydra::shortest_wavelength({0.5}, shallow));
  EXPECT_TRUE(std::isinf(hydra::shortest_wavelength({0.0}, deep)));
}

// omega = 5 rad/s in deep water: a wavelength of 2.47 m against a hemisphere of radius 1.
TEST(Quality, CoarseHemisphereWarnsAndAFineOneDoesNot) {
  hydra::Environment env;
  const double wavelength = hydra::shortest_wavelength({1.0, 5.0}, env);
  const auto coarse =
      hydra::wavelength_warning("hemi", hydra::mesh_quality(hydra::testing::hemisphere_mesh(1.0, 24)), wavelength);
  ASSERT_TRUE(coarse);
  for (const char* fragment : {"body 'hemi'", "panels per wavelength", "5 to 8", "WAMIT", "Capytaine",
                               "refine the mesh or lower the highest frequency"})
    EXPECT_NE(coarse->find(fragment), std::string::npos) << *coarse;
  EXPECT_FALSE(
      hydra::wavelength_warning("hemi", hydra::mesh_quality(hydra::testing::hemisphere_mesh(1.0, 1000)), wavelength));
}
