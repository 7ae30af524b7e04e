// The html report writer, loaded through the registry like any plugin: the
// page's structure and numbers (parsed as XML), its size for a large run, and
// its rendering in headless Chromium (no console message, every plot drawn).
#include <sys/wait.h>
#include <algorithm>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <numbers>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "hydra/io/result_io.hpp"
#include "plugin/registry.hpp"
#include "xml_check.hpp"

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A run shaped like a real one, from smooth made-up curves: one body,
// `headings` headings 0..180 deg, the limiting frequencies and `count` wave
// frequencies, each Green function and three drift methods (far_field 10%
// above near_field, middle_field 5% above).
hydra::RunResults synthetic_run(int headings, int count, const std::vector<std::string>& greens) {
  hydra::RunResults r;
  r.name = "synthetic";
  hydra::BodyResults b;
  b.name = "hemi";
  b.hydrostatics.volume = 2.0943951;
  b.hydrostatics.waterplane_area = 3.14159265;
  b.hydrostatics.cob = hydra::Vec3(0, 0, -0.375);
  b.hydrostatics.mass = 2094.395;
  b.hydrostatics.restoring(2, 2) = 30819.2;
  r.bodies.push_back(b);
  for (int h = 0; h < headings; ++h) r.headings_deg.push_back(headings == 1 ? 0.0 : 180.0 * h / (headings - 1));
  std::vector<double> omegas{0.0, std::numeric_limits<double>::infinity()};
  for (int k = 0; k < count; ++k) omegas.push_back(0.2 + 4.0 * k / (count - 1));
  for (const auto& green : greens)
    for (double w : omegas) {
      hydra::FrequencyResults f;
      f.green = green;
      f.omega = w;
      const double s = std::isfinite(w) ? w : 10.0;
      f.added_mass = Eigen::MatrixXd::Identity(6, 6) * (1000.0 + 200.0 * std::sin(s));
      f.added_mass(0, 4) = f.added_mass(4, 0) = 50.0 * std::cos(s);  // a surge-pitch coupling
      f.damping = Eigen::MatrixXd::Identity(6, 6) * (green == greens.front() ? 300.0 : 303.0) * s * std::exp(-s);
      r.frequencies.push_back(f);
      if (w == 0.0 || !std::isfinite(w)) continue;
      auto& g = r.frequencies.back();
      g.excitation = g.rao = Eigen::MatrixXcd::Zero(6, headings);
      for (int h = 0; h < headings; ++h) {
        const double beta = r.headings_deg[h] * std::numbers::pi / 180.0;
        const std::complex<double> wave = std::polar(1.0, -w * std::cos(beta));
        g.excitation(0, h) = 1e4 * std::cos(beta) * wave * w;
        g.excitation(2, h) = 3e4 * wave / (1.0 + w);
        g.excitation(4, h) = 2e3 * std::cos(beta) * wave;
        g.rao = g.excitation / 3e4;
        for (const auto& [method, factor] : {std::pair{"near_field", 1.0}, {"far_field", 1.1}, {"middle_field", 1.05}})
          for (int dof : {0, 2})
            r.drift.push_back({green, method, w, r.headings_deg[h], 0, dof, "total", factor * 100.0 * w * w});
      }
    }
  hydra::RunMetadata& m = r.metadata;
  m.config_file = "configs/synthetic.yaml";
  m.config_text = "name: synthetic  # <&> escaped\n";
  m.overrides = {"bodies.0.lid=true"};
  m.hydra_version = "0.1.0";
  m.host = "testhost";
  m.threads = 2;
  m.plugins = {{"green", greens.front(), "green", "9.8.7"}, {"output", "html", "io", "1.0.0"}};
  m.panels = {{"hemi", 1024, 64}};
  for (const auto& f : r.frequencies) m.timings.push_back({f.green, f.omega, 0.01, 0.02, 0.003});
  m.wall_seconds = 1.5;
  return r;
}

class HtmlReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new hydra::PluginRegistry();
    registry_->add_search_path(HYDRA_PLUGIN_DIR);
    registry_->load_all();
  }
  static void TearDownTestSuite() { delete registry_; }

  // The report of `r`, written into the test's output directory in the build tree.
  static std::string write(const hydra::RunResults& r, const std::string& name, fs::path* file = nullptr) {
    const auto& plugin = registry_->result_format("html");
    auto writer =
        registry_->create_as<hydra::ResultWriter>(plugin, hydra::ParamSet::defaults(plugin.descriptor.params));
    const fs::path dir = fs::path(HYDRA_BINARY_DIR) / "test_output" / "html" / name;
    fs::create_directories(dir);
    writer->write(r, dir);
    if (file) *file = dir / "report.html";
    return read_file(dir / "report.html");
  }

  static hydra::PluginRegistry* registry_;
};
hydra::PluginRegistry* HtmlReport::registry_ = nullptr;

// The page as an XML tree (without the HTML5 doctype, which is not XML).
XmlElement parse_page(const std::string& html) {
  const std::string doctype = "<!DOCTYPE html>\n";
  EXPECT_EQ(html.rfind(doctype, 0), 0u);
  return parse_xml(html.substr(doctype.size()));
}

// The second cell of the row whose first cell is `key`, in any table.
std::string cell_after(const XmlElement& root, const std::string& key) {
  for (const auto* tr : root.all("tr"))
    if (tr->children.size() >= 2 && tr->children[0].text == key) return tr->children[1].text;
  return "(no row '" + key + "')";
}

std::vector<std::string> texts(const XmlElement& root, const std::string& tag) {
  std::vector<std::string> out;
  for (const auto* e : root.all(tag)) out.push_back(e->text);
  return out;
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST_F(HtmlReport, IsWellFormedWithEverySectionAndTheTablesNumbers) {
  const std::string html = write(synthetic_run(2, 12, {"deep_water", "finite_depth"}), "two_greens");
  const XmlElement root = parse_page(html);
  std::vector<std::string> ids;
  for (const auto* h : root.all("h2")) ids.push_back(h->attribute("id"));
  EXPECT_EQ(ids,
            (std::vector<std::string>{"run", "hydrostatics", "radiation", "excitation", "rao", "drift", "greens"}));
  EXPECT_EQ(cell_after(root, "waterplane area [m^2]"), "3.14159");
  EXPECT_EQ(cell_after(root, "volume [m^3]"), "2.0944");
  EXPECT_EQ(cell_after(root, "centre of buoyancy [m]"), "(0, 0, -0.375)");
  EXPECT_EQ(cell_after(root, "host"), "testhost");
  EXPECT_EQ(cell_after(root, "hemi"), "1024");  // hull panels
  EXPECT_EQ(cell_after(root, "wall time [s]"), "1.500");
  // The config text escaped and read back intact, the override listed.
  EXPECT_EQ(texts(root, "pre").at(0), "name: synthetic  # <&> escaped\n");
  EXPECT_TRUE(contains(texts(root, "p"), "override (--set): bodies.0.lid=true"));
  // Plugins with versions.
  bool plugin_row = false;
  for (const auto* tr : root.all("tr"))
    plugin_row = plugin_row ||
                 (tr->children.size() == 4 && tr->children[1].text == "deep_water" && tr->children[3].text == "9.8.7");
  EXPECT_TRUE(plugin_row);
  // drift_comparison: far_field - near_field = 0.1 x 100 omega^2 at omega = 4.2: 176.4 N/m^2, 9.09% of the peak.
  bool drift_row = false;
  for (const auto* tr : root.all("tr"))
    if (tr->children.size() == 6 && tr->children[0].text == "deep_water" && tr->children[1].text == "surge" &&
        tr->children[2].text == "far_field" && tr->children[3].text == "near_field") {
      drift_row = true;
      EXPECT_EQ(tr->children[4].text, "176.4 N/m^2");
      EXPECT_EQ(tr->children[5].text, "9.09");
    }
  EXPECT_TRUE(drift_row);
  // Every plot an inline SVG with a drawn series and units on both axes.
  const auto svgs = root.all("svg");
  ASSERT_GT(svgs.size(), 20u);
  for (const auto* svg : svgs) {
    bool series = false;
    std::string x_label, y_label;
    for (const auto* p : svg->all("path"))
      series = series || (p->attribute("class") == "series" && !p->attribute("d").empty());
    for (const auto* t : svg->all("text")) {
      if (t->attribute("class") == "x-label") x_label = t->text;
      if (t->attribute("class") == "y-label") y_label = t->text;
    }
    EXPECT_TRUE(series) << "a plot without a line";
    EXPECT_EQ(x_label, "omega [rad/s]");
    EXPECT_NE(y_label.find('['), std::string::npos) << "no unit in " << y_label;
  }
  // Sway, roll and yaw excitation are zero here: left out, and said so.
  EXPECT_NE(html.find("Not plotted (zero at the headings plotted): sway, roll, yaw."), std::string::npos);
  EXPECT_NE(html.find("Drift differences deep_water, surge, beta = 0 deg"), std::string::npos);
  EXPECT_NE(html.find("A15 [kg m]"), std::string::npos);  // the surge-pitch coupling plotted
}

// Nothing that would reach out of the file: no scripts, no links, no
// external images or styles; only the namespaces name a URL.
TEST_F(HtmlReport, IsSelfContained) {
  const XmlElement root = parse_page(write(synthetic_run(3, 8, {"deep_water"}), "self_contained"));
  for (const char* tag : {"script", "link", "img", "iframe", "object"}) EXPECT_TRUE(root.all(tag).empty()) << tag;
  std::function<void(const XmlElement&)> visit = [&](const XmlElement& e) {
    for (const auto& [key, value] : e.attributes) {
      if (key == "xmlns") continue;
      EXPECT_EQ(value.find("://"), std::string::npos) << e.name << " " << key << "=" << value;
      if (key == "href") {
        EXPECT_EQ(value.rfind('#', 0), 0u) << value;
      }
    }
    for (const auto& c : e.children) visit(c);
  };
  visit(root);
}

// 19 headings x 58 frequencies (a real tanker run) with two Green functions
// and three drift methods: four headings plotted, the file well below 2 MB.
TEST_F(HtmlReport, ALargeRunPlotsFourHeadingsAndStaysSmall) {
  fs::path file;
  const std::string html = write(synthetic_run(19, 58, {"deep_water", "finite_depth"}), "large", &file);
  EXPECT_NE(html.find("Headings plotted: 0, 60, 120, 180 deg (4 of 19"), std::string::npos);
  const auto size = fs::file_size(file);
  std::printf("report of 19 headings x 58 frequencies, 2 Green functions, 3 drift methods: %s, %.0f kB\n", file.c_str(),
              size / 1e3);
  EXPECT_LT(size, 2'000'000u);
}

TEST_F(HtmlReport, HydrostaticsOnlyRunHasNoFrequencySections) {
  hydra::RunResults r = synthetic_run(1, 2, {"deep_water"});
  r.frequencies.clear();
  r.drift.clear();
  r.metadata.timings.clear();
  const XmlElement root = parse_page(write(r, "hydrostatics_only"));
  std::vector<std::string> ids;
  for (const auto* h : root.all("h2")) ids.push_back(h->attribute("id"));
  EXPECT_EQ(ids, (std::vector<std::string>{"run", "hydrostatics"}));
  EXPECT_TRUE(root.all("svg").empty());
}

// An incomplete run (docs/errors.md, "Incomplete runs") says so first: the
// signal and each failed frequency with its reason.
TEST_F(HtmlReport, IncompleteRunListsWhatIsMissingFirst) {
  hydra::RunResults r = synthetic_run(1, 2, {"deep_water"});
  r.metadata.failures = {{"deep_water", 1.5, "the damping is not finite (NaN or infinity)"}};
  r.metadata.interrupted_by = 2;
  r.metadata.config_file = "run.yaml";
  r.metadata.overrides = {"headings=[0]"};
  const XmlElement root = parse_page(write(r, "incomplete"));
  const auto h2 = root.all("h2");
  ASSERT_FALSE(h2.empty());
  EXPECT_EQ(h2[0]->attribute("id"), "incomplete");
  EXPECT_EQ(cell_after(root, "deep_water"), "1.5");
  EXPECT_TRUE(contains(texts(root, "td"), "the damping is not finite (NaN or infinity)"));
  const std::vector<std::string> paragraphs = texts(root, "p");
  auto said = [&](const std::string& s) {
    return std::any_of(paragraphs.begin(), paragraphs.end(), [&](const std::string& p) { return p.find(s) != p.npos; });
  };
  EXPECT_TRUE(said("interrupted by SIGINT before every frequency was solved"));
  EXPECT_TRUE(said("`hydra run run.yaml --set headings=[0] --resume` solves the others"));
  EXPECT_TRUE(said("`hydra run run.yaml --set headings=[0] --resume` solves only them"));
  const XmlElement complete = parse_page(write(synthetic_run(1, 2, {"deep_water"}), "complete"));
  for (const auto* h : complete.all("h2")) EXPECT_NE(h->attribute("id"), "incomplete");
}

// ---- in headless Chromium ------------------------------------------------------------

struct Output {
  int exit_code;
  std::string text;  // stdout and stderr
};

Output run(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  std::string text;
  std::array<char, 4096> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe)) text += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

// Console messages in Chromium's --enable-logging=stderr log: one line each,
// '[pid:tid:time:INFO:CONSOLE:LINE] "message", source: URL (LINE)' (older
// versions: 'CONSOLE(LINE)'), at every level (console.log and console.error
// look alike): so any message counts.
std::vector<std::string> console_messages(const std::string& log) {
  static const std::regex line(R"(:CONSOLE[:(][0-9]+\)?\] \"(.*)\", source: )");
  std::vector<std::string> out;
  std::stringstream in(log);
  for (std::string l; std::getline(in, l);)
    if (std::smatch m; std::regex_search(l, m, line)) out.push_back(m[1]);
  return out;
}

// Loaded after the page: every <svg> laid out with a size, and each of its
// series (lines, markers) drawn with a bounding box, reported on the console.
constexpr const char* kPlotCheck = R"(<script>
(function () {
  var svgs = document.querySelectorAll('svg'), drawn = 0, empty = [];
  for (var k = 0; k < svgs.length; ++k) {
    var box = svgs[k].getBoundingClientRect(), series = svgs[k].querySelectorAll('.series');
    var ok = box.width > 0 && box.height > 0 && series.length > 0;
    for (var n = 0; n < series.length; ++n) {
      var b = series[n].getBBox();
      ok = ok && b.width + b.height > 0;
    }
    if (ok) ++drawn; else empty.push(k);
  }
  console.log('hydra-plot-check: ' + drawn + ' of ' + svgs.length + ' drawn; empty: [' + empty.join(',') + ']');
})();
</script>
)";

struct Rendered {
  std::vector<std::string> console;  // but the plot check's line
  std::string plot_check;            // "N of M drawn; empty: [...]"
  fs::path screenshot;
};

// `html` with the plot check added before </body>, rendered by Chromium into
// a screenshot next to it; timeout so that a hung Chromium fails the test
// rather than hanging ctest.
Rendered render(const std::string& html, const fs::path& dir, const std::string& name) {
  const bool chromium = std::system("command -v chromium > /dev/null 2>&1") == 0;
  if (!chromium) {
    ADD_FAILURE() << "chromium not found: run scripts/setup (it installs the Debian package chromium)";
    return {};
  }
  std::string checked = html;
  const auto body = checked.rfind("</body>");
  checked.insert(body == std::string::npos ? checked.size() : body, kPlotCheck);
  const fs::path page = dir / (name + "_checked.html"), png = dir / (name + ".png"),
                 profile = dir / (name + "_profile");
  std::ofstream(page) << checked;
  fs::remove(png);
  const Output out =
      run("timeout 60 chromium --headless --no-sandbox --disable-gpu --enable-logging=stderr --v=0 "
          "--no-first-run --user-data-dir='" +
          profile.string() + "' --screenshot='" + png.string() + "' --window-size=1280,4000 'file://" + page.string() +
          "'");
  EXPECT_NE(out.exit_code, 124) << "chromium did not finish within 60 s";
  Rendered r;
  const std::string marker = "hydra-plot-check: ";
  for (const auto& m : console_messages(out.text)) {
    if (m.rfind(marker, 0) == 0)
      r.plot_check = m.substr(marker.size());
    else
      r.console.push_back(m);
  }
  if (r.plot_check.empty()) ADD_FAILURE() << "no plot check in chromium's log:\n" << out.text;
  r.screenshot = png;
  std::error_code ignored;
  fs::remove_all(profile, ignored);
  return r;
}

// The detectors themselves: a deliberate console.error is seen, and an
// empty plot is not counted as drawn.
TEST(HtmlInChromium, DetectsAConsoleErrorAndAnEmptyPlot) {
  const fs::path dir = fs::path(HYDRA_BINARY_DIR) / "test_output" / "html" / "fixture";
  fs::create_directories(dir);
  const std::string fixture =
      "<!DOCTYPE html>\n<html><body><svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"50\">"
      "<path class=\"series\" d=\"M10 10 L90 40\" stroke=\"black\"/></svg>"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"50\"><path class=\"series\" d=\"\"/></svg>"
      "<script>console.error('deliberate fixture error');</script></body></html>\n";
  const Rendered r = render(fixture, dir, "fixture");
  EXPECT_EQ(r.console, std::vector<std::string>{"deliberate fixture error"});
  EXPECT_EQ(r.plot_check, "1 of 2 drawn; empty: [1]");
}

TEST_F(HtmlReport, RendersInChromiumWithEveryPlotDrawnAndNoConsoleMessage) {
  const std::string html = write(synthetic_run(5, 30, {"deep_water", "finite_depth"}), "chromium");
  const fs::path dir = fs::path(HYDRA_BINARY_DIR) / "test_output" / "html" / "chromium";
  const Rendered r = render(html, dir, "report");
  EXPECT_TRUE(r.console.empty()) << "console: " << ::testing::PrintToString(r.console);
  std::size_t plots = 0;
  for (auto p = html.find("<svg "); p != std::string::npos; p = html.find("<svg ", p + 1)) ++plots;
  EXPECT_EQ(r.plot_check, std::to_string(plots) + " of " + std::to_string(plots) + " drawn; empty: []");
  ASSERT_TRUE(fs::exists(r.screenshot));
  EXPECT_GT(fs::file_size(r.screenshot), 50'000u);  // a 1280 x 4000 page of plots, not a blank one
  std::printf("screenshot: %s\n", r.screenshot.c_str());
}

}  // namespace
