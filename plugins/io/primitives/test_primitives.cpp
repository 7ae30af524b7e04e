// Tests of the primitives mesh generators, loaded through the plugin registry
// as the pipeline does.
//
// Volumes use the divergence theorem on each coordinate: V = sum c_x n_x A =
// sum c_y n_y A = sum c_z n_z A over the wetted panels; the open waterplane
// contributes nothing (n_x = n_y = 0 and z = 0 there). For flat panels the sums
// are the exact volume of the polyhedron, so a mesh with vertices on the
// surface converges as O(h^2) = O(1 / panels).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hydra/error.hpp"
#include "hydra/io/mesh_io.hpp"
#include "mesh/checks.hpp"
#include "plugin/registry.hpp"

namespace {

using hydra::Mesh;
using hydra::ParamValue;
using hydra::Vec3;
using Values = std::map<std::string, ParamValue>;

constexpr double kPi = std::numbers::pi;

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

const hydra::GeneratorSpec& spec_of(const hydra::LoadedPlugin& plugin, const std::string& name) {
  const auto& g = std::get<hydra::GeneratorSpec>(plugin.descriptor.spec);
  if (g.name != name) throw std::runtime_error("no generator " + name);
  return g;
}

Mesh generate(const std::string& generator, const Values& values = {}) {
  const auto& plugin = registry().generator(generator);
  auto io = registry().create_as<hydra::MeshGenerator>(plugin, hydra::ParamSet{});
  hydra::ParamSet params = hydra::ParamSet::defaults(spec_of(plugin, generator).params);
  for (const auto& [k, v] : values) params.set(k, v);
  return io->generate(params);
}

Vec3 volumes(const Mesh& mesh) {
  Vec3 v = Vec3::Zero();
  for (const auto& p : mesh.panels()) v += p.area * p.centroid.cwiseProduct(p.normal);
  return v;
}

double waterline_length(const Mesh& mesh) {
  double length = 0.0;
  for (const auto& s : mesh.waterline(1e-9)) length += s.length();
  return length;
}

double max_z(const Mesh& mesh) {
  double z = -1e300;
  for (const auto& p : mesh.panels())
    for (int k = 0; k < p.vertex_count; ++k) z = std::max(z, p.vertices[k].z());
  return z;
}

double min_area(const Mesh& mesh) {
  double a = 1e300;
  for (const auto& p : mesh.panels()) a = std::min(a, p.area);
  return a;
}

// Worst panel shape: longest edge^2 / area (1 for a square, 2.31 for an
// equilateral triangle, 4 for a right isosceles one, large for slivers).
double worst_shape(const Mesh& mesh) {
  double worst = 0.0;
  for (const auto& p : mesh.panels()) {
    double edge = 0.0;
    for (int k = 0; k < p.vertex_count; ++k)
      edge = std::max(edge, (p.vertices[(k + 1) % p.vertex_count] - p.vertices[k]).norm());
    worst = std::max(worst, edge * edge / p.area);
  }
  return worst;
}

// Every edge off the waterline is used exactly once in each direction (a
// watertight, consistently oriented surface); waterline edges once.
void expect_watertight(const Mesh& mesh) {
  using Key = std::array<double, 6>;
  std::map<Key, int> directed;
  for (const auto& p : mesh.panels())
    for (int k = 0; k < p.vertex_count; ++k) {
      const Vec3& a = p.vertices[k];
      const Vec3& b = p.vertices[(k + 1) % p.vertex_count];
      ++directed[Key{a.x(), a.y(), a.z(), b.x(), b.y(), b.z()}];
    }
  int open = 0, bad = 0;
  for (const auto& [e, n] : directed) {
    const auto reverse = directed.find(Key{e[3], e[4], e[5], e[0], e[1], e[2]});
    const bool on_waterline = e[2] == 0.0 && e[5] == 0.0;
    if (n != 1) ++bad;
    if (reverse == directed.end()) {
      if (on_waterline)
        ++open;
      else
        ++bad;
    } else if (reverse->second != 1) {
      ++bad;
    }
  }
  EXPECT_EQ(bad, 0) << "edges not shared by exactly two oppositely oriented panels";
  EXPECT_EQ(open, int(mesh.waterline(1e-9).size()));
}

// Checks every generated mesh must pass, whatever the body.
void expect_valid(const Mesh& mesh, long long requested) {
  EXPECT_NEAR(double(mesh.size()), double(requested), 0.15 * requested);
  EXPECT_LE(max_z(mesh), 1e-12);
  EXPECT_GT(min_area(mesh), 0.0);
  const Vec3 v = volumes(mesh);
  EXPECT_GT(v.minCoeff(), 0.0) << "normals point into the body";
  EXPECT_NO_THROW(hydra::check_mesh(mesh));
  expect_watertight(mesh);
}

// --------------------------------------------------------------- common checks

class PrimitivesEveryGenerator : public ::testing::TestWithParam<std::string> {};

TEST_P(PrimitivesEveryGenerator, DefaultMeshIsValid) {
  const Mesh mesh = generate(GetParam());
  expect_valid(mesh, 1024);
  EXPECT_EQ(mesh.source(), "generator " + GetParam());
  // The ellipsoid's end fans (every section's panels meet at the tip) are the
  // one place where a generator makes slender triangles.
  EXPECT_LT(worst_shape(mesh), GetParam() == "ellipsoid" ? 10.0 : 5.0);
}

TEST_P(PrimitivesEveryGenerator, PanelCountFollowsRequest) {
  for (long long n : {40LL, 100LL, 300LL, 2000LL, 5000LL}) {
    SCOPED_TRACE(n);
    expect_valid(generate(GetParam(), {{"panels", n}}), n);
  }
}

// Slender or flat bodies still get about the requested count.
TEST(PrimitivesCount, PanelCountForExtremeProportions) {
  const std::vector<std::pair<std::string, Values>> bodies = {
      {"cylinder", {{"radius", 0.1}, {"draft", 10.0}}},
      {"cylinder", {{"radius", 10.0}, {"draft", 0.1}}},
      {"barge", {{"length", 100.0}, {"beam", 1.0}, {"draft", 1.0}}},
      {"wigley", {{"length", 1.0}, {"beam", 1.0}, {"draft", 1.0}}},
      {"ellipsoid", {{"length", 20.0}, {"beam", 1.0}, {"draft", 0.5}}},
      {"sphere", {{"centre_z", 0.99}}},
      {"sphere", {{"centre_z", -0.99}}},
  };
  for (const auto& [generator, values] : bodies)
    for (long long n : {60LL, 1000LL}) {
      SCOPED_TRACE(generator + " " + std::to_string(n));
      Values v = values;
      v["panels"] = n;
      expect_valid(generate(generator, v), n);
    }
}

TEST_P(PrimitivesEveryGenerator, RejectsNonPositiveSize) {
  const std::string size =
      GetParam() == "barge" || GetParam() == "wigley" || GetParam() == "ellipsoid" ? "length" : "radius";
  for (double bad : {0.0, -1.0, std::nan("")}) {
    try {
      generate(GetParam(), {{size, bad}});
      ADD_FAILURE() << size << " = " << bad << " accepted";
    } catch (const hydra::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(size), std::string::npos) << e.what();
    }
  }
}

TEST_P(PrimitivesEveryGenerator, RejectsTooFewPanels) {
  EXPECT_THROW(generate(GetParam(), {{"panels", 3LL}}), hydra::InputError);
}

TEST_P(PrimitivesEveryGenerator, DescriptorDocumentsEveryParameter) {
  const auto& spec = spec_of(registry().generator(GetParam()), GetParam());
  EXPECT_FALSE(spec.summary.empty());
  for (const auto& p : spec.params) {
    EXPECT_FALSE(p.doc.empty()) << p.name;
    EXPECT_TRUE(p.default_value.has_value()) << p.name;
  }
}

INSTANTIATE_TEST_SUITE_P(All, PrimitivesEveryGenerator,
                         ::testing::Values("hemisphere", "sphere", "cylinder", "barge", "wigley", "ellipsoid"));

TEST(PrimitivesPlugin, Descriptor) {
  const auto& d = registry().get("primitives", hydra::PluginKind::io).descriptor;
  EXPECT_EQ(d.version, "1.0.0");
  EXPECT_TRUE(d.params.empty());
  EXPECT_EQ(registry().entries("primitives", hydra::PluginRole::mesh_generator).size(), 6u);
}

TEST(PrimitivesPlugin, UnknownGeneratorIsAnInputError) {
  try {
    registry().generator("spher");
    ADD_FAILURE() << "unknown generator accepted";
  } catch (const hydra::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sphere"), std::string::npos) << e.what();
  }
}

// ------------------------------------------------------------ convergence

// Relative volume error of `generator` at each panel count, printed for the record.
std::vector<double> volume_errors(const std::string& generator, const Values& values, double exact,
                                  const std::vector<long long>& counts) {
  std::vector<double> errors;
  for (long long n : counts) {
    Values v = values;
    v["panels"] = n;
    const Mesh mesh = generate(generator, v);
    const Vec3 vol = volumes(mesh);
    errors.push_back(std::abs(vol.x() - exact) / exact);
    std::printf("%-10s panels %6lld (got %6zu): volume %.9f %.9f %.9f exact %.9f rel.err %.3e\n", generator.c_str(), n,
                mesh.size(), vol.x(), vol.y(), vol.z(), exact, errors.back());
    // The three divergence forms agree: the surface is closed up to the
    // waterplane. They are identical for flat panels; slightly twisted ones
    // (Wigley) make them differ by far less than the discretisation error.
    const double tolerance = 1e-9 * exact + 0.02 * std::abs(vol.x() - exact);
    EXPECT_NEAR(vol.y(), vol.x(), tolerance);
    EXPECT_NEAR(vol.z(), vol.x(), tolerance);
  }
  return errors;
}

// Each doubling of the panel count roughly halves the error (O(h^2)).
void expect_second_order(const std::vector<double>& errors) {
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double ratio = errors[i] / errors[i - 1];
    EXPECT_GT(ratio, 0.3) << "step " << i;
    EXPECT_LT(ratio, 0.7) << "step " << i;
  }
}

const std::vector<long long> kDoublings = {256, 512, 1024, 2048, 4096, 8192};

TEST(PrimitivesVolume, HemisphereConverges) {
  const auto errors = volume_errors("hemisphere", {{"radius", 2.0}}, 2.0 / 3.0 * kPi * 8.0, kDoublings);
  expect_second_order(errors);
  EXPECT_LT(errors[2], 1e-2);  // 1024 panels
}

TEST(PrimitivesVolume, SubmergedSphereConverges) {
  const auto errors = volume_errors("sphere", {{"centre_z", -3.0}}, 4.0 / 3.0 * kPi, kDoublings);
  expect_second_order(errors);
}

TEST(PrimitivesVolume, CylinderConverges) {
  const Values v = {{"radius", 1.5}, {"draft", 0.75}};
  const auto errors = volume_errors("cylinder", v, kPi * 1.5 * 1.5 * 0.75, kDoublings);
  expect_second_order(errors);
}

TEST(PrimitivesVolume, WigleyConverges) {
  const double L = 2.5, B = 0.25, T = 0.15625;
  const auto errors = volume_errors("wigley", {}, 4.0 / 9.0 * L * B * T, kDoublings);
  expect_second_order(errors);
}

TEST(PrimitivesVolume, EllipsoidConverges) {
  const double L = 2.5, B = 0.25, T = 0.15625;  // half-ellipsoid: (2/3) pi (L/2) (B/2) T
  const auto errors = volume_errors("ellipsoid", {}, 2.0 / 3.0 * kPi * (L / 2) * (B / 2) * T, kDoublings);
  expect_second_order(errors);
}

TEST(PrimitivesVolume, BargeIsExact) {
  const Values v = {{"length", 3.0}, {"beam", 1.25}, {"draft", 0.4}, {"centre_x", 0.5}};
  const auto errors = volume_errors("barge", v, 3.0 * 1.25 * 0.4, {100, 1024, 4000});
  for (double e : errors) EXPECT_LT(e, 1e-12);
}

// ------------------------------------------------------------ bodies

TEST(PrimitivesGeometry, Hemisphere) {
  const double a = 2.0;
  const Vec3 centre(0.5, -1.0, 0.0);
  const Mesh mesh = generate("hemisphere", {{"radius", a}, {"centre_x", 0.5}, {"centre_y", -1.0}});
  for (const auto& p : mesh.panels()) {
    EXPECT_GT(p.normal.dot(p.centroid - centre), 0.0);
    EXPECT_LT(p.non_planarity, 1e-12 * a);  // lat-long trapezoids and triangles are flat
    for (int k = 0; k < p.vertex_count; ++k) EXPECT_NEAR((p.vertices[k] - centre).norm(), a, 1e-12 * a);
  }
  // The waterline is an inscribed polygon: its perimeter error is O(h^2) too.
  EXPECT_NEAR(waterline_length(mesh), 2.0 * kPi * a, 1e-3 * 2.0 * kPi * a);
  for (const auto& s : mesh.waterline(1e-9)) EXPECT_GT(s.normal.dot(0.5 * (s.start + s.end) - centre), 0.0);
}

TEST(PrimitivesGeometry, SphereAtZeroIsTheHemisphere) {
  const Mesh s = generate("sphere", {{"centre_z", 0.0}});
  const Mesh h = generate("hemisphere");
  ASSERT_EQ(s.size(), h.size());
  EXPECT_NEAR(volumes(s).x(), volumes(h).x(), 1e-14);
}

TEST(PrimitivesGeometry, SubmergedSphereHasNoWaterline) {
  const Vec3 centre(0.0, 0.0, -1.5);
  const Mesh mesh = generate("sphere", {{"centre_z", -1.5}});
  EXPECT_TRUE(mesh.waterline(1e-9).empty());
  EXPECT_LT(max_z(mesh), -0.5 + 1e-12);
  for (const auto& p : mesh.panels()) EXPECT_GT(p.normal.dot(p.centroid - centre), 0.0);
}

TEST(PrimitivesGeometry, PiercingSphereIsCutAtTheFreeSurface) {
  const double a = 1.0, cz = 0.5;
  const Mesh mesh = generate("sphere", {{"centre_z", cz}});
  expect_valid(mesh, 1024);
  const double h = a - cz;  // depth of the wetted cap
  const double exact = kPi * h * h * (3.0 * a - h) / 3.0;
  EXPECT_NEAR(volumes(mesh).x(), exact, 0.01 * exact);
  const double perimeter = 2.0 * kPi * std::sqrt(a * a - cz * cz);
  EXPECT_NEAR(waterline_length(mesh), perimeter, 2e-3 * perimeter);
}

TEST(PrimitivesErrors, SphereAboveWaterIsRejected) {
  for (double cz : {1.0, 1.0 - 1e-9, 2.5}) {
    try {
      generate("sphere", {{"centre_z", cz}});
      ADD_FAILURE() << "centre_z = " << cz << " accepted";
    } catch (const hydra::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("above the free surface"), std::string::npos) << e.what();
    }
  }
}

TEST(PrimitivesGeometry, Cylinder) {
  const double a = 1.5, T = 0.75;
  const Mesh mesh = generate("cylinder", {{"radius", a}, {"draft", T}, {"centre_y", 2.0}});
  int side = 0, bottom = 0;
  for (const auto& p : mesh.panels()) {
    EXPECT_LT(p.non_planarity, 1e-12 * a);
    if (std::abs(p.normal.z()) < 0.5) {
      ++side;
      const Vec3 radial(p.centroid.x(), p.centroid.y() - 2.0, 0.0);
      EXPECT_GT(p.normal.dot(radial), 0.0);
    } else {
      ++bottom;
      EXPECT_NEAR(p.normal.z(), -1.0, 1e-12);
      EXPECT_NEAR(p.centroid.z(), -T, 1e-12);
    }
  }
  EXPECT_GT(side, 0);
  EXPECT_GT(bottom, 0);
  // Volume is exactly that of the prism on the waterline polygon.
  const auto n = double(mesh.waterline(1e-9).size());
  const double prism = 0.5 * n * a * a * std::sin(2.0 * kPi / n) * T;
  EXPECT_NEAR(volumes(mesh).x(), prism, 1e-12 * prism);
  EXPECT_NEAR(waterline_length(mesh), 2.0 * kPi * a, 1e-3 * 2.0 * kPi * a);
}

// Standing on the sea bed: the side only, down to z = -draft, the bottom edge
// a free edge; about the requested count.
TEST(PrimitivesGeometry, BottomMountedCylinderHasNoBottom) {
  const Mesh mesh = generate("cylinder", {{"radius", 1.0}, {"draft", 1.0}, {"bottom", false}, {"panels", 600LL}});
  double deepest = 0.0;
  for (const auto& p : mesh.panels()) {
    EXPECT_LT(std::abs(p.normal.z()), 1e-12);
    for (int k = 0; k < p.vertex_count; ++k) deepest = std::min(deepest, p.vertices[k].z());
  }
  EXPECT_DOUBLE_EQ(deepest, -1.0);
  EXPECT_NEAR(double(mesh.size()), 600.0, 60.0);
  EXPECT_NEAR(waterline_length(mesh), 2.0 * kPi, 1e-3 * 2.0 * kPi);
}

TEST(PrimitivesGeometry, Barge) {
  const double L = 3.0, B = 1.25, T = 0.4;
  const Mesh mesh = generate("barge", {{"length", L}, {"beam", B}, {"draft", T}, {"centre_x", 0.5}});
  const Vec3 inside(0.5, 0.0, -0.5 * T);
  for (const auto& p : mesh.panels()) {
    EXPECT_GT(p.normal.dot(p.centroid - inside), 0.0);
    EXPECT_NEAR(p.normal.cwiseAbs().maxCoeff(), 1.0, 1e-14);  // axis-aligned faces
  }
  EXPECT_NEAR(waterline_length(mesh), 2.0 * (L + B), 1e-12);
  EXPECT_LT(worst_shape(mesh), 2.0);
}

TEST(PrimitivesGeometry, Wigley) {
  const double L = 2.5, B = 0.25, T = 0.15625;
  const Mesh mesh = generate("wigley");
  double length = 0.0, beam = 0.0, draft = 0.0;
  for (const auto& p : mesh.panels()) {
    EXPECT_GT(p.normal.y() * p.centroid.y(), 0.0);  // each side faces away from y = 0
    for (int k = 0; k < p.vertex_count; ++k) {
      length = std::max(length, 2.0 * std::abs(p.vertices[k].x()));
      beam = std::max(beam, 2.0 * std::abs(p.vertices[k].y()));
      draft = std::max(draft, -p.vertices[k].z());
    }
  }
  EXPECT_DOUBLE_EQ(length, L);
  EXPECT_DOUBLE_EQ(beam, B);
  EXPECT_DOUBLE_EQ(draft, T);
  // Waterline y = (B/2)(1 - (2x/L)^2) on both sides, by the midpoint rule.
  double exact = 0.0;
  constexpr int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = L * ((i + 0.5) / n - 0.5);
    const double slope = -4.0 * B * x / (L * L);
    exact += 2.0 * std::sqrt(1.0 + slope * slope) * L / n;
  }
  EXPECT_NEAR(waterline_length(mesh), exact, 1e-3 * exact);
}

}  // namespace

TEST(PrimitivesGeometry, Ellipsoid) {
  const double L = 4.0, B = 1.0, T = 0.5, a = L / 2, b = B / 2;
  const Mesh mesh = generate("ellipsoid", {{"length", L}, {"beam", B}, {"draft", T}, {"panels", 2000LL}});
  for (const auto& p : mesh.panels())
    for (int k = 0; k < p.vertex_count; ++k) {
      const Vec3& v = p.vertices[k];
      EXPECT_NEAR(std::pow(v.x() / a, 2) + std::pow(v.y() / b, 2) + std::pow(v.z() / T, 2), 1.0, 1e-12);
      EXPECT_LE(v.z(), 0.0);
    }
  // Waterline: the ellipse of semi-axes a, b (Ramanujan's perimeter, 1e-6 here),
  // inscribed polygon: O(h^2) short.
  const double h = (a - b) * (a - b) / ((a + b) * (a + b));
  const double perimeter = kPi * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
  EXPECT_NEAR(waterline_length(mesh), perimeter, 2e-3 * perimeter);
  EXPECT_LT(waterline_length(mesh), perimeter);
}
