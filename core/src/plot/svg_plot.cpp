#include "hydra/plot/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "hydra/error.hpp"
#include "hydra/io/text.hpp"

namespace hydra::plot {

namespace {

// Okabe & Ito's palette (distinct under the common colour-vision
// deficiencies), yellow last: it is faint on white.
constexpr const char* kPalette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                    "#E69F00", "#56B4E9", "#000000", "#F0E442"};
constexpr double kCharWidth = 7.0;  // of the 12 px sans-serif, roughly: sizes margins and the legend
constexpr double kTitleLine = 18.0;

const char* colour(std::size_t k) { return kPalette[k % std::size(kPalette)]; }

// One axis: data value -> pixel, and its ticks.
struct Axis {
  double lo = 0.0, hi = 1.0;  // the value range drawn (log10 of it on a log axis)
  bool log = false;
  std::vector<double> ticks;  // values (not logs)

  double fraction(double v) const { return ((log ? std::log10(v) : v) - lo) / (hi - lo); }
};

bool usable(double x, double y, bool log_x) { return std::isfinite(x) && std::isfinite(y) && (!log_x || x > 0.0); }

// lo == hi (one point, or constant data), or a range of round-off about a
// value (|polar(1, x)| over x: 1 +- 1e-16): a range around it, so it is
// drawn in the middle rather than dividing by zero, or stepping ticks of
// 1e-13 over a value of 1e3 (which never reaches the end in doubles).
void pad(double& lo, double& hi) {
  if (hi - lo > 1e-9 * std::max(std::abs(lo), std::abs(hi))) return;
  const double mid = 0.5 * (lo + hi);
  const double d = mid == 0.0 ? 1.0 : 0.1 * std::abs(mid);
  lo = mid - d;
  hi = mid + d;
}

Axis linear_axis(double lo, double hi) {
  Axis a;
  a.ticks = nice_ticks(lo, hi);
  a.lo = std::min(lo, a.ticks.front());
  a.hi = std::max(hi, a.ticks.back());
  return a;
}

// Whole decades around the data; with three decades or fewer, 2 and 5 of
// each too, so that a narrow range still has a few labels.
Axis log_axis(double lo, double hi) {
  Axis a;
  a.log = true;
  const int e0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
  int e1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
  if (e1 <= e0) e1 = e0 + 1;
  a.lo = e0;
  a.hi = e1;
  for (int e = e0; e <= e1; ++e)
    for (double m : {1.0, 2.0, 5.0})
      if (m == 1.0 || (e1 - e0 <= 3 && e < e1)) a.ticks.push_back(m * std::pow(10.0, e));
  return a;
}

struct Frame {
  double left, right, top, bottom;  // pixels of the plot area
  double x(const Axis& a, double v) const { return left + a.fraction(v) * (right - left); }
  double y(const Axis& a, double v) const { return bottom - a.fraction(v) * (bottom - top); }
};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size() && !text.empty()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

void draw_axes(std::string& svg, const Plot& p, const Frame& f, const Axis& ax, const Axis& ay, int width) {
  svg += "<g class=\"grid\" stroke=\"#dddddd\" stroke-width=\"1\">\n";
  for (double t : ax.ticks)
    svg += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\"/>\n", f.x(ax, t), f.top,
                       f.bottom);
  for (double t : ay.ticks)
    svg += fmt::format("<line x1=\"{1:.2f}\" y1=\"{0:.2f}\" x2=\"{2:.2f}\" y2=\"{0:.2f}\"/>\n", f.y(ay, t), f.left,
                       f.right);
  svg += "</g>\n";
  svg += fmt::format(
      "<rect class=\"frame\" x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"none\" "
      "stroke=\"#000000\"/>\n",
      f.left, f.top, f.right - f.left, f.bottom - f.top);
  svg += "<g class=\"x-ticks\" text-anchor=\"middle\">\n";
  for (double t : ax.ticks)
    svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\">{}</text>\n", f.x(ax, t), f.bottom + 16, tick_label(t));
  svg += "</g>\n<g class=\"y-ticks\" text-anchor=\"end\">\n";
  for (double t : ay.ticks)
    svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\">{}</text>\n", f.left - 6, f.y(ay, t) + 4, tick_label(t));
  svg += "</g>\n";
  svg += fmt::format("<text class=\"x-label\" x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\">{}</text>\n",
                     0.5 * (f.left + f.right), f.bottom + 36, xml_escape(p.x_label));
  svg += fmt::format(
      "<text class=\"y-label\" transform=\"translate(16 {:.2f}) rotate(-90)\" "
      "text-anchor=\"middle\">{}</text>\n",
      0.5 * (f.top + f.bottom), xml_escape(p.y_label));
  const auto title = lines_of(p.title);
  for (std::size_t k = 0; k < title.size(); ++k)
    svg += fmt::format(
        "<text class=\"title\" x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\" font-size=\"{}\">{}</text>\n",
        0.5 * width, 18 + kTitleLine * static_cast<double>(k), k == 0 ? 14 : 12, xml_escape(title[k]));
}

// A line: one sub-path per run of usable points. A run of one point is a
// zero-length segment, which the round caps draw as a dot.
void draw_line(std::string& svg, const Series& s, std::size_t k, const Frame& f, const Axis& ax, const Axis& ay,
               bool log_x) {
  std::string d;
  std::size_t run = 0;
  std::string first;
  auto end_run = [&] {
    if (run == 1) d += "L" + first;
    run = 0;
  };
  for (std::size_t n = 0; n < std::min(s.x.size(), s.y.size()); ++n) {
    if (!usable(s.x[n], s.y[n], log_x)) {
      end_run();
      continue;
    }
    const std::string point = fmt::format("{:.2f} {:.2f} ", f.x(ax, s.x[n]), f.y(ay, s.y[n]));
    if (run == 0) first = point;
    d += (run == 0 ? "M" : "L") + point;
    ++run;
  }
  end_run();
  if (d.empty()) return;
  d.pop_back();
  svg += fmt::format(
      "<path class=\"series\" d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.8\" "
      "stroke-linejoin=\"round\" stroke-linecap=\"round\"{}/>\n",
      d, colour(k), s.style == Series::Style::dashed ? " stroke-dasharray=\"6 4\"" : "");
}

// Hollow circles: a solid line of another series stays visible through them.
void draw_markers(std::string& svg, const Series& s, std::size_t k, const Frame& f, const Axis& ax, const Axis& ay,
                  bool log_x) {
  svg += fmt::format("<g class=\"series\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\">\n", colour(k));
  for (std::size_t n = 0; n < std::min(s.x.size(), s.y.size()); ++n)
    if (usable(s.x[n], s.y[n], log_x))
      svg += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3\"/>\n", f.x(ax, s.x[n]), f.y(ay, s.y[n]));
  svg += "</g>\n";
}

void draw_legend(std::string& svg, const Plot& p, const Frame& f) {
  if (p.series.empty()) return;
  std::size_t chars = 0;
  for (const auto& s : p.series) chars = std::max(chars, s.label.size());
  const double w = 40 + kCharWidth * static_cast<double>(chars), h = 8 + 18 * static_cast<double>(p.series.size());
  const double x = f.right - 8 - w, y = f.top + 8;
  svg += fmt::format(
      "<g class=\"legend\">\n<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" "
      "fill=\"#ffffff\" fill-opacity=\"0.85\" stroke=\"#999999\"/>\n",
      x, y, w, h);
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const Series& s = p.series[k];
    const double yk = y + 13 + 18 * static_cast<double>(k);
    if (s.style == Series::Style::markers)
      svg += fmt::format(
          "<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"/>\n", x + 18,
          yk, colour(k));
    else
      svg += fmt::format(
          "<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"{}\" "
          "stroke-width=\"1.8\"{}/>\n",
          x + 6, yk, x + 30, yk, colour(k), s.style == Series::Style::dashed ? " stroke-dasharray=\"6 4\"" : "");
    svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\">{}</text>\n", x + 36, yk + 4, xml_escape(s.label));
  }
  svg += "</g>\n";
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  pad(lo, hi);
  const double raw = (hi - lo) / std::max(target, 1);
  const int e = static_cast<int>(std::floor(std::log10(raw)));
  int m = 10;
  for (int candidate : {1, 2, 5})
    if (candidate * std::pow(10.0, e) >= raw) {
      m = candidate;
      break;
    }
  // k m 10^e computed as k m / 10^-e for negative e: 3 x 0.1 is then the
  // double nearest 0.3 (and its label "0.3"), not 0.30000000000000004.
  const double scale = std::pow(10.0, std::abs(e));
  auto tick = [&](double k) { return e >= 0 ? k * m * scale : k * m / scale; };
  const double step = tick(1.0);
  const double k0 = std::floor(lo / step + 1e-9), k1 = std::ceil(hi / step - 1e-9);
  std::vector<double> out;
  for (double k = k0; k <= k1; k += 1.0) out.push_back(tick(k) == 0.0 ? 0.0 : tick(k));  // no "-0"
  return out;
}

std::string tick_label(double value) { return fmt::format("{:g}", value); }

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // Control characters other than tab and newlines are not allowed in XML 1.0 at all.
        out += (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') ? ' ' : c;
    }
  }
  return out;
}

std::string render_svg(const Plot& p, int width, int height) {
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  for (const auto& s : p.series)
    for (std::size_t n = 0; n < std::min(s.x.size(), s.y.size()); ++n)
      if (usable(s.x[n], s.y[n], p.log_x)) {
        xlo = std::min(xlo, s.x[n]);
        xhi = std::max(xhi, s.x[n]);
        ylo = std::min(ylo, s.y[n]);
        yhi = std::max(yhi, s.y[n]);
      }
  if (xlo > xhi) {  // nothing to draw: empty axes of a unit range
    xlo = p.log_x ? 1.0 : 0.0;
    xhi = p.log_x ? 10.0 : 1.0;
    ylo = 0.0;
    yhi = 1.0;
  }
  pad(xlo, xhi);
  if (p.log_x && xlo <= 0.0) xlo = xhi / 10.0;  // padding a positive range went below 0
  pad(ylo, yhi);
  const Axis ax = p.log_x ? log_axis(xlo, xhi) : linear_axis(xlo, xhi), ay = linear_axis(ylo, yhi);

  std::size_t label_chars = 0;
  for (double t : ay.ticks) label_chars = std::max(label_chars, tick_label(t).size());
  const double title_lines = static_cast<double>(lines_of(p.title).size());
  const Frame f{30 + kCharWidth * static_cast<double>(label_chars), width - 16.0,
                title_lines > 0 ? 14 + kTitleLine * title_lines : 16.0, height - 46.0};

  std::string svg = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n"
      "<rect width=\"{0}\" height=\"{1}\" fill=\"#ffffff\"/>\n",
      width, height);
  draw_axes(svg, p, f, ax, ay, width);
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    if (p.series[k].style == Series::Style::markers)
      draw_markers(svg, p.series[k], k, f, ax, ay, p.log_x);
    else
      draw_line(svg, p.series[k], k, f, ax, ay, p.log_x);
  }
  draw_legend(svg, p, f);
  return svg + "</svg>\n";
}

void write_svg(const Plot& plot, const std::filesystem::path& file, int width, int height) {
  text::write_file(file, render_svg(plot, width, height), "plot");
}

}  // namespace hydra::plot
