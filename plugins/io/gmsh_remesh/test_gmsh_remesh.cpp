// Tests of the gmsh_remesh plugin (a MeshRemesher on Gmsh), loaded through the
// plugin registry as the pipeline does: a fine hemisphere and the KCS hull's
// CAD STL (tests/data/reference/kcs), full and half, remeshed; bad input.
//
// Volumes by the divergence theorem: with the normals out of the body (into
// the fluid), V = sum n_z z_c A over the wetted panels; the waterplane z = 0
// and a cut plane y = 0 (n_z = 0) add nothing.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hydra/error.hpp"
#include "hydra/mesh/remesher.hpp"
#include "hydra/testing/errors.hpp"
#include "hydra/testing/scratch.hpp"
#include "mesh/checks.hpp"
#include "plugin/registry.hpp"

namespace {

using hydra::Mesh;
using hydra::ParamValue;
using hydra::Vec3;
using Quads = std::vector<std::array<Vec3, 4>>;

constexpr double kPi = std::numbers::pi;
constexpr const char* kEngineFile = "libhydra_gmsh_remesh_engine.so";

struct Loaded {
  hydra::PluginRegistry registry;
  Loaded() {
    registry.add_search_path(HYDRA_PLUGIN_DIR);
    registry.load_all();
  }
};

const hydra::PluginRegistry& registry() {
  static Loaded loaded;
  return loaded.registry;
}

Mesh remesh(const Mesh& surface, const std::map<std::string, ParamValue>& values,
            const hydra::RemeshContext& context = {}) {
  const auto& plugin = registry().remesher("gmsh");
  auto params = hydra::ParamSet::defaults(plugin.descriptor.params);
  for (const auto& [k, v] : values) params.set(k, v);
  return registry().create_as<hydra::MeshRemesher>(plugin, params)->remesh(surface, context);
}

double volume(const Mesh& m) {
  double v = 0;
  for (const auto& p : m.panels()) v += p.normal.z() * p.centroid.z() * p.area;
  return v;
}

double area(const Mesh& m) {
  double a = 0;
  for (const auto& p : m.panels()) a += p.area;
  return a;
}

std::size_t quad_count(const Mesh& m) {
  return static_cast<std::size_t>(
      std::count_if(m.panels().begin(), m.panels().end(), [](const hydra::Panel& p) { return p.vertex_count == 4; }));
}

// Longest over shortest edge of the worst panel.
double max_aspect_ratio(const Mesh& m) {
  double worst = 0;
  for (const auto& p : m.panels()) {
    double lo = 1e300, hi = 0;
    for (int k = 0; k < p.vertex_count; ++k) {
      const double e = (p.vertices[(k + 1) % p.vertex_count] - p.vertices[k]).norm();
      lo = std::min(lo, e), hi = std::max(hi, e);
    }
    worst = std::max(worst, hi / lo);
  }
  return worst;
}

// The vertices of edges no other panel shares (vertices compared exactly:
// the remesher's panels share Gmsh's nodes).
std::vector<Vec3> boundary_vertices(const Mesh& m) {
  auto key = [](const Vec3& v) { return std::array<double, 3>{v.x(), v.y(), v.z()}; };
  std::map<std::pair<std::array<double, 3>, std::array<double, 3>>, int> uses;
  for (const auto& p : m.panels())
    for (int k = 0; k < p.vertex_count; ++k)
      ++uses[std::minmax(key(p.vertices[k]), key(p.vertices[(k + 1) % p.vertex_count]))];
  std::vector<Vec3> out;
  for (const auto& [e, n] : uses)
    if (n == 1)
      for (const auto& v : {e.first, e.second}) out.emplace_back(v[0], v[1], v[2]);
  return out;
}

// The lower half of the unit sphere: the four lower faces of an octahedron,
// each cut into n^2 triangles, projected onto the sphere (the equator's
// vertices stay on z = 0), normals outward.
Mesh fine_hemisphere(int n) {
  const Vec3 bottom(0, 0, -1);
  const std::array<Vec3, 4> equator{Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0)};
  Quads tris;
  for (int f = 0; f < 4; ++f) {
    const Vec3 a = equator[f], b = equator[(f + 1) % 4];
    auto point = [&](int i, int j) {  // i along a -> bottom, j along a -> b
      return Vec3(a + (bottom - a) * (double(i) / n) + (b - a) * (double(j) / n)).normalized();
    };
    auto add = [&](const Vec3& p, const Vec3& q, const Vec3& r) {
      Vec3 u = p, v = q, w = r;
      if ((v - u).cross(w - u).dot(u + v + w) < 0) std::swap(v, w);
      for (Vec3* x : {&u, &v, &w})
        if (std::abs(x->z()) < 1e-15) x->z() = 0.0;
      tris.push_back({u, v, w, w});
    };
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        add(point(i, j), point(i + 1, j), point(i, j + 1));
        if (i + j + 1 < n) add(point(i + 1, j), point(i + 1, j + 1), point(i, j + 1));
      }
  }
  Mesh m = Mesh::from_quads(tris);
  m.set_source("fine hemisphere");
  return m;
}

// ---- the KCS hull: its binary STL, z up, clipped at the waterline --------------------

// The triangles of a binary STL.
std::vector<std::array<Vec3, 3>> read_binary_stl(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + file);
  char header[80];
  std::uint32_t count = 0;
  in.read(header, 80);
  in.read(reinterpret_cast<char*>(&count), 4);
  std::vector<std::array<Vec3, 3>> tris(count);
  for (auto& t : tris) {
    char record[50];
    in.read(record, 50);
    if (!in) throw std::runtime_error(file + ": truncated");
    float f[12];
    std::memcpy(f, record, sizeof f);
    for (int k = 0; k < 3; ++k) t[k] = Vec3(f[3 + 3 * k], f[4 + 3 * k], f[5 + 3 * k]);
  }
  return tris;
}

// The part of a polygon where `side(p) <= 0`, cut exactly on side = 0 (the
// cut points' coordinate `axis` set to `value`).
std::vector<Vec3> clip(const std::vector<Vec3>& poly, int axis, double value, double sign) {
  std::vector<Vec3> out;
  const auto side = [&](const Vec3& p) { return sign * (p[axis] - value); };
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec3& a = poly[i];
    const Vec3& b = poly[(i + 1) % poly.size()];
    const double sa = side(a), sb = side(b);
    if (sa <= 0) out.push_back(a);
    if ((sa < 0 && sb > 0) || (sa > 0 && sb < 0)) {
      Vec3 c = a + (b - a) * (sa / (sa - sb));
      c[axis] = value;
      out.push_back(c);
    }
  }
  return out;
}

constexpr double kDraft = 10.8;
constexpr double kStlVolume = 52002.0, kStlWettedArea = 9547.0;  // README.md, at T = 10.8 m

// The KCS wetted surface: (x, y, z) -> (x, -y, -z - T), the part z <= 0;
// `half`: the part y >= 0 too, with stored_symmetry y.
Mesh kcs_wetted(bool half) {
  const auto stl = read_binary_stl(std::string(HYDRA_REFERENCE_DATA) + "/kcs/KCS.stl");
  Quads panels;
  for (const auto& t : stl) {
    std::vector<Vec3> poly;
    for (const auto& v : t) poly.emplace_back(v.x(), -v.y(), -v.z() - kDraft);
    poly = clip(poly, 2, 0.0, 1.0);
    if (half && poly.size() >= 3) poly = clip(poly, 1, 0.0, -1.0);
    // Fan into triangles (the clipped polygon is convex and planar).
    for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
      if ((poly[k] - poly[0]).cross(poly[k + 1] - poly[0]).norm() < 1e-14) continue;
      panels.push_back({poly[0], poly[k], poly[k + 1], poly[k + 1]});
    }
  }
  Mesh m = Mesh::from_quads(panels);
  m.set_source(half ? "KCS.stl (y >= 0)" : "KCS.stl");
  if (half) m.set_stored_symmetry({.x_plane = false, .y_plane = true});
  return m;
}

hydra::MeshCheckOptions closed() {
  hydra::MeshCheckOptions o;
  o.closed_surface = true;
  return o;
}

// ---- tests --------------------------------------------------------------------------

TEST(GmshRemesh, IsARemesherWithDocumentedParameters) {
  const auto& plugin = registry().remesher("gmsh");
  EXPECT_EQ(plugin.descriptor.name, "gmsh_remesh");
  EXPECT_EQ(plugin.descriptor.role, hydra::PluginRole::mesh_remesher);
  EXPECT_EQ(plugin.descriptor.kind, hydra::PluginKind::io);
  for (const char* name : {"panels", "quads", "waterline_refinement", "ends_refinement", "ends_length", "feature_angle",
                           "panels_per_wavelength", "keep_volume", "condition"}) {
    const auto* p = hydra::find_param(plugin.descriptor.params, name);
    ASSERT_NE(p, nullptr) << name;
    EXPECT_TRUE(p->default_value.has_value()) << name;
    EXPECT_FALSE(p->doc.empty()) << name;
  }
}

// Whether a library whose file name contains `name` is mapped into this process.
bool mapped(const std::string& name) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
    if (line.find(name) != std::string::npos) return true;
  return false;
}

// Describing the plugin loads neither Gmsh nor the engine (every hydra
// command loads every plugin: with Gmsh linked it took 0.5 s instead of 0.08);
// the first remesh loads both.
TEST(GmshRemesh, LoadsGmshOnlyToRemesh) {
  EXPECT_FALSE(registry().remesher("gmsh").descriptor.params.empty());
  EXPECT_TRUE(mapped("libhydra_plugin_gmsh_remesh.so"));
  EXPECT_FALSE(mapped("libgmsh.so"));
  EXPECT_FALSE(mapped(kEngineFile));
  const Mesh out = remesh(fine_hemisphere(20), {{"panels", 200LL}});
  EXPECT_GT(out.size(), 100u);
  EXPECT_TRUE(mapped("libgmsh.so"));
  EXPECT_TRUE(mapped(kEngineFile));
}

// A plugin installed without its engine says so, naming the file, at the
// remesh that needs it.
TEST(GmshRemesh, MissingEngineIsAnErrorNamingIt) {
  const auto dir = hydra::testing::scratch_directory("gmsh_remesh_without_engine");
  std::filesystem::copy_file(std::filesystem::path(HYDRA_PLUGIN_DIR) / "libhydra_plugin_gmsh_remesh.so",
                             dir / "libhydra_plugin_gmsh_remesh.so", std::filesystem::copy_options::overwrite_existing);
  hydra::PluginRegistry alone;
  alone.add_search_path(dir);
  alone.load_all();
  const auto& plugin = alone.remesher("gmsh");
  const auto remesher =
      alone.create_as<hydra::MeshRemesher>(plugin, hydra::ParamSet::defaults(plugin.descriptor.params));
  try {
    (void)remesher->remesh(fine_hemisphere(10), {});
    FAIL() << "no error without the engine";
  } catch (const hydra::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gmsh_remesh: cannot load its engine"), std::string::npos) << what;
    EXPECT_NE(what.find((dir / kEngineFile).string()), std::string::npos) << what;
    EXPECT_NE(what.find("reinstall"), std::string::npos) << what;
  }
}

TEST(GmshRemesh, HemisphereKeepsAreaVolumeWaterlineAndNormals) {
  const Mesh input = fine_hemisphere(40);  // 6400 triangles
  ASSERT_NEAR(volume(input), 2 * kPi / 3, 2e-3 * 2 * kPi / 3);
  const Mesh out = remesh(input, {{"panels", 600LL}});
  std::printf(
      "hemisphere: %zu panels in, %zu out (%zu quads), area error %.3f %%, volume error %.3f %%, max aspect "
      "ratio %.2f\n",
      input.size(), out.size(), quad_count(out), 100 * (area(out) / (2 * kPi) - 1),
      100 * (volume(out) / (2 * kPi / 3) - 1), max_aspect_ratio(out));
  EXPECT_NEAR(static_cast<double>(out.size()), 600.0, 0.15 * 600);
  EXPECT_NEAR(area(out), 2 * kPi, 0.005 * 2 * kPi);
  EXPECT_NEAR(volume(out), 2 * kPi / 3, 0.005 * 2 * kPi / 3);
  EXPECT_GT(quad_count(out), out.size() * 8 / 10);
  // Outward: every normal along the radius.
  for (const auto& p : out.panels()) ASSERT_GT(p.normal.dot(p.centroid.normalized()), 0.9);
  const auto boundary = boundary_vertices(out);
  ASSERT_FALSE(boundary.empty());
  for (const auto& v : boundary) ASSERT_EQ(v.z(), 0.0) << v.transpose();
  EXPECT_NO_THROW(hydra::check_mesh(out, closed()));
  EXPECT_EQ(out.source(), "fine hemisphere");
  // Triangles only when asked.
  const Mesh tris = remesh(input, {{"panels", 600LL}, {"quads", false}});
  EXPECT_EQ(quad_count(tris), 0u);
  EXPECT_NEAR(static_cast<double>(tris.size()), 600.0, 0.15 * 600);
  EXPECT_NEAR(volume(tris), 2 * kPi / 3, 0.005 * 2 * kPi / 3);
}

TEST(GmshRemesh, GradesTowardTheWaterline) {
  const Mesh out = remesh(fine_hemisphere(40), {{"panels", 600LL}, {"waterline_refinement", 3.0}});
  double top = 0, deep = 0;
  int n_top = 0, n_deep = 0;
  for (const auto& p : out.panels()) {
    if (p.centroid.z() > -0.1) top += p.area, ++n_top;
    if (p.centroid.z() < -0.6) deep += p.area, ++n_deep;
  }
  ASSERT_GT(n_top, 0);
  ASSERT_GT(n_deep, 0);
  EXPECT_LT(top / n_top, 0.5 * deep / n_deep);  // (1/3)^2 at z = 0 nominally
}

TEST(GmshRemesh, TheShortestWavelengthBoundsThePanels) {
  const Mesh out =
      remesh(fine_hemisphere(40), {{"panels", 100LL}, {"panels_per_wavelength", 5.0}}, {.shortest_wavelength = 1.0});
  for (const auto& p : out.panels()) ASSERT_LT(std::sqrt(p.area), 0.25);
  EXPECT_GT(out.size(), 150u);
}

// Without the conditioning pass Gmsh 4.8.4 cannot parametrise the KCS CAD
// tessellation clipped at the waterline (docs/meshing.md): createGeometry
// fails ("Wrong topology of boundary mesh for parametrization"). The
// remesher says so as an InputError naming the file and what to change, and
// does not crash.
TEST(GmshRemesh, KcsHullWithoutConditioningIsAnInputError) {
  const Mesh input = kcs_wetted(false);
  std::printf("KCS input: %zu triangles, volume %.1f m^3, area %.1f m^2\n", input.size(), volume(input), area(input));
  EXPECT_NEAR(volume(input), kStlVolume, 1e-3 * kStlVolume);
  EXPECT_NEAR(area(input), kStlWettedArea, 1e-3 * kStlWettedArea);
  const auto start = std::chrono::steady_clock::now();
  hydra::testing::expect_input_error(
      [&] {
        remesh(input, {{"panels", 2400LL}, {"condition", false}});
      },
      {"KCS.stl", "Gmsh failed in", "condition: true"});
  std::printf("KCS, condition false: refused in %.2f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

TEST(GmshRemesh, KcsHull) {
  const Mesh input = kcs_wetted(false);
  std::printf("KCS input: %zu triangles, volume %.1f m^3, area %.1f m^2\n", input.size(), volume(input), area(input));
  const auto start = std::chrono::steady_clock::now();
  const Mesh out = remesh(input, {{"panels", 2400LL}});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "KCS: %zu panels (%zu quads), volume %.1f m^3 (%.3f %%), area %.1f m^2 (%.3f %%), max aspect ratio "
      "%.2f, %.2f s\n",
      out.size(), quad_count(out), volume(out), 100 * (volume(out) / kStlVolume - 1), area(out),
      100 * (area(out) / kStlWettedArea - 1), max_aspect_ratio(out), seconds);
  EXPECT_NEAR(static_cast<double>(out.size()), 2400.0, 0.15 * 2400);
  EXPECT_NEAR(volume(out), kStlVolume, 0.005 * kStlVolume);
  EXPECT_NEAR(area(out), kStlWettedArea, 0.01 * kStlWettedArea);
  for (const auto& v : boundary_vertices(out)) ASSERT_EQ(v.z(), 0.0) << v.transpose();
  EXPECT_NO_THROW(hydra::check_mesh(out, closed()));
}

// The half hull (y >= 0) is tested through the core's whole pipeline
// (repair, transforms, the cut at y = 0: tests/cli/test_cli.cpp,
// Cli.KcsRemeshedHalfHasThePublishedHydrostatics and Cli.KcsExampleIsValid),
// whose repair this file's own clip does not make.

TEST(GmshRemesh, BadInputIsAnInputError) {
  Mesh empty;
  empty.set_source("empty.stl");
  hydra::testing::expect_input_error([&] { remesh(empty, {}); }, {"empty.stl", "no panels"});
  // Every panel degenerate: three vertices in a line.
  Mesh flat = Mesh::from_quads({{Vec3(0, 0, -1), Vec3(1, 0, -1), Vec3(2, 0, -1), Vec3(2, 0, -1)},
                                {Vec3(0, 0, -2), Vec3(0, 0, -2), Vec3(0, 0, -2), Vec3(0, 0, -2)}});
  flat.set_source("flat.stl");
  hydra::testing::expect_input_error([&] { remesh(flat, {}); }, {"flat.stl", "degenerate"});
}

}  // namespace
