// primitives: mesh generators for simple benchmark bodies (hemisphere, sphere,
// truncated cylinder, rectangular barge, Wigley hull).
//
// Every body is meshed on its mean wetted surface (z <= 0) with flat panels
// ordered anticlockwise seen from the fluid (mesh.hpp), waterline vertices
// exactly on z = 0, and shared vertices computed once so seams are watertight.
//
// Bodies of revolution are a meridian polyline (r, z) revolved about a
// vertical axis. A plain lat-long grid turns into slivers near the axis, so a
// ring gets n_phi / 2^p points with p chosen to keep panels near-square; two
// rings whose counts differ by a factor 2 are joined by a row of triangles
// (always planar). Equal-count rings are joined by trapezoids, which are planar
// because both rings use the same angles.

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "hydra/error.hpp"
#include "hydra/io/mesh_io.hpp"
#include "hydra/plugin/plugin.hpp"

namespace hydra {
namespace {

using Quad = std::array<Vec3, 4>;  // a triangle repeats one vertex (Mesh::from_quads)
using Quads = std::vector<Quad>;

constexpr double kPi = std::numbers::pi;
constexpr long long kMinPanels = 8;
// A dense BEM matrix of a million panels already needs 16 TB; more is a typo.
constexpr long long kMaxPanels = 1'000'000;
// Choosing a discretisation: among candidates whose panel count is within
// kCountTolerance (log of count / requested) the score adds kShapeWeight times
// the log of the aspect ratio; beyond it only the count error matters, so a
// body too slender for the requested count still gets about that count.
constexpr double kCountTolerance = 0.1;
constexpr double kShapeWeight = 0.3;
// Spacings tried: 2^(t / kStepsPerOctave) times sqrt(area / panels), t in
// [kFinest, kCoarsest]. Coarse spacings matter for slender bodies and few panels.
constexpr int kStepsPerOctave = 24;
constexpr int kFinest = -2 * kStepsPerOctave;
constexpr int kCoarsest = 5 * kStepsPerOctave;

// ---------------------------------------------------------------- parameters

ParamSpec length_param(const std::string& name, double def, const std::string& doc) {
  ParamSpec spec{name, ParamType::real, "m", ParamValue{def}, 0.0, std::nullopt, {}, doc};
  spec.min_exclusive = true;  // a length must be > 0
  return spec;
}

ParamSpec coordinate_param(const std::string& name, const std::string& doc) {
  return ParamSpec{name, ParamType::real, "m", ParamValue{0.0}, std::nullopt, std::nullopt, {}, doc};
}

ParamSpec panels_param() {
  return ParamSpec{
      "panels",           ParamType::integer, "", ParamValue{1024LL},
      double(kMinPanels), double(kMaxPanels), {}, "approximate number of panels (met within ~10% from 50 panels up)"};
}

// Reads a length that must be strictly positive (ParamSpec bounds are inclusive).
double positive_length(const ParamSet& p, const std::string& generator, const std::string& name) {
  const double v = p.real(name);
  if (!std::isfinite(v) || v <= 0.0)
    throw InputError(
        fmt::format("generator {}: {} = {} m is not a positive length; give {} > 0", generator, name, v, name));
  return v;
}

double coordinate(const ParamSet& p, const std::string& generator, const std::string& name) {
  const double v = p.real(name);
  if (!std::isfinite(v))
    throw InputError(
        fmt::format("generator {}: {} = {} is not finite; give a finite coordinate in m", generator, name, v));
  return v;
}

long long panel_target(const ParamSet& p, const std::string& generator) {
  const long long n = p.integer("panels");
  if (n < kMinPanels || n > kMaxPanels)
    throw InputError(
        fmt::format("generator {}: panels = {} is out of range; give {} to {}", generator, n, kMinPanels, kMaxPanels));
  return n;
}

// How far a candidate discretisation is from what was asked (lower is better).
double layout_score(long long panels, long long target, double aspect) {
  const double count_error = std::abs(std::log(double(panels) / double(target)));
  if (count_error > kCountTolerance) return 1e3 + count_error;
  return count_error + kShapeWeight * std::abs(std::log(aspect));
}

double spacing(double h0, int t) { return h0 * std::exp2(double(t) / kStepsPerOctave); }

// Coordinate of grid line i of n spanning [-size/2, size/2] about `centre`.
// i/n is exactly 0 and 1 at the ends, so boundary lines shared by two faces
// get bit-identical coordinates.
double grid_line(double centre, double size, int i, int n) { return centre + size * (double(i) / n - 0.5); }

// Depth of horizontal grid line k of n from z = -draft (k = 0) to z = 0
// (k = n, set exactly so the waterline is found and nothing lies above it).
double grid_depth(double draft, int k, int n) { return k == n ? 0.0 : -draft * (1.0 - double(k) / n); }

// Quads of a structured nu x nv patch. The order (u,v), (u+1,v), (u+1,v+1),
// (u,v+1) is anticlockwise seen from the side d/du x d/dv points to; `flip`
// reverses it for patches whose fluid lies on the other side.
template <class Point>
void add_patch(int nu, int nv, bool flip, const Point& point, Quads& out) {
  for (int u = 0; u < nu; ++u)
    for (int v = 0; v < nv; ++v) {
      Quad q{point(u, v), point(u + 1, v), point(u + 1, v + 1), point(u, v + 1)};
      if (flip) std::swap(q[1], q[3]);
      out.push_back(q);
    }
}

// ------------------------------------------------------- bodies of revolution

// A point of a meridian; r == 0 is a pole on the axis. A meridian runs from the
// bottom of the body outwards and up, so that (ring direction) x (meridian
// direction) points out of the body.
struct RZ {
  double r = 0.0;
  double z = 0.0;
};
using Meridian = std::vector<RZ>;
using MeridianAt = std::function<Meridian(double spacing)>;

double meridian_step(const Meridian& m, std::size_t i) { return std::hypot(m[i + 1].r - m[i].r, m[i + 1].z - m[i].z); }

// Mean length of the meridian segments next to point i.
double local_spacing(const Meridian& m, std::size_t i) {
  double sum = 0.0;
  int count = 0;
  if (i > 0) sum += meridian_step(m, i - 1), ++count;
  if (i + 1 < m.size()) sum += meridian_step(m, i), ++count;
  return sum / count;
}

// Points on each ring: n_phi / 2^p, p chosen so the spacing along the ring is
// close to the spacing along the meridian, and changing by at most one between
// neighbouring rings so one row of triangles can join them. Poles get 1.
std::vector<int> ring_counts(const Meridian& m, int n_phi) {
  // Halve while the result stays even (the mesh keeps both symmetry planes
  // x = 0 and y = 0 of the axis) and at least 4.
  int p_max = 0;
  while ((n_phi >> p_max) % 2 == 0 && (n_phi >> (p_max + 1)) % 2 == 0 && (n_phi >> (p_max + 1)) >= 4) ++p_max;
  const std::size_t n = m.size();
  std::vector<int> p(n, p_max);  // poles keep p_max: they constrain nobody below
  for (std::size_t i = 0; i < n; ++i) {
    if (m[i].r == 0.0) continue;
    const double ideal = 2.0 * kPi * m[i].r / local_spacing(m, i);
    p[i] = std::clamp(int(std::lround(std::log2(n_phi / ideal))), 0, p_max);
  }
  for (std::size_t i = 1; i < n; ++i) p[i] = std::min(p[i], p[i - 1] + 1);
  for (std::size_t i = n - 1; i-- > 0;) p[i] = std::min(p[i], p[i + 1] + 1);
  std::vector<int> counts(n);
  for (std::size_t i = 0; i < n; ++i) counts[i] = m[i].r == 0.0 ? 1 : n_phi >> p[i];
  return counts;
}

// Panels joining rings of a and b points (see join_rings).
long long band_panels(int a, int b) {
  if (a == 1 || b == 1) return std::max(a, b);
  if (a == b) return a;
  return 3LL * std::min(a, b);
}

long long revolution_panels(const Meridian& m, int n_phi) {
  const auto counts = ring_counts(m, n_phi);
  long long total = 0;
  for (std::size_t i = 0; i + 1 < counts.size(); ++i) total += band_panels(counts[i], counts[i + 1]);
  return total;
}

// Points of one ring at angles 2 pi j / count (a ring of 2n points contains
// the angles of a ring of n, which the transition triangles rely on).
std::vector<Vec3> ring_points(const RZ& q, int count, double cx, double cy) {
  if (count == 1) return {Vec3(cx, cy, q.z)};
  std::vector<Vec3> ring;
  ring.reserve(count);
  for (int j = 0; j < count; ++j) {
    const double phi = 2.0 * kPi * j / count;
    ring.emplace_back(cx + q.r * std::cos(phi), cy + q.r * std::sin(phi), q.z);
  }
  return ring;
}

// Panels between ring a (earlier on the meridian) and ring b. Every panel is
// (a_j, a_j+1, b_j+1, b_j), anticlockwise seen from outside; a triangle repeats
// a vertex. A ring of n points meets one of 2n through three triangles per
// coarse segment: two leaning on the coarse ring, one on the fine ring.
void join_rings(const std::vector<Vec3>& a, const std::vector<Vec3>& b, Quads& out) {
  const std::size_t na = a.size(), nb = b.size();
  auto add = [&out](const Vec3& a0, const Vec3& a1, const Vec3& b1, const Vec3& b0) {
    out.push_back({a0, a1, b1, b0});
  };
  if (na == 1) {
    for (std::size_t j = 0; j < nb; ++j) add(a[0], a[0], b[(j + 1) % nb], b[j]);
  } else if (nb == 1) {
    for (std::size_t j = 0; j < na; ++j) add(a[j], a[(j + 1) % na], b[0], b[0]);
  } else if (na == nb) {
    for (std::size_t j = 0; j < na; ++j) add(a[j], a[(j + 1) % na], b[(j + 1) % nb], b[j]);
  } else if (nb == 2 * na) {
    for (std::size_t j = 0; j < na; ++j) {
      const Vec3 &a0 = a[j], &a1 = a[(j + 1) % na];
      const Vec3 &b0 = b[2 * j], &bm = b[2 * j + 1], &b1 = b[(2 * j + 2) % nb];
      add(a0, a0, bm, b0);
      add(a0, a1, bm, bm);
      add(a1, a1, b1, bm);
    }
  } else {  // na == 2 nb
    for (std::size_t j = 0; j < nb; ++j) {
      const Vec3 &b0 = b[j], &b1 = b[(j + 1) % nb];
      const Vec3 &a0 = a[2 * j], &am = a[2 * j + 1], &a1 = a[(2 * j + 2) % na];
      add(a0, am, b0, b0);
      add(am, am, b1, b0);
      add(am, a1, b1, b1);
    }
  }
}

Quads revolve(const Meridian& m, int n_phi, double cx, double cy) {
  const auto counts = ring_counts(m, n_phi);
  Quads out;
  std::vector<Vec3> previous = ring_points(m[0], counts[0], cx, cy);
  for (std::size_t i = 1; i < m.size(); ++i) {
    std::vector<Vec3> ring = ring_points(m[i], counts[i], cx, cy);
    join_rings(previous, ring, out);
    previous = std::move(ring);
  }
  return out;
}

// Ring sizes k 2^m (k = 4..7) in [lo, hi], or {4} if none is. They halve down
// to 4, 10, 6 or 14 points near the axis, where a ring needs about 2 pi: an
// n_phi with a large odd factor would leave a fan of slivers around the pole.
std::vector<int> ring_sizes(double lo, double hi) {
  std::vector<int> sizes;
  for (int scale = 1; 4 * scale <= std::max(hi, 4.0); scale *= 2)
    for (int k = 4; k <= 7; ++k)
      if (k * scale >= lo && k * scale <= hi) sizes.push_back(k * scale);
  if (sizes.empty()) sizes.push_back(4);
  return sizes;
}

struct RevolutionLayout {
  Meridian meridian;
  int n_phi = 4;
};

// Searches meridian spacings around sqrt(area / target) and, for each, ring
// sizes around square panels at the widest ring, for the panel count closest
// to `target` with near-square panels. Counting is cheap (no geometry).
RevolutionLayout choose_revolution(const MeridianAt& meridian_at, double area, long long target) {
  const double h0 = std::sqrt(area / double(target));
  RevolutionLayout best;
  double best_score = std::numeric_limits<double>::infinity();
  for (int t = kFinest; t <= kCoarsest; ++t) {
    const double h = spacing(h0, t);
    Meridian m = meridian_at(h);
    double r_max = 0.0;
    for (const auto& q : m) r_max = std::max(r_max, q.r);
    const double ideal = 2.0 * kPi * r_max / h;  // ring points giving square panels
    for (int n_phi : ring_sizes(0.5 * ideal, 2.0 * ideal)) {
      const double score = layout_score(revolution_panels(m, n_phi), target, n_phi / ideal);
      if (score < best_score) best_score = score, best = RevolutionLayout{m, n_phi};
    }
  }
  return best;
}

// Wetted meridian of a sphere of radius a centred at height cz: from the bottom
// pole up to the top pole, or to the waterline circle if the sphere is cut.
Meridian sphere_meridian(double a, double cz, double h) {
  const bool cut = cz > -a;
  const double theta_max = cut ? std::acos(cz / a) : kPi;
  // A closed sphere needs one ring between its two poles.
  const int n = std::max(cut ? 1 : 2, int(std::lround(a * theta_max / h)));
  Meridian m;
  for (int j = 0; j <= n; ++j) {
    const double theta = theta_max * j / n;  // from the bottom pole
    m.push_back({a * std::sin(theta), cz - a * std::cos(theta)});
  }
  m.front().r = 0.0;  // exactly on the axis: sin(0) is, sin(pi) is not
  if (cut)
    m.back() = {std::sqrt(a * a - cz * cz), 0.0};  // waterline exactly on z = 0
  else
    m.back().r = 0.0;
  return m;
}

Quads sphere_quads(const std::string& generator, double a, double cx, double cy, double cz, long long target) {
  // A cap thinner than this has a waterline circle too small to panel.
  constexpr double kMinWettedDepth = 1e-6;
  if (a - cz <= kMinWettedDepth * a)
    throw InputError(
        fmt::format("generator {}: centre_z = {} m with radius = {} m puts the sphere above the free "
                    "surface z = 0, so nothing is wetted; give centre_z < radius",
                    generator, cz, a));
  // Area of the wetted zone: 2 pi a times its height (Archimedes).
  const double area = 2.0 * kPi * a * std::min(2.0 * a, a - cz);
  const auto at = [a, cz](double h) { return sphere_meridian(a, cz, h); };
  const RevolutionLayout layout = choose_revolution(at, area, target);
  return revolve(layout.meridian, layout.n_phi, cx, cy);
}

// Bottom disc from the axis outwards (unless the cylinder stands on the sea
// bed: no panels there), then the side up to the waterline.
Meridian cylinder_meridian(double radius, double draft, double h, bool bottom) {
  const int n_bottom = std::max(1, int(std::lround(radius / h)));
  const int n_side = std::max(1, int(std::lround(draft / h)));
  Meridian m;
  if (bottom)
    for (int j = 0; j < n_bottom; ++j) m.push_back({radius * (double(j) / n_bottom), -draft});
  for (int k = 0; k <= n_side; ++k) m.push_back({radius, grid_depth(draft, k, n_side)});
  return m;
}

// ----------------------------------------------------------------- generators

Quads hemisphere(const ParamSet& p) {
  const std::string g = "hemisphere";
  return sphere_quads(g, positive_length(p, g, "radius"), coordinate(p, g, "centre_x"), coordinate(p, g, "centre_y"),
                      0.0, panel_target(p, g));
}

Quads sphere(const ParamSet& p) {
  const std::string g = "sphere";
  return sphere_quads(g, positive_length(p, g, "radius"), coordinate(p, g, "centre_x"), coordinate(p, g, "centre_y"),
                      coordinate(p, g, "centre_z"), panel_target(p, g));
}

Quads cylinder(const ParamSet& p) {
  const std::string g = "cylinder";
  const double radius = positive_length(p, g, "radius");
  const double draft = positive_length(p, g, "draft");
  const bool bottom = p.boolean("bottom");
  const double area = (bottom ? kPi * radius * radius : 0.0) + 2.0 * kPi * radius * draft;
  const auto at = [radius, draft, bottom](double h) { return cylinder_meridian(radius, draft, h, bottom); };
  const RevolutionLayout layout = choose_revolution(at, area, panel_target(p, g));
  return revolve(layout.meridian, layout.n_phi, coordinate(p, g, "centre_x"), coordinate(p, g, "centre_y"));
}

struct BoxLayout {
  int nx = 1, ny = 1, nz = 1;
  long long panels() const { return 1LL * nx * ny + 2LL * nz * (nx + ny); }
};

double box_score(const BoxLayout& b, double length, double beam, double draft, long long target) {
  const double dx = length / b.nx, dy = beam / b.ny, dz = draft / b.nz;
  return layout_score(b.panels(), target, std::max({dx, dy, dz}) / std::min({dx, dy, dz}));
}

// Panel counts along each edge for near-square panels and about `target`
// panels: each spacing around sqrt(area / target), and each edge count
// rounded and moved by one either way (counts are coarse on small boxes).
BoxLayout choose_box(double length, double beam, double draft, long long target) {
  const double area = length * beam + 2.0 * draft * (length + beam);
  const double h0 = std::sqrt(area / double(target));
  const auto count = [](double size, double h, int shift) { return std::max(1, int(std::lround(size / h)) + shift); };
  BoxLayout best;
  double best_score = std::numeric_limits<double>::infinity();
  for (int t = kFinest; t <= kCoarsest; ++t) {
    const double h = spacing(h0, t);
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int k = -1; k <= 1; ++k) {
          const BoxLayout b{count(length, h, i), count(beam, h, j), count(draft, h, k)};
          const double score = box_score(b, length, beam, draft, target);
          if (score < best_score) best_score = score, best = b;
        }
  }
  return best;
}

Quads barge(const ParamSet& p) {
  const std::string g = "barge";
  const double length = positive_length(p, g, "length"), beam = positive_length(p, g, "beam");
  const double draft = positive_length(p, g, "draft");
  const double cx = coordinate(p, g, "centre_x"), cy = coordinate(p, g, "centre_y");
  const BoxLayout b = choose_box(length, beam, draft, panel_target(p, g));
  // One vertex function for all faces keeps the edges watertight.
  auto vertex = [&](int i, int j, int k) {
    return Vec3(grid_line(cx, length, i, b.nx), grid_line(cy, beam, j, b.ny), grid_depth(draft, k, b.nz));
  };
  Quads out;
  add_patch(
      b.nx, b.ny, true, [&](int u, int v) { return vertex(u, v, 0); }, out);  // -z
  add_patch(
      b.ny, b.nz, false, [&](int u, int v) { return vertex(b.nx, u, v); }, out);  // +x
  add_patch(
      b.ny, b.nz, true, [&](int u, int v) { return vertex(0, u, v); }, out);  // -x
  add_patch(
      b.nx, b.nz, true, [&](int u, int v) { return vertex(u, b.ny, v); }, out);  // +y
  add_patch(
      b.nx, b.nz, false, [&](int u, int v) { return vertex(u, 0, v); }, out);  // -y
  return out;
}

// Half-breadth of the Wigley hull at (x, z) relative to its centre.
double wigley_half_breadth(double length, double beam, double draft, double x, double z) {
  const double sx = 2.0 * x / length, sz = z / draft;
  return 0.5 * beam * (1.0 - sx * sx) * (1.0 - sz * sz);
}

// Girth of a hull section (arc length from keel to waterline) averaged over the
// length, the panel size scale across a side.
double wigley_mean_girth(double beam, double draft) {
  constexpr int n = 64;  // midpoint rule; only used to pick panel counts
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double sx = 2.0 * (i + 0.5) / n - 1.0;
    for (int k = 0; k < n; ++k) {
      const double sz = -(k + 0.5) / n;
      const double dydz = 0.5 * beam * (1.0 - sx * sx) * (-2.0 * sz / draft);
      sum += std::sqrt(1.0 + dydz * dydz) * draft / n;
    }
  }
  return sum / n;
}

Quads wigley(const ParamSet& p) {
  const std::string g = "wigley";
  const double length = positive_length(p, g, "length"), beam = positive_length(p, g, "beam");
  const double draft = positive_length(p, g, "draft");
  const double cx = coordinate(p, g, "centre_x"), cy = coordinate(p, g, "centre_y");
  const long long target = panel_target(p, g);
  const double girth = wigley_mean_girth(beam, draft);
  // nx x nz panels per side: try every nz, with nx rounding target / (2 nz)
  // both ways. nx is even so that midship (x = 0, full beam) is a grid line.
  int best_nx = 2, best_nz = 1;
  double best_score = std::numeric_limits<double>::infinity();
  for (long long nz = 1; 4 * nz <= target; ++nz)
    for (long long nx : {std::max(2LL, 2 * (target / (4 * nz))), 2 * (target / (4 * nz)) + 2}) {
      const double score = layout_score(2 * nx * nz, target, (length / double(nx)) / (girth / double(nz)));
      if (score < best_score) best_score = score, best_nx = int(nx), best_nz = int(nz);
    }
  // Starboard y >= 0 and port y <= 0 share the stems (x = +-L/2) and the keel
  // (z = -T), where the half-breadth is exactly 0.
  auto vertex = [&](int i, int k, double side) {
    const double x = length * (double(i) / best_nx - 0.5), z = grid_depth(draft, k, best_nz);
    const double y = wigley_half_breadth(length, beam, draft, x, z);
    return Vec3(cx + x, y == 0.0 ? cy : cy + side * y, z);  // no -0.0 on the centre plane
  };
  Quads out;
  add_patch(
      best_nx, best_nz, true, [&](int i, int k) { return vertex(i, k, 1.0); }, out);
  add_patch(
      best_nx, best_nz, false, [&](int i, int k) { return vertex(i, k, -1.0); }, out);
  return out;
}

// Half-ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1, z <= 0: a smooth hull without
// sharp edges or stems (a, b, c = length/2, beam/2, draft), parametrised as
// (a cos u, b sin u cos t, -c sin u sin t), u in [0, pi] along the length (its
// uniform steps crowd the panels towards the rounded ends), t in [0, pi] round
// the half-section; fans of slender triangles at the ends u = 0, pi.
Quads ellipsoid(const ParamSet& p) {
  const std::string g = "ellipsoid";
  const double length = positive_length(p, g, "length"), beam = positive_length(p, g, "beam");
  const double draft = positive_length(p, g, "draft");
  const double cx = coordinate(p, g, "centre_x"), cy = coordinate(p, g, "centre_y");
  const long long target = panel_target(p, g);
  const double a = 0.5 * length, b = 0.5 * beam, c = draft;
  // Half the perimeter of the midship section (Ramanujan's approximation).
  const double girth = 0.5 * kPi * (3 * (b + c) - std::sqrt((3 * b + c) * (b + 3 * c)));
  int best_nu = 2, best_nt = 2;
  double best_score = std::numeric_limits<double>::infinity();
  for (long long nt = 2; 2 * nt <= target; ++nt)
    for (long long nu : {std::max(2LL, target / nt), target / nt + 1}) {
      const double score = layout_score(nu * nt, target, (kPi * a / double(nu)) / (girth / double(nt)));
      if (score < best_score) best_score = score, best_nu = int(nu), best_nt = int(nt);
    }
  auto vertex = [&](int i, int k) {
    if (i == 0 || i == best_nu) return Vec3(cx + (i == 0 ? a : -a), cy, 0.0);  // the ends, exactly
    const double u = kPi * i / best_nu, t = kPi * k / best_nt;
    const double y = k == 0 ? b * std::sin(u) : k == best_nt ? -b * std::sin(u) : b * std::sin(u) * std::cos(t);
    const double z = (k == 0 || k == best_nt) ? 0.0 : -c * std::sin(u) * std::sin(t);
    return Vec3(cx + a * std::cos(u), cy + y, z);
  };
  Quads out;
  for (int i = 0; i < best_nu; ++i)
    for (int k = 0; k < best_nt; ++k) {
      // (i, k), (i, k+1), (i+1, k+1), (i+1, k) is anticlockwise seen from outside.
      if (i == 0)
        out.push_back({vertex(0, k), vertex(1, k + 1), vertex(1, k), vertex(1, k)});
      else if (i == best_nu - 1)
        out.push_back({vertex(i, k), vertex(i, k + 1), vertex(best_nu, k), vertex(best_nu, k)});
      else
        out.push_back({vertex(i, k), vertex(i, k + 1), vertex(i + 1, k + 1), vertex(i + 1, k)});
    }
  return out;
}

// --------------------------------------------------------------- the plugin

struct Generator {
  GeneratorSpec spec;
  Quads (*build)(const ParamSet&);
};

// The single list behind the plugin's entries, one per generator.
const std::vector<Generator>& generators() {
  static const std::vector<Generator> list = {
      {{"hemisphere",
        "floating hemisphere, centre on z = 0, wetted surface z in [-radius, 0]",
        {length_param("radius", 1.0, "radius (> 0)"), panels_param(), coordinate_param("centre_x", "x of the centre"),
         coordinate_param("centre_y", "y of the centre")}},
       hemisphere},
      {{"sphere",
        "sphere; the part above z = 0 is cut off (centre_z <= -radius: fully submerged)",
        {length_param("radius", 1.0, "radius (> 0)"), panels_param(), coordinate_param("centre_x", "x of the centre"),
         coordinate_param("centre_y", "y of the centre"),
         coordinate_param("centre_z", "z of the centre; must be < radius (0: hemisphere)")}},
       sphere},
      {{"cylinder",
        "truncated vertical circular cylinder with a flat bottom (side + bottom disc)",
        {length_param("radius", 1.0, "radius (> 0)"), length_param("draft", 1.0, "draft (> 0)"), panels_param(),
         coordinate_param("centre_x", "x of the axis"), coordinate_param("centre_y", "y of the axis"),
         ParamSpec{"bottom",
                   ParamType::boolean,
                   "",
                   ParamValue{true},
                   std::nullopt,
                   std::nullopt,
                   {},
                   "panel the bottom disc; false for a cylinder standing on the sea bed (draft = depth)"}}},
       cylinder},
      {{"barge",
        "rectangular box barge, sides parallel to the axes (bottom + four sides)",
        {length_param("length", 2.0, "length along x (> 0)"), length_param("beam", 1.0, "beam along y (> 0)"),
         length_param("draft", 0.5, "draft (> 0)"), panels_param(),
         coordinate_param("centre_x", "x of the centre of the waterplane"),
         coordinate_param("centre_y", "y of the centre of the waterplane")}},
       barge},
      {{"wigley",
        "parabolic Wigley hull y = +-(B/2)(1-(2x/L)^2)(1-(z/T)^2); defaults L/B = 10, B/T = 1.6",
        {length_param("length", 2.5, "length L along x (> 0)"), length_param("beam", 0.25, "beam B along y (> 0)"),
         length_param("draft", 0.15625, "draft T (> 0)"), panels_param(), coordinate_param("centre_x", "x of midship"),
         coordinate_param("centre_y", "y of the centre plane")}},
       wigley},
      {{"ellipsoid",
        "half-ellipsoid (x/a)^2 + (y/b)^2 + (z/c)^2 = 1, z <= 0, a = L/2, b = B/2, c = T: a smooth hull without edges",
        {length_param("length", 2.5, "length L along x (> 0)"), length_param("beam", 0.25, "beam B along y (> 0)"),
         length_param("draft", 0.15625, "draft T (> 0)"), panels_param(),
         coordinate_param("centre_x", "x of the centre"), coordinate_param("centre_y", "y of the centre")}},
       ellipsoid},
  };
  return list;
}

class Primitive final : public MeshGenerator {
 public:
  explicit Primitive(const Generator& g) : g_(g) {}

  Mesh generate(const ParamSet& params) const override {
    // Parameters the caller left out take their defaults.
    ParamSet full = ParamSet::defaults(g_.spec.params);
    for (const auto& [key, value] : params.values()) full.set(key, value);
    Mesh mesh = Mesh::from_quads(g_.build(full));
    mesh.set_source("generator " + g_.spec.name);
    return mesh;
  }

 private:
  const Generator& g_;  // of the static list
};

std::vector<PluginEntry> entries() {
  std::vector<PluginEntry> out;
  for (const Generator& g : generators())
    out.push_back(entry<Primitive>(g.spec, {}, [&g](const ParamSet&) { return new Primitive(g); }));
  return out;
}

}  // namespace
}  // namespace hydra

HYDRA_PLUGIN({.name = "primitives",
              .version = "1.0.0",
              .summary = "mesh generators: hemisphere, sphere, cylinder, barge, Wigley hull, half-ellipsoid"},
             hydra::entries())
