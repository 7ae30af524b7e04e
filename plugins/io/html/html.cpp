// Result writer: report.html, one self-contained page to open after a run:
// the run's metadata, hydrostatics, added mass and damping, excitation, RAOs,
// mean drift with every method overlaid and their differences, and with two
// Green functions their comparison. Plots are inline SVG (hydra/plot); the
// page has no scripts and no external resource, so that it shows the same
// offline, in any browser, years later. Markup is well-formed XML (XHTML
// syntax in an HTML5 document), so that the tests can parse it.
#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <map>
#include <numbers>
#include <tuple>

#include <fmt/format.h>

#include "hydra/dofs.hpp"
#include "hydra/error.hpp"
#include "hydra/io/result_io.hpp"
#include "hydra/io/text.hpp"
#include "hydra/plot/svg_plot.hpp"

namespace {

using hydra::plot::Plot;
using hydra::plot::Series;
using hydra::plot::xml_escape;

using hydra::kDofNames;
constexpr int kPlotWidth = 600, kPlotHeight = 360;
constexpr int kCouplings = 4;  // off-diagonal added mass and damping terms plotted per run
// Below this fraction of the largest value of its kind a dof is round-off
// (zero by symmetry) and not plotted, as in compare_drift.
constexpr double kRoundOff = 1e-6;

bool rotation(int dof) { return dof % 6 >= 3; }

// "heave", or "hull2 heave" with several bodies (dof = 6 body + d).
std::string dof_label(const hydra::RunResults& r, int dof) {
  const std::string name = kDofNames[dof % 6];
  return r.bodies.size() > 1 ? r.bodies[dof / 6].name + " " + name : name;
}

std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.6g}", v);
}

std::string coefficient_unit(int i, int j, bool damping) {
  static const char* mass[] = {"kg", "kg m", "kg m^2"};
  return std::string(mass[rotation(i) + rotation(j)]) + (damping ? "/s" : "");
}
std::string force_unit(int dof) { return rotation(dof) ? "N m/m" : "N/m"; }
std::string rao_unit(int dof) { return rotation(dof) ? "rad/m" : "m/m"; }
std::string drift_unit(int dof) { return rotation(dof) ? "N m/m^2" : "N/m^2"; }

// The SVG of a plot without its XML declaration: an element of the page.
std::string inline_svg(const Plot& p) {
  std::string svg = hydra::plot::render_svg(p, kPlotWidth, kPlotHeight);
  if (svg.rfind("<?xml", 0) == 0) svg.erase(0, svg.find("?>") + 2);
  return svg;
}

// ---- what is plotted -------------------------------------------------------------

// Up to `most` of `count` headings, spread evenly, first and last included.
std::vector<int> plotted_headings(int count, int most) {
  std::vector<int> out;
  if (count <= most) {
    for (int h = 0; h < count; ++h) out.push_back(h);
    return out;
  }
  for (int k = 0; k < most; ++k) {
    const int h = most == 1 ? 0 : static_cast<int>(std::lround(k * (count - 1.0) / (most - 1.0)));
    if (out.empty() || out.back() != h) out.push_back(h);
  }
  return out;
}

// The frequencies of each Green function, in the order run, without the
// limiting frequencies 0 and infinity (no place on a frequency axis).
using Sweeps = std::vector<std::pair<std::string, std::vector<const hydra::FrequencyResults*>>>;
Sweeps wave_frequencies(const hydra::RunResults& r) {
  Sweeps out;
  for (const auto& f : r.frequencies) {
    if (f.omega == 0.0 || !std::isfinite(f.omega)) continue;
    auto it = std::find_if(out.begin(), out.end(), [&](const auto& s) { return s.first == f.green; });
    if (it == out.end()) it = out.insert(out.end(), {f.green, {}});
    it->second.push_back(&f);
  }
  return out;
}

Series sweep_series(const std::string& label, const std::vector<const hydra::FrequencyResults*>& sweep,
                    const std::function<double(const hydra::FrequencyResults&)>& value) {
  Series s{label, {}, {}, Series::Style::line};
  for (const auto* f : sweep) {
    s.x.push_back(f->omega);
    s.y.push_back(value(*f));
  }
  return s;
}

double peak(const Plot& p) {
  double m = 0.0;
  for (const auto& s : p.series)
    for (double y : s.y)
      if (std::isfinite(y)) m = std::max(m, std::abs(y));
  return m;
}

// ---- the page ----------------------------------------------------------------------

class Page {
 public:
  void add(std::string_view html) { text_ += html; }
  void heading(int level, const std::string& id, const std::string& title) {
    text_ += fmt::format("<h{0} id=\"{1}\">{2}</h{0}>\n", level, id, xml_escape(title));
    if (level == 2) contents_.emplace_back(id, title);
  }
  void paragraph(const std::string& text) { text_ += "<p>" + xml_escape(text) + "</p>\n"; }
  void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
             const std::string& css_class = "") {
    text_ += css_class.empty() ? "<table>\n<tr>" : "<table class=\"" + css_class + "\">\n<tr>";
    for (const auto& h : header) text_ += "<th>" + xml_escape(h) + "</th>";
    text_ += "</tr>\n";
    for (const auto& row : rows) {
      text_ += "<tr>";
      for (const auto& c : row) text_ += "<td>" + xml_escape(c) + "</td>";
      text_ += "</tr>\n";
    }
    text_ += "</table>\n";
  }
  void plots(const std::vector<Plot>& plots) {
    if (plots.empty()) return;
    text_ += "<div class=\"plots\">\n";
    for (const auto& p : plots) text_ += "<figure class=\"plot\">" + inline_svg(p) + "</figure>\n";
    text_ += "</div>\n";
    plot_count_ += static_cast<int>(plots.size());
  }
  std::string document(const std::string& title) const;

 private:
  std::string text_;
  std::vector<std::pair<std::string, std::string>> contents_;
  int plot_count_ = 0;
};

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 1.5em; color: #222; max-width: 1300px; }
h1 { font-size: 1.6em; } h2 { border-bottom: 1px solid #999; margin-top: 1.6em; }
table { border-collapse: collapse; margin: 0.6em 0; }
th, td { border: 1px solid #bbb; padding: 2px 8px; text-align: right; }
th { background: #eee; } td:first-child, th:first-child { text-align: left; }
table.matrix td { font-family: monospace; }
.plots { display: flex; flex-wrap: wrap; gap: 8px; }
figure.plot { margin: 0; border: 1px solid #ddd; }
pre { background: #f6f6f6; padding: 0.6em; overflow-x: auto; }
nav li { display: inline; margin-right: 1em; }
)";

std::string Page::document(const std::string& title) const {
  std::string nav = "<nav><ul>";
  for (const auto& [id, t] : contents_) nav += fmt::format("<li><a href=\"#{}\">{}</a></li>", id, xml_escape(t));
  nav += "</ul></nav>\n";
  return fmt::format(
      "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n"
      "<meta charset=\"utf-8\"/>\n<title>{0}</title>\n<style>{1}</style>\n</head>\n<body>\n"
      "<h1>{0}</h1>\n<p class=\"summary\">{2} plots; SI units, per unit wave amplitude (drift: per unit amplitude "
      "squared), moments about each body's reference point, time dependence e^(i omega t), phases in degrees as "
      "the lead over the incident wave elevation at the origin (docs/results.md, docs/conventions.md).</p>\n"
      "{3}{4}</body>\n</html>\n",
      xml_escape(title), kStyle, plot_count_, nav, text_);
}

// ---- sections ------------------------------------------------------------------------

void metadata_section(Page& page, const hydra::RunResults& r) {
  const hydra::RunMetadata& m = r.metadata;
  page.heading(2, "run", "Run");
  const auto& e = r.environment;
  page.table({"", ""}, {{"name", r.name},
                        {"config file", m.config_file},
                        {"hydra version", m.hydra_version},
                        {"started", m.started},
                        {"host", m.host},
                        {"threads", std::to_string(m.threads)},
                        {"wall time [s]", fmt::format("{:.3f}", m.wall_seconds)},
                        {"rho [kg/m^3]", number(e.rho)},
                        {"g [m/s^2]", number(e.g)},
                        {"depth [m]", e.deep() ? "infinite" : number(e.depth)},
                        {"frequencies", std::to_string(r.frequencies.size())},
                        {"headings [deg]", fmt::format("{}", fmt::join(r.headings_deg, ", "))}});
  std::vector<std::vector<std::string>> plugins;
  for (const auto& p : m.plugins) plugins.push_back({p.role, p.name, p.kind, p.version});
  page.heading(3, "plugins", "Plugins");
  page.table({"role", "plugin", "kind", "version"}, plugins);
  std::vector<std::vector<std::string>> panels;
  for (const auto& b : m.panels) panels.push_back({b.body, std::to_string(b.hull), std::to_string(b.lid)});
  page.heading(3, "meshes", "Meshes");
  page.table({"body", "hull panels", "lid panels"}, panels);
  if (!m.config_text.empty() || !m.overrides.empty()) {
    page.add("<details><summary>config as given</summary>\n<pre>" + xml_escape(m.config_text) + "</pre>\n");
    for (const auto& o : m.overrides) page.paragraph("override (--set): " + o);
    page.add("</details>\n");
  }
}

// An incomplete run says so before anything else: which frequencies the
// plots and tables miss, and why (docs/errors.md, "Incomplete runs").
void incomplete_section(Page& page, const hydra::RunResults& r) {
  const hydra::RunMetadata& m = r.metadata;
  if (m.failures.empty() && m.interrupted_by == 0) return;
  page.heading(2, "incomplete", "Incomplete run");
  if (m.interrupted_by != 0)
    page.paragraph(
        fmt::format("The run was interrupted by {} before every frequency was solved: the report shows "
                    "the {} finished; {} solves the others.",
                    hydra::signal_name(m.interrupted_by), r.frequencies.size(), hydra::resume_command(m)));
  if (m.failures.empty()) return;
  page.paragraph(
      fmt::format("These frequencies failed and are missing from every table and plot; fix the cause, "
                  "then {} solves only them:",
                  hydra::resume_command(m)));
  std::vector<std::vector<std::string>> rows;
  for (const auto& f : m.failures) rows.push_back({f.green, number(f.omega), f.message});
  page.table({"green", "omega [rad/s]", "why"}, rows);
}

void timings_section(Page& page, const hydra::RunResults& r) {
  const auto& t = r.metadata.timings;
  if (t.empty()) return;
  page.heading(3, "timings", "Timings");
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> greens;
  for (const auto& x : t)
    if (std::find(greens.begin(), greens.end(), x.green) == greens.end()) greens.push_back(x.green);
  std::vector<Plot> plots;
  for (const auto& g : greens) {
    double assembly = 0, factorization = 0, solve = 0, rankine = 0;
    Series sa{g + " assembly", {}, {}, Series::Style::line}, sf{g + " factorization", {}, {}, Series::Style::dashed},
        ss{g + " solve", {}, {}, Series::Style::markers};
    int n = 0;
    for (const auto& x : t) {
      if (x.green != g) continue;
      ++n;
      assembly += x.assembly, factorization += x.factorization, solve += x.solve;
      for (auto [s, v] : {std::pair<Series*, double>{&sa, x.assembly}, {&sf, x.factorization}, {&ss, x.solve}})
        if (std::isfinite(x.omega) && x.omega > 0) s->x.push_back(x.omega), s->y.push_back(v);
    }
    for (const auto& [name, seconds] : r.metadata.rankine_assembly)
      if (name == g) rankine = seconds;
    rows.push_back({g, std::to_string(n), fmt::format("{:.3f}", rankine), fmt::format("{:.3f}", assembly),
                    fmt::format("{:.3f}", factorization), fmt::format("{:.3f}", solve)});
    plots.push_back(Plot{"Time per frequency, " + g, "omega [rad/s]", "time [s]", {sa, sf, ss}, false});
  }
  page.table({"green", "frequencies", "frequency-independent [s]", "assembly [s]", "factorization [s]", "solve [s]"},
             rows);
  page.paragraph("Sums over the frequencies (several may run at once: the sums can exceed the wall time).");
  page.plots(plots);
}

std::vector<std::vector<std::string>> matrix_rows(const hydra::Mat6& m) {
  std::vector<std::vector<std::string>> rows;
  for (int i = 0; i < 6; ++i) {
    rows.push_back({kDofNames[i]});
    for (int j = 0; j < 6; ++j) rows.back().push_back(fmt::format("{:.6g}", m(i, j)));
  }
  return rows;
}

void hydrostatics_section(Page& page, const hydra::RunResults& r) {
  page.heading(2, "hydrostatics", "Hydrostatics");
  const std::vector<std::string> dofs(std::begin(kDofNames), std::end(kDofNames));
  std::vector<std::string> header{""};
  header.insert(header.end(), dofs.begin(), dofs.end());
  for (const auto& b : r.bodies) {
    const hydra::Hydrostatics& h = b.hydrostatics;
    const auto point = [](const hydra::Vec3& v) {
      return fmt::format("({:.6g}, {:.6g}, {:.6g})", v.x(), v.y(), v.z());
    };
    page.heading(3, "hydrostatics-" + b.name, "Body " + b.name + (b.fixed ? " (fixed)" : ""));
    page.table({"quantity", "value"}, {{"volume [m^3]", number(h.volume)},
                                       {"volume estimates x, y, z [m^3]", point(h.volume_estimates)},
                                       {"waterplane area [m^2]", number(h.waterplane_area)},
                                       {"centre of buoyancy [m]", point(h.cob)},
                                       {"centre of flotation [m]", point(h.waterplane_centroid)},
                                       {"reference point [m]", point(h.reference_point)},
                                       {"mass [kg]", number(h.mass)}});
    page.paragraph("Restoring matrix C (hydrostatic + gravity, WAMIT convention) [N/m, N, N m]:");
    page.table(header, matrix_rows(h.restoring), "matrix");
    page.paragraph("Rigid-body mass matrix about the reference point [kg, kg m, kg m^2]:");
    page.table(header, matrix_rows(h.mass_matrix), "matrix");
  }
}

// ---- first order ---------------------------------------------------------------------

struct Context {
  const hydra::RunResults& r;
  Sweeps sweeps;
  std::vector<int> headings;  // indices plotted
  std::string label(const std::string& green, const std::string& rest) const {
    return sweeps.size() > 1 ? green + (rest.empty() ? "" : ", " + rest) : rest;
  }
  std::string beta(int h) const { return fmt::format("beta = {:g} deg", r.headings_deg[h]); }
};

Plot coefficient_plot(const Context& c, int i, int j, bool damping) {
  const std::string symbol = fmt::format("{}{}{}", damping ? "B" : "A", i + 1, j + 1);
  const std::string unit = coefficient_unit(i, j, damping);
  Plot p{fmt::format("{} {}, {}: {} [{}]", damping ? "Damping" : "Added mass", dof_label(c.r, i), dof_label(c.r, j),
                     symbol, unit),
         "omega [rad/s]",
         symbol + " [" + unit + "]",
         {},
         false};
  for (const auto& [green, sweep] : c.sweeps)
    p.series.push_back(sweep_series(c.label(green, symbol), sweep, [&](const hydra::FrequencyResults& f) {
      return damping ? f.damping(i, j) : f.added_mass(i, j);
    }));
  return p;
}

// The largest off-diagonal terms, relative to their diagonal ones, above round-off.
std::vector<std::pair<int, int>> largest_couplings(const Context& c, int dofs) {
  std::vector<double> diagonal(dofs, 0.0);
  std::vector<std::tuple<double, int, int>> ranked;
  for (int i = 0; i < dofs; ++i) diagonal[i] = std::max(peak(coefficient_plot(c, i, i, false)), 1e-300);
  for (int i = 0; i < dofs; ++i)
    for (int j = i + 1; j < dofs; ++j) {
      const double relative = peak(coefficient_plot(c, i, j, false)) / std::sqrt(diagonal[i] * diagonal[j]);
      if (relative > 1e-3) ranked.emplace_back(relative, i, j);
    }
  std::sort(ranked.rbegin(), ranked.rend());
  std::vector<std::pair<int, int>> out;
  for (std::size_t k = 0; k < ranked.size() && k < kCouplings; ++k)
    out.emplace_back(std::get<1>(ranked[k]), std::get<2>(ranked[k]));
  return out;
}

void coefficients_section(Page& page, const Context& c) {
  const int dofs = 6 * static_cast<int>(c.r.bodies.size());
  page.heading(2, "radiation", "Added mass and damping");
  page.paragraph(
      "Diagonal terms per dof, then the largest couplings (off-diagonal terms relative to "
      "sqrt(A_ii A_jj), above 1e-3). The limiting frequencies 0 and infinity are in added_mass.csv.");
  std::vector<Plot> plots;
  for (int i = 0; i < dofs; ++i) {
    plots.push_back(coefficient_plot(c, i, i, false));
    plots.push_back(coefficient_plot(c, i, i, true));
  }
  page.plots(plots);
  const auto couplings = largest_couplings(c, dofs);
  if (couplings.empty()) return;
  page.heading(3, "couplings", "Largest couplings");
  plots.clear();
  for (const auto& [i, j] : couplings) {
    plots.push_back(coefficient_plot(c, i, j, false));
    plots.push_back(coefficient_plot(c, i, j, true));
  }
  page.plots(plots);
}

using Vector = Eigen::MatrixXcd hydra::FrequencyResults::*;

Plot headed_plot(const Context& c, Vector quantity, int dof, bool phase, const std::string& title,
                 const std::string& y_label) {
  Plot p{title, "omega [rad/s]", y_label, {}, false};
  for (const auto& [green, sweep] : c.sweeps)
    for (int h : c.headings)
      p.series.push_back(sweep_series(c.label(green, c.beta(h)), sweep, [&](const hydra::FrequencyResults& f) {
        const std::complex<double> z = (f.*quantity)(dof, h);
        return phase ? std::arg(z) * 180.0 / std::numbers::pi : std::abs(z);
      }));
  return p;
}

// Which dofs to plot: those above round-off among the body's forces or moments.
std::vector<int> live_dofs(const std::vector<double>& peaks) {
  std::vector<int> out;
  for (std::size_t i = 0; i < peaks.size(); ++i) {
    const std::size_t kind = 3 * (i / 3);  // the same body's forces or moments
    const double largest = std::max({peaks[kind], peaks[kind + 1], peaks[kind + 2]});
    if (peaks[i] > kRoundOff * largest) out.push_back(static_cast<int>(i));
  }
  return out;
}

std::string left_out(const Context& c, const std::vector<int>& live, int dofs) {
  std::vector<std::string> names;
  for (int i = 0; i < dofs; ++i)
    if (std::find(live.begin(), live.end(), i) == live.end()) names.push_back(dof_label(c.r, i));
  return names.empty() ? "" : fmt::format(" Not plotted (zero at the headings plotted): {}.", fmt::join(names, ", "));
}

std::string headings_note(const Context& c) {
  std::vector<std::string> shown;
  for (int h : c.headings) shown.push_back(fmt::format("{:g}", c.r.headings_deg[h]));
  if (c.headings.size() == c.r.headings_deg.size()) return fmt::format("Headings: {} deg.", fmt::join(shown, ", "));
  return fmt::format(
      "Headings plotted: {} deg ({} of {}: parameter `headings` of the html writer; every heading "
      "is in the csv files).",
      fmt::join(shown, ", "), shown.size(), c.r.headings_deg.size());
}

void excitation_section(Page& page, const Context& c) {
  const int dofs = 6 * static_cast<int>(c.r.bodies.size());
  page.heading(2, "excitation", "Excitation");
  std::vector<Plot> moduli, phases;
  std::vector<double> peaks;
  for (int i = 0; i < dofs; ++i) {
    const std::string symbol = fmt::format("|X{}|", i + 1), unit = force_unit(i);
    moduli.push_back(headed_plot(c, &hydra::FrequencyResults::excitation, i, false,
                                 fmt::format("Excitation {}: {} [{}]", dof_label(c.r, i), symbol, unit),
                                 symbol + " [" + unit + "]"));
    phases.push_back(headed_plot(c, &hydra::FrequencyResults::excitation, i, true,
                                 fmt::format("Excitation {}: phase of X{} [deg]", dof_label(c.r, i), i + 1),
                                 fmt::format("phase X{} [deg]", i + 1)));
    peaks.push_back(peak(moduli.back()));
  }
  const auto live = live_dofs(peaks);
  page.paragraph("Froude-Krylov + diffraction, modulus and phase. " + headings_note(c) + left_out(c, live, dofs));
  std::vector<Plot> plots;
  for (int i : live) plots.push_back(moduli[i]), plots.push_back(phases[i]);
  page.plots(plots);
}

void rao_section(Page& page, const Context& c) {
  const int dofs = 6 * static_cast<int>(c.r.bodies.size());
  page.heading(2, "rao", "Motions (RAO)");
  std::vector<Plot> moduli;
  std::vector<double> peaks;
  for (int i = 0; i < dofs; ++i) {
    const std::string symbol = fmt::format("|RAO{}|", i + 1), unit = rao_unit(i);
    moduli.push_back(headed_plot(c, &hydra::FrequencyResults::rao, i, false,
                                 fmt::format("RAO {}: {} [{}]", dof_label(c.r, i), symbol, unit),
                                 symbol + " [" + unit + "]"));
    peaks.push_back(peak(moduli.back()));
  }
  const auto live = live_dofs(peaks);
  page.paragraph("Modulus (phases in rao.csv). " + headings_note(c) + left_out(c, live, dofs));
  std::vector<Plot> plots;
  for (int i : live) plots.push_back(moduli[i]);
  page.plots(plots);
}

// ---- drift ---------------------------------------------------------------------------

// Totals per (green, dof, heading) and method: omega -> value.
struct DriftCurves {
  std::vector<std::string> greens, methods;  // in the order of the results
  std::map<std::tuple<std::string, int, double>, std::map<std::string, std::map<double, double>>> curves;
};

DriftCurves drift_curves(const hydra::RunResults& r) {
  DriftCurves d;
  for (const auto& x : r.drift) {
    if (x.term != "total" || x.omega == 0.0 || !std::isfinite(x.omega)) continue;
    if (std::find(d.greens.begin(), d.greens.end(), x.green) == d.greens.end()) d.greens.push_back(x.green);
    if (std::find(d.methods.begin(), d.methods.end(), x.method) == d.methods.end()) d.methods.push_back(x.method);
    d.curves[{x.green, 6 * x.body + x.dof, x.heading_deg}][x.method][x.omega] = x.value;
  }
  return d;
}

Series curve_series(const std::string& label, const std::map<double, double>& curve, Series::Style style) {
  Series s{label, {}, {}, style};
  for (const auto& [omega, value] : curve) s.x.push_back(omega), s.y.push_back(value);
  return s;
}

// Method a minus method b where both have a value.
std::map<double, double> difference(const std::map<double, double>& a, const std::map<double, double>& b) {
  std::map<double, double> out;
  for (const auto& [omega, value] : a)
    if (const auto it = b.find(omega); it != b.end()) out[omega] = value - it->second;
  return out;
}

// The methods overlaid, and every pair's difference, at one green, dof and heading.
std::vector<Plot> drift_plots(const Context& c, const std::string& green, int dof, double heading,
                              const std::map<std::string, std::map<double, double>>& by_method,
                              const std::vector<std::string>& methods) {
  const std::string unit = drift_unit(dof), symbol = fmt::format("F{}", dof + 1);
  const std::string where =
      fmt::format("{}{}, beta = {:g} deg", c.sweeps.size() > 1 ? green + ", " : "", dof_label(c.r, dof), heading);
  Plot values{fmt::format("Mean drift {}: {} [{}]", where, symbol, unit),
              "omega [rad/s]",
              symbol + " [" + unit + "]",
              {},
              false};
  Plot differences{fmt::format("Drift differences {}: {} [{}]", where, symbol, unit),
                   "omega [rad/s]",
                   "difference " + symbol + " [" + unit + "]",
                   {},
                   false};
  std::vector<std::string> present;
  for (const auto& m : methods)
    if (by_method.count(m)) present.push_back(m);
  for (std::size_t a = 0; a < present.size(); ++a) {
    values.series.push_back(curve_series(present[a], by_method.at(present[a]), Series::Style::line));
    for (std::size_t b = a + 1; b < present.size(); ++b)
      differences.series.push_back(curve_series(present[a] + " - " + present[b],
                                                difference(by_method.at(present[a]), by_method.at(present[b])),
                                                Series::Style::line));
  }
  if (differences.series.empty()) return {values};
  return {values, differences};
}

std::vector<std::vector<std::string>> drift_comparison_rows(const hydra::RunResults& r) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& x : hydra::compare_drift(r))
    rows.push_back({x.green, dof_label(r, 6 * x.body + x.dof), x.method_a, x.method_b,
                    fmt::format("{:.4g} {}", x.max_absolute, drift_unit(x.dof)),
                    fmt::format("{:.2f}", 100.0 * x.max_relative)});
  return rows;
}

void drift_section(Page& page, const Context& c) {
  const DriftCurves d = drift_curves(c.r);
  if (d.curves.empty()) return;
  page.heading(2, "drift", "Mean drift");
  page.paragraph(
      fmt::format("Every method overlaid ({}), then the differences of each pair, per dof and heading. {} "
                  "Dofs below {:g} of the body's largest drift force (or moment) are zero by symmetry and "
                  "not plotted.",
                  fmt::join(d.methods, ", "), headings_note(c), kRoundOff));
  page.heading(3, "drift-comparison", "Largest differences between methods (drift_comparison.csv)");
  page.table({"green", "dof", "method a", "method b", "max |a - b|", "% of the peak"}, drift_comparison_rows(c.r));
  const int dofs = 6 * static_cast<int>(c.r.bodies.size());
  for (const auto& green : d.greens) {
    std::vector<double> peaks(dofs, 0.0);
    for (const auto& [key, by_method] : d.curves)
      if (std::get<0>(key) == green)
        for (const auto& [m, curve] : by_method)
          for (const auto& [omega, v] : curve) peaks[std::get<1>(key)] = std::max(peaks[std::get<1>(key)], std::abs(v));
    std::vector<Plot> plots;
    for (int dof : live_dofs(peaks))
      for (int h : c.headings) {
        const auto it = d.curves.find({green, dof, c.r.headings_deg[h]});
        if (it == d.curves.end()) continue;
        for (auto& p : drift_plots(c, green, dof, c.r.headings_deg[h], it->second, d.methods))
          plots.push_back(std::move(p));
      }
    page.plots(plots);
  }
}

void green_comparison_section(Page& page, const hydra::RunResults& r) {
  const auto rows = hydra::compare_greens(r);
  if (rows.empty()) return;
  page.heading(2, "greens", "Green functions compared (green_comparison.csv)");
  page.paragraph(
      "Largest difference over frequency (and heading) between Green functions, relative to the largest "
      "magnitude either reaches; the plots above overlay them.");
  std::vector<std::vector<std::string>> table;
  for (const auto& x : rows)
    table.push_back({x.quantity, dof_label(r, 6 * x.body + x.dof), x.green_a, x.green_b,
                     fmt::format("{:.4g}", x.max_absolute), fmt::format("{:.3f}", 100.0 * x.max_relative)});
  page.table({"quantity", "dof", "green a", "green b", "max |a - b| [SI]", "% of the peak"}, table);
}

std::string report(const hydra::RunResults& r, int most_headings) {
  Page page;
  incomplete_section(page, r);
  metadata_section(page, r);
  timings_section(page, r);
  hydrostatics_section(page, r);
  Context c{r, wave_frequencies(r), plotted_headings(static_cast<int>(r.headings_deg.size()), most_headings)};
  if (!c.sweeps.empty()) {
    coefficients_section(page, c);
    excitation_section(page, c);
    rao_section(page, c);
    drift_section(page, c);
    green_comparison_section(page, r);
  }
  return page.document("HydRA report: " + r.name);
}

class HtmlWriter final : public hydra::ResultWriter {
 public:
  explicit HtmlWriter(const hydra::ParamSet& params)
      : headings_(static_cast<int>(params.has("headings") ? params.integer("headings") : 4)) {}
  void write(const hydra::RunResults& results, const std::filesystem::path& directory) const override {
    const auto file = directory / "report.html";
    hydra::text::write_file(file, report(results, headings_), "report");
  }

 private:
  int headings_;
};

hydra::ParamSpec headings_param() {
  hydra::ParamSpec headings;
  headings.name = "headings";
  headings.type = hydra::ParamType::integer;
  headings.default_value = 4LL;
  headings.min = 1;
  headings.doc = "most headings plotted, spread evenly over the run's (first and last included); all if fewer";
  return headings;
}

}  // namespace

HYDRA_PLUGIN({.name = "html",
              .version = "1.0.0",
              .summary = "report.html: one self-contained page (inline SVG, no scripts or network) of the run's "
                         "metadata, hydrostatics, added mass, damping, excitation, RAOs and drift"},
             hydra::entry<HtmlWriter>({.format = "html"}, {headings_param()}))
