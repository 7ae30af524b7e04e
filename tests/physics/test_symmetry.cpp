// Vertical symmetry planes (solver.hpp): the problems split into symmetry
// classes of half or quarter size must give the full-mesh results, in the
// full-mesh layout, to 1e-8 of each quantity's largest magnitude: added mass,
// damping, excitation at oblique headings too, RAOs, panel potentials and,
// with the source formulation, sources and velocities. Bodies: a hemisphere
// and a barge (both planes), a hemisphere off the x = 0 plane with a reference
// point off both planes (y = 0 only), two bodies, a GDF half mesh (ISY), and
// a truncated cylinder with an irregular-frequency lid (both formulations).
#include <cstdio>
#include <filesystem>

#include "bem/lid.hpp"
#include "bem/motions.hpp"
#include "first_order_support.hpp"
#include "hydra/hydrostatics/hydrostatics.hpp"
#include "hydra/testing/errors.hpp"
#include "hydra/testing/meshes.hpp"
#include "hydra/testing/scratch.hpp"
#include "run/pipeline.hpp"

using hydra::testing::expect_input_error;
using hydra::testing::scratch_directory;

using namespace hydra;
using namespace hydra::test;
namespace fs = std::filesystem;

namespace {

constexpr double kAgreement = 1e-8;
const double kDeg = std::numbers::pi / 180.0;
const std::vector<double> kHeadings = {0.0, 30 * kDeg, 90 * kDeg, 150 * kDeg, 225 * kDeg};

// max |a - b| / max |b|: the difference relative to the quantity's largest magnitude.
template <class A, class B>
double relative_difference(const A& a, const B& b) {
  const double scale = b.cwiseAbs().maxCoeff();
  return scale > 0 ? (a - b).cwiseAbs().maxCoeff() / scale : (a - b).cwiseAbs().maxCoeff();
}

Mesh with_symmetry(Mesh m, bool x, bool y) {
  m.set_symmetry({x, y});
  return m;
}

// Free-floating dynamics of a body: mass rho V at the centre of buoyancy
// lowered by 0.1 m, radii of gyration 0.4 m (only the RAOs' algebra is tested).
BodyDynamics dynamics(const SolverBody& b) {
  const Hydrostatics h0 = compute_hydrostatics(b.mesh, MassProperties{}, 1000.0, 9.81, b.reference_point);
  MassProperties mass{1000.0 * h0.volume, h0.cob - Vec3(0, 0, 0.1), Mat3::Zero()};
  mass.inertia = mass.mass * 0.16 * Mat3::Identity();
  const Hydrostatics h = compute_hydrostatics(b.mesh, mass, 1000.0, 9.81, b.reference_point);
  return BodyDynamics{h.mass_matrix, h.restoring, Mat6::Zero(), Mat6::Zero(), false};
}

struct Agreement {
  double added_mass = 0, damping = 0, excitation = 0, rao = 0, potential = 0, sources = 0, velocity = 0, field = 0;
  double worst() const { return std::max({added_mass, damping, excitation, rao, potential, sources, velocity, field}); }
};

// Solves `bodies` with and without their symmetry at each omega and returns
// the largest relative differences; also checks the solver used `expected`.
Agreement compare_with_full(const std::vector<SolverBody>& bodies, const Symmetry& expected,
                            const std::vector<double>& omegas, bool velocities = false,
                            std::shared_ptr<GreenFunction> green = deep_water()) {
  SolverOptions reduced_options, full_options;
  reduced_options.velocities = full_options.velocities = velocities;
  full_options.symmetry = false;
  const FirstOrderSolver reduced(bodies, water(), green, reduced_options);
  const FirstOrderSolver full(bodies, water(), green, full_options);
  EXPECT_EQ(reduced.symmetry().x_plane, expected.x_plane);
  EXPECT_EQ(reduced.symmetry().y_plane, expected.y_plane);
  EXPECT_FALSE(full.symmetry().x_plane || full.symmetry().y_plane);
  std::vector<BodyDynamics> dyn;
  for (const auto& b : bodies) dyn.push_back(dynamics(b));
  Agreement d;
  auto track = [](double& worst, double value) { worst = std::max(worst, value); };
  for (double omega : omegas) {
    const auto r = reduced.solve(omega, kHeadings), f = full.solve(omega, kHeadings);
    track(d.added_mass, relative_difference(r.added_mass(), f.added_mass()));
    track(d.potential, relative_difference(r.panel_potential(), f.panel_potential()));
    EXPECT_EQ(r.panel_normal_velocity(), f.panel_normal_velocity());
    if (r.limiting_frequency()) continue;
    track(d.damping, relative_difference(r.damping(), f.damping()));
    track(d.excitation, relative_difference(r.excitation(), f.excitation()));
    const auto rao_r = solve_motions(omega, dyn, r.added_mass(), r.damping(), r.excitation());
    const auto rao_f = solve_motions(omega, dyn, f.added_mass(), f.damping(), f.excitation());
    track(d.rao, relative_difference(rao_r, rao_f));
    if (!velocities) continue;
    track(d.sources, relative_difference(r.panel_sources(), f.panel_sources()));
    const FlowValues vr = r.panel_flow(), vf = f.panel_flow();
    for (int c = 0; c < 3; ++c) track(d.velocity, relative_difference(vr.velocity[c], vf.velocity[c]));
    const std::vector<Vec3> points = {Vec3(2.5, 0.7, -0.4), Vec3(-1.9, -2.2, -1.0), Vec3(0.3, 3.0, -0.1)};
    const FlowValues pr = r.field_flow(points), pf = f.field_flow(points);
    track(d.field, relative_difference(pr.potential, pf.potential));
    for (int c = 0; c < 3; ++c) track(d.field, relative_difference(pr.velocity[c], pf.velocity[c]));
  }
  std::printf("relative differences: A %.1e B %.1e X %.1e RAO %.1e phi %.1e sigma %.1e grad phi %.1e field %.1e\n",
              d.added_mass, d.damping, d.excitation, d.rao, d.potential, d.sources, d.velocity, d.field);
  return d;
}

const std::vector<double> kOmegas = {0.0, 1.7, std::sqrt(9.81), 4.5, kInfiniteFrequency};

// deep_water's kernel, declaring that G is not symmetric about the plane x = 0
// (fore_aft) or y = 0 (port_starboard) where `fore_aft` or `port_starboard`
// is false: as a kernel with forward speed along x must declare for x = 0.
// Its values are deep_water's, so the full problem's results are the
// reference, and the solver must reduce by the declared planes alone.
class DeclaredAsymmetric final : public GreenKernel {
 public:
  DeclaredAsymmetric(std::shared_ptr<const GreenKernel> inner, bool fore_aft, bool port_starboard)
      : inner_(std::move(inner)), fore_aft_(fore_aft), port_starboard_(port_starboard) {}
  KernelProperties properties() const override {
    KernelProperties p = inner_->properties();
    p.fore_aft_symmetric = p.fore_aft_symmetric && fore_aft_;
    p.port_starboard_symmetric = p.port_starboard_symmetric && port_starboard_;
    return p;
  }
  GreenValue evaluate(const Vec3& x, const Vec3& xi, const WaveFrequency& f) const override {
    return inner_->evaluate(x, xi, f);
  }
  void rankine_block(const BlockRequest& request, RankineBlock& block) const override {
    inner_->rankine_block(request, block);
  }
  void wave_block(const BlockRequest& request, const WaveFrequency& f, WaveBlock& block) const override {
    inner_->wave_block(request, f, block);
  }
  double centroid_weight(int panel, const Vec3& x, const WaveFrequency& f) const override {
    return inner_->centroid_weight(panel, x, f);
  }
  KernelPoint centroid_point(int panel, const Vec3& x, const WaveFrequency& f) const override {
    return inner_->centroid_point(panel, x, f);
  }

 private:
  std::shared_ptr<const GreenKernel> inner_;
  bool fore_aft_, port_starboard_;
};

class DeclaredAsymmetricGreen final : public GreenFunction {
 public:
  DeclaredAsymmetricGreen(bool fore_aft, bool port_starboard)
      : inner_(deep_water()), fore_aft_(fore_aft), port_starboard_(port_starboard) {}
  std::vector<std::string> validate(const Environment& environment, const std::vector<Panel>& panels,
                                    const std::vector<double>& omegas) const override {
    return inner_->validate(environment, panels, omegas);
  }
  std::shared_ptr<const GreenKernel> bind(const std::vector<Panel>& panels,
                                          const Environment& environment) const override {
    return std::make_shared<DeclaredAsymmetric>(inner_->bind(panels, environment), fore_aft_, port_starboard_);
  }

 private:
  std::shared_ptr<GreenFunction> inner_;
  bool fore_aft_, port_starboard_;
};

}  // namespace

TEST(Symmetry, HemisphereAboutBothPlanes) {
  const Mesh m = generate_mesh("hemisphere", {{"radius", 1.0}, {"panels", 1024LL}});
  const auto d = compare_with_full({body("hemi", with_symmetry(m, true, true))}, {true, true}, kOmegas);
  EXPECT_LT(d.worst(), kAgreement);
}

// A barge with graded panels. On the generator's uniform grid panel pairs
// sit exactly on deep_water's quadrature switches (diagonal neighbours at one
// panel diameter), where round-off in the plugin's panel geometry picks
// different rules for a pair and its mirror: that full-mesh solution is
// itself asymmetric by ~1e-6 (docs/performance.md), which no symmetric solve
// reproduces. Grading the grid with odd maps of x, y (and of z about
// mid-draft) keeps the box and its symmetry but moves the pairs off the
// switches. The quarter x > 0, y > 0 is reflected as a GDF quarter would be.
Mesh graded_barge(double length, double beam, double draft, long long panels, double centre_x = 0.0) {
  const Mesh m = generate_mesh("barge", {{"length", length}, {"beam", beam}, {"draft", draft}, {"panels", panels}});
  auto grade = [](double u, double half) { return u + 0.08 * half * std::sin(std::numbers::pi * u / half); };
  std::vector<std::array<Vec3, 4>> quarter;
  for (const auto& p : m.panels()) {
    EXPECT_TRUE(std::abs(p.centroid.x()) > 1e-9 && std::abs(p.centroid.y()) > 1e-9) << "a panel across a plane";
    if (p.centroid.x() < 0 || p.centroid.y() < 0) continue;
    std::array<Vec3, 4> v = p.vertices;
    for (auto& x : v)
      x = Vec3(grade(x.x(), 0.5 * length), grade(x.y(), 0.5 * beam),
               grade(x.z() + 0.5 * draft, 0.5 * draft) - 0.5 * draft);
    quarter.push_back(v);
  }
  Mesh q = Mesh::from_quads(quarter);
  q.set_stored_symmetry({true, true});
  return q.reflected().translated(Vec3(centre_x, 0, 0));
}

TEST(Symmetry, BargeAboutBothPlanesAndAboutOne) {
  const Mesh m = graded_barge(3.1, 1.3, 0.55, 1000);
  EXPECT_LT(compare_with_full({body("barge", with_symmetry(m, true, true))}, {true, true}, kOmegas).worst(),
            kAgreement);
  // The same barge with only y = 0 declared: half-size problems.
  EXPECT_LT(compare_with_full({body("barge", with_symmetry(m, false, true))}, {false, true}, {2.0}).worst(),
            kAgreement);
}

// Off x = 0 the hemisphere keeps only y = 0; the reference point off both
// planes mixes the classes in every radiation mode (roll about y = 0.3 is not
// antisymmetric), which the projection of each right-hand side handles.
TEST(Symmetry, HemisphereOffCentreAboutYOnlyWithReferenceOffThePlanes) {
  const Mesh m = generate_mesh("hemisphere", {{"radius", 1.0}, {"panels", 900LL}, {"centre_x", 1.5}});
  const auto d =
      compare_with_full({body("hemi", with_symmetry(m, false, true), Vec3(1.5, 0.3, -0.2))}, {false, true}, kOmegas);
  EXPECT_LT(d.worst(), kAgreement);
}

// A kernel that is not symmetric about x = 0 (KernelProperties::fore_aft_symmetric
// false, as with forward speed) is reduced by y = 0 alone, one not symmetric
// about y = 0 by x = 0 alone, although the body has both planes; the
// results are the full problem's.
TEST(Symmetry, KernelPropertiesLimitThePlanesUsed) {
  const Mesh m = generate_mesh("hemisphere", {{"radius", 1.0}, {"panels", 600LL}});
  const std::vector<SolverBody> bodies = {body("hemi", with_symmetry(m, true, true), Vec3(0.2, -0.1, -0.3))};
  const std::vector<double> omegas = {0.0, 2.0, kInfiniteFrequency};
  const auto y_only =
      compare_with_full(bodies, {false, true}, omegas, true, std::make_shared<DeclaredAsymmetricGreen>(false, true));
  EXPECT_LT(y_only.worst(), kAgreement);
  const auto x_only =
      compare_with_full(bodies, {true, false}, omegas, false, std::make_shared<DeclaredAsymmetricGreen>(true, false));
  EXPECT_LT(x_only.worst(), kAgreement);
}

// Source formulation: sources, surface velocities and field points.
TEST(Symmetry, VelocitiesOfTheSourceFormulation) {
  const Mesh m = generate_mesh("hemisphere", {{"radius", 1.0}, {"panels", 600LL}});
  const auto both = compare_with_full({body("hemi", with_symmetry(m, true, true))}, {true, true}, {2.0}, true);
  EXPECT_LT(both.worst(), kAgreement);
  EXPECT_GT(both.velocity, 0.0);  // compared, not skipped
  const Mesh w = generate_mesh("wigley", {{"panels", 600LL}, {"centre_x", 0.8}});
  const auto y =
      compare_with_full({body("wigley", with_symmetry(w, false, true), Vec3(0.8, 0, 0))}, {false, true}, {3.0}, true);
  EXPECT_LT(y.worst(), kAgreement);
}

// Two bodies: the planes they share (y = 0) are used, x = 0 of the centred
// hemisphere is not (the barge off x = 0 lacks it).
TEST(Symmetry, TwoBodiesShareOnlyTheirCommonPlane) {
  const Mesh hemi = generate_mesh("hemisphere", {{"radius", 1.0}, {"panels", 500LL}});
  const Mesh barge = graded_barge(3.1, 1.3, 0.55, 1000, 3.0);
  const std::vector<SolverBody> bodies = {body("hemi", with_symmetry(hemi, true, true)),
                                          body("barge", with_symmetry(barge, false, true), Vec3(3, 0, 0))};
  EXPECT_FALSE(common_symmetry(bodies).x_plane);
  EXPECT_LT(compare_with_full(bodies, {false, true}, {0.0, 2.2}).worst(), kAgreement);
}

// Without symmetry requested the full path runs unchanged: a mesh whose
// symmetry is not declared gives bit-identical results whatever the option.
TEST(Symmetry, UndeclaredSymmetryLeavesTheFullProblem) {
  const Mesh m = generate_mesh("hemisphere", {{"radius", 1.0}, {"panels", 300LL}});
  SolverOptions off;
  off.symmetry = false;
  const FirstOrderSolver a({body("hemi", m)}, water(), deep_water()), b({body("hemi", m)}, water(), deep_water(), off);
  EXPECT_FALSE(a.symmetry().x_plane || a.symmetry().y_plane);
  EXPECT_EQ(a.solve(2.0, kHeadings).panel_potential(), b.solve(2.0, kHeadings).panel_potential());
}

// A solver asked for a symmetry the mesh lacks refuses it, naming the body.
TEST(Symmetry, AsymmetricMeshIsRefused) {
  const Mesh m = generate_mesh("hemisphere", {{"radius", 1.0}, {"panels", 300LL}, {"centre_x", 0.5}});
  expect_input_error([&] { FirstOrderSolver({body("shifted", with_symmetry(m, true, false))}, water(), deep_water()); },
                     {"body 'shifted'", "not symmetric", "x = 0"});
}

namespace {

// The y >= 0 half of a mesh as a GDF file with ISY = 1.
fs::path write_half_gdf(const Mesh& full, const std::string& name) {
  const fs::path file = scratch_directory("hydra_test_symmetry") / (name + ".gdf");
  std::vector<const Panel*> half;
  for (const auto& p : full.panels())
    if (p.centroid.y() > 0) half.push_back(&p);
  std::FILE* out = std::fopen(file.c_str(), "w");
  std::fprintf(out, "half hemisphere, y >= 0\n1.0 9.81\n0 1\n%zu\n", half.size());
  for (const Panel* p : half) {
    for (int k = 0; k < 4; ++k) {
      const Vec3& v = p->vertices[std::min(k, p->vertex_count - 1)];
      std::fprintf(out, " %.17g %.17g %.17g", v.x(), v.y(), v.z());
    }
    std::fprintf(out, "\n");
  }
  std::fclose(out);
  return file;
}

}  // namespace

// A GDF half mesh (ISY = 1), reflected on reading, is solved by symmetry;
// the same reflected mesh solved in full agrees to 1e-8.
TEST(Symmetry, GdfHalfMeshWithIsyIsSolvedBySymmetry) {
  const fs::path file = write_half_gdf(generate_mesh("hemisphere", {{"radius", 1.0}, {"panels", 800LL}}), "isy");
  BodyConfig config;
  config.name = "hemi";
  config.mesh.file = file;
  config.mesh.format = "gdf";
  config.mesh.plugin = "gdf";
  const Mesh mesh = load_body_mesh(config, shipped_plugins());
  EXPECT_TRUE(mesh.symmetry().y_plane);
  EXPECT_FALSE(mesh.symmetry().x_plane);
  EXPECT_LT(compare_with_full({body("hemi", mesh)}, {false, true}, {0.0, 2.0, 4.0}).worst(), kAgreement);
  fs::remove(file);
}

// A config claiming a plane the mesh does not have is an InputError naming
// the body (load_body_mesh checks before any work).
TEST(Symmetry, ConfigClaimingSymmetryOfAnAsymmetricMeshIsAnInputError) {
  BodyConfig config;
  config.name = "lopsided";
  config.mesh.generator = "hemisphere";
  config.mesh.plugin = "primitives";
  auto& registry = shipped_plugins();
  config.mesh.generator_params =
      ParamSet::defaults(std::get<GeneratorSpec>(registry.generator("hemisphere").descriptor.spec).params);
  config.mesh.generator_params.set("centre_y", 0.25);
  config.symmetry = {true, true};
  config.symmetry_where = SourceLocation{"run.yaml", 7, 15};
  expect_input_error([&] { load_body_mesh(config, registry); },
                     {"run.yaml:7:15", "body 'lopsided'", "not symmetric about x = 0 and y = 0"});
  config.symmetry = {true, false};  // x = 0 it has
  EXPECT_TRUE(load_body_mesh(config, registry).symmetry().x_plane);
}

namespace {

// The truncated cylinder a = T = 1 of test_irregular.cpp, turned by `turn`
// about z (half a sector puts the planes across waterline edges, the panels
// there being their own images), with its automatic lid.
SolverBody cylinder_with_lid(long long panels, double turn, const Symmetry& planes) {
  const Mesh m = generate_mesh("cylinder", {{"radius", 1.0}, {"draft", 1.0}, {"panels", panels}});
  const double c = std::cos(turn), s = std::sin(turn);
  std::vector<std::array<Vec3, 4>> quads;
  for (const auto& p : m.panels()) {
    std::array<Vec3, 4> v = {p.vertices[0], p.vertices[1], p.vertices[2], p.vertices[p.vertex_count - 1]};
    for (auto& x : v) x = Vec3(c * x.x() - s * x.y(), s * x.x() + c * x.y(), x.z());
    quads.push_back(v);
  }
  SolverBody b = body("cylinder", with_symmetry(Mesh::from_quads(quads), planes.x_plane, planes.y_plane));
  b.lid = make_lid(b.mesh, b.name);
  return b;
}

// A vertical prism of radius 1 and draft 1 on `sides` sides (a multiple of
// 4), its vertices at angles (k + 1/2) 2 pi / sides: the planes x = 0 and
// y = 0 cross waterline edges at their midpoints, and the panels there (and
// the bottom's fan triangles across them) are their own images.
SolverBody prism_with_lid(int sides, int layers, const Symmetry& planes) {
  std::vector<std::array<Vec3, 4>> quads;
  auto at = [&](int k, double r, double z) {
    const double t = (k + 0.5) * 2.0 * std::numbers::pi / sides;
    return Vec3(r * std::cos(t), r * std::sin(t), z);
  };
  for (int k = 0; k < sides; ++k) {
    for (int l = 0; l < layers; ++l) {  // anticlockwise seen from outside: normals out
      const double top = -double(l) / layers, bottom = -double(l + 1) / layers;
      quads.push_back({at(k, 1, top), at(k, 1, bottom), at(k + 1, 1, bottom), at(k + 1, 1, top)});
    }
    quads.push_back({Vec3(0, 0, -1), at(k + 1, 1, -1), at(k, 1, -1), at(k, 1, -1)});
  }
  Mesh m = Mesh::from_quads(quads);
  m.set_source("prism");
  SolverBody b = body("prism", with_symmetry(m, planes.x_plane, planes.y_plane));
  b.lid = make_lid(b.mesh, b.name);
  return b;
}

// Half the angle between the generated cylinder's waterline vertices.
double half_sector(long long panels) {
  const Mesh m = generate_mesh("cylinder", {{"radius", 1.0}, {"draft", 1.0}, {"panels", panels}});
  return std::numbers::pi / static_cast<double>(m.waterline(1e-9).size());
}

// The first irregular frequency of the cylinder (test_irregular.cpp).
const double kIrregular = std::sqrt(9.81 * 2.404825557695773 / std::tanh(2.404825557695773));

}  // namespace

// The automatic lid is built on the fundamental part and reflected: exact
// mirror images in pairs, with the waterline's vertices on the planes or
// across them, and it covers the waterplane as the unsymmetric one does.
TEST(Symmetry, AutomaticLidIsSymmetric) {
  for (double turn : {0.0, half_sector(400), 0.3}) {
    const SolverBody b = cylinder_with_lid(400, turn, {true, true});
    SymmetryImages images;
    const std::string both = match_symmetry_images(b.lid, {true, true}, 1e-9, images);
    const std::string x = match_symmetry_images(b.lid, {true, false}, 1e-9, images);
    if (turn == 0.3) {  // a generic turn keeps no plane
      EXPECT_FALSE(x.empty()) << "turn " << turn;
    } else {
      EXPECT_EQ(both, "") << "turn " << turn;
    }
    double area = 0.0;
    for (const auto& p : b.lid.panels()) area += p.area;
    const auto waterline = b.mesh.waterline(1e-9);
    const double n = static_cast<double>(waterline.size());
    EXPECT_NEAR(area, 0.5 * n * std::sin(2.0 * std::numbers::pi / n), 1e-10) << "turn " << turn;
  }
}

// With a lid both formulations reduce by the planes like the hull alone:
// the same added mass, damping, excitation, potentials, sources (hull and
// lid) and velocities as the full solve, at the irregular frequency and away
// from it, the limits (the hull's own systems) included; about both planes
// and about y = 0 only, with the planes through waterline vertices (the
// generated cylinder) and across waterline edges (a prism).
TEST(Symmetry, LidReducesLikeTheHull) {
  const auto d = compare_with_full({cylinder_with_lid(400, 0.0, {true, true})}, {true, true},
                                   {0.0, 2.0, kIrregular, kInfiniteFrequency}, true);
  EXPECT_LT(d.worst(), kAgreement);
  EXPECT_GT(d.velocity, 0.0);  // compared, not skipped
  EXPECT_LT(compare_with_full({cylinder_with_lid(400, 0.0, {false, true})}, {false, true}, {kIrregular}, true).worst(),
            kAgreement);
  const SolverBody prism = prism_with_lid(24, 6, {true, true});
  SymmetryImages images;
  ASSERT_EQ(match_symmetry_images(prism.mesh, {true, true}, 1e-9, images), "");
  EXPECT_LT(compare_with_full({prism}, {true, true}, {2.0, kIrregular}, true).worst(), kAgreement);
  EXPECT_LT(compare_with_full({prism_with_lid(24, 6, {true, false})}, {true, false}, {kIrregular}, true).worst(),
            kAgreement);
}

// A lid without the hull's symmetry is refused, naming the body and the lid.
TEST(Symmetry, AsymmetricLidIsRefused) {
  SolverBody b = cylinder_with_lid(400, 0.0, {true, true});
  std::vector<std::array<Vec3, 4>> quads;
  for (const auto& p : b.lid.panels())
    if (p.centroid.x() > 0.0)
      quads.push_back({p.vertices[0], p.vertices[1], p.vertices[2], p.vertices[p.vertex_count - 1]});
  b.lid = Mesh::from_quads(quads);
  b.lid.set_source("half.gdf");
  expect_input_error([&] { FirstOrderSolver({b}, water(), deep_water()); },
                     {"body 'cylinder'", "lid", "not symmetric"});
}
