// Tests of the stl I/O plugin (ASCII and binary STL, welded), loaded through
// the registry, and of the surfaces it reads going through core's shaping
// (mesh/shaping.hpp: orientation check, transforms, clip at z = 0) as a
// run's do. Suite names start with "stl".

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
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

#include <fmt/format.h>

#include "bem/lid.hpp"
#include "hydra/error.hpp"
#include "hydra/hydrostatics/hydrostatics.hpp"
#include "hydra/io/mesh_io.hpp"
#include "hydra/mesh/mesh.hpp"
#include "hydra/testing/mesh_reader.hpp"
#include "hydra/testing/scratch.hpp"
#include "hydra/util/log.hpp"
#include "mesh/checks.hpp"
#include "mesh/shaping.hpp"

namespace fs = std::filesystem;
using hydra::Mesh;
using hydra::Vec3;
using Triangle = std::array<Vec3, 3>;
using hydra::testing::MeshReader;
using hydra::testing::scratch_directory;

namespace {

const MeshReader& reader() {
  static const MeshReader instance("stl", "stl");
  return instance;
}

// Read and shaped as a run's body mesh is (orientation checked, clipped at z = 0).
Mesh read(const fs::path& file) { return reader().read_wetted(file); }

fs::path scratch(const std::string& name) { return scratch_directory("stl") / name; }

Vec3 normal_of(const Triangle& t) { return (t[1] - t[0]).cross(t[2] - t[0]).normalized(); }

// The test's own writers, independent of the plugin's. `normal_sign` -1
// writes facet normals against the vertex order.
fs::path write_ascii(const std::string& name, const std::vector<Triangle>& tris, double normal_sign = 1.0) {
  std::string s = "solid test\n";
  for (const auto& t : tris) {
    const Vec3 n = normal_sign * normal_of(t);
    s += fmt::format("facet normal {} {} {}\n outer loop\n", n.x(), n.y(), n.z());
    for (const auto& v : t) s += fmt::format("  vertex {} {} {}\n", v.x(), v.y(), v.z());
    s += " endloop\nendfacet\n";
  }
  s += "endsolid test\n";
  const fs::path file = scratch(name);
  std::ofstream(file) << s;
  return file;
}

fs::path write_binary(const std::string& name, const std::vector<Triangle>& tris) {
  std::string s(84 + 50 * tris.size(), '\0');
  s.replace(0, 10, "solid fake");  // binary headers may start with "solid" too
  const auto n = static_cast<std::uint32_t>(tris.size());
  std::memcpy(s.data() + 80, &n, 4);
  for (std::size_t i = 0; i < tris.size(); ++i) {
    float f[12];
    const Vec3 nn = normal_of(tris[i]);
    for (int k = 0; k < 3; ++k) f[k] = static_cast<float>(nn[k]);
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k) f[3 + 3 * v + k] = static_cast<float>(tris[i][v][k]);
    std::memcpy(s.data() + 84 + 50 * i, f, sizeof f);
  }
  const fs::path file = scratch(name);
  std::ofstream(file, std::ios::binary) << s;
  return file;
}

// Box x, y in [-1, 1], z in [z0, z1], closed, 12 triangles, normals out.
std::vector<Triangle> box(double z0, double z1) {
  const std::array<Vec3, 8> p = {Vec3(-1, -1, z0), Vec3(1, -1, z0), Vec3(1, 1, z0), Vec3(-1, 1, z0),
                                 Vec3(-1, -1, z1), Vec3(1, -1, z1), Vec3(1, 1, z1), Vec3(-1, 1, z1)};
  const int faces[6][4] = {{0, 3, 2, 1}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}};
  std::vector<Triangle> tris;
  for (const auto& f : faces) {
    tris.push_back({p[f[0]], p[f[1]], p[f[2]]});
    tris.push_back({p[f[0]], p[f[2]], p[f[3]]});
  }
  return tris;
}

// Icosphere of radius 1 about (0, 0, zc), `levels` subdivisions of the
// icosahedron, vertices rounded to float so that ASCII and binary agree.
std::vector<Triangle> sphere(int levels, double zc) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& x : v) x.normalize();
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto middle = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size() - 1);
    };
    std::vector<std::array<int, 3>> g;
    for (const auto& q : f) {
      const int a = middle(q[0], q[1]), b = middle(q[1], q[2]), c = middle(q[2], q[0]);
      g.insert(g.end(), {{q[0], a, c}, {q[1], b, a}, {q[2], c, b}, {a, b, c}});
    }
    f = g;
  }
  std::vector<Triangle> tris;
  auto rounded = [&](const Vec3& x) {
    return Vec3(static_cast<float>(x.x()), static_cast<float>(x.y()), static_cast<float>(x.z() + zc));
  };
  for (const auto& q : f) tris.push_back({rounded(v[q[0]]), rounded(v[q[1]]), rounded(v[q[2]])});
  return tris;
}

hydra::Hydrostatics hydrostatics(const Mesh& m) {
  return hydra::compute_hydrostatics(m, {}, 1025.0, 9.81, Vec3::Zero());
}

double waterline_length(const Mesh& m) {
  double l = 0.0;
  for (const auto& s : m.waterline(1e-6 * m.characteristic_length())) l += s.length();
  return l;
}

void expect_same(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.panels()[i].vertex_count, b.panels()[i].vertex_count) << i;
    for (int k = 0; k < a.panels()[i].vertex_count; ++k)
      EXPECT_EQ(a.panels()[i].vertices[k], b.panels()[i].vertices[k]) << i;
  }
}

std::string error_of(const fs::path& file) {
  try {
    read(file);
  } catch (const hydra::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// Collects what the plugin logs while alive.
struct LogCapture {
  std::vector<std::string> messages;
  LogCapture() {
    hydra::log::set_sink([this](hydra::log::Level, const std::string& m) { messages.push_back(m); });
  }
  ~LogCapture() { hydra::log::set_sink(nullptr); }
  bool contains(const std::string& fragment) const {
    for (const auto& m : messages)
      if (m.find(fragment) != std::string::npos) return true;
    return false;
  }
};

}  // namespace

// A closed cube half out of the water is clipped to the open box below z = 0:
// exact volume, waterplane, waterline and restoring of the 2 x 2 x 1 box.
TEST(Stl, ClosedCubeIsClippedAtTheWaterline) {
  LogCapture log;
  const Mesh m = read(write_ascii("cube.stl", box(-1.0, 1.0)));
  EXPECT_TRUE(log.contains(
      "closed surface of 12 panels clipped at z = 0: 2 kept, 8 cut at the waterline (into 8 panels), 2 above"));
  ASSERT_EQ(m.size(), 10u);  // bottom 2 triangles; each side a quadrilateral and a triangle
  EXPECT_TRUE(hydra::check_mesh(m).empty());
  const auto h = hydrostatics(m);
  EXPECT_NEAR(h.volume, 4.0, 1e-12);
  EXPECT_LT(h.volume_spread(), 1e-12);
  EXPECT_NEAR(h.waterplane_area, 4.0, 1e-12);
  EXPECT_NEAR(h.cob.z(), -0.5, 1e-12);
  EXPECT_NEAR(waterline_length(m), 8.0, 1e-12);
  const double rho_g = 1025.0 * 9.81;
  EXPECT_NEAR(h.restoring(2, 2), rho_g * 4.0, 1e-6);
  EXPECT_NEAR(h.restoring(3, 3), rho_g * (2.0 * 8.0 / 12.0 - 4.0 * 0.5), 1e-6);  // rho g (I_wp - V |z_B|)
  EXPECT_EQ(m.panels()[0].source_line, 2);                                       // "facet" line of the first triangle
}

TEST(Stl, BinaryAndAsciiGiveTheSameMesh) {
  const auto tris = sphere(3, 0.2);
  const Mesh ascii = read(write_ascii("sphere.stl", tris));
  const Mesh binary = read(write_binary("sphere_binary.stl", tris));
  expect_same(ascii, binary);
  // Binary panels carry the triangle's number, ASCII ones the line of its "facet" (7 lines a facet).
  EXPECT_GT(binary.panels()[0].source_line, 0);
  EXPECT_EQ(ascii.panels()[0].source_line, 2 + 7 * (binary.panels()[0].source_line - 1));
}

// Sphere of radius 1 centred at z = 0.2: the cap below z = 0 has height
// h = 0.8, volume pi h^2 (3 - h) / 3, waterline radius sqrt(1 - 0.04).
TEST(Stl, SphereClippedMatchesTheCapToTheFacetingTolerance) {
  const Mesh m = read(write_binary("sphere4.stl", sphere(4, 0.2)));
  EXPECT_TRUE(hydra::check_mesh(m).empty());
  const double pi = std::numbers::pi, h = 0.8, r = std::sqrt(1.0 - 0.04);
  const auto hs = hydrostatics(m);
  EXPECT_NEAR(hs.volume, pi * h * h * (3.0 - h) / 3.0, 0.005 * hs.volume);
  EXPECT_LT(hs.volume_spread(), 1e-6);  // closed at z = 0, consistently oriented
  EXPECT_NEAR(hs.waterplane_area, pi * r * r, 0.005 * pi * r * r);
  EXPECT_NEAR(waterline_length(m), 2.0 * pi * r, 0.005 * 2.0 * pi * r);
  // One closed waterline loop (the automatic lid chains it), enclosing the waterplane.
  const Mesh lid = hydra::make_lid(m, "sphere");
  double lid_area = 0.0;
  for (const auto& p : lid.panels()) lid_area += p.area;
  EXPECT_NEAR(lid_area, hs.waterplane_area, 1e-9 * lid_area);
  // No slivers: every cut piece keeps a fair share of a triangle.
  double smallest = 1e9, median_area = 0.0;
  std::vector<double> areas;
  for (const auto& p : m.panels()) areas.push_back(p.area), smallest = std::min(smallest, p.area);
  std::nth_element(areas.begin(), areas.begin() + areas.size() / 2, areas.end());
  median_area = areas[areas.size() / 2];
  EXPECT_GT(smallest, 1e-6 * median_area);
}

// The icosphere is symmetric about its equator: the parts below z = 0 with
// the centre at +0.2 and at -0.2 add up to the whole polyhedron, to round-off.
TEST(Stl, ClippingConservesTheFacetedVolume) {
  const double below = hydrostatics(read(write_binary("up.stl", sphere(3, 0.2)))).volume;
  const double above = hydrostatics(read(write_binary("down.stl", sphere(3, -0.2)))).volume;
  double whole = 0.0;  // of the closed polyhedron, by the divergence theorem
  for (const auto& t : sphere(3, 0.2)) whole += t[0].dot(t[1].cross(t[2])) / 6.0;
  EXPECT_NEAR(below + above, whole, 1e-9 * whole);
}

// A deck on z = 0 of a surface clipped there is dropped; a surface wholly at
// z <= 0 is not clipped, and its panels on z = 0 are an interior lid (WAMIT's
// IRR = 1 layout: `lid: true` takes them) as in every format.
TEST(Stl, DeckOnTheWaterlineIsDropped) {
  LogCapture log;
  const Mesh m = read(write_binary("decked.stl", box(-1.0, 1e-5)));  // within the snap of z = 0
  EXPECT_TRUE(log.contains("2 on z = 0 (a deck) dropped"));
  EXPECT_EQ(m.size(), 10u);
  EXPECT_NEAR(hydrostatics(m).volume, 4.0, 1e-6);
  EXPECT_NEAR(waterline_length(m), 8.0, 1e-6);
  const Mesh lidded = read(write_binary("lidded.stl", box(-1.0, 0.0)));
  EXPECT_EQ(lidded.size(), 12u);
}

// The reader returns the whole closed surface, unclipped, in its own frame.
TEST(Stl, TheReaderReturnsTheWholeSurface) {
  const Mesh m = reader().read(write_binary("whole.stl", box(-1.0, 1.0)));
  EXPECT_EQ(m.size(), 12u);
  double top = -1.0;
  for (const auto& p : m.panels())
    for (int k = 0; k < 3; ++k) top = std::max(top, p.vertices[k].z());
  EXPECT_EQ(top, 1.0);
}

// A CAD box in its own frame, z down with the keel at z = 0 (as KCS.stl):
// turned by 180 degrees about x and put at its draft, then clipped.
TEST(Stl, ZDownBoxIsTurnedPutAtItsDraftAndClipped) {
  auto tris = box(0.0, 3.0);  // x, y in [-1, 1], "depth" 3 downwards
  const Mesh surface = reader().read(write_binary("zdown.stl", tris));
  hydra::MeshShaping spec;
  hydra::MeshTransform turn;
  turn.kind = hydra::MeshTransform::Kind::rotate;
  turn.axis = 0;
  turn.degrees = 180.0;
  spec.transforms = {turn};
  spec.draft = 1.25;
  const Mesh m = hydra::shape_mesh(surface, spec);
  hydra::MeshCheckOptions closed;
  closed.closed_surface = true;
  EXPECT_TRUE(hydra::check_mesh(m, closed).empty());
  const auto h = hydrostatics(m);
  EXPECT_NEAR(h.volume, 4.0 * 1.25, 1e-12);
  EXPECT_NEAR(h.waterplane_area, 4.0, 1e-12);
  EXPECT_NEAR(h.cob.z(), -0.625, 1e-12);
  EXPECT_NEAR(waterline_length(m), 8.0, 1e-12);
}

// KCS.stl (tests/data/reference/kcs): 47 edges at the stern shaft boss are
// run alike by both their triangles, so the hull is refused, naming two of
// them and the repair that would orient them; without the check, turned and
// put at T = 10.8 m, its hydrostatics are the README's.
TEST(Stl, KcsIsRefusedForItsOrientationAndItsHydrostaticsMatch) {
  const fs::path kcs = fs::path(HYDRA_REFERENCE_DATA) / "kcs" / "KCS.stl";
  const Mesh surface = reader().read(kcs);
  hydra::MeshShaping spec;
  hydra::MeshTransform turn;
  turn.kind = hydra::MeshTransform::Kind::rotate;
  turn.axis = 0;
  turn.degrees = 180.0;
  spec.transforms = {turn};
  spec.draft = 10.8;
  try {
    hydra::shape_mesh(surface, spec);
    ADD_FAILURE() << "KCS.stl was accepted";
  } catch (const hydra::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("share an edge run in the same direction"), std::string::npos) << what;
    std::size_t lines = 0;  // "panel A (line a) and panel B (line b)": two triangles named
    for (std::size_t at = what.find("(line "); at != std::string::npos; at = what.find("(line ", at + 1)) ++lines;
    EXPECT_EQ(lines, 2u) << what;
    EXPECT_NE(what.find("repair: true"), std::string::npos) << what;
    EXPECT_NE(what.find("--repair"), std::string::npos) << what;
    EXPECT_GT(e.where().line, 0) << what;
  }
  spec.check_orientation = false;  // what a repair will have to leave: the shape
  const Mesh m = hydra::shape_mesh(surface, spec);
  const auto h = hydrostatics(m);
  std::printf("KCS at T = 10.8 m: %zu panels, volume %.1f m^3 (spread %.2e), waterplane %.1f m^2, LCB %.2f m\n",
              m.size(), h.volume, h.volume_spread(), h.waterplane_area, h.cob.x());
  EXPECT_NEAR(h.volume, 52030.0, 0.005 * 52030.0);
  EXPECT_NEAR(h.waterplane_area, 6152.0, 0.005 * 6152.0);
}

TEST(Stl, InwardNormalsAreRefused) {
  auto tris = box(-1.0, 1.0);
  for (auto& t : tris) std::swap(t[1], t[2]);
  const std::string e = error_of(write_ascii("inward.stl", tris, -1.0));
  EXPECT_NE(e.find("normals point into the body"), std::string::npos) << e;
  EXPECT_NE(e.find("facet normals point out"), std::string::npos) << e;
}

TEST(Stl, InconsistentOrientationNamesTheTriangles) {
  auto tris = box(-1.0, 1.0);
  std::swap(tris[5][1], tris[5][2]);
  const std::string e = error_of(write_ascii("flipped.stl", tris));
  EXPECT_NE(e.find("share an edge run in the same direction"), std::string::npos) << e;
  EXPECT_NE(e.find("panel 6 (line 37)"), std::string::npos) << e;  // facet 6 starts on line 2 + 5 x 7
  EXPECT_NE(e.find("repair: true"), std::string::npos) << e;
  const std::string b = error_of(write_binary("flipped_binary.stl", tris));
  EXPECT_NE(b.find("panel 6 (line 6)"), std::string::npos) << b;  // a binary triangle's "line" is its number
}

TEST(Stl, DisagreeingFacetNormalsAreReportedAndTheVertexOrderKept) {
  LogCapture log;
  const Mesh m = read(write_ascii("normals.stl", box(-1.0, 1.0), -1.0));
  EXPECT_TRUE(log.contains("12 of 12 facet normals disagree with their vertex order"));
  EXPECT_NEAR(hydrostatics(m).volume, 4.0, 1e-12);
}

TEST(Stl, WrittenMeshReadsBackInBothEncodings) {
  const Mesh m = read(write_binary("sphere3.stl", sphere(3, 0.2)));
  for (const char* format : {"stl", "stl_ascii"}) {
    SCOPED_TRACE(format);
    const fs::path out = scratch(std::string("again_") + format + ".stl");
    reader().write(m, out, format);
    const Mesh again = read(out);
    const auto a = hydrostatics(m), b = hydrostatics(again);
    EXPECT_EQ(
        again.size(), m.size() + [&] {
          std::size_t q = 0;
          for (const auto& p : m.panels()) q += p.vertex_count == 4;
          return q;
        }());
    EXPECT_NEAR(b.volume, a.volume, 1e-6 * a.volume);
    EXPECT_NEAR(b.waterplane_area, a.waterplane_area, 1e-6 * a.waterplane_area);
  }
}

TEST(Stl, MalformedFilesNameTheLineOrTriangle) {
  const fs::path cube = write_ascii("ok.stl", box(-1.0, 1.0));
  std::ifstream in(cube);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto with = [&](const std::string& name, std::string from, std::string to, std::size_t nth = 0) {
    std::string s = text;
    std::size_t at = s.find(from);
    for (std::size_t k = 0; k < nth; ++k) at = s.find(from, at + 1);
    s.replace(at, from.size(), to);
    std::ofstream(scratch(name)) << s;
    return scratch(name);
  };
  std::string e = error_of(with("garbage.stl", "vertex -1 -1 -1", "vertex -1 x -1"));
  EXPECT_NE(e.find("garbage.stl:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("'x' is not a number"), std::string::npos) << e;
  e = error_of(with("endloop.stl", "endloop", "endlop", 2));
  EXPECT_NE(e.find("endloop.stl:21:"), std::string::npos) << e;
  e = error_of(with("vertices.stl", "vertex -1 -1 -1", "vertex -1 -1"));
  EXPECT_NE(e.find("needs 3 numbers, 2 given"), std::string::npos) << e;
  std::ofstream(scratch("truncated_ascii.stl")) << text.substr(0, text.find("endloop"));
  e = error_of(scratch("truncated_ascii.stl"));
  EXPECT_NE(e.find("file ends inside a facet"), std::string::npos) << e;
  // A binary file cut short no longer has 84 + 50 N bytes.
  const fs::path bin = write_binary("short.stl", box(-1.0, 1.0));
  fs::resize_file(bin, fs::file_size(bin) - 7);
  e = error_of(bin);
  EXPECT_NE(e.find("binary STL of 677 bytes, but its header counts 12 triangles"), std::string::npos) << e;
  std::ofstream(scratch("foreign.stl")) << "ply\nformat ascii 1.0\n";
  e = error_of(scratch("foreign.stl"));
  EXPECT_NE(e.find("neither ASCII STL"), std::string::npos) << e;
  auto tris = box(-1.0, 1.0);
  tris[3][1].y() = std::nan("");
  e = error_of(write_binary("nan.stl", tris));
  EXPECT_NE(e.find("triangle 4 (binary STL) has a non-finite vertex 2"), std::string::npos) << e;
  e = error_of(write_ascii("dry.stl", box(1.0, 2.0)));
  EXPECT_NE(e.find("no part of the mesh lies below z = 0"), std::string::npos) << e;
}
