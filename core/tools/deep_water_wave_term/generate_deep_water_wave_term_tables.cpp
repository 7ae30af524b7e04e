// Offline generator of deep_water_wave_term_tables.cpp (Chebyshev fits of the deep-water wave
// term and of the Bessel functions J0, J1, Y0, Y1).  Not part of the build:
//
//   g++ -O2 -std=c++20 -I../../src/greens generate_deep_water_wave_term_tables.cpp -o gen && ./gen > ../../src/greens/deep_water_wave_term_tables.cpp
//
// (run from core/tools/deep_water_wave_term/; needs only Boost headers; ~10-30 s on one core; statistics go to
// stderr).  The output is deterministic and committed, so the library build has no
// initialisation cost and no dependency on Boost.
//
// Reference values come from representation.hpp (this folder) (Struve/Laplace-integral
// representation in long double), NOT from the PV quadrature used by the tests.
//
// Fitting: tensor Chebyshev interpolation at first-kind nodes (no node on a box edge,
// so no node on the axis X = 0 or at the origin) with kFitNodes points per direction,
// truncated to the table degree.  A Cartesian box is accepted when the discarded
// coefficients bound the error of F, dF/du and dF/dv (|T_n| <= 1, |T_n'| <= n^2) below
// kTol times the maximum of the same quantity over the box; otherwise it is split
// into four (dyadic quadtree from [0,64]^2).
#include "representation.hpp"
#include "deep_water_wave_term_tables.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace gen = hydra::greens::deep_water::generator;
namespace tab = hydra::greens::deep_water::tables;
using gen::LD;

namespace {

constexpr int kFitNodes = 22;
constexpr LD kTol = 2e-12L;

std::vector<LD> cheb_nodes(int n) {
  std::vector<LD> x(n);
  for (int k = 0; k < n; ++k) x[k] = std::cos(gen::kPi * (k + 0.5L) / n);
  return x;
}

// c_i of the degree-(n-1) interpolant of samples at cheb_nodes(n).
std::vector<LD> cheb_coeffs_1d(const std::vector<LD>& samples) {
  const int n = static_cast<int>(samples.size());
  std::vector<LD> c(n, 0);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < n; ++k) c[i] += samples[k] * std::cos(gen::kPi * i * (k + 0.5L) / n);
    c[i] *= (i == 0 ? 1.0L : 2.0L) / n;
  }
  return c;
}

using Grid = std::vector<std::vector<LD>>;  // [i][j]

// 2-D interpolant coefficients from samples g[k][l] at nodes (x_k, y_l).
Grid cheb_coeffs_2d(const Grid& g) {
  const int n = static_cast<int>(g.size());
  Grid tmp(n, std::vector<LD>(n)), c(n, std::vector<LD>(n));
  for (int k = 0; k < n; ++k) {  // transform along j (second variable)
    auto row = cheb_coeffs_1d(g[k]);
    for (int j = 0; j < n; ++j) tmp[k][j] = row[j];
  }
  for (int j = 0; j < n; ++j) {  // then along i
    std::vector<LD> col(n);
    for (int k = 0; k < n; ++k) col[k] = tmp[k][j];
    auto cc = cheb_coeffs_1d(col);
    for (int i = 0; i < n; ++i) c[i][j] = cc[i];
  }
  return c;
}

// Chebyshev T_i(x) and T_i'(x), i < n.
void cheb_basis(LD x, int n, std::vector<LD>& t, std::vector<LD>& dt) {
  t.assign(n, 0);
  dt.assign(n, 0);
  t[0] = 1;
  if (n > 1) t[1] = x, dt[1] = 1;
  for (int i = 2; i < n; ++i) {
    t[i] = 2 * x * t[i - 1] - t[i - 2];
    dt[i] = 2 * t[i - 1] + 2 * x * dt[i - 1] - dt[i - 2];
  }
}

struct FitQuality {
  LD err_f, err_u, err_v;        // bounds from the discarded coefficients
  LD scale_f, scale_u, scale_v;  // max |F|, |dF/du|, |dF/dv| at the nodes
  bool ok(LD tol) const {
    return err_f <= tol * scale_f && err_u <= tol * scale_u && err_v <= tol * scale_v;
  }
  LD worst() const {
    return std::max({err_f / scale_f, err_u / scale_u, err_v / scale_v});
  }
};

// The reference values carry long-double rounding noise (~1e-19 relative), which
// shows up as a floor of random coefficients; kNoise * max|F| is subtracted from each
// discarded |c_ij| so that this floor is not mistaken for truncation error.
constexpr LD kNoise = 2e-18L;

FitQuality assess(const Grid& c, int keep) {
  const int n = static_cast<int>(c.size());
  FitQuality q{0, 0, 0, 0, 0, 0};
  const auto x = cheb_nodes(n);
  std::vector<LD> tu, dtu, tv, dtv;
  for (int k = 0; k < n; ++k)
    for (int l = 0; l < n; ++l) {
      cheb_basis(x[k], n, tu, dtu);
      cheb_basis(x[l], n, tv, dtv);
      LD f = 0, fu = 0, fv = 0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          f += c[i][j] * tu[i] * tv[j];
          fu += c[i][j] * dtu[i] * tv[j];
          fv += c[i][j] * tu[i] * dtv[j];
        }
      q.scale_f = std::max(q.scale_f, std::abs(f));
      q.scale_u = std::max(q.scale_u, std::abs(fu));
      q.scale_v = std::max(q.scale_v, std::abs(fv));
    }
  const LD noise = kNoise * q.scale_f;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i < keep && j < keep) continue;
      const LD a = std::max(0.0L, std::abs(c[i][j]) - noise);
      q.err_f += a;
      q.err_u += a * i * i;
      q.err_v += a * j * j;
    }
  // A quantity that is identically ~0 over the box needs no relative accuracy.
  const LD tiny = 1e-30L;
  q.scale_f = std::max(q.scale_f, tiny);
  q.scale_u = std::max(q.scale_u, tiny);
  q.scale_v = std::max(q.scale_v, tiny);
  return q;
}

// Samples g(u, v) on the Chebyshev grid of [-1,1]^2 and returns the coefficients.
Grid fit_2d(const std::function<LD(LD, LD)>& g) {
  const auto x = cheb_nodes(kFitNodes);
  Grid s(kFitNodes, std::vector<LD>(kFitNodes));
  for (int k = 0; k < kFitNodes; ++k)
    for (int l = 0; l < kFitNodes; ++l) s[k][l] = g(x[k], x[l]);
  return cheb_coeffs_2d(s);
}

// ---------------- Cartesian quadtree ----------------

struct Leaf {
  tab::Box box;
  Grid coef;
  FitQuality q;
};

Grid fit_box(const tab::Box& b) {
  return fit_2d([&](LD u, LD v) {
    const LD y = b.y0 + (v + 1) * b.size / 2;
    LD x;
    if (b.even) {
      const LD w = (u + 1) * b.size * b.size / 2;  // w = X^2 in [0, size^2]
      x = std::sqrt(w);
    } else {
      x = b.x0 + (u + 1) * b.size / 2;
    }
    return gen::wave_term_F(x, y);
  });
}

void build_quadtree(LD x0, LD y0, LD size, std::vector<Leaf>& leaves) {
  const LD dmin = std::hypot(x0, y0), dmax = std::hypot(x0 + size, y0 + size);
  const bool in_strip = x0 < tab::kAxisStripX && y0 < tab::kAxisStripY;
  if ((dmin >= tab::kFarRadius && !in_strip) || dmax < tab::kPolarRadius) return;  // not looked up
  auto split = [&] {
    const LD h = size / 2;
    for (LD dy : {0.0L, h})
      for (LD dx : {0.0L, h}) build_quadtree(x0 + dx, y0 + dy, h, leaves);
  };
  if (size > 8) return split();
  tab::Box b{double(x0), double(y0), double(size), x0 == 0 ? 1 : 0, 0};
  Grid c = fit_box(b);
  FitQuality q = assess(c, tab::kBoxDeg);
  if (q.ok(kTol)) {
    leaves.push_back({b, c, q});
    return;
  }
  if (size / 2 < tab::kCellSize) {
    std::fprintf(stderr, "WARNING: box (%g,%g,%g) fails: worst %.3Le\n", b.x0, b.y0, b.size, q.worst());
    leaves.push_back({b, c, q});
    return;
  }
  split();
}

// ---------------- polar patches: T = F + e^{-Y} J0(X) ln(rho + Y) ----------------

LD polar_target(LD rho, LD mu) {
  const LD y = rho * mu, x = rho * std::sqrt(std::max(0.0L, 1 - mu * mu));
  return gen::wave_term_F(x, y) + std::exp(-y) * boost::math::cyl_bessel_j(0, x) * std::log(rho + y);
}

Grid fit_polar(int band_rho, int band_mu) {
  const LD hr = LD(tab::kPolarRadius) / tab::kPolarRhoBands, hm = 1.0L / tab::kPolarMuBands;
  return fit_2d([&](LD u, LD v) {
    return polar_target(hr * (band_rho + (u + 1) / 2), hm * (band_mu + (v + 1) / 2));
  });
}

// ---------------- Bessel fits ----------------

std::vector<LD> fit_1d(const std::function<LD(LD)>& g, int n) {
  const auto t = cheb_nodes(n);
  std::vector<LD> s(n);
  for (int k = 0; k < n; ++k) s[k] = g(t[k]);
  return cheb_coeffs_1d(s);
}

struct BesselSet {
  std::vector<LD> j0s, j1s, y0s, y1s, p0, q0, p1, q1;
};

BesselSet fit_bessel(int n) {
  using boost::math::cyl_bessel_j;
  using boost::math::cyl_neumann;
  const LD two_over_pi = 2 / gen::kPi;
  auto x_small = [](LD t) { return std::sqrt(32 * (t + 1)); };  // t = x^2/32 - 1
  auto x_large = [](LD t) { return 8 / std::sqrt((t + 1) / 2); };  // t = 2 (8/x)^2 - 1
  BesselSet b;
  b.j0s = fit_1d([&](LD t) { return cyl_bessel_j(0, x_small(t)); }, n);
  b.j1s = fit_1d([&](LD t) { const LD x = x_small(t); return cyl_bessel_j(1, x) / x; }, n);
  b.y0s = fit_1d([&](LD t) {
    const LD x = x_small(t);
    return cyl_neumann(0, x) - two_over_pi * std::log(x) * cyl_bessel_j(0, x);
  }, n);
  b.y1s = fit_1d([&](LD t) {
    const LD x = x_small(t);
    return (cyl_neumann(1, x) - two_over_pi * (std::log(x) * cyl_bessel_j(1, x) - 1 / x)) / x;
  }, n);
  // Modulus-phase form J = A (P cos chi - Q sin chi), Y = A (P sin chi + Q cos chi),
  // A = sqrt(2/(pi x)), chi = x - (2 nu + 1) pi/4 (DLMF 10.17.3-4 define P, Q).
  auto pq = [&](int nu, LD x, bool want_p) {
    const LD chi = x - (2 * nu + 1) * gen::kPi / 4, a = std::sqrt(gen::kPi * x / 2);
    const LD j = cyl_bessel_j(nu, x), y = cyl_neumann(nu, x);
    return want_p ? a * (j * std::cos(chi) + y * std::sin(chi)) : a * x * (y * std::cos(chi) - j * std::sin(chi));
  };
  b.p0 = fit_1d([&](LD t) { return pq(0, x_large(t), true); }, n);
  b.q0 = fit_1d([&](LD t) { return pq(0, x_large(t), false); }, n);
  b.p1 = fit_1d([&](LD t) { return pq(1, x_large(t), true); }, n);
  b.q1 = fit_1d([&](LD t) { return pq(1, x_large(t), false); }, n);
  return b;
}

// ---------------- output ----------------

void print_array(const char* decl, const std::vector<LD>& v, int keep) {
  std::printf("%s = {\n", decl);
  for (int i = 0; i < keep; ++i) std::printf("    %.17g,\n", double(v[i]));
  std::printf("};\n");
}

// Layout [j * keep + i] (see deep_water_wave_term_tables.hpp).
void print_grid(const Grid& c, int keep) {
  std::printf("    {");
  for (int j = 0; j < keep; ++j)
    for (int i = 0; i < keep; ++i) std::printf("%s%.17g", (i || j) ? ", " : "", double(c[i][j]));
  std::printf("},\n");
}

}  // namespace

int main() {
  std::vector<Leaf> leaves;
  build_quadtree(0, 0, LD(tab::kCells * tab::kCellSize), leaves);
  LD worst_box = 0;
  for (auto& l : leaves) worst_box = std::max(worst_box, l.q.worst());
  std::fprintf(stderr, "boxes: %zu, worst relative tail %.3Le\n", leaves.size(), worst_box);
  if (leaves.size() > 32767) return 1;

  std::vector<Grid> polar;
  for (int br = 0; br < tab::kPolarRhoBands; ++br)
    for (int bm = 0; bm < tab::kPolarMuBands; ++bm) {
      polar.push_back(fit_polar(br, bm));
      const FitQuality q = assess(polar.back(), tab::kPolarDeg);
      std::fprintf(stderr, "polar band (%d,%d): tails F %.2Le u %.2Le v %.2Le (scales %.2Le %.2Le %.2Le)\n", br, bm,
                   q.err_f, q.err_u, q.err_v, q.scale_f, q.scale_u, q.scale_v);
    }

  const BesselSet bes = fit_bessel(40);
  auto tail = [](const std::vector<LD>& c, int keep) {
    LD s = 0;
    for (size_t i = keep; i < c.size(); ++i) s += std::abs(c[i]);
    return s;
  };
  const int ns = tab::kBesselSmallDeg, nl = tab::kBesselLargeDeg;
  std::fprintf(stderr, "bessel tails: %.2Le %.2Le %.2Le %.2Le | %.2Le %.2Le %.2Le %.2Le\n", tail(bes.j0s, ns),
               tail(bes.j1s, ns), tail(bes.y0s, ns), tail(bes.y1s, ns), tail(bes.p0, nl), tail(bes.q0, nl),
               tail(bes.p1, nl), tail(bes.q1, nl));

  std::vector<int> index(tab::kCells * tab::kCells, -1);
  for (size_t n = 0; n < leaves.size(); ++n) {
    const auto& b = leaves[n].box;
    const int i0 = int(b.x0 / tab::kCellSize), j0 = int(b.y0 / tab::kCellSize);
    const int m = int(b.size / tab::kCellSize);
    for (int j = j0; j < j0 + m; ++j)
      for (int i = i0; i < i0 + m; ++i) index[j * tab::kCells + i] = int(n);
  }

  std::printf("// GENERATED by core/tools/deep_water_wave_term/generate_deep_water_wave_term_tables.cpp -- do not edit.\n");
  std::printf("// %zu Cartesian boxes (worst coefficient-tail bound %.2Le relative).\n", leaves.size(), worst_box);
  std::printf("#include \"deep_water_wave_term_tables.hpp\"\n\nnamespace hydra::greens::deep_water::tables {\n\n");
  std::printf("const int32_t kBoxCount = %zu;\n\n", leaves.size());
  std::printf("const Box boxes[] = {\n");
  for (auto& l : leaves) std::printf("    {%.17g, %.17g, %.17g, %d, 0},\n", l.box.x0, l.box.y0, l.box.size, l.box.even);
  std::printf("};\n\nconst double box_coef[][kBoxDeg * kBoxDeg] = {\n");
  for (auto& l : leaves) print_grid(l.coef, tab::kBoxDeg);
  std::printf("};\n\nconst int16_t box_index[kCells * kCells] = {");
  for (size_t k = 0; k < index.size(); ++k) std::printf("%s%s%d", k ? "," : "", k % 32 ? " " : "\n    ", index[k]);
  std::printf("};\n\nconst double polar_coef[kPolarRhoBands * kPolarMuBands][kPolarDeg * kPolarDeg] = {\n");
  for (auto& p : polar) print_grid(p, tab::kPolarDeg);
  std::printf("};\n\n");
  print_array("const double bessel_j0_small[kBesselSmallDeg]", bes.j0s, ns);
  print_array("const double bessel_j1_small[kBesselSmallDeg]", bes.j1s, ns);
  print_array("const double bessel_y0_small[kBesselSmallDeg]", bes.y0s, ns);
  print_array("const double bessel_y1_small[kBesselSmallDeg]", bes.y1s, ns);
  print_array("const double bessel_p0[kBesselLargeDeg]", bes.p0, nl);
  print_array("const double bessel_q0[kBesselLargeDeg]", bes.q0, nl);
  print_array("const double bessel_p1[kBesselLargeDeg]", bes.p1, nl);
  print_array("const double bessel_q1[kBesselLargeDeg]", bes.q1, nl);
  std::printf("\n}  // namespace hydra::greens::deep_water::tables\n");
  return 0;
}
