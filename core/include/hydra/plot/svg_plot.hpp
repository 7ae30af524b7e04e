#pragma once
// Line plots as standalone SVG 1.1 text, with no dependency: `hydra compare
// --plots` (docs/results.md), and whatever report embeds them later. No
// scripts, no external fonts or resources: a file that any browser or
// document viewer shows as it is.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hydra::plot {

struct Series {
  enum class Style { line, dashed, markers };
  std::string label;         // in the legend
  std::vector<double> x, y;  // same length; a non-finite point (or x <= 0 on a log axis) breaks a line
  Style style = Style::line;
};

struct Plot {
  std::string title;  // one line per '\n'
  std::string x_label, y_label;
  std::vector<Series> series;  // coloured in order from a colour-blind-safe palette
  bool log_x = false;
};

// The plot as an SVG document: axes spanning the data (padded when it is one
// value), "nice" ticks (1, 2, 5 x 10^n) with grid lines, axis labels, the
// title above, a legend in the top right corner of the plot area. A line or
// dashed series is one <path> (a sub-path per unbroken run of points), a
// marker series one <g> of <circle>s.
std::string render_svg(const Plot& plot, int width = 640, int height = 400);

// render_svg into a file; Error naming the file when it cannot be written.
void write_svg(const Plot& plot, const std::filesystem::path& file, int width = 640, int height = 400);

// Ticks of a linear axis: multiples of a step 1, 2 or 5 x 10^n, about
// `target` of them, the first <= lo and the last >= hi (so they span the
// data). lo == hi (or equal to round-off, 1e-9 relative) is padded first.
std::vector<double> nice_ticks(double lo, double hi, int target = 5);

// A tick value in the short format of every label: "%g" (0.5, 150000, 1e+06).
std::string tick_label(double value);

// Text for XML character data and attribute values (& < > " ').
std::string xml_escape(std::string_view text);

}  // namespace hydra::plot
