// WAMIT numeric output files (WAMIT User Manual v7, Ch. 4 "Output"): written
// from a run and read back, with those of WAMIT itself (and of HAMS, which
// writes the same files) and the mean drift tables of a WAMIT .out listing.
//
// Files hold non-dimensional values (manual Sec. 4.1-4.3, 4.7-4.9, formulas.md
// Sec. 6), L = ULEN, per unit wave amplitude A:
//   .1   PER I J Abar Bbar        A = Abar rho L^k, B = Bbar rho omega L^k, k = 3 + rotations in (i, j)
//   .3   PER BETA I |X| pha Re Im X = Xbar rho g A L^m, m = 2 forces, 3 moments (.3fk, .3sc alike)
//   .4   PER BETA I |x| pha Re Im xi = xibar A / L^n, n = 0 translations, 1 rotations
//   .hst I J Cbar                 C = Cbar rho g L^k, k = 2 + rotations in (i, j)
//   .7/.8/.9 PER BETA1 BETA2 I |F| pha Re Im   F = Fbar rho g A^2 L^m, m = 1 forces, 2 moments
// The limits are flagged in the first column: with periods (WAMIT's usual
// IPERIO = 1) PER = -1 is zero frequency (infinite period) and PER = 0
// infinite frequency (zero period); with omega or a wavenumber 0 is the
// value itself, zero frequency, and -1 infinite frequency, as HAMS writes them
// (its OC4 Buoy.1: the -1 row's added mass continues the trend of the rising
// wavenumbers, the 0 row's is the largest, as A(0) for a floating body). Dofs of several bodies are
// I = 6 (body - 1) + dof. Time dependence e^{i omega t} and headings (towards,
// from +x) are HydRA's own: no conversion.
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "hydra/error.hpp"
#include "hydra/io/result_io.hpp"
#include "hydra/io/text.hpp"
#include "hydra/util/log.hpp"

namespace fs = std::filesystem;

namespace {

using hydra::InputError;
using hydra::SourceLocation;
using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

enum class Column { period, omega, wavenumber };

Column column_from(const std::string& s) {
  return s == "omega" ? Column::omega : s == "wavenumber" ? Column::wavenumber : Column::period;
}

// Whether global dof i (0-based) is a rotation: the power of L depends on it.
int rot(long i) { return i % 6 >= 3 ? 1 : 0; }

// The first column, with the limits flagged as the file header says.
double first_column(double omega, Column c) {
  const bool period = c == Column::period;
  if (omega == 0.0) return period ? -1.0 : 0.0;
  if (std::isinf(omega)) return period ? 0.0 : -1.0;
  return period ? 2.0 * kPi / omega : omega;
}

// ES13.6 with a leading blank: the 14-character columns of WAMIT 7 and HAMS;
// the blank keeps a three-digit exponent apart from the previous column.
std::string e(double v) { return fmt::format(" {:13.6E}", v); }

std::string complex_columns(Complex z) {
  return e(std::abs(z)) + e(std::arg(z) * 180.0 / kPi) + e(z.real()) + e(z.imag());
}

const std::map<std::string, std::string> kDriftExtension = {
    {"near_field", ".9"}, {"far_field", ".8"}, {"middle_field", ".7"}};

// ---- reading ------------------------------------------------------------------

const std::vector<std::string> kExtensions = {".1", ".3", ".3fk", ".3sc", ".4", ".hst", ".7", ".8", ".9", ".out"};

// The kind of a WAMIT file from its name: an extension of kExtensions, or a
// listing named like NAME.out or NAME.out.wamit.
std::string file_kind(const fs::path& file) {
  const std::string ext = file.extension().string();
  if (std::find(kExtensions.begin(), kExtensions.end(), ext) != kExtensions.end()) return ext;
  if (file.filename().string().find(".out") != std::string::npos) return ".out";
  return "";
}

struct Line {
  const fs::path* file;
  int number;
  std::vector<std::string_view> tokens;

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(SourceLocation{file->string(), number}, message);
  }
  double real(std::size_t k) const {
    const auto v = hydra::text::parse_real(tokens[k]);  // Fortran forms, as every reader takes them
    if (!v || !std::isfinite(*v)) fail(fmt::format("'{}' is not a finite number", tokens[k]));
    return *v;
  }
  int dof(std::size_t k) const {
    const double v = real(k);
    if (v < 1.0 || v != std::floor(v) || v > 6000.0) fail(fmt::format("'{}' is not a dof number I >= 1", tokens[k]));
    return static_cast<int>(v);
  }
};

std::vector<std::string_view> split(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    std::size_t j = i;
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

std::vector<std::string> read_lines(const fs::path& file) {
  return hydra::text::split_lines(hydra::text::read_file(file, "WAMIT file"));
}

struct Frequency {
  double omega = 0.0;
  bool coefficients = false;                                    // a .1 row was read
  std::map<std::pair<int, int>, std::pair<double, double>> ab;  // non-dimensional
  // per file kind (.3, .3fk, .3sc, .4): (heading index, I) -> non-dimensional value
  std::map<std::string, std::map<std::pair<int, int>, Complex>> vectors;
};

struct DriftRow {
  std::string method;
  std::size_t frequency;
  int heading, dof;
  double value;  // non-dimensional
};

// Everything read, before dimensions are put back.
class Store {
 public:
  std::size_t frequency(double omega) {
    for (std::size_t k = 0; k < frequencies.size(); ++k) {
      const double w = frequencies[k].omega;
      if (w == omega || (std::isfinite(w) && std::abs(w - omega) <= 1e-6 * w)) return k;
    }
    frequencies.emplace_back().omega = omega;
    return frequencies.size() - 1;
  }
  int heading(double beta) {
    for (std::size_t k = 0; k < headings.size(); ++k)
      if (std::abs(headings[k] - beta) <= 1e-9) return static_cast<int>(k);
    headings.push_back(beta);
    return static_cast<int>(headings.size()) - 1;
  }
  void saw_dof(int i) { dofs = std::max(dofs, i); }

  std::vector<Frequency> frequencies;
  std::vector<double> headings;
  std::vector<DriftRow> drift;
  std::map<std::pair<int, int>, double> restoring;  // non-dimensional
  int dofs = 0;
};

struct Constants {
  double rho = 1025.0, g = 9.80665, ulen = 1.0, depth = kInf;
  Column column = Column::period;

  double omega(double first, const Line& line) const {
    const bool period = column == Column::period;
    if (first < 0.0) return period ? 0.0 : kInf;
    if (first == 0.0) return period ? kInf : 0.0;
    switch (column) {
      case Column::period:
        return 2.0 * kPi / first;
      case Column::omega:
        return first;
      case Column::wavenumber: {
        const double kh = first * depth;
        return std::sqrt(g * first * (std::isinf(depth) || kh > 20.0 ? 1.0 : std::tanh(kh)));
      }
    }
    line.fail("internal: unknown first column");
  }
};

// A numeric file: every non-blank line has `count` columns (or one of them).
template <class Row>
void for_each_row(const fs::path& file, const std::vector<std::size_t>& counts, const std::string& layout, Row row) {
  const auto lines = read_lines(file);
  int rows = 0;
  for (std::size_t n = 0; n < lines.size(); ++n) {
    Line line{&file, static_cast<int>(n + 1), split(lines[n])};
    if (line.tokens.empty()) continue;
    if (std::find(counts.begin(), counts.end(), line.tokens.size()) == counts.end())
      line.fail(fmt::format("expected {} columns ({}), found {}", counts.front(), layout, line.tokens.size()));
    row(line);
    ++rows;
  }
  if (rows == 0) throw InputError(SourceLocation{file.string()}, "no data rows (" + layout + ")");
}

void read_coefficients(const fs::path& file, const Constants& c, Store& s) {
  for_each_row(file, {5, 4}, "PER I J Abar Bbar", [&](const Line& l) {
    Frequency& f = s.frequencies[s.frequency(c.omega(l.real(0), l))];
    const int i = l.dof(1), j = l.dof(2);
    s.saw_dof(std::max(i, j));
    f.coefficients = true;
    f.ab[{i, j}] = {l.real(3), l.tokens.size() == 5 ? l.real(4) : 0.0};
  });
}

void read_vector(const fs::path& file, const std::string& kind, const Constants& c, Store& s) {
  for_each_row(file, {7}, "PER BETA I |X| phase Re Im", [&](const Line& l) {
    const std::size_t k = s.frequency(c.omega(l.real(0), l));
    const int h = s.heading(l.real(1)), i = l.dof(2);
    s.saw_dof(i);
    s.frequencies[k].vectors[kind][{h, i}] = Complex(l.real(5), l.real(6));
  });
}

void read_drift_file(const fs::path& file, const std::string& method, const Constants& c, Store& s) {
  for_each_row(file, {8}, "PER BETA1 BETA2 I |F| phase Re Im", [&](const Line& l) {
    if (std::abs(l.real(1) - l.real(2)) > 1e-9) return;  // bidirectional pairs: not a mean drift of one heading
    // I = -4, -5, -6: WAMIT's alternative moments (the .out's second column), not read.
    if (l.real(3) < 0.0 && l.real(3) >= -6.0 * 1000) return;
    const std::size_t k = s.frequency(c.omega(l.real(0), l));
    const int h = s.heading(l.real(1)), i = l.dof(3);
    s.saw_dof(i);
    s.drift.push_back(DriftRow{method, k, h, i, l.real(6)});
  });
}

void read_hydrostatics(const fs::path& file, Store& s) {
  for_each_row(file, {3}, "I J Cbar", [&](const Line& l) {
    const int i = l.dof(0), j = l.dof(1);
    s.saw_dof(std::max(i, j));
    s.restoring[{i, j}] = l.real(2);
  });
}

// The listing's constants: "Gravity: 9.80665   Length scale: 1.00000" and
// "Water depth: infinite   Water density: 1025.00000".
struct ListingConstants {
  std::optional<double> g, ulen, depth, rho;
};

// The value after `label` on a line of the listing, if there.
std::optional<double> labelled(const std::string& text, const std::string& label, const Line& line,
                               bool allow_infinite = false) {
  const auto at = text.find(label);
  if (at == std::string::npos) return std::nullopt;
  const auto tokens = split(std::string_view(text).substr(at + label.size()));
  if (tokens.empty()) line.fail("no value after '" + label + "'");
  if (allow_infinite && tokens.front() == "infinite") return kInf;
  Line value{line.file, line.number, {tokens.front()}};
  return value.real(0);
}

ListingConstants listing_constants(const fs::path& file) {
  ListingConstants c;
  const auto lines = read_lines(file);
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const Line line{&file, static_cast<int>(n + 1), {}};
    if (!c.g) c.g = labelled(lines[n], "Gravity:", line);
    if (!c.ulen) c.ulen = labelled(lines[n], "Length scale:", line);
    if (!c.depth) c.depth = labelled(lines[n], "Water depth:", line, true);
    if (!c.rho) c.rho = labelled(lines[n], "Water density:", line);
  }
  return c;
}

// Mean drift tables of a listing (manual Sec. 4.9): after each "Wave period"
// line, "... DRIFT FORCES (Pressure Integration)" (or "(Momentum
// Conservation)", "(Control Surface)"), per heading pair "Wave Heading (deg)
// : B1 B2" rows "I Mod[F] Pha[F]" (moments: a second pair, not read: the
// first is what the .9 file holds). Periods are in seconds there whatever
// IPERIO says.
// GCC 12 reports the std::optional payloads below as maybe read uninitialised
// (GCC bug 80635, a false positive: each is read only once set, checked).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
void read_listing(const fs::path& file, Store& s) {
  static const std::vector<std::pair<std::string, std::string>> sections = {{"(Pressure Integration)", "near_field"},
                                                                            {"(Momentum Conservation)", "far_field"},
                                                                            {"(Control Surface)", "middle_field"}};
  const auto lines = read_lines(file);
  std::optional<std::size_t> frequency;
  std::string method;
  std::optional<int> heading;
  int rows = 0;
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const std::string& text = lines[n];
    Line line{&file, static_cast<int>(n + 1), split(text)};
    if (line.tokens.empty()) continue;
    if (text.find("Wave period") != std::string::npos) {
      method.clear();
      if (text.find("Wave period = infinite") != std::string::npos) {
        frequency = s.frequency(0.0);
      } else if (text.find("Wave period = zero") != std::string::npos) {
        frequency = s.frequency(kInf);
      } else if (auto t = labelled(text, "Wave period (sec) =", line)) {
        if (*t <= 0.0) line.fail("a wave period must be > 0");
        frequency = s.frequency(2.0 * kPi / *t);
      } else {
        frequency.reset();
      }
      continue;
    }
    if (text.find("DRIFT FORCES") != std::string::npos) {
      method.clear();
      heading.reset();
      for (const auto& [marker, name] : sections)
        if (text.find(marker) != std::string::npos) method = name;
      if (!method.empty() && !frequency) line.fail("a drift table before any 'Wave period' line");
      continue;
    }
    if (method.empty()) continue;
    if (text.find("Wave Heading (deg) :") != std::string::npos) {
      const auto tokens = split(std::string_view(text).substr(text.find(':') + 1));
      if (tokens.size() != 2) line.fail("expected two headings after 'Wave Heading (deg) :'");
      const Line h{&file, line.number, tokens};
      heading.reset();
      if (std::abs(h.real(0) - h.real(1)) <= 1e-9) heading = s.heading(h.real(0));
      continue;
    }
    if (line.tokens.front() == "I") continue;  // column header
    const bool row = (line.tokens.size() == 3 || line.tokens.size() == 5) &&
                     std::all_of(line.tokens.front().begin(), line.tokens.front().end(),
                                 [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)); });
    if (!row) {  // the table ended
      method.clear();
      continue;
    }
    if (!heading) continue;  // a pair of different headings
    const int i = line.dof(0);
    s.saw_dof(i);
    s.drift.push_back(DriftRow{method, *frequency, *heading, i, line.real(1) * std::cos(line.real(2) * kPi / 180.0)});
    ++rows;
  }
  if (rows == 0)
    throw InputError(SourceLocation{file.string()},
                     "no mean drift table ('DRIFT FORCES (Pressure Integration)', '(Momentum Conservation)' or "
                     "'(Control Surface)') in this listing");
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

// Files named by `path`: the file itself, the files STEM.1, STEM.3, ... that
// exist, or those of the one stem a directory holds.
std::vector<fs::path> expand(const fs::path& path) {
  if (fs::is_regular_file(path)) {
    if (file_kind(path).empty())
      throw InputError(SourceLocation{path.string()},
                       "not a WAMIT file: expected an extension .1 .3 .3fk .3sc .4 .hst .7 .8 .9 or .out");
    return {path};
  }
  fs::path stem = path;
  if (fs::is_directory(path)) {
    std::set<std::string> stems;
    for (const auto& entry : fs::directory_iterator(path))
      if (entry.is_regular_file() && file_kind(entry.path()) != "" && file_kind(entry.path()) != ".out")
        stems.insert(entry.path().stem().string());
    if (stems.size() != 1)
      throw InputError(
          SourceLocation{path.string()},
          stems.empty() ? "no WAMIT file (.1 .3 .4 .hst .9 ...) in this directory"
                        : fmt::format("several WAMIT stems in this directory ({}): name one", fmt::join(stems, ", ")));
    stem = path / *stems.begin();
  }
  std::vector<fs::path> files;
  for (const auto& ext : kExtensions) {
    fs::path f = stem;
    f += ext;
    if (fs::is_regular_file(f)) files.push_back(f);
  }
  if (files.empty())
    throw InputError(SourceLocation{path.string()},
                     "no such file, and no WAMIT file with this stem (.1 .3 .3fk .3sc .4 .hst .7 .8 .9 .out)");
  return files;
}

class WamitWriter final : public hydra::ResultWriter {
 public:
  explicit WamitWriter(const hydra::ParamSet& params)
      : column_(column_from(params.has("first_column") ? params.string("first_column") : "period")) {}

  void write(const hydra::RunResults& r, const fs::path& directory) const override {
    const double rho = r.environment.rho, g = r.environment.g, L = r.length_scale;
    std::vector<const hydra::FrequencyResults*> freqs;
    for (const auto& f : r.frequencies)
      if (f.green == r.frequencies.front().green) freqs.push_back(&f);
    if (freqs.size() != r.frequencies.size())
      hydra::log::warning(fmt::format("wamit: the files hold the results of the first Green function ('{}') only",
                                      freqs.front()->green));
    const std::string green = freqs.empty() ? "" : freqs.front()->green;
    auto path = [&](const std::string& ext) { return directory / (r.name + ext); };
    auto col = [&](double omega) { return e(first_column(omega, column_)); };

    if (!freqs.empty() && freqs.front()->added_mass.size() > 0) {
      const fs::path file = path(".1");
      std::ostringstream out;
      for (const auto* f : freqs) {
        const bool limit = f->omega == 0.0 || std::isinf(f->omega);
        for (Eigen::Index i = 0; i < f->added_mass.rows(); ++i)
          for (Eigen::Index j = 0; j < f->added_mass.cols(); ++j) {
            const double s = rho * std::pow(L, 3 + rot(i) + rot(j));
            out << col(f->omega) << fmt::format("{:6d}{:6d}", i + 1, j + 1) << e(f->added_mass(i, j) / s);
            if (!limit) out << e(f->damping(i, j) / (s * f->omega));  // WAMIT writes no B at the limits
            out << '\n';
          }
      }
      hydra::text::write_file(file, out.str(), "WAMIT file");
    }
    const std::pair<const char*, Eigen::MatrixXcd hydra::FrequencyResults::*> vectors[] = {
        {".3", &hydra::FrequencyResults::excitation},
        {".3fk", &hydra::FrequencyResults::froude_krylov},
        {".3sc", &hydra::FrequencyResults::diffraction},
        {".4", &hydra::FrequencyResults::rao}};
    const bool waves = std::any_of(freqs.begin(), freqs.end(), [](const auto* f) { return f->excitation.cols() > 0; });
    for (const auto& [ext, member] : vectors) {
      if (!waves) break;
      const bool motions = std::string(ext) == ".4";
      const fs::path file = path(ext);
      std::ostringstream out;
      for (const auto* f : freqs) {
        const Eigen::MatrixXcd& m = f->*member;
        for (Eigen::Index h = 0; h < m.cols(); ++h)
          for (Eigen::Index i = 0; i < m.rows(); ++i) {
            const double s = motions ? 1.0 / std::pow(L, rot(i)) : rho * g * std::pow(L, 2 + rot(i));
            out << col(f->omega) << e(r.headings_deg[h]) << fmt::format("{:6d}", i + 1) << complex_columns(m(i, h) / s)
                << '\n';
          }
      }
      hydra::text::write_file(file, out.str(), "WAMIT file");
    }
    {
      const fs::path file = path(".hst");
      std::ostringstream out;
      for (std::size_t b = 0; b < r.bodies.size(); ++b)
        for (int i = 0; i < 6; ++i)
          for (int j = 0; j < 6; ++j)
            out << fmt::format("{:6d}{:6d}", 6 * b + i + 1, 6 * b + j + 1)
                << e(r.bodies[b].hydrostatics.restoring(i, j) / (rho * g * std::pow(L, 2 + rot(i) + rot(j)))) << '\n';
      hydra::text::write_file(file, out.str(), "WAMIT file");
    }
    for (const auto& [method, ext] : kDriftExtension) {
      std::vector<const hydra::DriftResult*> rows;
      for (const auto& d : r.drift)
        if (d.method == method && d.term == "total" && d.green == green) rows.push_back(&d);
      if (rows.empty()) continue;
      const fs::path file = path(ext);
      std::ostringstream out;
      for (const auto* d : rows) {  // stored by frequency, heading, body, dof: WAMIT's order
        const double v = d->value / (rho * g * std::pow(L, 1 + rot(d->dof)));
        out << col(d->omega) << e(d->heading_deg) << e(d->heading_deg) << fmt::format("{:6d}", 6 * d->body + d->dof + 1)
            << complex_columns(Complex(v, 0.0)) << '\n';
      }
      hydra::text::write_file(file, out.str(), "WAMIT file");
    }
  }

 private:
  Column column_;
};

class WamitReader final : public hydra::ResultReader {
 public:
  hydra::RunResults read(const std::vector<fs::path>& paths, const hydra::ParamSet& params) const override {
    std::vector<fs::path> files;
    for (const auto& p : paths)
      for (auto& f : expand(p)) files.push_back(std::move(f));
    ListingConstants listed;
    for (const auto& f : files)
      if (file_kind(f) == ".out") {
        const ListingConstants c = listing_constants(f);
        listed.g = listed.g ? listed.g : c.g;
        listed.ulen = listed.ulen ? listed.ulen : c.ulen;
        listed.depth = listed.depth ? listed.depth : c.depth;
        listed.rho = listed.rho ? listed.rho : c.rho;
      }
    // A parameter 0 (the default) means: the listing's value, else the usual one.
    auto pick = [&](const char* name, const std::optional<double>& listing, double fallback) {
      const double v = params.has(name) ? params.real(name) : 0.0;
      return v > 0.0 ? v : listing.value_or(fallback);
    };
    Constants c;
    c.rho = pick("rho", listed.rho, 1025.0);
    c.g = pick("g", listed.g, 9.80665);
    c.ulen = pick("ULEN", listed.ulen, 1.0);
    c.depth = pick("depth", listed.depth, kInf);
    c.column = column_from(params.has("first_column") ? params.string("first_column") : "period");

    Store s;
    for (const auto& f : files) {
      const std::string kind = file_kind(f);
      if (kind == ".1")
        read_coefficients(f, c, s);
      else if (kind == ".hst")
        read_hydrostatics(f, s);
      else if (kind == ".out")
        read_listing(f, s);
      else if (kind == ".7")
        read_drift_file(f, "middle_field", c, s);
      else if (kind == ".8")
        read_drift_file(f, "far_field", c, s);
      else if (kind == ".9")
        read_drift_file(f, "near_field", c, s);
      else
        read_vector(f, kind, c, s);
    }
    return assemble(s, c, files.front());
  }

 private:
  static hydra::RunResults assemble(const Store& s, const Constants& c, const fs::path& first) {
    const double L = c.ulen;
    hydra::RunResults r;
    r.name = first.stem().string();
    r.environment = hydra::Environment{c.rho, c.g, c.depth};
    r.length_scale = L;
    r.headings_deg = s.headings;
    const int n = (s.dofs + 5) / 6 * 6;
    for (int b = 0; b < n / 6; ++b) {
      hydra::BodyResults body;
      body.name = fmt::format("body{}", b + 1);
      for (const auto& [ij, v] : s.restoring) {
        const int i = ij.first - 1 - 6 * b, j = ij.second - 1 - 6 * b;
        if (i >= 0 && i < 6 && j >= 0 && j < 6)
          body.hydrostatics.restoring(i, j) = v * c.rho * c.g * std::pow(L, 2 + rot(i) + rot(j));
      }
      r.bodies.push_back(body);
    }
    const long H = static_cast<long>(s.headings.size());
    for (const Frequency& f : s.frequencies) {
      hydra::FrequencyResults out;
      out.green = "wamit";
      out.omega = f.omega;
      const bool limit = f.omega == 0.0 || std::isinf(f.omega);
      if (f.coefficients) {
        out.added_mass = Eigen::MatrixXd::Zero(n, n);  // WAMIT omits entries zero by symmetry
        out.damping = Eigen::MatrixXd::Zero(n, n);
        for (const auto& [ij, ab] : f.ab) {
          const int i = ij.first - 1, j = ij.second - 1;
          const double scale = c.rho * std::pow(L, 3 + rot(i) + rot(j));
          out.added_mass(i, j) = ab.first * scale;
          out.damping(i, j) = limit ? 0.0 : ab.second * scale * f.omega;
        }
      }
      const std::pair<const char*, Eigen::MatrixXcd hydra::FrequencyResults::*> members[] = {
          {".3", &hydra::FrequencyResults::excitation},
          {".3fk", &hydra::FrequencyResults::froude_krylov},
          {".3sc", &hydra::FrequencyResults::diffraction},
          {".4", &hydra::FrequencyResults::rao}};
      for (const auto& [kind, member] : members) {
        const auto it = f.vectors.find(kind);
        if (it == f.vectors.end()) continue;
        Eigen::MatrixXcd& m = out.*member;
        m = Eigen::MatrixXcd::Zero(n, H);
        const bool motions = std::string(kind) == ".4";
        for (const auto& [hi, v] : it->second) {
          const int i = hi.second - 1;
          m(i, hi.first) = v * (motions ? 1.0 / std::pow(L, rot(i)) : c.rho * c.g * std::pow(L, 2 + rot(i)));
        }
      }
      r.frequencies.push_back(std::move(out));
    }
    for (const DriftRow& d : s.drift) {
      const int i = d.dof - 1;
      r.drift.push_back(hydra::DriftResult{"wamit", d.method, s.frequencies[d.frequency].omega, s.headings[d.heading],
                                           i / 6, i % 6, "total", d.value * c.rho * c.g * std::pow(L, 1 + rot(i))});
    }
    return r;
  }
};

hydra::ParamSpec first_column_spec(std::vector<std::string> choices, const std::string& doc) {
  hydra::ParamSpec p;
  p.name = "first_column";
  p.type = hydra::ParamType::string;
  p.default_value = std::string("period");
  p.choices = std::move(choices);
  p.doc = doc;
  return p;
}

hydra::ParamSpec positive(const std::string& name, const std::string& unit, const std::string& doc) {
  hydra::ParamSpec p;
  p.name = name;
  p.unit = unit;
  p.default_value = 0.0;
  p.min = 0.0;
  p.doc = doc;
  return p;
}

// The writer's parameter goes to its constructor, the reader's to each read
// (hydra compare reads the result and the reference with different ones).
std::vector<hydra::PluginEntry> entries() {
  return {
      hydra::entry<WamitWriter>(
          {.format = "wamit"},
          {first_column_spec({"period", "omega"},
                             "first column of the files: wave period [s] or frequency omega [rad/s] "
                             "(limits: period -1 zero frequency, 0 infinite; omega 0 zero frequency, -1 infinite)")}),
      hydra::entry<WamitReader>(
          {.format = "wamit",
           .params = {
               positive("rho", "kg/m^3", "water density for the dimensions (0: the .out's, else 1025)"),
               positive("g", "m/s^2", "gravity for the dimensions and wavenumbers (0: the .out's, else 9.80665)"),
               positive("ULEN", "m", "WAMIT's length scale (0: the .out's, else 1)"),
               first_column_spec({"period", "omega", "wavenumber"},
                                 "first column: period [s], omega [rad/s] or finite-depth wavenumber k [rad/m] "
                                 "(HAMS)"),
               positive("depth", "m", "water depth for wavenumbers (0: the .out's, else infinite)")}})};
}

}  // namespace

HYDRA_PLUGIN({.name = "wamit",
              .version = "1.0.0",
              .summary = "WAMIT numeric output files (.1 .3 .3fk .3sc .4 .hst .7 .8 .9), written and read back (with "
                         ".out drift)"},
             entries())
