// Tests of the gdf I/O plugin, loaded through the plugin registry as the
// hydra executable loads it (the plugin is a MODULE: its functions are not
// linkable, so everything goes through hydra::MeshReader and MeshWriter).
// Suite names start with "gdf" so that `ctest -R gdf` selects them.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "hydra/error.hpp"
#include "hydra/io/mesh_io.hpp"
#include "hydra/mesh/mesh.hpp"
#include "plugin/registry.hpp"

namespace fs = std::filesystem;
using hydra::Mesh;
using hydra::Vec3;

namespace {

const fs::path kData = fs::path(HYDRA_SOURCE_DIR) / "plugins" / "io" / "gdf" / "testdata";
const fs::path kRefData = HYDRA_REFERENCE_DATA;

// Loads only this plugin's library, so that a broken sibling plugin in the
// same directory cannot fail these tests.
struct LoadedGdf {
  hydra::PluginRegistry registry;
  std::shared_ptr<hydra::MeshReader> reader;
  std::shared_ptr<hydra::MeshWriter> writer;
  LoadedGdf() {
    registry.add_search_path(HYDRA_PLUGIN_DIR);
    registry.load_library(fs::path(HYDRA_PLUGIN_DIR) / "libhydra_plugin_gdf.so");
    reader = registry.create_as<hydra::MeshReader>(registry.mesh_format("gdf"), hydra::ParamSet{});
    writer = registry.create_as<hydra::MeshWriter>(registry.mesh_writer("gdf"), hydra::ParamSet{});
  }
};

LoadedGdf& loaded() {
  static LoadedGdf instance;
  return instance;
}

const hydra::MeshWriter& gdf() { return *loaded().writer; }

Mesh read(const fs::path& file) { return loaded().reader->read(file); }

fs::path output_path(const std::string& name) {
  const fs::path dir = fs::path(HYDRA_BINARY_DIR) / "test_output" / "gdf";
  fs::create_directories(dir);
  return dir / name;
}

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

// Displaced volume by the divergence theorem, V = sum z n_z dS with n out of
// the body; panels on z = 0 and on the planes x = 0, y = 0 add nothing, so a
// half mesh gives half the volume.
double volume(const Mesh& mesh) {
  double v = 0.0;
  for (const auto& p : mesh.panels()) v += p.centroid.z() * p.normal.z() * p.area;
  return v;
}

void expect_same_vertices(const Mesh& a, const Mesh& b, double rel_tol) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto& pa = a.panels()[i];
    const auto& pb = b.panels()[i];
    ASSERT_EQ(pa.vertex_count, pb.vertex_count) << "panel " << i;
    for (int k = 0; k < pa.vertex_count; ++k) {
      const double scale = std::max(1.0, pa.vertices[k].norm());
      EXPECT_LE((pa.vertices[k] - pb.vertices[k]).norm(), rel_tol * scale) << "panel " << i << " vertex " << k;
    }
  }
}

// A small body with awkward coordinates (two quads and two triangles), half of
// it given (y >= 0).
Mesh awkward_half_mesh() {
  const double a = std::numbers::pi, b = std::exp(1.0) / 3.0, c = 1.0 / 7.0;
  std::vector<std::array<Vec3, 4>> quads = {
      {Vec3(-a, b, -c), Vec3(0.1, b, -c), Vec3(0.1, 0, -c), Vec3(-a, 0, -c)},
      {Vec3(0.1, 0, -c), Vec3(a, b, -c), Vec3(a, 0, -c), Vec3(a, 0, -c)},    // triangle
      {Vec3(0.1, 0, -c), Vec3(0.1, b, -c), Vec3(a, b, -c), Vec3(a, b, -c)},  // triangle
      {Vec3(-a, b, 0), Vec3(a, b, 0), Vec3(a, b, -c), Vec3(-a, b, -c)},
      {Vec3(1e-9, 123456.789, -2e5), Vec3(-1e-17, 0.3, 1e-300), Vec3(5, 6, 7), Vec3(8, 9, 10)},
  };
  Mesh mesh = Mesh::from_quads(quads);
  mesh.set_stored_symmetry({false, true});
  mesh.set_source("unit-test body");
  return mesh;
}

}  // namespace

// ---------------------------------------------------------------------------
// Plugin identity.

TEST(GdfPlugin, DescriptorDeclaresTheGdfFormat) {
  const auto& d = loaded().registry.mesh_format("gdf").descriptor;
  EXPECT_EQ(d.name, "gdf");
  EXPECT_EQ(d.kind, hydra::PluginKind::io);
  EXPECT_EQ(d.version, "1.0.0");
  EXPECT_FALSE(d.summary.empty());
  EXPECT_EQ(d.summary.find('\n'), std::string::npos);
  EXPECT_TRUE(d.params.empty());
  // A reader and a writer of the format (each lookup finds its role's entry).
  EXPECT_EQ(std::get<hydra::MeshReaderSpec>(d.spec).format, "gdf");
  EXPECT_EQ(std::get<hydra::MeshReaderSpec>(d.spec).extensions, std::vector<std::string>{".gdf"});
  const auto& w = loaded().registry.mesh_writer("gdf").descriptor;
  EXPECT_EQ(std::get<hydra::MeshWriterSpec>(w.spec).extensions, std::vector<std::string>{".gdf"});
  EXPECT_EQ(loaded().registry.mesh_format_for_extension(".GDF").descriptor.name, "gdf");
}

TEST(GdfPlugin, RefusesOtherFormatNames) {
  EXPECT_THROW(loaded().registry.mesh_format("stl"), hydra::Error);  // one format per entry: a lookup
}

// ---------------------------------------------------------------------------
// Writing and reading back.

TEST(GdfRoundTrip, VerticesTrianglesAndSymmetrySurvive) {
  Mesh mesh = awkward_half_mesh();
  mesh.set_length_scale(246.0);  // written as ULEN
  const fs::path file = output_path("roundtrip.gdf");
  gdf().write(mesh, file);
  const Mesh back = read(file);

  expect_same_vertices(mesh, back, 1e-12);
  EXPECT_EQ(back.panels()[1].vertex_count, 3);
  EXPECT_EQ(back.panels()[2].vertex_count, 3);
  EXPECT_EQ(back.panels()[0].vertex_count, 4);
  EXPECT_FALSE(back.stored_symmetry().x_plane);
  EXPECT_TRUE(back.stored_symmetry().y_plane);
  EXPECT_EQ(back.source(), file.string());
  EXPECT_EQ(back.length_scale(), 246.0);
  for (std::size_t i = 0; i < back.size(); ++i)
    EXPECT_EQ(back.panels()[i].source_line, 5 + 4 * static_cast<int>(i));  // one vertex per line
}

TEST(GdfRoundTrip, WritesWamitHeaderLines) {
  const Mesh mesh = awkward_half_mesh();
  const fs::path file = output_path("header.gdf");
  gdf().write(mesh, file);
  const auto lines = lines_of(file);
  ASSERT_EQ(lines.size(), 4 + 4 * mesh.size());
  EXPECT_EQ(lines[0], "HydRA mesh: unit-test body");
  EXPECT_EQ(lines[1].rfind("1.0 9.80665", 0), 0u) << lines[1];
  EXPECT_EQ(lines[2].rfind("0 1", 0), 0u) << lines[2];
  EXPECT_EQ(lines[3].rfind("5", 0), 0u) << lines[3];
  // The triangle's 4th vertex repeats its 3rd (GDF convention).
  EXPECT_EQ(lines[4 + 4 * 1 + 3], lines[4 + 4 * 1 + 2]);
}

TEST(GdfRoundTrip, RealTankerSurvivesWriteAndRead) {
  const fs::path src = kRefData / "mss_tanker" / "tanker.gdf";
  if (!fs::exists(src)) FAIL() << "reference file not found: " << src;
  const Mesh mesh = read(src);
  const fs::path file = output_path("tanker_copy.gdf");
  gdf().write(mesh, file);
  const Mesh back = read(file);
  expect_same_vertices(mesh, back, 0.0);  // shortest round-trip digits: exact
  EXPECT_TRUE(back.stored_symmetry().y_plane);
}

TEST(GdfWrite, ErrorsNameTheFile) {
  const fs::path nowhere = output_path("no_such_dir") / "x.gdf";
  try {
    gdf().write(awkward_half_mesh(), nowhere);
    FAIL() << "expected InputError";
  } catch (const hydra::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.gdf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot be opened for writing"), std::string::npos) << e.what();
  }
  EXPECT_THROW(gdf().write(Mesh{}, output_path("empty.gdf")), hydra::InputError);
}

// ---------------------------------------------------------------------------
// Free-format panel data.

TEST(GdfRead, LineBreaksDoNotMatter) {
  const Mesh reference = read(kData / "box_half_4x3.gdf");
  ASSERT_EQ(reference.size(), 6u);
  for (const char* name : {"box_half_3x4.gdf", "box_half_1x12.gdf", "box_half_mixed.gdf", "box_half_wamit_style.gdf"}) {
    SCOPED_TRACE(name);
    const Mesh m = read(kData / name);
    expect_same_vertices(reference, m, 0.0);
    EXPECT_EQ(m.stored_symmetry().y_plane, reference.stored_symmetry().y_plane);
    EXPECT_EQ(m.stored_symmetry().x_plane, reference.stored_symmetry().x_plane);
  }
}

TEST(GdfRead, PanelsRememberTheirFirstLine) {
  const Mesh m4x3 = read(kData / "box_half_4x3.gdf");
  const Mesh m1x12 = read(kData / "box_half_1x12.gdf");
  const Mesh wamit = read(kData / "box_half_wamit_style.gdf");  // a blank line after panel 3
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(m4x3.panels()[i].source_line, 5 + 4 * i);
    EXPECT_EQ(m1x12.panels()[i].source_line, 5 + i);
    EXPECT_EQ(wamit.panels()[i].source_line, 5 + 4 * i + (i >= 3 ? 1 : 0));
  }
}

TEST(GdfRead, TrianglesAreRecognised) {
  const Mesh m = read(kData / "box_half_4x3.gdf");
  EXPECT_EQ(m.panels()[0].vertex_count, 4);
  EXPECT_EQ(m.panels()[1].vertex_count, 3);
  EXPECT_EQ(m.panels()[2].vertex_count, 3);
  EXPECT_NEAR(m.panels()[1].area, 0.5, 1e-15);
}

TEST(GdfRead, UlenDoesNotScaleCoordinates) {
  // WAMIT manual 6.1: ULEN is the length scale of the nondimensional outputs;
  // the coordinates are dimensional already.
  const Mesh ulen1 = read(kData / "box_half_4x3.gdf");
  const Mesh ulen2 = read(kData / "box_ulen2.gdf");
  expect_same_vertices(ulen1, ulen2, 0.0);
  EXPECT_EQ(ulen1.length_scale(), 1.0);
  EXPECT_EQ(ulen2.length_scale(), 2.0);  // kept for the caller
  EXPECT_EQ(ulen2.reflected().length_scale(), 2.0);
}

// ---------------------------------------------------------------------------
// Symmetry (ISX / ISY): stored as given, reflected by core.

TEST(GdfSymmetry, HalfMeshReflectsIntoTheFullBox) {
  const Mesh half = read(kData / "box_half_4x3.gdf");
  EXPECT_FALSE(half.stored_symmetry().x_plane);
  EXPECT_TRUE(half.stored_symmetry().y_plane);
  EXPECT_NEAR(volume(half), 2.0, 1e-12);

  const Mesh full = half.reflected();
  ASSERT_EQ(full.size(), 2 * half.size());
  EXPECT_FALSE(full.stored_symmetry().y_plane);
  EXPECT_TRUE(full.symmetry().y_plane);
  EXPECT_NEAR(volume(full), 4.0, 1e-12);  // 2 x 2 x 1 m box
  const Vec3 centre(0.0, 0.0, -0.5);
  for (std::size_t i = 0; i < full.size(); ++i) {
    const auto& p = full.panels()[i];
    EXPECT_GT(p.normal.dot(p.centroid - centre), 0.0) << "panel " << i << " normal points into the body";
    if (i >= half.size()) {
      EXPECT_LT(p.centroid.y(), 0.0) << "panel " << i;
    }
  }
}

TEST(GdfSymmetry, QuarterMeshHasBothPlanes) {
  const Mesh quarter = read(kData / "box_quarter.gdf");
  EXPECT_TRUE(quarter.stored_symmetry().x_plane);
  EXPECT_TRUE(quarter.stored_symmetry().y_plane);
  const Mesh full = quarter.reflected();
  EXPECT_EQ(full.size(), 4 * quarter.size());
  EXPECT_NEAR(volume(full), 4.0, 1e-12);
}

// ---------------------------------------------------------------------------
// Bad input: one-line InputError naming file, line and what is wrong.

struct BadCase {
  const char* file;
  int line;
  const char* phrase;
};

// Test names in ctest show the file, not the bytes of the struct.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.file; }

class GdfBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(GdfBadInput, ThrowsInputErrorWithFileLineAndReason) {
  const BadCase& c = GetParam();
  try {
    read(kData / c.file);
    FAIL() << "expected InputError for " << c.file;
  } catch (const hydra::InputError& e) {
    const std::string what = e.what();
    SCOPED_TRACE(what);
    EXPECT_EQ(e.where().line, c.line);
    EXPECT_NE(what.find(std::string(c.file) + ":" + std::to_string(c.line)), std::string::npos);
    EXPECT_NE(what.find(c.phrase), std::string::npos);
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, GdfBadInput,
    ::testing::Values(
        BadCase{"bad_empty.gdf", 1, "file is empty"},
        BadCase{"bad_header_only.gdf", 2, "file ends after line 2, before line 3 (ISX ISY)"},
        BadCase{"bad_npan_text.gdf", 4, "NPAN is 'abc', expected a panel count (positive integer)"},
        BadCase{"bad_npan_zero.gdf", 4, "NPAN is '0', expected a panel count"},
        BadCase{"bad_npan_negative.gdf", 4, "NPAN is '-2', expected a panel count"},
        BadCase{"bad_truncated.gdf", 23,
                "file ends after 4 of the 6 panels declared by NPAN (19 of 24 vertices found); "
                "NPAN on line 4 must match"},
        // NPAN far beyond what the file holds (tests/fuzz: such a file once
        // made the reader reserve room for a million panels on every read).
        BadCase{"bad_npan_huge.gdf", 24,
                "file ends after 5 of the 10000000000 panels declared by NPAN (20 of 40000000000 vertices found)"},
        // 4 NPAN beyond the range of long long (tests/fuzz: it overflowed).
        BadCase{"bad_npan_overflow.gdf", 24,
                "file ends after 5 of the 9000000000000000000 panels declared by NPAN "
                "(20 of 4 x 9000000000000000000 vertices found)"},
        BadCase{"bad_extra.gdf", 25, "extra data '-1.0' after the 5 panels declared by NPAN"},
        BadCase{"bad_token.gdf", 11, "z of vertex 3 of panel 2 is '-1.0x', not a number"},
        BadCase{"bad_nan.gdf", 14, "is 'nan', not a finite number"},
        BadCase{"bad_inf.gdf", 18, "is '-inf', not a finite number"},
        BadCase{"bad_isx.gdf", 3, "ISX is '2', expected 0 (no symmetry) or 1"},
        BadCase{"bad_isy.gdf", 3, "ISY is 'yes', expected 0 (no symmetry) or 1"},
        BadCase{"bad_ulen_zero.gdf", 2, "ULEN is '0.0', expected a positive length"},
        BadCase{"bad_ulen_negative.gdf", 2, "ULEN is '-1.0', expected a positive length"},
        BadCase{"bad_grav.gdf", 2, "GRAV is '0', expected the acceleration of gravity"},
        BadCase{"bad_packed.gdf", 5, "more numbers follow the 12 coordinates of panel 1"},
        BadCase{"bad_no_title.gdf", 2, "a GDF must start with a free-text title line"},
        BadCase{"bad_higher_order.gdf", 4, "higher-order GDF"}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string name = fs::path(info.param.file).stem().string();
      for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return name;
    });

TEST(GdfErrors, TokenErrorsGiveTheColumn) {
  try {
    read(kData / "bad_token.gdf");
    FAIL();
  } catch (const hydra::InputError& e) {
    EXPECT_EQ(e.where().column, 11);
    EXPECT_NE(std::string(e.what()).find("bad_token.gdf:11:11:"), std::string::npos) << e.what();
  }
}

TEST(GdfErrors, MissingFile) {
  try {
    read(kData / "no_such_mesh.gdf");
    FAIL();
  } catch (const hydra::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no_such_mesh.gdf"), std::string::npos) << what;
    EXPECT_NE(what.find("not found"), std::string::npos) << what;
  }
}

TEST(GdfErrors, DirectoryInsteadOfFile) {
  try {
    read(kData);
    FAIL();
  } catch (const hydra::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------
// Real WAMIT GDFs from tests/data/reference (see the README of each case).

struct RealGdf {
  const char* path;  // relative to tests/data/reference/
  std::size_t npan;  // from the case README
  bool isx, isy;
  double volume;  // displaced volume from the README [m^3], 0 if not given
};

void PrintTo(const RealGdf& c, std::ostream* os) { *os << c.path; }

class GdfRealFile : public ::testing::TestWithParam<RealGdf> {};

// NPAN as written on line 4, read independently of the plugin.
long long npan_on_line_4(const fs::path& file) {
  const auto lines = lines_of(file);
  if (lines.size() < 4) return -1;
  std::istringstream in(lines[3]);
  long long n = -1;
  in >> n;
  return n;
}

TEST_P(GdfRealFile, PanelCountAndSymmetryMatchTheFile) {
  const RealGdf& c = GetParam();
  const fs::path file = kRefData / c.path;
  if (!fs::exists(file)) FAIL() << "reference file not found: " << file;

  const Mesh mesh = read(file);
  EXPECT_EQ(mesh.size(), c.npan);
  EXPECT_EQ(static_cast<long long>(mesh.size()), npan_on_line_4(file));
  EXPECT_EQ(mesh.stored_symmetry().x_plane, c.isx);
  EXPECT_EQ(mesh.stored_symmetry().y_plane, c.isy);
  EXPECT_EQ(mesh.panels().front().source_line, 5);
  for (const auto& p : mesh.panels()) EXPECT_TRUE(p.vertices[0].allFinite());
  if (c.volume > 0.0) {
    const double factor = (c.isx ? 2.0 : 1.0) * (c.isy ? 2.0 : 1.0);
    EXPECT_NEAR(factor * volume(mesh), c.volume, 0.01 * c.volume);
  }
}

INSTANTIATE_TEST_SUITE_P(Refdata, GdfRealFile,
                         ::testing::Values(RealGdf{"mss_tanker/tanker.gdf", 2375, false, true, 92310.0},
                                           RealGdf{"mss_fpso/fpso_low.gdf", 1775, false, true, 97961.0},
                                           RealGdf{"hams_oc4_semi/marin_semi_low.gdf", 1617, false, true, 0.0},
                                           RealGdf{"iea15_umaine_semi/wamit_inputs_1stOrder/IEA-15-240-RWT.gdf", 2766,
                                                   false, true, 0.0}),
                         [](const ::testing::TestParamInfo<RealGdf>& info) {
                           std::string name = fs::path(info.param.path).stem().string();
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });
