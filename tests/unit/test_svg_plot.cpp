// The SVG plot writer: a well-formed standalone document whose curves have
// the points given, inside the plot area, on nice ticks spanning the data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "hydra/error.hpp"
#include "hydra/plot/svg_plot.hpp"
#include "hydra/testing/scratch.hpp"
#include "xml_check.hpp"

using hydra::testing::scratch_directory;

using namespace hydra::plot;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using Point = std::pair<double, double>;

// The sub-paths of a path's d ("M x y L x y ... M ..."), as the writer writes them.
std::vector<std::vector<Point>> subpaths(const std::string& d) {
  std::vector<std::vector<Point>> out;
  std::istringstream in(d);
  char command;
  double x, y;
  while (in >> command >> x >> y) {
    EXPECT_TRUE(command == 'M' || command == 'L') << command;
    if (command == 'M' || out.empty()) out.emplace_back();
    out.back().emplace_back(x, y);
  }
  EXPECT_TRUE(in.eof()) << d;
  return out;
}

std::size_t count_points(const std::vector<std::vector<Point>>& paths) {
  std::size_t n = 0;
  for (const auto& p : paths) n += p.size();
  return n;
}

std::vector<const XmlElement*> series_of(const XmlElement& svg) {
  std::vector<const XmlElement*> out;
  for (const auto* tag : {"path", "g"})
    for (const auto* e : svg.all(tag))
      if (e->attribute("class") == "series") out.push_back(e);
  return out;
}

struct Area {
  double left, top, right, bottom;
  bool contains(Point p) const {
    const double eps = 1e-6;
    return p.first >= left - eps && p.first <= right + eps && p.second >= top - eps && p.second <= bottom + eps;
  }
};

Area plot_area(const XmlElement& svg) {
  for (const auto* r : svg.all("rect"))
    if (r->attribute("class") == "frame") {
      const double x = std::stod(r->attribute("x")), y = std::stod(r->attribute("y"));
      return {x, y, x + std::stod(r->attribute("width")), y + std::stod(r->attribute("height"))};
    }
  ADD_FAILURE() << "no frame";
  return {};
}

// The tick values of one axis group ("x-ticks", "y-ticks"), from their labels.
std::vector<double> tick_values(const XmlElement& svg, const std::string& group) {
  std::vector<double> out;
  for (const auto* g : svg.all("g"))
    if (g->attribute("class") == group)
      for (const auto* t : g->all("text")) out.push_back(std::stod(t->text));
  return out;
}

// step = m 10^n with m in {1, 2, 5}, every tick a multiple of it.
void expect_nice(const std::vector<double>& ticks) {
  ASSERT_GE(ticks.size(), 2u);
  const double step = ticks[1] - ticks[0];
  ASSERT_GT(step, 0.0);
  const double m = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  EXPECT_TRUE(std::abs(m - 1) < 1e-6 || std::abs(m - 2) < 1e-6 || std::abs(m - 5) < 1e-6) << "step " << step;
  for (std::size_t k = 0; k < ticks.size(); ++k) {
    EXPECT_NEAR(ticks[k] / step, std::round(ticks[k] / step), 1e-6) << ticks[k];
    if (k > 0) {
      EXPECT_NEAR(ticks[k] - ticks[k - 1], step, 1e-6 * step);
    }
  }
}

XmlElement parsed(const std::string& svg) {
  try {
    return parse_xml(svg);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not well formed: " << e.what() << "\n" << svg;
    return {};
  }
}

Plot three_series() {
  Plot p{"omega sweep", "omega [rad/s]", "A33 [kg]", {}, false};
  p.series.push_back({"result", {0.5, 1.0, 1.5, 2.0, 2.5}, {1e6, 1.2e6, 1.5e6, 1.3e6, 1.1e6}, Series::Style::line});
  p.series.push_back({"other", {0.5, 1.0, 2.0, 3.0}, {0.9e6, 1.1e6, 1.2e6, 1.0e6}, Series::Style::dashed});
  p.series.push_back(
      {"reference", {0.4, 0.8, 1.2, 1.6, 2.0, 2.4}, {1e6, 1.1e6, 1.4e6, 1.4e6, 1.2e6, 1.1e6}, Series::Style::markers});
  return p;
}

}  // namespace

TEST(SvgPlot, StandaloneDocumentWithOneElementPerSeries) {
  const std::string text = render_svg(three_series(), 640, 400);
  const XmlElement svg = parsed(text);
  EXPECT_EQ(svg.name, "svg");
  EXPECT_EQ(svg.attribute("xmlns"), "http://www.w3.org/2000/svg");
  EXPECT_EQ(svg.attribute("version"), "1.1");
  EXPECT_EQ(svg.attribute("viewBox"), "0 0 640 400");
  // Nothing run or fetched: no script, no links, no external fonts or images.
  for (const char* banned : {"<script", "href", "url(", "@import", "<image", "<foreignObject"})
    EXPECT_EQ(text.find(banned), std::string::npos) << banned;

  const auto series = series_of(svg);
  ASSERT_EQ(series.size(), 3u);
  EXPECT_EQ(series[0]->name, "path");
  EXPECT_EQ(count_points(subpaths(series[0]->attribute("d"))), 5u);
  EXPECT_EQ(series[0]->attribute("stroke-dasharray"), "");
  EXPECT_EQ(series[1]->name, "path");
  EXPECT_EQ(count_points(subpaths(series[1]->attribute("d"))), 4u);
  EXPECT_NE(series[1]->attribute("stroke-dasharray"), "");
  EXPECT_EQ(series[2]->name, "g");
  EXPECT_EQ(series[2]->all("circle").size(), 6u);
  const std::set<std::string> colours = {series[0]->attribute("stroke"), series[1]->attribute("stroke"),
                                         series[2]->attribute("stroke")};
  EXPECT_EQ(colours.size(), 3u);

  // Title, axis labels and a legend entry per series.
  std::set<std::string> texts;
  for (const auto* t : svg.all("text")) texts.insert(t->text);
  for (const char* t : {"omega sweep", "omega [rad/s]", "A33 [kg]", "result", "other", "reference"})
    EXPECT_TRUE(texts.count(t)) << t;

  // An independent parser where there is one.
  if (std::system("command -v xmllint >/dev/null 2>&1") == 0) {
    const auto file = scratch_directory("hydra_test_svg") / "three.svg";
    write_svg(three_series(), file);
    EXPECT_EQ(std::system(("xmllint --noout '" + file.string() + "'").c_str()), 0);
  }
}

TEST(SvgPlot, PointsLieInsideThePlotArea) {
  const XmlElement svg = parsed(render_svg(three_series()));
  const Area area = plot_area(svg);
  EXPECT_GT(area.right - area.left, 400.0);
  EXPECT_GT(area.bottom - area.top, 200.0);
  const auto series = series_of(svg);
  ASSERT_EQ(series.size(), 3u);
  for (int k = 0; k < 2; ++k)
    for (const auto& path : subpaths(series[k]->attribute("d")))
      for (const Point& p : path) EXPECT_TRUE(area.contains(p)) << p.first << " " << p.second;
  for (const auto* c : series[2]->all("circle"))
    EXPECT_TRUE(area.contains({std::stod(c->attribute("cx")), std::stod(c->attribute("cy"))}));
  // Larger values higher up: y grows downwards in SVG.
  const auto line = subpaths(series[0]->attribute("d")).front();
  EXPECT_LT(line[2].second, line[0].second);
  EXPECT_LT(line[0].first, line[1].first);
}

TEST(SvgPlot, TicksAreNiceAndSpanTheData) {
  const XmlElement svg = parsed(render_svg(three_series()));
  const auto x = tick_values(svg, "x-ticks"), y = tick_values(svg, "y-ticks");
  expect_nice(x);
  expect_nice(y);
  EXPECT_LE(x.front(), 0.4);
  EXPECT_GE(x.back(), 3.0);
  EXPECT_LE(y.front(), 0.9e6);
  EXPECT_GE(y.back(), 1.5e6);

  for (const auto& [lo, hi] : std::vector<Point>{{0, 1},
                                                 {-3.7, 12.2},
                                                 {1e5, 3e6},
                                                 {0.0012, 0.0013},
                                                 {-2e-7, 5e-8},
                                                 {5, 5},
                                                 {-2, -2},
                                                 {0, 0},
                                                 {0.1, 0.7},
                                                 {2000.0 - 4.5e-13, 2000.0}}) {  // round-off: padded like 5, 5
    SCOPED_TRACE(std::to_string(lo) + " " + std::to_string(hi));
    const auto t = nice_ticks(lo, hi);
    expect_nice(t);
    EXPECT_GE(t.size(), 3u);
    EXPECT_LE(t.size(), 12u);
    EXPECT_LE(t.front(), lo + 1e-9 * std::abs(t[1] - t[0]));
    EXPECT_GE(t.back(), hi - 1e-9 * std::abs(t[1] - t[0]));
    if (hi - lo < 1e-9 * std::abs(hi)) {
      EXPECT_LT(t.front(), lo);  // padded: the value is not on the frame
    }
  }
  // Short labels in one format: no 0.30000000000000004, no "-0".
  std::vector<std::string> labels;
  for (double t : nice_ticks(0.1, 0.7, 6)) labels.push_back(tick_label(t));
  EXPECT_EQ(labels, (std::vector<std::string>{"0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7"}));
  for (double t : nice_ticks(-1, 1)) EXPECT_NE(tick_label(t), "-0");
  EXPECT_EQ(tick_label(0.5), "0.5");
  EXPECT_EQ(tick_label(1e6), "1e+06");
  EXPECT_EQ(tick_label(150000), "150000");
}

TEST(SvgPlot, NonFinitePointsBreakTheLine) {
  Plot p{"", "x", "y", {}, false};
  const double inf = std::numeric_limits<double>::infinity();
  p.series.push_back({"broken", {1, 2, 3, 4, 5, 6, 7}, {1, 2, kNaN, 4, 5, inf, 7}, Series::Style::line});
  p.series.push_back({"dots", {1, kNaN, 3}, {1, 1, 2}, Series::Style::markers});
  const XmlElement svg = parsed(render_svg(p));
  const auto series = series_of(svg);
  ASSERT_EQ(series.size(), 2u);
  const auto paths = subpaths(series[0]->attribute("d"));
  ASSERT_EQ(paths.size(), 3u);
  EXPECT_EQ(paths[0].size(), 2u);
  EXPECT_EQ(paths[1].size(), 2u);
  // A lone point: a zero-length segment (drawn as a dot by the round caps).
  ASSERT_EQ(paths[2].size(), 2u);
  EXPECT_EQ(paths[2][0], paths[2][1]);
  EXPECT_EQ(series[0]->attribute("stroke-linecap"), "round");
  EXPECT_EQ(series[1]->all("circle").size(), 2u);
}

TEST(SvgPlot, OnePointAndConstantDataAreDrawn) {
  for (const auto& [x, y] : std::vector<std::pair<std::vector<double>, std::vector<double>>>{
           {{2.0}, {3.0}}, {{1, 2, 3, 4}, {5, 5, 5, 5}}, {{0, 0}, {0, 0}}}) {
    Plot p{"", "x", "y", {{"s", x, y, Series::Style::line}}, false};
    const XmlElement svg = parsed(render_svg(p));
    const Area area = plot_area(svg);
    const auto series = series_of(svg);
    ASSERT_EQ(series.size(), 1u);
    const auto paths = subpaths(series[0]->attribute("d"));
    ASSERT_EQ(paths.size(), 1u);
    EXPECT_EQ(paths[0].size(), std::max<std::size_t>(x.size(), 2));
    for (const Point& q : paths[0]) {
      EXPECT_TRUE(area.contains(q));
      // Padded: strictly inside in y, not on the frame.
      EXPECT_GT(q.second, area.top + 1.0);
      EXPECT_LT(q.second, area.bottom - 1.0);
    }
    expect_nice(tick_values(svg, "y-ticks"));
  }
  // Nothing drawable at all: empty axes, still a document.
  Plot empty{"nothing", "x", "y", {{"s", {kNaN}, {1.0}, Series::Style::line}}, false};
  const XmlElement svg = parsed(render_svg(empty));
  EXPECT_TRUE(series_of(svg).empty());
}

TEST(SvgPlot, TextIsEscaped) {
  const std::string title = "a < b & c > \"d\" 'e'\nsecond <line>";
  Plot p{
      title, "x & y", "<script>alert(1)</script>", {{"A & B \"quoted\"", {1, 2}, {1, 2}, Series::Style::line}}, false};
  const std::string text = render_svg(p);
  EXPECT_EQ(text.find("<script"), std::string::npos);
  const XmlElement svg = parsed(text);
  std::vector<std::string> titles;
  std::set<std::string> texts;
  for (const auto* t : svg.all("text")) {
    texts.insert(t->text);
    if (t->attribute("class") == "title") titles.push_back(t->text);
  }
  EXPECT_EQ(titles, (std::vector<std::string>{"a < b & c > \"d\" 'e'", "second <line>"}));
  for (const char* t : {"x & y", "<script>alert(1)</script>", "A & B \"quoted\""}) EXPECT_TRUE(texts.count(t)) << t;
  EXPECT_EQ(xml_escape("<&>\"'"), "&lt;&amp;&gt;&quot;&apos;");
  EXPECT_EQ(xml_escape(std::string("a\x01z")), "a z");  // not allowed in XML 1.0
}

TEST(SvgPlot, LogarithmicX) {
  Plot p{"", "omega", "y", {}, true};
  p.series.push_back({"s", {0.0, 0.1, 1.0, 10.0, 100.0}, {1, 2, 3, 4, 5}, Series::Style::line});
  const XmlElement svg = parsed(render_svg(p));
  const auto paths = subpaths(series_of(svg).at(0)->attribute("d"));
  ASSERT_EQ(paths.size(), 1u);  // x = 0 has no place on a log axis
  ASSERT_EQ(paths[0].size(), 4u);
  // Decades equally spaced.
  const double d1 = paths[0][1].first - paths[0][0].first, d2 = paths[0][2].first - paths[0][1].first;
  EXPECT_NEAR(d1, d2, 0.02);
  EXPECT_GT(d1, 10.0);
  const auto x = tick_values(svg, "x-ticks");
  for (double decade : {0.1, 1.0, 10.0, 100.0})
    EXPECT_TRUE(std::any_of(x.begin(), x.end(), [&](double t) { return std::abs(t - decade) < 1e-9 * decade; }))
        << decade;
  const Area area = plot_area(svg);
  for (const Point& q : paths[0]) EXPECT_TRUE(area.contains(q));
}

TEST(SvgPlot, WriteFailureNamesTheFile) {
  const std::string file = "/nonexistent_hydra_dir/plot.svg";
  try {
    write_svg(three_series(), file);
    FAIL() << "no error";
  } catch (const hydra::Error& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
}
