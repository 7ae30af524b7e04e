// WAMIT low-order GDF reader and writer, and the "gdf" I/O plugin.
// Format reference: WAMIT User Manual (v6.4 / v7), section 6.1.

#include "gdf.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "hydra/error.hpp"
#include "hydra/io/line_reader.hpp"
#include "hydra/io/mesh_io.hpp"
#include "hydra/io/text.hpp"
#include "hydra/plugin/plugin.hpp"

namespace hydra::gdf {

namespace fs = std::filesystem;

namespace {

constexpr int kCoordinatesPerPanel = 12;  // 4 vertices x (x, y, z)
constexpr const char* kLayoutHint =
    "a low-order GDF has a title line, then ULEN GRAV, ISX ISY and NPAN lines, then the panels "
    "(WAMIT manual 6.1)";

using text::is_number;
using text::parse_integer;
using text::parse_real;
using text::Token;

std::string read_text(const fs::path& file) { return text::read_file(file, "mesh file"); }

// ---------------------------------------------------------------------------
// Reader: header lines 1-4, then the panels, then the tail of the file.

class GdfReader {
 public:
  GdfReader(std::string label, const std::string& content) : lines_(std::move(label), content) {}

  GdfFile read() {
    GdfFile gdf;
    check_text();
    read_header(gdf);
    const long long npan = read_npan();
    std::vector<std::array<Vec3, 4>> quads;
    std::vector<int> source_lines;
    // Each panel takes at least one line, so the file cannot hold more than
    // it has lines: a huge NPAN in a short file reserves nothing big (tests/fuzz
    // found a 200-byte file that made every read reserve 100 MB).
    quads.reserve(static_cast<std::size_t>(std::min<long long>(npan, static_cast<long long>(lines_.size()))));
    for (long long p = 0; p < npan; ++p) {
      int line = 0;
      quads.push_back(read_panel(p, npan, line));
      source_lines.push_back(line);
    }
    check_tail(npan);
    gdf.mesh = Mesh::from_quads(quads, source_lines);
    gdf.mesh.set_stored_symmetry(Symmetry{gdf.isx, gdf.isy});
    gdf.mesh.set_length_scale(gdf.ulen);
    gdf.mesh.set_source(lines_.label());
    return gdf;
  }

 private:
  int line_count() const { return static_cast<int>(lines_.size()); }

  // A binary file (or another format's) would otherwise be quoted back byte
  // by byte in the first message about it. Tabs and form feeds are text.
  void check_text() const {
    for (std::size_t l = 0; l < lines_.size(); ++l)
      for (std::size_t c = 0; c < lines_.line(l).size(); ++c) {
        const unsigned char b = static_cast<unsigned char>(lines_.line(l)[c]);
        if ((b < 0x20 && b != '\t' && b != '\f' && b != '\v' && b != '\r') || b == 0x7f)
          lines_.fail(l + 1, static_cast<int>(c + 1),
                      fmt::format("byte 0x{:02x} is not text: a GDF is a text file (is this a binary file, or a mesh "
                                  "of another format?); {}",
                                  b, kLayoutHint));
      }
  }

  // --- lines 1-3 ---------------------------------------------------------

  void read_header(GdfFile& gdf) {
    if (lines_.size() == 0) lines_.fail(1, 0, std::string("file is empty; ") + kLayoutHint);
    gdf.header = lines_.line(0);
    header_line(2, "ULEN GRAV");
    gdf.ulen = positive_real(2, 0, "ULEN", "a positive length (1.0 gives dimensional output)");
    gdf.gravity = positive_real(2, 1, "GRAV", "the acceleration of gravity (9.80665 in SI units)");
    header_line(3, "ISX ISY");
    gdf.isx = symmetry_flag(0, "ISX", "x = 0");
    gdf.isy = symmetry_flag(1, "ISY", "y = 0");
  }

  // Line `n` (1-based) of the header; says which line is missing otherwise.
  const std::vector<Token>& header_line(int n, const char* contents) const {
    if (line_count() < n)
      lines_.fail(
          line_count(), 0,
          fmt::format("file ends after line {}, before line {} ({}); {}", line_count(), n, contents, kLayoutHint));
    return lines_.tokens(n - 1);
  }

  // A file whose first line is numeric has probably lost its title line,
  // which shifts every header value by one line.
  std::string title_hint() const {
    const auto& t = lines_.tokens(0);
    const bool numeric = !t.empty() && std::all_of(t.begin(), t.end(), is_number);
    return numeric ? "; line 1 holds numbers: a GDF must start with a free-text title line" : "";
  }

  // How the values of header line `n` are said to be wrong: what each
  // should be, and that a lost title line shifted them. (Expected refers to
  // these strings: they must outlive its use.)
  struct HeaderWording {
    std::string number, missing;
    text::Expected expected() const { return {.number = number, .missing = missing}; }
  };
  HeaderWording header_wording(int n, const std::string& expected) const {
    return {fmt::format("expected {}{}", expected, title_hint()),
            fmt::format(" on line {}, expected {}{}", n, expected, title_hint())};
  }

  // Value `i` of header line `n` outside its range: worded as a bad number.
  [[noreturn]] void fail_range(int n, std::size_t i, const char* name, const HeaderWording& w) const {
    const Token& tok = lines_.tokens(n - 1)[i];
    lines_.fail(n, tok.column, fmt::format("{} is '{}', {}", name, tok.text, w.number));
  }

  double positive_real(int n, std::size_t i, const char* name, const char* expected) const {
    const HeaderWording w = header_wording(n, expected);
    const double v = lines_.real(n - 1, i, name, w.expected());
    if (v <= 0.0) fail_range(n, i, name, w);
    return v;
  }

  bool symmetry_flag(std::size_t i, const char* name, const char* plane) const {
    const HeaderWording w =
        header_wording(3, fmt::format("0 (no symmetry) or 1 ({} is a plane of symmetry, half the body given)", plane));
    const long long v = lines_.integer(2, i, name, w.expected());
    if (v != 0 && v != 1) fail_range(3, i, name, w);
    return v == 1;
  }

  // --- line 4 ------------------------------------------------------------

  long long read_npan() const {
    const auto& t = header_line(4, "NPAN");
    const HeaderWording w = header_wording(4, "a panel count (positive integer)");
    const long long n = lines_.integer(3, 0, "NPAN", w.expected());
    if (n <= 0) fail_range(4, 0, "NPAN", w);
    // Higher-order GDFs (manual ch. 7) have "NPATCH IGDEF" here instead.
    if (t.size() > 1 && parse_integer(t[1].text))
      lines_.fail(4, t[1].column,
                  fmt::format("line 4 holds two integers ({} {}), as 'NPATCH IGDEF' of a higher-order GDF "
                              "(WAMIT manual ch. 7); this reader takes low-order panel GDFs only: export "
                              "the panels as a low-order GDF (e.g. WAMIT ILOWGDF)",
                              t[0].text, t[1].text));
    return n;
  }

  // --- panels ------------------------------------------------------------

  // Panel p (0-based). As in WAMIT, which reads each panel with one
  // list-directed READ, a panel starts on a new line, its 12 numbers may span
  // any number of lines, and the rest of its last line is not data.
  std::array<Vec3, 4> read_panel(long long p, long long npan, int& first_line) {
    std::array<double, kCoordinatesPerPanel> c{};
    int n = 0;
    first_line = 0;
    while (n < kCoordinatesPerPanel) {
      if (next_ >= lines_.size()) fail_truncated(p, n, npan);
      const std::size_t line = ++next_;  // 1-based number of the line being read
      const auto& t = lines_.tokens(line - 1);
      std::size_t i = 0;
      for (; i < t.size() && n < kCoordinatesPerPanel; ++i, ++n) c[n] = coordinate(t[i], line, p, n);
      if (first_line == 0 && !t.empty()) first_line = static_cast<int>(line);
      if (n == kCoordinatesPerPanel) check_rest_of_panel_line(t, i, line, p);
    }
    std::array<Vec3, 4> v;
    for (int k = 0; k < 4; ++k) v[k] = Vec3(c[3 * k], c[3 * k + 1], c[3 * k + 2]);
    return v;
  }

  double coordinate(const Token& tok, std::size_t line, long long p, int n) const {
    const auto v = parse_real(tok.text);
    const char axis = "xyz"[n % 3];
    if (!v)
      lines_.fail(line, tok.column,
                  fmt::format("{} of vertex {} of panel {} is '{}', not a number; each panel is 12 numbers "
                              "(x y z of 4 vertices), nothing else may appear among them",
                              axis, n / 3 + 1, p + 1, tok.text));
    if (!std::isfinite(*v))
      lines_.fail(line, tok.column,
                  fmt::format("{} of vertex {} of panel {} is '{}', not a finite number; fix the vertex", axis,
                              n / 3 + 1, p + 1, tok.text));
    return *v;
  }

  // After a panel's 12th number WAMIT ignores the rest of the line, which some
  // exporters use for a panel number (e.g. the IEA-15 UMaine GDF). More numbers
  // than one integer there mean the panels are packed several per line, which
  // WAMIT would silently misread.
  void check_rest_of_panel_line(const std::vector<Token>& t, std::size_t i, std::size_t line, long long p) const {
    std::vector<const Token*> numbers;
    for (; i < t.size(); ++i)
      if (is_number(t[i])) numbers.push_back(&t[i]);
    if (numbers.empty() || (numbers.size() == 1 && parse_integer(numbers[0]->text))) return;
    lines_.fail(line, numbers[0]->column,
                fmt::format("{} more numbers follow the 12 coordinates of panel {} on this line; WAMIT "
                            "starts each panel on a new line and would ignore them: write each panel on "
                            "its own line(s)",
                            numbers.size(), p + 1));
  }

  [[noreturn]] void fail_truncated(long long p, int n, long long npan) const {
    // 4 NPAN overflows for an NPAN beyond 2.3e18 (found by tests/fuzz); p,
    // fewer than the file's lines, cannot.
    const std::string vertices =
        npan <= std::numeric_limits<long long>::max() / 4 ? std::to_string(4 * npan) : fmt::format("4 x {}", npan);
    lines_.fail(line_count(), 0,
                fmt::format("file ends after {} of the {} panels declared by NPAN ({} of {} vertices found); "
                            "NPAN on line 4 must match the number of panels listed",
                            p, npan, 4 * p + n / 3, vertices));
  }

  // --- after the panels --------------------------------------------------

  // Only blank or text lines may follow the panels, except a lone "0": some
  // exporters end the file with NPAND = 0 (no dipole panels), e.g. the IEA-15
  // and OC4 semi-submersible GDFs. Numbers mean NPAN is too small.
  void check_tail(long long npan) const {
    std::size_t i = lines_.next_data(next_);
    if (i < lines_.size() && is_npand_zero(lines_.tokens(i))) ++i;
    const std::size_t first = i;
    for (; i < lines_.size(); ++i)
      for (const Token& tok : lines_.tokens(i))
        if (is_number(tok)) fail_extra(i + 1, tok, npan, count_numbers(first));
  }

  static bool is_npand_zero(const std::vector<Token>& t) {
    const auto first = parse_integer(t[0].text);
    return first && *first == 0 && std::count_if(t.begin(), t.end(), is_number) == 1;
  }

  std::size_t count_numbers(std::size_t from) const {
    std::size_t n = 0;
    for (std::size_t i = from; i < lines_.size(); ++i)
      n += std::count_if(lines_.tokens(i).begin(), lines_.tokens(i).end(), is_number);
    return n;
  }

  [[noreturn]] void fail_extra(std::size_t line, const Token& tok, long long npan, std::size_t count) const {
    lines_.fail(line, tok.column,
                fmt::format("extra data '{}' after the {} panels declared by NPAN ({} more numbers = "
                            "{:g} panel(s) of 12); NPAN on line 4 must match the number of panels listed",
                            tok.text, npan, count, static_cast<double>(count) / kCoordinatesPerPanel));
  }

  text::LineReader lines_;
  std::size_t next_ = 4;  // number of lines consumed (the 4 header lines, then panel data)
};

// ---------------------------------------------------------------------------
// Writer.

// Shortest decimal that reads back as the same double, right-aligned so that
// the columns line up ("1" is written "1.0" so that it reads as a real).
std::string real_text(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

void check_writable(const Mesh& mesh, const std::string& where, double ulen, double gravity) {
  if (!std::isfinite(ulen) || ulen <= 0.0)
    throw InputError(SourceLocation{where},
                     fmt::format("cannot write ULEN = {}; ULEN must be a positive length", ulen));
  if (!std::isfinite(gravity) || gravity <= 0.0)
    throw InputError(SourceLocation{where},
                     fmt::format("cannot write GRAV = {}; GRAV must be positive (9.80665 in SI units)", gravity));
  if (mesh.size() == 0)
    throw InputError(SourceLocation{where}, "cannot write an empty mesh: a GDF needs at least one panel");
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    const Panel& p = mesh.panels()[i];
    for (const Vec3& v : p.vertices)
      if (!v.allFinite())
        throw InputError(SourceLocation{mesh.source(), p.source_line},
                         fmt::format("panel {} has a non-finite vertex; cannot write it to {}", i + 1, where));
  }
}

std::string gdf_text(const Mesh& mesh, double ulen, double gravity, const std::string& header) {
  fmt::memory_buffer out;
  const auto& sym = mesh.stored_symmetry();
  fmt::format_to(std::back_inserter(out), "{}\n", one_line(header));
  fmt::format_to(std::back_inserter(out), "{} {}   ULEN GRAV\n", real_text(ulen), real_text(gravity));
  fmt::format_to(std::back_inserter(out), "{} {}   ISX ISY\n", sym.x_plane ? 1 : 0, sym.y_plane ? 1 : 0);
  fmt::format_to(std::back_inserter(out), "{}   NPAN\n", mesh.size());
  for (const Panel& p : mesh.panels()) {
    for (int k = 0; k < 4; ++k) {
      // A triangle is written as a quadrilateral whose last vertex repeats the third.
      const Vec3& v = p.vertices[std::min(k, p.vertex_count - 1)];
      fmt::format_to(std::back_inserter(out), "{:>24} {:>24} {:>24}\n", real_text(v.x()), real_text(v.y()),
                     real_text(v.z()));
    }
  }
  return fmt::to_string(out);
}

// ---------------------------------------------------------------------------
// Plugin.

class GdfMeshReader final : public MeshReader {
 public:
  Mesh read(const fs::path& file) const override {
    return read_gdf(file).mesh;  // coordinates as in the file; ULEN kept as length_scale()
  }
};

class GdfMeshWriter final : public MeshWriter {
 public:
  void write(const Mesh& mesh, const fs::path& file) const override { write_gdf(mesh, file, mesh.length_scale()); }
};

}  // namespace

GdfFile read_gdf(const fs::path& file) { return GdfReader(file.string(), read_text(file)).read(); }

void write_gdf(const Mesh& mesh, const fs::path& file, double ulen, double gravity, std::string header) {
  const std::string where = file.string();
  check_writable(mesh, where, ulen, gravity);
  if (header.empty()) header = "HydRA mesh: " + (mesh.source().empty() ? std::string("(unnamed)") : mesh.source());
  const std::string text = gdf_text(mesh, ulen, gravity, header);
  text::write_file(file, text, "GDF");
}

}  // namespace hydra::gdf

HYDRA_PLUGIN({.name = "gdf",
              .version = "1.0.0",
              .summary = "WAMIT low-order GDF panel meshes (.gdf): read and write, half/quarter meshes via ISX/ISY"},
             hydra::entry<hydra::gdf::GdfMeshReader>({.format = "gdf", .extensions = {".gdf"}}),
             hydra::entry<hydra::gdf::GdfMeshWriter>({.format = "gdf", .extensions = {".gdf"}}))
