// Gmsh mesh (.msh, ASCII 2.2 and 4.1): reader and writer, the "gmsh" I/O plugin.
//
// Format (Gmsh reference manual, "MSH file format", sections 10.1 (4.1) and
// 10.7 (legacy 2.2)): sections $MeshFormat (version, 0 = ASCII), $Nodes and
// $Elements; other sections ($PhysicalNames, $Entities, ...) are skipped.
//   2.2  $Nodes: N, then N lines "tag x y z".
//        $Elements: N, then N lines "tag type ntags tag... node...".
//   4.1  $Nodes: "blocks N min max", per block "dim entity parametric n",
//        n tag lines, then n lines "x y z" (+ parametric coordinates).
//        $Elements: "blocks N min max", per block "dim entity type n", n lines
//        "tag node...".
// Triangles (type 2) and quadrangles (type 3) become panels; points and lines
// (types 15, 1) and volume elements are ignored; second-order elements are
// refused. Every surface element is taken, whatever its physical group: mesh
// the wetted hull only (z <= 0), normals into the fluid.
// Own parser rather than libgmsh: the library pulls in OpenCASCADE and the
// whole mesher for what is a few line-oriented sections.

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

#include "hydra/error.hpp"
#include "hydra/io/line_reader.hpp"
#include "hydra/io/mesh_io.hpp"
#include "hydra/io/text.hpp"
#include "hydra/plugin/plugin.hpp"
#include "hydra/util/log.hpp"

namespace hydra::gmsh {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "gmsh";
using text::Token;
constexpr text::Expected kInteger{.number = "not an integer"};
constexpr text::Expected kReal{.number = "not a number", .finite = "not finite; fix the node"};

// Nodes of a first-order element type, 0 if it is not a surface panel
// (types from the Gmsh manual's element list).
int panel_nodes(long long type) { return type == 2 ? 3 : type == 3 ? 4 : 0; }
bool is_second_order_surface(long long type) {
  return type == 9 || type == 10 || type == 16 || type == 20 || type == 21;
}
bool is_volume(long long type) { return (type >= 4 && type <= 7) || type == 11 || type == 12 || type == 17; }

class MshReader {
 public:
  MshReader(std::string label, const std::string& content) : lines_(std::move(label), content) {}

  Mesh read() {
    read_format();
    read_nodes();
    std::vector<std::array<Vec3, 4>> quads;
    std::vector<int> lines;
    read_elements(quads, lines);
    if (quads.empty())
      lines_.fail(elements_line_ + 1, 0,
                  "no triangles or quadrangles in $Elements; mesh the hull surface (2D elements)");
    if (volumes_ > 0)
      log::info(fmt::format("{}: {} volume elements ignored; only the surface triangles and quadrangles are panels",
                            lines_.label(), volumes_));
    Mesh mesh = Mesh::from_quads(quads, lines);
    mesh.set_source(lines_.label());
    return mesh;
  }

 private:
  // Index of the line "$name", after `from`.
  std::size_t section(const char* name, std::size_t from = 0) const {
    for (std::size_t i = from; i < lines_.size(); ++i)
      if (!lines_.tokens(i).empty() && lines_.tokens(i)[0].text == name) return i;
    lines_.fail(lines_.size(), 0,
                fmt::format("no {} section; a .msh file has $MeshFormat, $Nodes and $Elements", name));
  }

  // The data line after `i` (0-based), failing at the end of the file or of the section.
  std::size_t data_line(std::size_t i, const char* what) const {
    if (i >= lines_.size() || (!lines_.tokens(i).empty() && lines_.tokens(i)[0].text.starts_with("$End")))
      lines_.fail(std::min(i + 1, lines_.size()), 0,
                  fmt::format("the section ends before {}; the counts do not match the data", what));
    if (lines_.tokens(i).empty()) lines_.fail(i + 1, 0, fmt::format("blank line where {} was expected", what));
    return i;
  }

  long long integer(std::size_t i, std::size_t k, const char* name) const {
    return lines_.integer(i, k, name, kInteger);
  }
  double real(std::size_t i, std::size_t k, const char* name) const { return lines_.real(i, k, name, kReal); }

  void read_format() {
    const std::size_t i = data_line(section("$MeshFormat") + 1, "the version line");
    const std::string& version = lines_.tokens(i)[0].text;
    if (version.starts_with("4"))
      v4_ = true;
    else if (!version.starts_with("2"))
      lines_.fail(i + 1, 1, fmt::format("MSH version {}; this reader takes 2.2 and 4.1", version));
    if (integer(i, 1, "the file type") != 0)
      lines_.fail(i + 1, lines_.tokens(i)[1].column,
                  "binary .msh; save it as ASCII (Gmsh: File > Export with 'Save all' off and binary unchecked, or "
                  "-format msh41 -bin 0)");
  }

  Vec3 point(std::size_t i, std::size_t first) const {
    return Vec3(real(i, first, "x"), real(i, first + 1, "y"), real(i, first + 2, "z"));
  }

  void add_node(long long tag, const Vec3& x, std::size_t line) {
    if (!nodes_.emplace(tag, x).second) lines_.fail(line + 1, 1, fmt::format("node {} is defined twice", tag));
  }

  void read_nodes() {
    std::size_t i = data_line(section("$Nodes") + 1, "the node count");
    if (!v4_) {
      const long long n = integer(i, 0, "the node count");
      for (long long k = 0; k < n; ++k) {
        i = data_line(i + 1, "a node line 'tag x y z'");
        add_node(integer(i, 0, "the node tag"), point(i, 1), i);
      }
      return;
    }
    const long long blocks = integer(i, 0, "the number of node blocks");
    for (long long b = 0; b < blocks; ++b) {
      i = data_line(i + 1, "a node block line 'dim entity parametric count'");
      const long long n = integer(i, 3, "the block's node count");
      std::vector<long long> tags;
      for (long long k = 0; k < n; ++k) tags.push_back(integer(i = data_line(i + 1, "a node tag"), 0, "the node tag"));
      for (long long k = 0; k < n; ++k) {
        i = data_line(i + 1, "a node line 'x y z'");
        add_node(tags[k], point(i, 0), i);
      }
    }
  }

  Vec3 node(std::size_t i, std::size_t k) const {
    const long long tag = integer(i, k, "a node tag");
    const auto it = nodes_.find(tag);
    if (it == nodes_.end())
      lines_.fail(i + 1, lines_.tokens(i)[k].column, fmt::format("node {} is not in $Nodes", tag));
    return it->second;
  }

  // One element on line i, its nodes from token `first` on.
  void element(long long type, std::size_t i, std::size_t first, std::vector<std::array<Vec3, 4>>& quads,
               std::vector<int>& lines) {
    if (is_second_order_surface(type))
      lines_.fail(
          i + 1, 0,
          fmt::format("second-order element (type {}); mesh with first-order elements (Mesh.ElementOrder = 1)", type));
    if (is_volume(type)) ++volumes_;
    const int n = panel_nodes(type);
    if (n == 0) return;
    std::array<Vec3, 4> q;
    for (int k = 0; k < n; ++k) q[k] = node(i, first + k);
    if (n == 3) q[3] = q[2];
    if (lines_.tokens(i).size() != first + n)
      lines_.fail(
          i + 1, 0,
          fmt::format("an element of type {} has {} nodes, {} given", type, n, lines_.tokens(i).size() - first));
    quads.push_back(q);
    lines.push_back(static_cast<int>(i + 1));
  }

  void read_elements(std::vector<std::array<Vec3, 4>>& quads, std::vector<int>& lines) {
    elements_line_ = section("$Elements");
    std::size_t i = data_line(elements_line_ + 1, "the element count");
    if (!v4_) {
      const long long n = integer(i, 0, "the element count");
      for (long long k = 0; k < n; ++k) {
        i = data_line(i + 1, "an element line 'tag type ntags tag... node...'");
        const long long type = integer(i, 1, "the element type");
        const long long ntags = integer(i, 2, "the number of tags");
        element(type, i, static_cast<std::size_t>(3 + std::max(0LL, ntags)), quads, lines);
      }
      return;
    }
    const long long blocks = integer(i, 0, "the number of element blocks");
    for (long long b = 0; b < blocks; ++b) {
      i = data_line(i + 1, "an element block line 'dim entity type count'");
      const long long type = integer(i, 2, "the element type");
      const long long n = integer(i, 3, "the block's element count");
      for (long long k = 0; k < n; ++k)
        element(type, i = data_line(i + 1, "an element line 'tag node...'"), 1, quads, lines);
    }
  }

  text::LineReader lines_;
  bool v4_ = false;
  std::size_t elements_line_ = 0;
  long long volumes_ = 0;
  std::unordered_map<long long, Vec3> nodes_;
};

// MSH 2.2 ASCII, read by every Gmsh and by meshio: shared vertices written once.
std::string msh_text(const Mesh& mesh) {
  fmt::memory_buffer nodes, elements;
  std::map<std::tuple<double, double, double>, std::size_t> ids;
  for (std::size_t e = 0; e < mesh.size(); ++e) {
    const Panel& p = mesh.panels()[e];
    fmt::format_to(std::back_inserter(elements), "{} {} 2 1 1", e + 1, p.vertex_count == 3 ? 2 : 3);
    for (int k = 0; k < p.vertex_count; ++k) {
      const Vec3& v = p.vertices[k];
      const auto [it, added] = ids.emplace(std::make_tuple(v.x(), v.y(), v.z()), ids.size() + 1);
      if (added) fmt::format_to(std::back_inserter(nodes), "{} {} {} {}\n", it->second, v.x(), v.y(), v.z());
      fmt::format_to(std::back_inserter(elements), " {}", it->second);
    }
    fmt::format_to(std::back_inserter(elements), "\n");
  }
  return fmt::format("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n{}\n{}$EndNodes\n$Elements\n{}\n{}$EndElements\n",
                     ids.size(), fmt::to_string(nodes), mesh.size(), fmt::to_string(elements));
}

class GmshMeshReader final : public MeshReader {
 public:
  Mesh read(const fs::path& file) const override {
    return MshReader(file.string(), text::read_file(file, "mesh file")).read();
  }
};

class GmshMeshWriter final : public MeshWriter {
 public:
  void write(const Mesh& mesh, const fs::path& file) const override {
    if (mesh.size() == 0) throw InputError(SourceLocation{file.string()}, "cannot write an empty mesh");
    // .msh has no symmetry flags: a half mesh is written whole.
    const std::string content = msh_text(mesh.reflected());
    text::write_file(file, content, "mesh");
  }
};

}  // namespace
}  // namespace hydra::gmsh

HYDRA_PLUGIN({.name = "gmsh",
              .version = "1.0.0",
              .summary = "Gmsh meshes (.msh, ASCII 2.2 and 4.1): triangles and quadrangles read, MSH 2.2 written "
                         "(full body)"},
             hydra::entry<hydra::gmsh::GmshMeshReader>({.format = hydra::gmsh::kFormat, .extensions = {".msh"}}),
             hydra::entry<hydra::gmsh::GmshMeshWriter>({.format = hydra::gmsh::kFormat, .extensions = {".msh"}}))
