// Tests of the hams I/O plugin (.pnl meshes), loaded through the registry as
// the hydra executable loads it. Suite names start with "hams".

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "hydra/error.hpp"
#include "hydra/hydrostatics/hydrostatics.hpp"
#include "hydra/io/mesh_io.hpp"
#include "hydra/mesh/mesh.hpp"
#include "hydra/testing/mesh_reader.hpp"
#include "hydra/testing/scratch.hpp"

namespace fs = std::filesystem;
using hydra::Mesh;
using hydra::testing::MeshReader;
using hydra::testing::scratch_directory;

namespace {

const fs::path kOc4 = fs::path(HYDRA_REFERENCE_DATA) / "hams_oc4_semi" / "Input";

const MeshReader& reader() {
  static const MeshReader instance("hams", "hams_pnl");
  return instance;
}

Mesh read(const fs::path& file) { return reader().read(file); }

fs::path write_text(const std::string& name, const std::string& content) { return reader().write_text(name, content); }

// A unit square at z = -1 (normal -z, into the fluid below) and one triangle.
std::string small_pnl(const std::string& counts = "2 5 0 0",
                      const std::string& relations = "1 4 1 2 3 4\n2 3 1 5 2\n") {
  return "    --------------Hull Mesh File---------------\n\n"
         "    # Number of Panels, Nodes, X-Symmetry and Y-Symmetry\n    " +
         counts +
         "\n\n"
         "    #Start Definition of Node Coordinates     ! node_number   x   y   z\n"
         "1 0 0 -1\n2 0 1 -1\n3 1 1 -1\n4 1 0 -1\n5 0 0 0\n"
         "   #End Definition of Node Coordinates\n\n"
         "   #Start Definition of Node Relations   ! panel_number number_of_vertices ...\n" +
         relations + "   #End Definition of Node Relations\n";
}

void expect_error(const fs::path& file, int line, const std::string& fragment) {
  try {
    read(file);
    ADD_FAILURE() << "no error for " << file;
  } catch (const hydra::InputError& e) {
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

}  // namespace

// The OC4 DeepCwind hull of the HAMS certification test: 1479 panels on the
// half y >= 0. Design (Robertson et al. 2014, NREL/TP-5000-60601, Table 3-1):
// a centre column of diameter 6.5 m and three offset columns of 12 m at
// 28.868 m from the centre; displaced volume 13 917 m^3. The columns'
// waterline nodes lie on those circles (the stored half is y <= 0); the faceted mesh (polygonal columns and pontoons)
// displaces 1.7% less than the smooth design, hence the 2% bound.
TEST(Hams, ReadsTheOc4HullAsAHalfMesh) {
  const Mesh half = read(kOc4 / "HullMesh.pnl");
  EXPECT_EQ(half.size(), 1479u);
  EXPECT_FALSE(half.stored_symmetry().x_plane);
  EXPECT_TRUE(half.stored_symmetry().y_plane);
  EXPECT_EQ(half.panels()[2].vertex_count, 3);
  EXPECT_EQ(half.panels()[0].source_line, 1764);
  const Mesh full = half.reflected();
  ASSERT_EQ(full.size(), 2958u);
  const double pi = 3.14159265358979323846;
  std::vector<hydra::Vec3> centres{hydra::Vec3::Zero()};
  for (int k = 0; k < 3; ++k)
    centres.emplace_back(28.8675 * std::cos(pi / 3 + 2 * pi * k / 3), 28.8675 * std::sin(pi / 3 + 2 * pi * k / 3), 0);
  const auto waterline = full.waterline(1e-6);
  EXPECT_GT(waterline.size(), 40u);
  for (const auto& segment : waterline) {
    double r = 1e9;
    for (const auto& c : centres) r = std::min(r, (segment.start - c).norm());
    if (r < 7.0) {  // 6-decimal nodes
      EXPECT_NEAR(r, r < 4.5 ? 3.25 : 6.0, 2e-4) << segment.start.transpose();
    }
  }
  const auto h = hydra::compute_hydrostatics(full, {}, 1025.0, 9.80665, hydra::Vec3::Zero());
  EXPECT_NEAR(h.volume, 13917.0, 0.02 * 13917.0);
  EXPECT_LT(h.volume_spread(), 1e-3);  // closed, consistently oriented, normals into the fluid
}

TEST(Hams, ReadsTheOc4WaterplaneLid) {
  const Mesh lid = read(kOc4 / "WaterplaneMesh.pnl");
  EXPECT_EQ(lid.size(), 138u);
  for (const auto& p : lid.panels())
    for (int k = 0; k < p.vertex_count; ++k) EXPECT_EQ(p.vertices[k].z(), 0.0);
}

TEST(Hams, WrittenMeshReadsBackBitForBit) {
  const Mesh half = read(kOc4 / "HullMesh.pnl");
  const fs::path out = scratch_directory("hams") / "roundtrip.pnl";
  reader().write(half, out, "hams_pnl");
  const Mesh again = read(out);
  ASSERT_EQ(again.size(), half.size());
  EXPECT_EQ(again.stored_symmetry().y_plane, true);
  for (std::size_t i = 0; i < half.size(); ++i) {
    ASSERT_EQ(again.panels()[i].vertex_count, half.panels()[i].vertex_count);
    for (int k = 0; k < half.panels()[i].vertex_count; ++k)
      EXPECT_EQ(again.panels()[i].vertices[k], half.panels()[i].vertices[k]) << "panel " << i;
  }
}

TEST(Hams, SmallMeshTrianglesRepeatTheirLastVertex) {
  const Mesh m = read(write_text("small.pnl", small_pnl()));
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m.panels()[1].vertex_count, 3);
  EXPECT_NEAR(m.panels()[0].area, 1.0, 1e-15);
  EXPECT_NEAR(m.panels()[0].normal.z(), -1.0, 1e-15);
}

TEST(Hams, MalformedFilesNameTheLine) {
  expect_error(write_text("undefined.pnl", small_pnl("2 5 0 0", "1 4 1 2 3 9\n2 3 1 5 2\n")), 15,
               "node 9 is not defined");
  expect_error(write_text("vertices.pnl", small_pnl("2 5 0 0", "1 5 1 2 3 4\n2 3 1 5 2\n")), 15, "3 or 4 vertices");
  expect_error(write_text("fewer.pnl", small_pnl("3 5 0 0")), 17, "2 panels found, NPANEL on line 4 declares 3");
  expect_error(write_text("more.pnl", small_pnl("1 5 0 0")), 16, "more panels than NPANEL = 1");
  expect_error(write_text("nodes.pnl", small_pnl("2 6 0 0")), 12, "5 nodes found, NNODE on line 4 declares 6");
  expect_error(write_text("flag.pnl", small_pnl("2 5 0 2")), 4, "Y-Symmetry is 2");
  expect_error(write_text("counts.pnl", "title\n# Number of Panels, Nodes\n"), 2, "file ends before the counts");
  expect_error(write_text("empty.pnl", ""), 0, "Number of Panels");
  std::string bad = small_pnl();
  bad.replace(bad.find("3 1 1 -1"), 8, "3 1 x -1");
  expect_error(write_text("nan.pnl", bad), 9, "y is 'x', not a number");
}
