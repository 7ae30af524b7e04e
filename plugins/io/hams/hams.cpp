// HAMS panel mesh (.pnl): reader and writer, the "hams" I/O plugin.
//
// Format (HAMS user manual, "Mesh files"; e.g. CertTest/DeepCwind/Input/HullMesh.pnl):
//   free-text lines, then "# Number of Panels, Nodes, X-Symmetry and Y-Symmetry"
//   followed by a line NPANEL NNODE ISX ISY (ISX/ISY as WAMIT: 1 = half body
//   given, the plane x = 0 / y = 0 is a plane of symmetry);
//   "#Start Definition of Node Coordinates", NNODE lines "id x y z",
//   "#End Definition of Node Coordinates";
//   "#Start Definition of Node Relations", NPANEL lines "id n v1 v2 v3 [v4]"
//   (n = 3 or 4 vertices, node ids), "#End Definition of Node Relations".
// Vertices are ordered as in WAMIT's GDF (anticlockwise seen from the fluid,
// normal into the fluid), which the mesh checks verify on loading.
// HAMS has no ULEN in the mesh: the length scale is 1.

#include <array>
#include <cmath>
#include <fstream>
#include <string>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

#include "hydra/error.hpp"
#include "hydra/io/line_reader.hpp"
#include "hydra/io/mesh_io.hpp"
#include "hydra/io/text.hpp"
#include "hydra/plugin/plugin.hpp"

namespace hydra::hams {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "hams_pnl";
constexpr const char* kLayoutHint =
    "a HAMS .pnl has a line 'NPANEL NNODE ISX ISY' after '# Number of Panels...', then the "
    "'#Start Definition of Node Coordinates' and '#Start Definition of Node Relations' sections";

using text::Token;
// A node's coordinate (the line has its four tokens).
constexpr text::Expected kCoordinate{.number = "not a number", .finite = "not finite; fix the node"};

bool contains(const std::string& line, const char* what) { return line.find(what) != std::string::npos; }

class PnlReader {
 public:
  PnlReader(std::string label, const std::string& content) : lines_(std::move(label), content) {}

  Mesh read() {
    read_counts();
    read_nodes();
    std::vector<std::array<Vec3, 4>> quads;
    std::vector<int> source_lines;
    read_panels(quads, source_lines);
    Mesh mesh = Mesh::from_quads(quads, source_lines);
    mesh.set_stored_symmetry(Symmetry{isx_, isy_});
    mesh.set_source(lines_.label());
    return mesh;
  }

 private:
  // Index (0-based) of the first line at or after `from` containing `marker`.
  std::size_t find(const char* marker, std::size_t from, const char* section) const {
    for (std::size_t i = from; i < lines_.size(); ++i)
      if (contains(lines_.line(i), marker)) return i;
    lines_.fail(lines_.size(), 0, fmt::format("no '{}' line ({}); {}", marker, section, kLayoutHint));
  }

  // A count or a node number, said to be what `expected` says whether it is
  // wrong or missing.
  long long integer(std::size_t i, std::size_t k, const char* name, const char* expected) const {
    const std::string number = fmt::format("expected {}", expected), missing = ", " + number;
    return lines_.integer(i, k, name, {.number = number, .missing = missing});
  }

  void read_counts() {
    const std::size_t header = find("Number of Panels", 0, "the counts");
    const std::size_t i = lines_.next_data(header + 1);
    if (i >= lines_.size()) lines_.fail(lines_.size(), 0, std::string("file ends before the counts; ") + kLayoutHint);
    npanel_ = integer(i, 0, "NPANEL", "a positive panel count");
    nnode_ = integer(i, 1, "NNODE", "a positive node count");
    if (npanel_ <= 0) lines_.fail(i + 1, lines_.tokens(i)[0].column, "NPANEL must be positive");
    if (nnode_ < 3) lines_.fail(i + 1, lines_.tokens(i)[1].column, "NNODE must be at least 3");
    isx_ = flag(i, 2, "X-Symmetry");
    isy_ = flag(i, 3, "Y-Symmetry");
    counts_line_ = i;
  }

  bool flag(std::size_t i, std::size_t k, const char* name) const {
    const long long v = integer(i, k, name, "0 or 1 (1: half the body given, the plane is one of symmetry)");
    if (v != 0 && v != 1)
      lines_.fail(i + 1, lines_.tokens(i)[k].column, fmt::format("{} is {}, expected 0 or 1", name, v));
    return v == 1;
  }

  void read_nodes() {
    const std::size_t start = find("Start Definition of Node Coordinates", counts_line_, "the nodes");
    std::size_t i = start + 1;
    for (long long n = 0; n < nnode_; ++n, ++i) {
      i = lines_.next_data(i);
      if (i >= lines_.size() || contains(lines_.line(i), "End Definition"))
        lines_.fail(
            std::min(i + 1, lines_.size()), 0,
            fmt::format("{} nodes found, NNODE on line {} declares {}; make them agree", n, counts_line_ + 1, nnode_));
      const long long id = integer(i, 0, "the node number", "an integer");
      if (lines_.tokens(i).size() < 4) lines_.fail(i + 1, 0, "a node line is 'id x y z'; coordinates are missing");
      Vec3 x;
      for (int k = 0; k < 3; ++k) x[k] = coordinate(i, k + 1);
      if (!nodes_.emplace(id, x).second)
        lines_.fail(i + 1, lines_.tokens(i)[0].column, fmt::format("node {} is defined twice", id));
    }
    end_nodes_ = i;
  }

  double coordinate(std::size_t i, std::size_t k) const {
    return lines_.real(i, k, std::string_view("xyz").substr(k - 1, 1), kCoordinate);
  }

  void read_panels(std::vector<std::array<Vec3, 4>>& quads, std::vector<int>& source_lines) {
    const std::size_t start = find("Start Definition of Node Relations", end_nodes_, "the panels");
    std::size_t i = start + 1;
    for (long long p = 0; p < npanel_; ++p, ++i) {
      i = lines_.next_data(i);
      if (i >= lines_.size() || contains(lines_.line(i), "End Definition"))
        lines_.fail(std::min(i + 1, lines_.size()), 0,
                    fmt::format("{} panels found, NPANEL on line {} declares {}; make them agree", p, counts_line_ + 1,
                                npanel_));
      const long long n = integer(i, 1, "the vertex count", "3 or 4");
      if (n != 3 && n != 4)
        lines_.fail(i + 1, lines_.tokens(i)[1].column, fmt::format("a panel has 3 or 4 vertices, not {}", n));
      std::array<Vec3, 4> q;
      for (int k = 0; k < n; ++k) q[k] = node(i, 2 + k);
      if (n == 3) q[3] = q[2];  // a triangle repeats its last vertex, as in GDF
      quads.push_back(q);
      source_lines.push_back(static_cast<int>(i + 1));
    }
    const std::size_t after = lines_.next_data(i);
    if (after < lines_.size() && !contains(lines_.line(after), "End Definition") &&
        text::is_number(lines_.tokens(after)[0]))
      lines_.fail(after + 1, lines_.tokens(after)[0].column,
                  fmt::format("more panels than NPANEL = {} (line {}); make them agree", npanel_, counts_line_ + 1));
  }

  Vec3 node(std::size_t i, std::size_t k) const {
    const long long id = integer(i, k, "a vertex", "a node number");
    const auto it = nodes_.find(id);
    if (it == nodes_.end())
      lines_.fail(i + 1, lines_.tokens(i)[k].column, fmt::format("node {} is not defined in the node coordinates", id));
    return it->second;
  }

  text::LineReader lines_;
  long long npanel_ = 0, nnode_ = 0;
  bool isx_ = false, isy_ = false;
  std::size_t counts_line_ = 0, end_nodes_ = 0;
  std::unordered_map<long long, Vec3> nodes_;
};

// Nodes are written per panel (no merging): HAMS reads any node numbering,
// and a mesh written then read gives back the same panels bit for bit.
std::string pnl_text(const Mesh& mesh) {
  fmt::memory_buffer out;
  auto put = [&]<typename... A>(fmt::format_string<A...> f, A&&... args) {
    fmt::format_to(std::back_inserter(out), f, std::forward<A>(args)...);
  };
  const auto& sym = mesh.stored_symmetry();
  std::size_t nodes = 0;
  for (const Panel& p : mesh.panels()) nodes += static_cast<std::size_t>(p.vertex_count);
  put("    --------------Hull Mesh File---------------\n\n");
  put("    # Number of Panels, Nodes, X-Symmetry and Y-Symmetry\n");
  put("    {:>10} {:>10} {:>10} {:>10}\n\n", mesh.size(), nodes, sym.x_plane ? 1 : 0, sym.y_plane ? 1 : 0);
  put("    #Start Definition of Node Coordinates     ! node_number   x   y   z\n");
  std::size_t id = 0;
  for (const Panel& p : mesh.panels())
    for (int k = 0; k < p.vertex_count; ++k)
      put("{:>8} {:>24} {:>24} {:>24}\n", ++id, p.vertices[k].x(), p.vertices[k].y(), p.vertices[k].z());
  put("   #End Definition of Node Coordinates\n\n");
  put("   #Start Definition of Node Relations   ! panel_number number_of_vertices   Vertex1_ID   Vertex2_ID   "
      "Vertex3_ID   (Vertex4_ID)\n");
  id = 0;
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    const Panel& p = mesh.panels()[i];
    put("{:>8} {:>4}", i + 1, p.vertex_count);
    for (int k = 0; k < p.vertex_count; ++k) put(" {:>9}", ++id);
    put("\n");
  }
  put("   #End Definition of Node Relations\n\n    --------------End Hull Mesh File---------------\n");
  return fmt::to_string(out);
}

class HamsMeshReader final : public MeshReader {
 public:
  Mesh read(const fs::path& file) const override {
    return PnlReader(file.string(), text::read_file(file, "mesh file")).read();
  }
};

class HamsMeshWriter final : public MeshWriter {
 public:
  void write(const Mesh& mesh, const fs::path& file) const override {
    if (mesh.size() == 0) throw InputError(SourceLocation{file.string()}, "cannot write an empty mesh");
    const std::string content = pnl_text(mesh);
    text::write_file(file, content, "mesh");
  }
};

}  // namespace
}  // namespace hydra::hams

HYDRA_PLUGIN({.name = "hams",
              .version = "1.0.0",
              .summary = "HAMS panel meshes (.pnl: hull or waterplane lid): read and write, half/quarter meshes via "
                         "the symmetry flags"},
             hydra::entry<hydra::hams::HamsMeshReader>({.format = hydra::hams::kFormat, .extensions = {".pnl"}}),
             hydra::entry<hydra::hams::HamsMeshWriter>({.format = hydra::hams::kFormat, .extensions = {".pnl"}}))
