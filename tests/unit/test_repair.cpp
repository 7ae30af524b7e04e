// Tests of repair_surface (core/src/mesh/repair.hpp): each kind of defect a
// CAD export carries, made on a closed box, and the real KCS hull's
// (tests/data/reference/kcs/README.md: double walls at the stern shaft boss,
// a stray triangle at the stem).

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "hydra/hydrostatics/hydrostatics.hpp"
#include "hydra/mesh/mesh.hpp"
#include "mesh/checks.hpp"
#include "mesh/repair.hpp"

using hydra::Mesh;
using hydra::RepairReport;
using hydra::Vec3;
using Quad = std::array<Vec3, 4>;

namespace {

Quad tri(const Vec3& a, const Vec3& b, const Vec3& c) { return {a, b, c, c}; }

// A closed cube [0,1]^3 of 12 triangles, normals out of the body.
std::vector<Quad> cube() {
  const auto p = [](int i, int j, int k) { return Vec3(i, j, k); };
  const std::vector<std::array<Vec3, 4>> faces = {
      {p(0, 0, 0), p(0, 1, 0), p(1, 1, 0), p(1, 0, 0)},  // z = 0, normal -z
      {p(0, 0, 1), p(1, 0, 1), p(1, 1, 1), p(0, 1, 1)},  // z = 1, +z
      {p(0, 0, 0), p(1, 0, 0), p(1, 0, 1), p(0, 0, 1)},  // y = 0, -y
      {p(0, 1, 0), p(0, 1, 1), p(1, 1, 1), p(1, 1, 0)},  // y = 1, +y
      {p(0, 0, 0), p(0, 0, 1), p(0, 1, 1), p(0, 1, 0)},  // x = 0, -x
      {p(1, 0, 0), p(1, 1, 0), p(1, 1, 1), p(1, 0, 1)},  // x = 1, +x
  };
  std::vector<Quad> out;
  for (const auto& f : faces) {
    out.push_back(tri(f[0], f[1], f[2]));
    out.push_back(tri(f[0], f[2], f[3]));
  }
  return out;
}

Mesh mesh_of(const std::vector<Quad>& quads) {
  std::vector<int> lines;
  for (std::size_t i = 0; i < quads.size(); ++i) lines.push_back(static_cast<int>(i + 1));
  return Mesh::from_quads(quads, lines);
}

double volume(const Mesh& m) {
  double v = 0.0;  // divergence theorem, normals out of the body
  for (const auto& p : m.panels()) v += p.centroid.dot(p.normal) * p.area / 3.0;
  return v;
}

void expect_closed_and_outward(const Mesh& m) {
  hydra::MeshCheckOptions closed;
  closed.closed_surface = true;
  closed.relative_tolerance = 1e-9;
  // A closed surface entirely above z = 0 would fail the z check: move it below.
  EXPECT_NO_THROW(hydra::check_mesh(m.translated(Vec3(0, 0, -10)), closed));
}

Quad flipped(const Quad& q) { return {q[2], q[1], q[0], q[0]}; }

TEST(Repair, LeavesAGoodSurfaceAsItIs) {
  RepairReport report;
  const Mesh out = hydra::repair_surface(mesh_of(cube()), report);
  EXPECT_FALSE(report.changed());
  EXPECT_TRUE(report.lines().empty());
  EXPECT_EQ(out.size(), 12u);
  EXPECT_NEAR(volume(out), 1.0, 1e-12);
}

TEST(Repair, TurnsPanelsThatDisagreeWithTheirNeighbours) {
  auto quads = cube();
  for (int i : {3, 7}) quads[i] = flipped(quads[i]);
  RepairReport report;
  const Mesh out = hydra::repair_surface(mesh_of(quads), report);
  EXPECT_EQ(report.flipped.count, 2);
  EXPECT_EQ(report.flipped.first_line, 4);
  EXPECT_NEAR(volume(out), 1.0, 1e-12);
  expect_closed_and_outward(out);
}

TEST(Repair, TurnsAnInsideOutSurfaceWhole) {
  auto quads = cube();
  for (auto& q : quads) q = flipped(q);
  RepairReport report;
  const Mesh out = hydra::repair_surface(mesh_of(quads), report);
  EXPECT_EQ(report.flipped.count, 12);
  EXPECT_NEAR(volume(out), 1.0, 1e-12);
}

TEST(Repair, RemovesDoubleWallsRepeatsSliversAndFins) {
  auto quads = cube();
  const Vec3 a(0.2, 0.0, 0.2), b(0.5, 0.0, 0.7), c(0.8, 0.0, 0.3);
  quads.push_back(tri(a, b, c));  // a double wall inside the y = 0 face's plane
  quads.push_back(tri(a, c, b));
  quads.push_back(quads[0]);                                                 // a repeat
  quads.push_back(tri(Vec3(1, 1, 1), Vec3(1, 1, 1 + 1e-9), Vec3(0, 0, 0)));  // collapses when welded
  quads.push_back(tri(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, -0.3, 0.0)));  // a fin on a cube edge
  RepairReport report;
  const Mesh out = hydra::repair_surface(mesh_of(quads), report);
  EXPECT_EQ(report.opposite_pairs.count, 1);
  EXPECT_EQ(report.duplicates.count, 1);
  EXPECT_EQ(report.slivers.count, 1);
  EXPECT_EQ(report.dangling.count, 1);
  EXPECT_EQ(report.dangling.first_line, 17);
  EXPECT_EQ(report.non_manifold_left, 0);
  EXPECT_EQ(out.size(), 12u);
  EXPECT_NEAR(volume(out), 1.0, 1e-12);
  expect_closed_and_outward(out);
}

TEST(Repair, ClosesASmallHoleAndLeavesALargeOne) {
  // A cube of 8 x 8 squares per face, one square taken out: a 4-edge hole of
  // perimeter 0.5 (of a size sqrt(3)), a CAD gap.
  std::vector<Quad> quads;
  const int n = 8;
  const auto face = [&](const Vec3& o, const Vec3& u, const Vec3& v) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const Vec3 p = o + u * (i / double(n)) + v * (j / double(n));
        quads.push_back({p, p + u / n, p + (u + v) / n, p + v / n});
      }
  };
  face(Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(1, 0, 0));
  face(Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, 1, 0));
  face(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 1));
  face(Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 0, 0));
  face(Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(0, 1, 0));
  face(Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1));
  const Mesh closed = mesh_of(quads);
  ASSERT_NEAR(volume(closed), 1.0, 1e-12);
  quads.erase(quads.begin() + 70);
  hydra::RepairOptions options;
  options.hole_perimeter = 0.5 / std::sqrt(3.0) * 1.01;
  RepairReport report;
  const Mesh out = hydra::repair_surface(mesh_of(quads), report, options);
  EXPECT_EQ(report.holes.count, 1);
  EXPECT_EQ(report.hole_panels, 4);
  EXPECT_EQ(report.holes_left, 0);
  EXPECT_NEAR(volume(out), 1.0, 1e-12);  // the hole is flat: its fan fills it exactly
  expect_closed_and_outward(out);

  options.hole_perimeter = 0.5 / std::sqrt(3.0) * 0.99;
  (void)hydra::repair_surface(mesh_of(quads), report, options);
  EXPECT_EQ(report.holes.count, 0);
  EXPECT_EQ(report.holes_left, 1);
  ASSERT_EQ(report.lines().size(), 1u);
  EXPECT_NE(report.lines()[0].find("left 1 holes open"), std::string::npos);
}

// The binary STL as triangles, read here so that the test does not depend on
// the stl plugin's own checks (which refuse this file).
Mesh read_binary_stl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 84) return Mesh{};
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  std::vector<Quad> quads;
  for (std::uint32_t t = 0; t < n; ++t) {
    float f[12];
    std::memcpy(f, bytes.data() + 84 + 50 * static_cast<std::size_t>(t), sizeof f);
    const auto v = [&](int k) { return Vec3(f[3 + 3 * k], f[4 + 3 * k], f[5 + 3 * k]); };
    quads.push_back(tri(v(0), v(1), v(2)));
  }
  std::vector<int> lines;
  std::vector<Quad> kept;
  for (std::size_t i = 0; i < quads.size(); ++i) {
    const Vec3 c = (quads[i][1] - quads[i][0]).cross(quads[i][2] - quads[i][0]);
    if (c.norm() == 0.0) continue;  // exactly degenerate in float: Mesh would give it no normal
    kept.push_back(quads[i]);
    lines.push_back(static_cast<int>(i + 1));
  }
  return Mesh::from_quads(kept, lines);
}

TEST(Repair, MendsTheKcsHullAsItsReadmeDescribes) {
  const Mesh kcs = read_binary_stl(std::string(HYDRA_REFERENCE_DATA) + "/kcs/KCS.stl");
  ASSERT_GT(kcs.size(), 28000u) << "tests/data/reference/kcs/KCS.stl is missing or truncated";
  RepairReport report;
  const Mesh out = hydra::repair_surface(kcs, report);
  for (const auto& line : report.lines()) std::printf("  %s\n", line.c_str());
  // The double walls where the mirrored halves meet at the shaft boss
  // (triangles 981-1043 against 15333-15395), and the stray triangle at the
  // stem (14305), measured in the file.
  EXPECT_EQ(report.opposite_pairs.count, 15);
  EXPECT_EQ(report.opposite_pairs.first_line, 981);
  EXPECT_EQ(report.dangling.count, 1);
  EXPECT_EQ(report.dangling.first_line, 14305);
  EXPECT_EQ(report.flipped.count, 0);  // the README: normals out of the body
  EXPECT_EQ(report.holes_left, 0);
  EXPECT_EQ(report.non_manifold_left, 0);
  // Closed, outward, and the whole hull's volume (z down, keel at 0): turned
  // z up, it is what the checks of a run see.
  std::vector<Quad> turned;
  for (const auto& p : out.panels()) {
    Quad q;
    for (int k = 0; k < 4; ++k) {
      const Vec3& v = p.vertices[std::min(k, p.vertex_count - 1)];
      q[k] = Vec3(v.x(), -v.y(), -v.z() - 23.6);  // 180 deg about x, below z = 0
    }
    turned.push_back(q);
  }
  const Mesh below = Mesh::from_quads(turned);
  hydra::MeshCheckOptions checks;
  checks.closed_surface = true;
  EXPECT_NO_THROW(hydra::check_mesh(below, checks));
  EXPECT_GT(volume(out), 0.0);
}

}  // namespace
