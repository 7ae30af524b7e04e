// The checkpoint (checkpoint.hpp): a frequency's record reads back bit for
// bit, an existing checkpoint is never overwritten without --resume, one of
// other inputs is refused naming what differs, and a broken record is named.
#include "run/checkpoint.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "hydra/error.hpp"
#include "hydra/testing/scratch.hpp"

using hydra::testing::scratch_directory;

namespace fs = std::filesystem;
using namespace hydra;

namespace {

bool same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a.data()[i]) != std::bit_cast<std::uint64_t>(b.data()[i])) return false;
  return true;
}

bool same_bits(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  return same_bits(Eigen::MatrixXd(a.real()), Eigen::MatrixXd(b.real())) &&
         same_bits(Eigen::MatrixXd(a.imag()), Eigen::MatrixXd(b.imag()));
}

// Values of every magnitude, sign and kind a double has (but NaN, which a
// finished frequency never holds): the JSON text must keep each bit.
Eigen::MatrixXd awkward(Eigen::Index rows, Eigen::Index cols, std::mt19937_64& rng) {
  std::uniform_int_distribution<std::uint64_t> bits;
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    double x;
    do x = std::bit_cast<double>(bits(rng));
    while (!std::isfinite(x));
    m.data()[i] = x;
  }
  if (m.size() > 3) {
    m.data()[0] = -0.0;
    m.data()[1] = std::numeric_limits<double>::denorm_min();
    m.data()[2] = 0.1;
  }
  return m;
}

Eigen::MatrixXcd awkward_complex(Eigen::Index rows, Eigen::Index cols, std::mt19937_64& rng) {
  Eigen::MatrixXcd m(rows, cols);
  m.real() = awkward(rows, cols, rng);
  m.imag() = awkward(rows, cols, rng);
  return m;
}

FrequencyRecord record(double omega, std::mt19937_64& rng, bool pressures) {
  FrequencyRecord r;
  FrequencyResults& f = r.frequency;
  f.green = "deep_water";
  f.omega = omega;
  f.added_mass = awkward(12, 12, rng);
  f.damping = awkward(12, 12, rng);
  f.froude_krylov = awkward_complex(12, 3, rng);
  f.diffraction = awkward_complex(12, 3, rng);
  f.excitation = awkward_complex(12, 3, rng);
  f.rao = awkward_complex(12, 3, rng);
  f.kochin = awkward_complex(8, 3, rng);
  r.drift = {{"deep_water", "near_field", omega, 22.5, 1, 4, "waterline", 1.0 / 3.0},
             {"deep_water", "far_field", omega, -0.0, 0, 0, "total", -7.25e-300}};
  r.timing = {"deep_water", omega, 0.125, 2.5, 1e-3};
  if (pressures)
    r.pressures = PanelPressures{"deep_water", omega, awkward_complex(40, 12, rng), awkward_complex(40, 3, rng)};
  return r;
}

void expect_same(const FrequencyRecord& a, const FrequencyRecord& b) {
  EXPECT_EQ(a.frequency.green, b.frequency.green);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.frequency.omega), std::bit_cast<std::uint64_t>(b.frequency.omega));
  EXPECT_TRUE(same_bits(a.frequency.added_mass, b.frequency.added_mass));
  EXPECT_TRUE(same_bits(a.frequency.damping, b.frequency.damping));
  EXPECT_TRUE(same_bits(a.frequency.froude_krylov, b.frequency.froude_krylov));
  EXPECT_TRUE(same_bits(a.frequency.diffraction, b.frequency.diffraction));
  EXPECT_TRUE(same_bits(a.frequency.excitation, b.frequency.excitation));
  EXPECT_TRUE(same_bits(a.frequency.rao, b.frequency.rao));
  EXPECT_TRUE(same_bits(a.frequency.kochin, b.frequency.kochin));
  ASSERT_EQ(a.drift.size(), b.drift.size());
  for (std::size_t i = 0; i < a.drift.size(); ++i) {
    EXPECT_EQ(a.drift[i].method, b.drift[i].method);
    EXPECT_EQ(a.drift[i].term, b.drift[i].term);
    EXPECT_EQ(a.drift[i].body, b.drift[i].body);
    EXPECT_EQ(a.drift[i].dof, b.drift[i].dof);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.drift[i].value), std::bit_cast<std::uint64_t>(b.drift[i].value));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.drift[i].heading_deg),
              std::bit_cast<std::uint64_t>(b.drift[i].heading_deg));
  }
  EXPECT_EQ(a.timing.assembly, b.timing.assembly);
  EXPECT_EQ(a.timing.factorization, b.timing.factorization);
  EXPECT_EQ(a.pressures.has_value(), b.pressures.has_value());
  if (a.pressures && b.pressures) {
    EXPECT_TRUE(same_bits(a.pressures->radiation, b.pressures->radiation));
    EXPECT_TRUE(same_bits(a.pressures->diffraction, b.pressures->diffraction));
  }
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

}  // namespace

TEST(Checkpoint, RecordReadsBackBitForBit) {
  std::mt19937_64 rng(20261212);
  for (double omega : {0.7853981633974483, 0.1, 0.0, std::numeric_limits<double>::infinity()}) {
    SCOPED_TRACE(omega);
    const FrequencyRecord r = record(omega, rng, std::isfinite(omega) && omega > 0);
    expect_same(r, frequency_record_from_json(to_json(r), "test"));
  }
  // A limiting frequency has no forces: empty matrices stay empty.
  FrequencyRecord limit = record(0.0, rng, false);
  limit.frequency.excitation.resize(12, 0);
  limit.frequency.kochin.resize(0, 0);
  expect_same(limit, frequency_record_from_json(to_json(limit), "test"));
}

TEST(Checkpoint, FileNamesAreTheShortestExactOmega) {
  EXPECT_EQ(checkpoint_file_name(1.5), "omega_1.5.json");
  EXPECT_EQ(checkpoint_file_name(0.1), "omega_0.1.json");
  EXPECT_EQ(checkpoint_file_name(std::nextafter(0.1, 1.0)), "omega_0.10000000000000002.json");  // the next double
  EXPECT_EQ(checkpoint_file_name(std::numeric_limits<double>::infinity()), "omega_inf.json");
}

TEST(Checkpoint, ResumesOnlyTheSameInputsAndNeverOverwritesWithoutBeingAsked) {
  const fs::path out = scratch_directory("hydra_checkpoint") / "out";
  fs::remove_all(out);
  std::mt19937_64 rng(7);
  const std::string inputs = R"({"bodies": [1, 2], "headings_deg": [0, 90]})";
  {
    Checkpoint c(out, inputs, false);
    EXPECT_FALSE(fs::exists(out / "checkpoint"));  // nothing finished yet: nothing written
    c.save(record(0.5, rng, false));
    c.save(record(1.5, rng, true));
  }
  EXPECT_TRUE(fs::exists(out / "checkpoint" / "deep_water" / "omega_1.5.json"));
  std::ofstream(out / "checkpoint" / "deep_water" / "omega_2.json.tmp.123.4") << "{\"cut\": ";  // a write cut short
  EXPECT_NE(message_of([&] { Checkpoint(out, inputs, false); })
                .find("checkpoint/run.json: an unfinished run left 2 finished frequencies here; continue it with "
                      "`hydra run CONFIG --resume`"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              Checkpoint(out, R"({"bodies": [1, 2], "headings_deg": [0, 45]})", true);
            }).find("the checkpoint was written for other inputs: 'headings_deg' differs from the config's"),
            std::string::npos);
  Checkpoint resumed(out, inputs, true);
  EXPECT_EQ(resumed.size(), 2u);
  EXPECT_NE(resumed.find("deep_water", 0.5, false), nullptr);
  EXPECT_EQ(resumed.find("deep_water", 0.5, true), nullptr);  // saved without panel pressures: solve it again
  EXPECT_NE(resumed.find("deep_water", 1.5, true), nullptr);
  EXPECT_EQ(resumed.find("deep_water", 2.0, false), nullptr);
  EXPECT_EQ(resumed.find("finite_depth", 1.5, false), nullptr);
  EXPECT_TRUE(resumed.take("deep_water", 1.5).has_value());
  EXPECT_EQ(resumed.find("deep_water", 1.5, false), nullptr);
  EXPECT_FALSE(resumed.take("deep_water", 1.5).has_value());
  resumed.remove();
  EXPECT_FALSE(fs::exists(out / "checkpoint"));
}

TEST(Checkpoint, BrokenRecordIsNamedWithWhatToDo) {
  const fs::path out = scratch_directory("hydra_checkpoint_broken") / "out";
  fs::remove_all(out);
  std::mt19937_64 rng(8);
  const std::string inputs = R"({"bodies": []})";
  Checkpoint(out, inputs, false).save(record(0.5, rng, false));
  const fs::path file = out / "checkpoint" / "deep_water" / "omega_0.5.json";
  std::ofstream(file) << "{\"format\": \"hydra checkpoint frequency\", \"version\": 1, \"green\": 3}";
  const std::string m = message_of([&] { Checkpoint(out, inputs, true); });
  EXPECT_EQ(m.rfind(file.string() + ": not a readable checkpoint record", 0), 0u) << m;
  EXPECT_NE(m.find("delete the file to solve that frequency again"), std::string::npos) << m;
}

// Results solved on another processor (other kernel clones, other OpenBLAS
// kernels) differ by rounding only: such a checkpoint is resumed (with a
// warning), whatever else differs is refused. A run.json that is not a JSON
// object is named with what to do.
TEST(Checkpoint, AnotherProcessorIsResumedAndABrokenRunJsonNamed) {
  const fs::path out = scratch_directory("hydra_checkpoint_processor") / "out";
  fs::remove_all(out);
  std::mt19937_64 rng(9);
  Checkpoint(out, R"({"bodies": [], "processor": {"kernels": "x86-64", "openblas": "Haswell"}})", false)
      .save(record(0.5, rng, false));
  EXPECT_EQ(Checkpoint(out, R"({"bodies": [], "processor": {"kernels": "x86-64-v3", "openblas": "Zen"}})", true).size(),
            1u);
  EXPECT_EQ(Checkpoint(out, R"({"bodies": []})", true).size(), 1u);  // a checkpoint of an older HydRA
  EXPECT_NE(message_of([&] {
              Checkpoint(out, R"({"bodies": [1], "processor": {"kernels": "x86-64", "openblas": "Haswell"}})", true);
            }).find("'bodies' differs from the config's"),
            std::string::npos);
  std::ofstream(out / "checkpoint" / "run.json") << "[1, 2]";
  const std::string m = message_of([&] { Checkpoint(out, R"({"bodies": []})", true); });
  EXPECT_EQ(m.rfind((out / "checkpoint" / "run.json").string() + ": not a readable checkpoint (not a JSON object)", 0),
            0u)
      << m;
}
