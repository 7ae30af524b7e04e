// Tests of the gmsh I/O plugin (.msh 2.2 and 4.1 ASCII), loaded through the
// registry. Suite names start with "gmsh".

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "hydra/error.hpp"
#include "hydra/hydrostatics/hydrostatics.hpp"
#include "hydra/io/mesh_io.hpp"
#include "hydra/mesh/mesh.hpp"
#include "hydra/testing/mesh_reader.hpp"
#include "hydra/testing/scratch.hpp"
#include "mesh/checks.hpp"

namespace fs = std::filesystem;
using hydra::Mesh;
using hydra::testing::MeshReader;
using hydra::testing::scratch_directory;

namespace {

const MeshReader& reader() {
  static const MeshReader instance("gmsh", "gmsh");
  return instance;
}

Mesh read(const fs::path& file) { return reader().read(file); }

fs::path write_text(const std::string& name, const std::string& content) { return reader().write_text(name, content); }

// Open box 2 x 2 x 1 (z in [-1, 0]): bottom as two triangles, four sides as
// quadrangles, anticlockwise seen from the fluid; plus a line and a point
// element that must be ignored.
const std::string kXyz[8] = {"-1 -1 -1", "1 -1 -1", "1 1 -1", "-1 1 -1", "-1 -1 0", "1 -1 0", "1 1 0", "-1 1 0"};

std::string box22(const std::string& version = "2.2 0 8", const std::string& bottom = "1 2 2 0 1 1 4 3") {
  std::string s =
      "$MeshFormat\n" + version + "\n$EndMeshFormat\n$PhysicalNames\n1\n2 1 \"hull\"\n$EndPhysicalNames\n$Nodes\n8\n";
  for (int i = 0; i < 8; ++i) s += std::to_string(i + 1) + " " + kXyz[i] + "\n";
  s += "$EndNodes\n$Elements\n8\n" + bottom +
       "\n2 2 2 0 1 1 3 2\n3 3 2 0 1 1 2 6 5\n4 3 2 0 1 2 3 7 6\n"
       "5 3 2 0 1 3 4 8 7\n6 3 2 0 1 4 1 5 8\n7 1 2 0 1 5 6\n8 15 2 0 1 7\n$EndElements\n";
  return s;
}

std::string box41() {
  std::string s =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 0 1 0\n1 -1 -1 -1 1 1 0 0 0\n$EndEntities\n"
      "$Nodes\n2 8 1 8\n2 1 0 5\n1\n2\n3\n4\n5\n";
  for (int i = 0; i < 5; ++i) s += std::string(kXyz[i]) + "\n";
  s += "2 1 0 3\n6\n7\n8\n";
  for (int i = 5; i < 8; ++i) s += std::string(kXyz[i]) + "\n";
  s += "$EndNodes\n$Elements\n3 7 1 7\n2 1 2 2\n1 1 4 3\n2 1 3 2\n2 1 3 4\n3 1 2 6 5\n4 2 3 7 6\n5 3 4 8 7\n6 4 1 5 8\n"
       "1 1 1 1\n7 5 6\n$EndElements\n";
  return s;
}

void expect_box(const Mesh& m) {
  ASSERT_EQ(m.size(), 6u);
  EXPECT_EQ(m.panels()[0].vertex_count, 3);
  EXPECT_EQ(m.panels()[2].vertex_count, 4);
  EXPECT_TRUE(hydra::check_mesh(m).empty());
  const auto h = hydra::compute_hydrostatics(m, {}, 1025.0, 9.81, hydra::Vec3::Zero());
  EXPECT_NEAR(h.volume, 4.0, 1e-12);
  EXPECT_NEAR(h.waterplane_area, 4.0, 1e-12);
}

void expect_error(const std::string& name, const std::string& content, int line, const std::string& fragment) {
  reader().expect_error(name, content, line, fragment);
}

}  // namespace

TEST(Gmsh, ReadsVersion22TrianglesAndQuadrangles) {
  const Mesh m = read(write_text("box22.msh", box22()));
  expect_box(m);
  EXPECT_EQ(m.panels()[0].source_line, 21);
}

TEST(Gmsh, ReadsVersion41AsVersion22) {
  const Mesh a = read(write_text("box22.msh", box22()));
  const Mesh b = read(write_text("box41.msh", box41()));
  expect_box(b);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 4; ++k) EXPECT_EQ(a.panels()[i].vertices[k], b.panels()[i].vertices[k]) << i;
}

TEST(Gmsh, WrittenMeshReadsBack) {
  const Mesh m = read(write_text("box22.msh", box22())).translated(hydra::Vec3(0.1, 1.0 / 3.0, -0.25));
  const fs::path out = scratch_directory("gmsh") / "again.msh";
  reader().write(m, out, "gmsh");
  const Mesh again = read(out);
  ASSERT_EQ(again.size(), m.size());
  for (std::size_t i = 0; i < m.size(); ++i)
    for (int k = 0; k < 4; ++k) EXPECT_EQ(again.panels()[i].vertices[k], m.panels()[i].vertices[k]) << i;
}

TEST(Gmsh, MalformedFilesNameTheLine) {
  expect_error("binary.msh", box22("4.1 1 8"), 2, "binary .msh");
  expect_error("version.msh", box22("3.0 0 8"), 2, "MSH version 3.0");
  expect_error("node.msh", box22("2.2 0 8", "1 2 2 0 1 1 4 9"), 21, "node 9 is not in $Nodes");
  expect_error("order.msh", box22("2.2 0 8", "1 9 2 0 1 1 4 3 2 5 6"), 21, "second-order");
  expect_error("count.msh", box22("2.2 0 8", "1 2 2 0 1 1 4 3 5"), 21, "has 3 nodes, 4 given");
  std::string fewer = box22();
  fewer.replace(fewer.find("$Elements\n8"), 11, "$Elements\n9");
  expect_error("fewer.msh", fewer, 29, "counts do not match");
  std::string bad = box22();
  bad.replace(bad.find("3 1 1 -1"), 8, "3 1 q -1");
  expect_error("garbage.msh", bad, 12, "y is 'q'");
  expect_error("nonodes.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n", 3, "no $Nodes section");
}
