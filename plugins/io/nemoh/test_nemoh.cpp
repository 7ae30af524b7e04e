// Tests of the nemoh I/O plugin (NEMOH .dat meshes), loaded through the
// registry as the hydra executable loads it. Suite names start with "nemoh".

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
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
  static const MeshReader instance("nemoh", "nemoh");
  return instance;
}

Mesh read(const fs::path& file) { return reader().read(file); }

fs::path write_text(const std::string& name, const std::string& content) { return reader().write_text(name, content); }

// Open box 2 x 2 x 1 (x, y in [-1, 1], z in [-1, 0]), 5 quadrilaterals
// anticlockwise seen from the fluid. Lines: 1 header, 2-9 nodes, 10 end,
// 11-15 panels, 16 end.
const std::string kNodes = "1 -1 -1 -1\n2 1 -1 -1\n3 1 1 -1\n4 -1 1 -1\n5 -1 -1 0\n6 1 -1 0\n7 1 1 0\n8 -1 1 0\n";
const std::string kPanels = "1 4 3 2\n1 2 6 5\n2 3 7 6\n3 4 8 7\n4 1 5 8\n";
std::string box(const std::string& header = "2 0", const std::string& panels = kPanels) {
  return header + "\n" + kNodes + "0 0. 0. 0.\n" + panels + "0 0 0 0\n";
}

void expect_error(const std::string& name, const std::string& content, int line, const std::string& fragment) {
  reader().expect_error(name, content, line, fragment);
}

}  // namespace

TEST(Nemoh, ReadsABoxWithItsHydrostatics) {
  const Mesh m = read(write_text("box.dat", box()));
  ASSERT_EQ(m.size(), 5u);
  EXPECT_FALSE(m.stored_symmetry().y_plane);
  EXPECT_EQ(m.panels()[0].source_line, 11);
  EXPECT_TRUE(hydra::check_mesh(m).empty());
  const auto h = hydra::compute_hydrostatics(m, {}, 1025.0, 9.81, hydra::Vec3::Zero());
  EXPECT_NEAR(h.volume, 4.0, 1e-12);
  EXPECT_NEAR(h.waterplane_area, 4.0, 1e-12);
  EXPECT_NEAR(h.cob.z(), -0.5, 1e-12);
  EXPECT_NEAR(h.restoring(2, 2), 1025.0 * 9.81 * 4.0, 1e-6);
  double length = 0.0;
  for (const auto& s : m.waterline(1e-9)) length += s.length();
  EXPECT_NEAR(length, 8.0, 1e-12);
}

TEST(Nemoh, HalfMeshWithIsymIsReflectedAboutYZero) {
  // The half y >= 0: bottom and three sides cut at y = 0, no face on y = 0.
  const std::string half =
      "2 1\n1 -1 0 -1\n2 1 0 -1\n3 1 1 -1\n4 -1 1 -1\n5 -1 0 0\n6 1 0 0\n7 1 1 0\n8 -1 1 0\n0 0. 0. 0.\n"
      "1 4 3 2\n2 3 7 6\n3 4 8 7\n4 1 5 8\n0 0 0 0\n";
  const Mesh m = read(write_text("half.dat", half));
  EXPECT_TRUE(m.stored_symmetry().y_plane);
  const Mesh full = m.reflected();
  EXPECT_EQ(full.size(), 8u);
  EXPECT_NEAR(hydra::compute_hydrostatics(full, {}, 1025.0, 9.81, hydra::Vec3::Zero()).volume, 4.0, 1e-12);
}

TEST(Nemoh, TriangleRepeatsANode) {
  const Mesh m = read(write_text("tri.dat", box("2 0", "1 4 3 3\n1 3 2 2\n1 2 6 5\n2 3 7 6\n3 4 8 7\n4 1 5 8\n")));
  ASSERT_EQ(m.size(), 6u);
  EXPECT_EQ(m.panels()[0].vertex_count, 3);
  EXPECT_NEAR(m.panels()[0].area + m.panels()[1].area, 4.0, 1e-12);
}

TEST(Nemoh, WrittenMeshReadsBackBitForBit) {
  Mesh m = read(write_text("box.dat", box("2 1")));
  m = m.translated(hydra::Vec3(0.1, 1.0 / 3.0, -1e-3));
  const fs::path out = scratch_directory("nemoh") / "again.dat";
  reader().write(m, out, "nemoh");
  const Mesh again = read(out);
  ASSERT_EQ(again.size(), m.size());
  EXPECT_TRUE(again.stored_symmetry().y_plane);
  for (std::size_t i = 0; i < m.size(); ++i)
    for (int k = 0; k < 4; ++k) EXPECT_EQ(again.panels()[i].vertices[k], m.panels()[i].vertices[k]) << i;
  // 8 distinct nodes written once each.
  std::ifstream in(out);
  int lines = 0;
  for (std::string l; std::getline(in, l);) ++lines;
  EXPECT_EQ(lines, 16);
}

TEST(Nemoh, MalformedFilesNameTheLine) {
  expect_error("isym.dat", box("2 3"), 1, "ISYM is 3");
  expect_error("first.dat", box("1 0"), 1, "'2 ISYM'");
  expect_error("node.dat", box("2 0", "1 4 3 9\n"), 11, "node 9 is not in the node list");
  expect_error("count.dat", box("2 0", "1 4 3\n"), 11, "4 node ids; 3 values");
  std::string bad = box();
  bad.replace(bad.find("3 1 1 -1"), 8, "3 1 x -1");
  expect_error("garbage.dat", bad, 4, "y is 'x', not a number");
  expect_error("truncated.dat", "2 0\n" + kNodes + "0 0. 0. 0.\n1 4 3 2\n", 11, "before the end line '0 0 0 0'");
  expect_error("nodes_end.dat", "2 0\n" + kNodes, 9, "node list");
  expect_error("extra.dat", box() + "1 2 3 4\n", 17, "after the end line");
  expect_error("twice.dat", "2 0\n1 0 0 0\n" + kNodes + "0 0. 0. 0.\n" + kPanels + "0 0 0 0\n", 3,
               "node 1 is defined twice");
  expect_error("empty.dat", "", 1, "file is empty");
}
