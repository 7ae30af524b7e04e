// NEMOH mesh (.dat): reader and writer, the "nemoh" I/O plugin.
//
// Format (NEMOH v2/v3 user manual, "Mesh file"; the same as Capytaine's
// "nemoh"/"mar" loader):
//   line 1    2 ISYM            (2, then 1 if the plane y = 0 (xOz) is a plane of
//                                symmetry and only the half y >= 0 is given, else 0)
//   nodes     id x y z          one per line, ended by the line "0 0. 0. 0."
//   panels    n1 n2 n3 n4       node ids, one panel per line (a triangle repeats a
//                                node), ended by the line "0 0 0 0"
// Vertices are ordered as in WAMIT's GDF (normal into the fluid), which the
// mesh checks verify when the mesh is used. NEMOH has no x = 0 symmetry flag
// and no length scale (1).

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

namespace hydra::nemoh {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "nemoh";
constexpr const char* kLayoutHint =
    "a NEMOH mesh is the line '2 ISYM', node lines 'id x y z' ended by '0 0. 0. 0.', then panel lines of 4 "
    "node ids ended by '0 0 0 0'";

using text::Token;
// Ids and counts: a wrong or missing one is told with the layout.
const std::string kNotAnInteger = std::string("not an integer; ") + kLayoutHint;
const std::string kMissingInteger = std::string("; ") + kLayoutHint;
// A node's coordinate (the line has its four tokens).
constexpr text::Expected kCoordinate{.number = "not a number", .finite = "not finite; fix the node"};

class DatReader {
 public:
  DatReader(std::string label, const std::string& content) : lines_(std::move(label), content) {}

  Mesh read() {
    read_header();
    read_nodes();
    std::vector<std::array<Vec3, 4>> quads;
    std::vector<int> lines;
    read_panels(quads, lines);
    Mesh mesh = Mesh::from_quads(quads, lines);
    mesh.set_stored_symmetry(Symmetry{false, isym_});
    mesh.set_source(lines_.label());
    return mesh;
  }

 private:
  long long integer(std::size_t i, std::size_t k, const char* name) const {
    return lines_.integer(i, k, name, {.number = kNotAnInteger, .missing = kMissingInteger});
  }

  void read_header() {
    const std::size_t i = lines_.next_data(0);
    if (i >= lines_.size()) lines_.fail(1, 0, std::string("file is empty; ") + kLayoutHint);
    if (integer(i, 0, "the first number") != 2 || lines_.tokens(i).size() < 2)
      lines_.fail(i + 1, lines_.tokens(i)[0].column,
                  std::string("the first line must be '2 ISYM' (ISYM 0 or 1)") + "; " + kLayoutHint);
    const long long isym = integer(i, 1, "ISYM");
    if (isym != 0 && isym != 1)
      lines_.fail(
          i + 1, lines_.tokens(i)[1].column,
          fmt::format("ISYM is {}, expected 0 (no symmetry) or 1 (y = 0 is a plane of symmetry, the half y >= 0 given)",
                      isym));
    isym_ = isym == 1;
    next_ = i + 1;
  }

  void read_nodes() {
    for (;; ++next_) {
      next_ = lines_.next_data(next_);
      if (next_ >= lines_.size())
        lines_.fail(lines_.size(), 0,
                    "file ends in the node list, before its end line '0 0. 0. 0.'; " + std::string(kLayoutHint));
      const std::size_t i = next_;
      const long long id = integer(i, 0, "the node id");
      if (lines_.tokens(i).size() < 4)
        lines_.fail(i + 1, 0, fmt::format("a node line is 'id x y z'; {} values found", lines_.tokens(i).size()));
      if (id == 0) break;
      if (id < 0) lines_.fail(i + 1, lines_.tokens(i)[0].column, fmt::format("node id {} is negative", id));
      Vec3 x;
      for (int k = 0; k < 3; ++k) x[k] = coordinate(i, k + 1);
      if (!nodes_.emplace(id, x).second)
        lines_.fail(i + 1, lines_.tokens(i)[0].column, fmt::format("node {} is defined twice", id));
    }
    if (nodes_.size() < 3)
      lines_.fail(next_ + 1, 0,
                  fmt::format("{} nodes before the end of the node list; a mesh needs at least 3", nodes_.size()));
    ++next_;
  }

  double coordinate(std::size_t i, std::size_t k) const {
    return lines_.real(i, k, std::string_view("xyz").substr(k - 1, 1), kCoordinate);
  }

  void read_panels(std::vector<std::array<Vec3, 4>>& quads, std::vector<int>& lines) {
    for (;; ++next_) {
      next_ = lines_.next_data(next_);
      if (next_ >= lines_.size())
        lines_.fail(
            lines_.size(), 0,
            fmt::format("file ends after {} panels, before the end line '0 0 0 0' of the panel list", quads.size()));
      const std::size_t i = next_;
      if (lines_.tokens(i).size() < 4)
        lines_.fail(i + 1, 0, fmt::format("a panel line is 4 node ids; {} values found", lines_.tokens(i).size()));
      if (integer(i, 0, "a node id") == 0) break;
      std::array<Vec3, 4> q;
      for (int k = 0; k < 4; ++k) q[k] = node(i, k);
      quads.push_back(q);
      lines.push_back(static_cast<int>(i + 1));
    }
    if (quads.empty()) lines_.fail(next_ + 1, 0, "the panel list is empty");
    const std::size_t after = lines_.next_data(next_ + 1);
    if (after < lines_.size())
      lines_.fail(
          after + 1, lines_.tokens(after)[0].column,
          fmt::format("data '{}' after the end line '0 0 0 0' of the panels (line {}); a NEMOH mesh file ends there",
                      lines_.tokens(after)[0].text, next_ + 1));
  }

  Vec3 node(std::size_t i, std::size_t k) const {
    const long long id = integer(i, k, "a node id");
    const auto it = nodes_.find(id);
    if (it == nodes_.end())
      lines_.fail(i + 1, lines_.tokens(i)[k].column, fmt::format("node {} is not in the node list", id));
    return it->second;
  }

  text::LineReader lines_;
  std::size_t next_ = 0;
  bool isym_ = false;
  std::unordered_map<long long, Vec3> nodes_;
};

// Shared vertices are written once (NEMOH's own meshes are connected); the
// shortest decimal of each coordinate reads back as the same double.
std::string dat_text(const Mesh& mesh) {
  fmt::memory_buffer out;
  std::map<std::tuple<double, double, double>, std::size_t> ids;
  std::vector<std::array<std::size_t, 4>> panels;
  fmt::format_to(std::back_inserter(out), "2 {}\n", mesh.stored_symmetry().y_plane ? 1 : 0);
  for (const Panel& p : mesh.panels()) {
    std::array<std::size_t, 4> q{};
    for (int k = 0; k < 4; ++k) {
      const Vec3& v = p.vertices[std::min(k, p.vertex_count - 1)];  // a triangle repeats its last node
      const auto [it, added] = ids.emplace(std::make_tuple(v.x(), v.y(), v.z()), ids.size() + 1);
      if (added)
        fmt::format_to(std::back_inserter(out), "{:>8} {:>24} {:>24} {:>24}\n", it->second, v.x(), v.y(), v.z());
      q[k] = it->second;
    }
    panels.push_back(q);
  }
  fmt::format_to(std::back_inserter(out), "       0 0. 0. 0.\n");
  for (const auto& q : panels)
    fmt::format_to(std::back_inserter(out), "{:>8} {:>8} {:>8} {:>8}\n", q[0], q[1], q[2], q[3]);
  fmt::format_to(std::back_inserter(out), "       0        0        0        0\n");
  return fmt::to_string(out);
}

class NemohMeshReader final : public MeshReader {
 public:
  Mesh read(const fs::path& file) const override {
    return DatReader(file.string(), text::read_file(file, "mesh file")).read();
  }
};

class NemohMeshWriter final : public MeshWriter {
 public:
  void write(const Mesh& mesh, const fs::path& file) const override {
    if (mesh.size() == 0) throw InputError(SourceLocation{file.string()}, "cannot write an empty mesh");
    // NEMOH knows only the y = 0 plane: a mesh halved about x = 0 is written whole.
    const bool whole = mesh.stored_symmetry().x_plane;
    if (whole) log::info(fmt::format("{}: NEMOH has no x = 0 symmetry flag; the full mesh is written", file.string()));
    const std::string content = dat_text(whole ? mesh.reflected() : mesh);
    text::write_file(file, content, "mesh");
  }
};

}  // namespace
}  // namespace hydra::nemoh

HYDRA_PLUGIN({.name = "nemoh",
              .version = "1.0.0",
              .summary = "NEMOH v2/v3 panel meshes (.dat, as Capytaine's 'nemoh'): read and write, half meshes via "
                         "ISYM (y = 0)"},
             hydra::entry<hydra::nemoh::NemohMeshReader>({.format = hydra::nemoh::kFormat, .extensions = {".dat"}}),
             hydra::entry<hydra::nemoh::NemohMeshWriter>({.format = hydra::nemoh::kFormat, .extensions = {".dat"}}))
