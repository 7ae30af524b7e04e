// One library holding entries of five roles, each taken from its class
// (tests/unit/test_registry.cpp): a result writer and a reader of the format
// "multi" (its volume file, written and read back), a mesh generator
// "multi_square", a drift method, which is found by the plugin's name, and a
// remesher of tool "multi_shift".
#include <fstream>
#include <string>

#include "hydra/drift/drift_method.hpp"
#include "hydra/error.hpp"
#include "hydra/io/mesh_io.hpp"
#include "hydra/io/result_io.hpp"
#include "hydra/mesh/remesher.hpp"

namespace {

// multi.txt: the first body's volume times `scale`.
class Writer final : public hydra::ResultWriter {
 public:
  explicit Writer(const hydra::ParamSet& p) : scale_(p.real("scale")) {}
  void write(const hydra::RunResults& r, const std::filesystem::path& dir) const override {
    std::ofstream(dir / "multi.txt") << r.bodies.at(0).hydrostatics.volume * scale_ << "\n";
  }

 private:
  double scale_;
};

// One body whose volume is the file's number plus `offset` (a parameter of each read).
class Reader final : public hydra::ResultReader {
 public:
  hydra::RunResults read(const std::vector<std::filesystem::path>& paths, const hydra::ParamSet& p) const override {
    hydra::RunResults r;
    r.bodies.resize(1);
    std::ifstream(paths.at(0) / "multi.txt") >> r.bodies[0].hydrostatics.volume;
    r.bodies[0].hydrostatics.volume += p.real("offset");
    return r;
  }
};

// One square panel of side `side` at z = -1, made by a factory (not a constructor).
class Square final : public hydra::MeshGenerator {
 public:
  explicit Square(double z) : z_(z) {}
  hydra::Mesh generate(const hydra::ParamSet& p) const override {
    const double a = p.real("side");
    return hydra::Mesh::from_quads(
        {{hydra::Vec3(0, 0, z_), hydra::Vec3(a, 0, z_), hydra::Vec3(a, a, z_), hydra::Vec3(0, a, z_)}});
  }

 private:
  double z_;
};

class Drift final : public hydra::DriftMethod {
 public:
  std::vector<hydra::DriftValue> compute(const hydra::DriftInput&, int) const override {
    throw hydra::Error("the multi drift method computes nothing");
  }
};

// A "remesher" that moves the surface down by its parameter `dz`.
class Shift final : public hydra::MeshRemesher {
 public:
  explicit Shift(const hydra::ParamSet& p) : dz_(p.real("dz")) {}
  hydra::Mesh remesh(const hydra::Mesh& surface, const hydra::RemeshContext&) const override {
    hydra::Mesh out = surface.translated(hydra::Vec3(0, 0, -dz_));
    out.set_source(surface.source());
    return out;
  }

 private:
  double dz_;
};

hydra::ParamSpec real_param(const std::string& name, double value) {
  hydra::ParamSpec p;
  p.name = name;
  p.default_value = value;
  p.doc = "a real";
  return p;
}

}  // namespace

HYDRA_PLUGIN(
    {.name = "multi", .version = "0.1.0", .summary = "test fixture: one library, entries of five roles"},
    hydra::entry<Writer>({.format = "multi"}, {real_param("scale", 2.0)}),
    hydra::entry<Reader>({.format = "multi", .params = {real_param("offset", 0.0)}}),
    hydra::entry<Square>({.name = "multi_square", .summary = "a square panel", .params = {real_param("side", 1.0)}}, {},
                         [](const hydra::ParamSet&) { return new Square(-1.0); }),
    hydra::entry<Drift>(),
    hydra::entry<Shift>({.tool = "multi_shift", .summary = "moves the surface down by dz"}, {real_param("dz", 0.5)}))
