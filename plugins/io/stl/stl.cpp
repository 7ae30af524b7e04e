// STL (ASCII and binary): reader and writer, the "stl" I/O plugin.
//
// STL (3D Systems' StereoLithography Interface Specification, 1989) is a bag
// of triangles: ASCII "solid ... facet normal n / outer loop / vertex x y z
// (x3) / endloop / endfacet ... endsolid", or binary: an 80-byte header, a
// uint32 count N, then N records of 12 float32 (normal, 3 vertices) and a
// uint16, little-endian (file size 84 + 50 N, which is how binary is told
// from ASCII: some binary headers also start with "solid").
//
// CAD exports a closed solid, usually not cut at the waterline and in its
// own frame, so reading
//   1. welds vertices closer than 1e-6 of the mesh size (STL repeats every
//      vertex in each triangle) and drops triangles that collapse;
//   2. returns the whole surface, unclipped: core checks that neighbouring
//      triangles are oriented alike (mesh/surface_topology.hpp, after a
//      repair), applies the config's transforms and draft, and clips at
//      z = 0 (mesh/shaping.hpp), as for every mesh format;
//   3. orientation: the vertex order (right-hand rule, normal out of the
//      solid) is what counts, as the format defines and as CAD tools and
//      Capytaine use it; facet normals disagreeing with it are reported. A
//      closed, consistently oriented surface whose normals point into the
//      body is refused (as a GDF is), not silently flipped: the file is
//      wrong and other tools would misread it.
// Source lines of panels: the line of "facet" (ASCII) or the triangle's
// number, from 1 (binary), so that the mesh checks name them.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

#include "hydra/error.hpp"
#include "hydra/io/line_reader.hpp"
#include "hydra/io/mesh_io.hpp"
#include "hydra/io/text.hpp"
#include "hydra/plugin/plugin.hpp"
#include "hydra/util/log.hpp"

namespace hydra::stl {

namespace fs = std::filesystem;

namespace {

static_assert(std::endian::native == std::endian::little, "the binary STL reader assumes a little-endian machine");

constexpr const char* kBinary = "stl";       // writes binary
constexpr const char* kAscii = "stl_ascii";  // writes ASCII
constexpr double kWeld = 1e-6;               // of the bounding-box diagonal

struct Facet {
  std::array<Vec3, 3> v;
  Vec3 normal = Vec3::Zero();  // as written in the file
  int source = 0;              // line (ASCII) or triangle number (binary)
};

struct Soup {
  std::string label;
  bool binary = false;
  std::vector<Facet> facets;
  std::string where(int source) const {
    return binary ? fmt::format("triangle {}", source) : fmt::format("the facet on line {}", source);
  }
  SourceLocation at(int source) const { return SourceLocation{label, source, 0}; }
};

// ---------------------------------------------------------------------------
// Parsing.

bool looks_binary(const std::string& bytes) {
  if (bytes.size() < 84) return false;
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  return bytes.size() == 84 + 50 * static_cast<std::uint64_t>(n);
}

Soup parse_binary(const std::string& label, const std::string& bytes) {
  Soup soup{label, true, {}};
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  soup.facets.reserve(n);
  for (std::uint32_t t = 0; t < n; ++t) {
    float f[12];
    std::memcpy(f, bytes.data() + 84 + 50 * static_cast<std::size_t>(t), sizeof f);
    Facet facet;
    facet.source = static_cast<int>(t + 1);
    facet.normal = Vec3(f[0], f[1], f[2]);
    for (int k = 0; k < 3; ++k) {
      facet.v[k] = Vec3(f[3 + 3 * k], f[4 + 3 * k], f[5 + 3 * k]);
      if (!facet.v[k].allFinite())
        throw InputError(
            SourceLocation{label},
            fmt::format("triangle {} (binary STL) has a non-finite vertex {}; fix the file", t + 1, k + 1));
    }
    soup.facets.push_back(facet);
  }
  return soup;
}

class AsciiParser {
 public:
  AsciiParser(std::string label, const std::string& content) : lines_(std::move(label), content) {}

  Soup parse() {
    Soup soup{lines_.label(), false, {}};
    for (i_ = 0; i_ < lines_.size(); ++i_) {
      const auto& t = lines_.tokens(i_);
      if (t.empty()) continue;
      const std::string& key = t[0].text;
      if (key == "solid" || key == "endsolid") continue;
      if (key != "facet")
        lines_.fail(i_ + 1, t[0].column, fmt::format("'{}' where 'facet' (or 'endsolid') was expected", key));
      soup.facets.push_back(facet());
    }
    if (soup.facets.empty()) lines_.fail(std::max<std::size_t>(lines_.size(), 1), 0, "no facets in the ASCII STL");
    return soup;
  }

 private:
  // The next non-blank line, which must start with `word`.
  const std::vector<text::Token>& expect(const char* word) {
    i_ = lines_.next_data(i_ + 1);
    if (i_ >= lines_.size()) lines_.fail(lines_.size(), 0, fmt::format("file ends inside a facet, before '{}'", word));
    const auto& t = lines_.tokens(i_);
    if (t[0].text != word)
      lines_.fail(i_ + 1, t[0].column, fmt::format("'{}' where '{}' was expected", t[0].text, word));
    return t;
  }

  // STL's wording differs from the toolkit's typed tokens ("<what> '<token>' is ..."): parsed here.
  Vec3 triple(const std::vector<text::Token>& t, std::size_t first, const char* what) const {
    if (t.size() != first + 3)
      lines_.fail(i_ + 1, 0, fmt::format("{} needs 3 numbers, {} given", what, t.size() - first));
    Vec3 x;
    for (int k = 0; k < 3; ++k) {
      const text::Token& tok = t[first + k];
      const auto v = text::parse_real(tok.text);
      if (!v) lines_.fail(i_ + 1, tok.column, fmt::format("{} '{}' is not a number", what, tok.text));
      if (!std::isfinite(*v))
        lines_.fail(i_ + 1, tok.column, fmt::format("{} '{}' is not finite; fix the file", what, tok.text));
      x[k] = *v;
    }
    return x;
  }

  Facet facet() {
    Facet f;
    f.source = static_cast<int>(i_ + 1);
    const auto& head = lines_.tokens(i_);
    if (head.size() < 2 || head[1].text != "normal") lines_.fail(i_ + 1, 0, "a facet line is 'facet normal nx ny nz'");
    f.normal = triple(head, 2, "the facet normal");
    expect("outer");
    for (int k = 0; k < 3; ++k) f.v[k] = triple(expect("vertex"), 1, "a vertex");
    expect("endloop");  // a loop of more than 3 vertices (not STL) fails here
    expect("endfacet");
    return f;
  }

  text::LineReader lines_;
  std::size_t i_ = 0;
};

Soup parse(const fs::path& file) {
  const std::string bytes = text::read_file(file, "mesh file");
  if (looks_binary(bytes)) return parse_binary(file.string(), bytes);
  const auto first = bytes.find_first_not_of(" \t\r\n");
  // NUL bytes: binary, whatever the header says (some start with "solid").
  const bool text_like = bytes.find('\0') == std::string::npos;
  if (text_like && first != std::string::npos && bytes.compare(first, 5, "solid") == 0)
    return AsciiParser(file.string(), bytes).parse();
  if (!text_like && bytes.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    throw InputError(
        SourceLocation{file.string()},
        fmt::format("binary STL of {} bytes, but its header counts {} triangles (84 + 50 x {} = {} bytes): "
                    "the file is truncated or corrupt; export it again",
                    bytes.size(), n, n, 84 + 50 * static_cast<std::uint64_t>(n)));
  }
  throw InputError(SourceLocation{file.string()},
                   fmt::format("neither ASCII STL (starting with 'solid') nor binary STL (84 + 50 x N bytes for N "
                               "triangles; this file has {} bytes): a truncated or foreign file",
                               bytes.size()));
}

// ---------------------------------------------------------------------------
// Welding and topology.

struct Indexed {
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> facet;  // index into soup.facets of each triangle
};

// Vertices within `tol` are one (a hash grid of cell `tol`: a point's twin
// is in its cell or a neighbouring one).
Indexed weld(const Soup& soup, double tol) {
  Indexed out;
  std::unordered_map<std::int64_t, std::vector<int>> grid;
  auto cell = [&](double x) { return static_cast<std::int64_t>(std::floor(x / tol)); };
  auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    return (i * 73856093) ^ (j * 19349663) ^ (k * 83492791);
  };
  auto index_of = [&](const Vec3& p) {
    const std::int64_t ci = cell(p.x()), cj = cell(p.y()), ck = cell(p.z());
    for (std::int64_t a = -1; a <= 1; ++a)
      for (std::int64_t b = -1; b <= 1; ++b)
        for (std::int64_t c = -1; c <= 1; ++c) {
          const auto it = grid.find(key(ci + a, cj + b, ck + c));
          if (it == grid.end()) continue;
          for (int q : it->second)
            if ((out.points[q] - p).norm() <= tol) return q;
        }
    out.points.push_back(p);
    grid[key(ci, cj, ck)].push_back(static_cast<int>(out.points.size() - 1));
    return static_cast<int>(out.points.size() - 1);
  };
  int collapsed = 0;
  for (std::size_t f = 0; f < soup.facets.size(); ++f) {
    std::array<int, 3> t;
    for (int k = 0; k < 3; ++k) t[k] = index_of(soup.facets[f].v[k]);
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      ++collapsed;
      continue;
    }
    out.triangles.push_back(t);
    out.facet.push_back(static_cast<int>(f));
  }
  if (collapsed > 0)
    log::info(fmt::format("{}: {} degenerate triangles (two vertices in one) dropped", soup.label, collapsed));
  return out;
}

// Whether the surface is closed and oriented alike: every edge run once in
// each direction. The enclosed volume of such a surface tells its normals'
// side wherever it lies, before any transform or clip; another surface is
// left to core's orientation and mesh checks (mesh/surface_topology.hpp),
// which name the triangles at fault.
bool closed_and_consistent(const Indexed& m) {
  std::map<std::pair<int, int>, int> runs;  // directed edge a -> b: how many triangles run it so
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++runs[{t[k], t[(k + 1) % 3]}];
  return std::all_of(runs.begin(), runs.end(), [&](const auto& r) {
    const auto back = runs.find({r.first.second, r.first.first});
    return r.second == 1 && back != runs.end() && back->second == 1;
  });
}

// ---------------------------------------------------------------------------

double signed_volume(const Mesh& mesh) {
  double v = 0.0;
  for (const auto& p : mesh.panels()) v += p.centroid.z() * p.normal.z() * p.area;
  return v;
}

// Facet normals that point against the vertex order's (zero normals, which
// many exporters write, say nothing).
int disagreeing_normals(const Soup& soup) {
  int n = 0;
  for (const auto& f : soup.facets) {
    const Vec3 by_order = (f.v[1] - f.v[0]).cross(f.v[2] - f.v[0]);
    if (f.normal.norm() > 0.0 && by_order.dot(f.normal) < 0.0) ++n;
  }
  return n;
}

Mesh read_stl(const fs::path& file) {
  const Soup soup = parse(file);
  if (soup.facets.empty()) throw InputError(SourceLocation{soup.label}, "the STL has no triangles");
  Vec3 lo = soup.facets[0].v[0], hi = lo;
  for (const auto& f : soup.facets)
    for (const auto& v : f.v) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const double size = (hi - lo).norm();
  Indexed m = weld(soup, kWeld * size);
  if (m.triangles.empty()) throw InputError(SourceLocation{soup.label}, "every triangle of the STL is degenerate");
  std::vector<std::array<Vec3, 4>> quads;
  std::vector<int> lines;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    quads.push_back({m.points[tri[0]], m.points[tri[1]], m.points[tri[2]], m.points[tri[2]]});
    lines.push_back(soup.facets[m.facet[t]].source);
  }
  Mesh mesh = Mesh::from_quads(quads, lines);
  mesh.set_source(soup.label);
  const int wrong = disagreeing_normals(soup);
  if (wrong > 0)
    log::warning(
        fmt::format("{}: {} of {} facet normals disagree with their vertex order; the vertex order "
                    "(right-hand rule) is used, as the STL format defines",
                    soup.label, wrong, soup.facets.size()));
  const double volume = closed_and_consistent(m) ? signed_volume(mesh) : 0.0;  // an open surface's depends on the frame
  if (volume < 0.0)
    throw InputError(
        SourceLocation{soup.label},
        fmt::format("the triangles' vertex order makes the normals point into the body (enclosed volume "
                    "{:.6g} m^3 is negative){}; STL lists vertices anticlockwise seen from outside: flip the "
                    "normals (reverse the vertex order) in the CAD tool",
                    volume,
                    wrong * 2 > static_cast<int>(soup.facets.size())
                        ? " although the facet normals point out (the exporter wrote clockwise loops)"
                        : ""));
  return mesh;
}

// ---------------------------------------------------------------------------
// Writing: the full body (STL has no symmetry flags), each quadrilateral as
// the triangles (0,1,2) and (0,2,3), facet normals from the vertex order.

std::vector<std::array<Vec3, 3>> triangles_of(const Mesh& mesh) {
  std::vector<std::array<Vec3, 3>> out;
  for (const Panel& p : mesh.panels()) {
    out.push_back({p.vertices[0], p.vertices[1], p.vertices[2]});
    if (p.vertex_count == 4) out.push_back({p.vertices[0], p.vertices[2], p.vertices[3]});
  }
  return out;
}

Vec3 unit_normal(const std::array<Vec3, 3>& t) {
  const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
  return n.norm() > 0.0 ? Vec3(n.normalized()) : Vec3::Zero();
}

std::string binary_bytes(const std::vector<std::array<Vec3, 3>>& tris, const std::string& name) {
  std::string out(84 + 50 * tris.size(), '\0');
  const std::string header = ("HydRA binary STL " + name).substr(0, 80);
  std::memcpy(out.data(), header.data(), header.size());  // never starts with "solid"
  const auto n = static_cast<std::uint32_t>(tris.size());
  std::memcpy(out.data() + 80, &n, 4);
  for (std::size_t t = 0; t < tris.size(); ++t) {
    float f[12];
    const Vec3 normal = unit_normal(tris[t]);
    for (int k = 0; k < 3; ++k) f[k] = static_cast<float>(normal[k]);
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k) f[3 + 3 * v + k] = static_cast<float>(tris[t][v][k]);
    std::memcpy(out.data() + 84 + 50 * t, f, sizeof f);
  }
  return out;
}

std::string ascii_text(const std::vector<std::array<Vec3, 3>>& tris) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "solid hydra\n");
  for (const auto& t : tris) {
    const Vec3 n = unit_normal(t);
    fmt::format_to(std::back_inserter(out), "  facet normal {} {} {}\n    outer loop\n", n.x(), n.y(), n.z());
    for (const auto& v : t) fmt::format_to(std::back_inserter(out), "      vertex {} {} {}\n", v.x(), v.y(), v.z());
    fmt::format_to(std::back_inserter(out), "    endloop\n  endfacet\n");
  }
  fmt::format_to(std::back_inserter(out), "endsolid hydra\n");
  return fmt::to_string(out);
}

class StlMeshReader final : public MeshReader {
 public:
  Mesh read(const fs::path& file) const override { return read_stl(file); }
};

class StlMeshWriter final : public MeshWriter {
 public:
  explicit StlMeshWriter(bool ascii) : ascii_(ascii) {}

  void write(const Mesh& mesh, const fs::path& file) const override {
    if (mesh.size() == 0) throw InputError(SourceLocation{file.string()}, "cannot write an empty mesh");
    const auto tris = triangles_of(mesh.reflected());
    const std::string content = ascii_ ? ascii_text(tris) : binary_bytes(tris, mesh.source());
    text::write_file(file, content, "mesh");
  }

 private:
  bool ascii_;
};

}  // namespace

// Both formats are read by one reader, which tells ASCII from binary by the
// file; they differ in what is written.
std::vector<PluginEntry> entries() {
  const auto writer = [](bool ascii) { return [ascii](const ParamSet&) { return new StlMeshWriter(ascii); }; };
  return {entry<StlMeshReader>({.format = kBinary, .extensions = {".stl"}}), entry<StlMeshReader>({.format = kAscii}),
          entry<StlMeshWriter>({.format = kBinary, .extensions = {".stl"}}, {}, writer(false)),
          entry<StlMeshWriter>({.format = kAscii}, {}, writer(true))};
}

}  // namespace hydra::stl

HYDRA_PLUGIN(
    {.name = "stl",
     .version = "1.0.0",
     .summary = "STL triangle meshes (.stl, ASCII or binary, detected): read and welded (core clips them at z = 0); "
                "written binary ('stl') or ASCII ('stl_ascii')"},
    hydra::stl::entries())
