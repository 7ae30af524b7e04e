#include "run/checkpoint.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "hydra/error.hpp"
#include "hydra/io/text.hpp"
#include "hydra/util/kernel_clones.hpp"
#include "hydra/version.hpp"
#include "plugin/registry.hpp"

extern "C" char* openblas_get_corename(void);

namespace hydra {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kRecordFormat = "hydra checkpoint frequency";
constexpr int kRecordVersion = 1;

// JSON has no infinity or NaN: they are written as strings (omega = inf is a
// limiting frequency; a finished frequency has no NaN, the pipeline refuses it).
json number(double x) {
  if (std::isfinite(x)) return x;
  return std::isnan(x) ? "nan" : x > 0 ? "inf" : "-inf";
}

double to_number(const json& j) {
  if (j.is_number()) return j.get<double>();
  const std::string s = j.get<std::string>();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  throw std::invalid_argument("not a number: " + s);
}

json numbers(const double* data, Eigen::Index n) {
  json a = json::array();
  for (Eigen::Index i = 0; i < n; ++i) a.push_back(number(data[i]));
  return a;
}

json matrix(const Eigen::MatrixXd& m) {
  return {{"rows", m.rows()}, {"cols", m.cols()}, {"values", numbers(m.data(), m.size())}};
}

// Column-major, real and imaginary parts apart.
json matrix(const Eigen::MatrixXcd& m) {
  const Eigen::MatrixXd re = m.real(), im = m.imag();
  return {{"rows", m.rows()},
          {"cols", m.cols()},
          {"re", numbers(re.data(), re.size())},
          {"im", numbers(im.data(), im.size())}};
}

Eigen::MatrixXd values(const json& j, const char* key, Eigen::Index rows, Eigen::Index cols) {
  const json& a = j.at(key);
  if (static_cast<Eigen::Index>(a.size()) != rows * cols)
    throw std::invalid_argument(std::string(key) + ": wrong size");
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = to_number(a[static_cast<std::size_t>(i)]);
  return m;
}

Eigen::MatrixXd real_matrix(const json& j) {
  return values(j, "values", j.at("rows").get<Eigen::Index>(), j.at("cols").get<Eigen::Index>());
}

Eigen::MatrixXcd complex_matrix(const json& j) {
  const auto rows = j.at("rows").get<Eigen::Index>(), cols = j.at("cols").get<Eigen::Index>();
  Eigen::MatrixXcd m(rows, cols);
  m.real() = values(j, "re", rows, cols);
  m.imag() = values(j, "im", rows, cols);
  return m;
}

// `content` to `file` through a temporary name in the same directory: a
// reader (or a resumed run) sees the whole file or none.
void write_atomically(const fs::path& file, const std::string& content) {
  std::ostringstream tag;
  tag << ::getpid() << '.' << std::this_thread::get_id();
  const fs::path temporary = file.string() + ".tmp." + tag.str();
  text::write_file(temporary, content, "checkpoint");
  fs::rename(temporary, file);
}

bool is_temporary(const fs::path& file) { return file.filename().string().find(".tmp.") != std::string::npos; }

// The fingerprint's "processor": the kernels' clone and OpenBLAS's kernels
// for this CPU. Results solved on another processor differ by rounding
// only, so a checkpoint from one is resumed, with a warning: the resumed
// files are then not bit for bit an uninterrupted run's.
json processor() {
  const char* openblas = openblas_get_corename();
  return {{"kernels", kernel_clone_target()}, {"openblas", openblas ? openblas : "unknown"}};
}

void warn_if_other_processor(json& old_inputs, json& new_inputs, const fs::path& run) {
  const json old_processor = old_inputs.value("processor", json()),
             new_processor = new_inputs.value("processor", json());
  old_inputs.erase("processor");
  new_inputs.erase("processor");
  if (old_processor != new_processor)
    spdlog::warn(
        "{}: the finished frequencies were solved on another processor ({}; this one: {}): the files will "
        "differ from an uninterrupted run's by rounding",
        run.string(), old_processor.dump(), new_processor.dump());
}

// The first top-level key whose value differs between two fingerprints.
std::string first_difference(const json& old_inputs, const json& new_inputs) {
  for (const auto& [key, value] : new_inputs.items())
    if (!old_inputs.contains(key) || old_inputs.at(key) != value) return key;
  for (const auto& [key, value] : old_inputs.items())
    if (!new_inputs.contains(key)) return key;
  return "";
}

}  // namespace

// ---- the fingerprint --------------------------------------------------------------

namespace {

// FNV-1a over the panels' vertices: two meshes that differ in any bit of any
// coordinate differ here (up to a 2^-64 chance).
std::string mesh_digest(const Mesh& mesh) {
  std::uint64_t h = 1469598103934665603ULL;
  const auto add = [&](const void* data, std::size_t bytes) {
    for (std::size_t i = 0; i < bytes; ++i) h = (h ^ static_cast<const unsigned char*>(data)[i]) * 1099511628211ULL;
  };
  for (const Panel& p : mesh.panels()) {
    add(&p.vertex_count, sizeof p.vertex_count);
    for (int k = 0; k < p.vertex_count; ++k) add(p.vertices[k].data(), 3 * sizeof(double));
  }
  return fmt::format("{:016x} ({} panels)", h, mesh.size());
}

template <typename Matrix>
json flat(const Matrix& m) {
  return std::vector<double>(m.data(), m.data() + m.size());
}

template <class Interface>
json plugin_inputs(const std::vector<Instance<Interface>>& instances) {
  json out = json::array();
  for (const auto& i : instances) {
    json params = json::object();
    for (const auto& [name, value] : i.params.values()) params[name] = to_string(value);
    out.push_back({{"plugin", i.name}, {"version", i.plugin->descriptor.version}, {"params", params}});
  }
  return out;
}

}  // namespace

std::string run_fingerprint(const PreparedRun& run) {
  const RunConfig& config = run.config;
  json b = json::array();
  for (const PreparedBody& body : run.bodies) {
    const BodyDynamics dynamics = body.dynamics();
    b.push_back({{"name", body.name},
                 {"mesh", mesh_digest(body.hull)},
                 {"lid", mesh_digest(body.lid)},
                 {"fixed", body.fixed},
                 {"reference_point", flat(body.hydrostatics.reference_point)},
                 {"mass", body.mass.mass},
                 {"cog", flat(body.mass.cog)},
                 {"inertia", flat(body.mass.inertia)},
                 {"mass_matrix", flat(dynamics.mass)},
                 {"restoring", flat(dynamics.restoring)},
                 {"external_stiffness", flat(dynamics.external_stiffness)},
                 {"external_damping", flat(dynamics.external_damping)}});
  }
  const Environment& env = config.environment;
  const LinearSolveOptions& ls = config.linear_solver;
  return json{{"hydra_version", kVersion},
              {"environment",
               {{"rho", env.rho}, {"g", env.g}, {"depth", env.deep() ? "infinite" : fmt::format("{}", env.depth)}}},
              {"bodies", b},
              {"headings_deg", config.headings_deg},
              {"greens", plugin_inputs(run.greens)},
              {"drift", plugin_inputs(run.drifts)},
              {"solver",
               {{"method", static_cast<int>(ls.method)},
                {"tolerance", ls.tolerance},
                {"max_iterations", ls.max_iterations},
                {"preconditioner", static_cast<int>(ls.preconditioner)},
                {"restart", ls.restart},
                {"block_size", ls.block_size}}},
              {"kochin_directions", config.outputs.kochin_directions},
              {"processor", processor()}}
      .dump();
}

// ---- the records ----------------------------------------------------------------

std::string checkpoint_file_name(double omega) {
  return std::isfinite(omega) ? fmt::format("omega_{}.json", omega) : "omega_inf.json";
}

std::string to_json(const FrequencyRecord& r) {
  const FrequencyResults& f = r.frequency;
  json drift = json::array();
  for (const DriftResult& d : r.drift)
    drift.push_back({{"method", d.method},
                     {"heading_deg", number(d.heading_deg)},
                     {"body", d.body},
                     {"dof", d.dof},
                     {"term", d.term},
                     {"value", number(d.value)}});
  json j = {{"format", kRecordFormat},
            {"version", kRecordVersion},
            {"green", f.green},
            {"omega", number(f.omega)},
            {"added_mass", matrix(f.added_mass)},
            {"damping", matrix(f.damping)},
            {"froude_krylov", matrix(f.froude_krylov)},
            {"diffraction", matrix(f.diffraction)},
            {"excitation", matrix(f.excitation)},
            {"rao", matrix(f.rao)},
            {"kochin", matrix(f.kochin)},
            {"drift", drift},
            {"timing",
             {{"assembly", r.timing.assembly}, {"factorization", r.timing.factorization}, {"solve", r.timing.solve}}}};
  if (r.pressures)
    j["panel_pressures"] = {{"radiation", matrix(r.pressures->radiation)},
                            {"diffraction", matrix(r.pressures->diffraction)}};
  return j.dump(1) + "\n";
}

FrequencyRecord frequency_record_from_json(const std::string& text, const std::string& source) {
  try {
    const json j = json::parse(text);
    if (j.at("format") != kRecordFormat || j.at("version") != kRecordVersion)
      throw std::invalid_argument("not a checkpoint record of this HydRA version");
    FrequencyRecord r;
    FrequencyResults& f = r.frequency;
    f.green = j.at("green").get<std::string>();
    f.omega = to_number(j.at("omega"));
    f.added_mass = real_matrix(j.at("added_mass"));
    f.damping = real_matrix(j.at("damping"));
    f.froude_krylov = complex_matrix(j.at("froude_krylov"));
    f.diffraction = complex_matrix(j.at("diffraction"));
    f.excitation = complex_matrix(j.at("excitation"));
    f.rao = complex_matrix(j.at("rao"));
    f.kochin = complex_matrix(j.at("kochin"));
    for (const json& d : j.at("drift"))
      r.drift.push_back(DriftResult{f.green, d.at("method").get<std::string>(), f.omega, to_number(d.at("heading_deg")),
                                    d.at("body").get<int>(), d.at("dof").get<int>(), d.at("term").get<std::string>(),
                                    to_number(d.at("value"))});
    const json& t = j.at("timing");
    r.timing = {f.green, f.omega, t.at("assembly").get<double>(), t.at("factorization").get<double>(),
                t.at("solve").get<double>()};
    if (j.contains("panel_pressures")) {
      const json& p = j.at("panel_pressures");
      r.pressures =
          PanelPressures{f.green, f.omega, complex_matrix(p.at("radiation")), complex_matrix(p.at("diffraction"))};
    }
    return r;
  } catch (const std::exception& e) {  // json's parse_error, out_of_range, type_error; ours
    throw InputError(SourceLocation{source},
                     fmt::format("not a readable checkpoint record ({}); delete the file to solve that frequency "
                                 "again",
                                 e.what()));
  }
}

namespace {

// The checkpoint's frequency files (not run.json, not a temporary file).
std::vector<fs::path> record_files(const fs::path& directory) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(directory))
    if (e.is_regular_file() && e.path().filename() != "run.json" && !is_temporary(e.path())) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

Checkpoint::Checkpoint(const fs::path& output_directory, const std::string& fingerprint, bool resume)
    : directory_(output_directory / "checkpoint"), fingerprint_(fingerprint) {
  const fs::path run = directory_ / "run.json";
  const std::vector<fs::path> files = fs::exists(run) ? record_files(directory_) : std::vector<fs::path>{};
  if (files.empty()) {  // nothing finished: nothing to keep
    if (resume) spdlog::info("nothing to resume in {}: every frequency is solved", output_directory.string());
    std::error_code ec;
    fs::remove_all(directory_, ec);
    return;
  }
  if (!resume)
    throw InputError(SourceLocation{run.string()},
                     fmt::format("an unfinished run left {} finished frequencies here; continue it with "
                                 "`hydra run CONFIG --resume`, or delete {} to start over",
                                 files.size(), directory_.string()));
  const auto unreadable = [&](const std::string& why) {
    return InputError(SourceLocation{run.string()},
                      fmt::format("not a readable checkpoint ({}); delete {} to start over", why, directory_.string()));
  };
  json old_inputs;
  try {
    old_inputs = json::parse(text::read_file(run, "checkpoint"));
  } catch (const json::exception& e) {
    throw unreadable(e.what());
  }
  if (!old_inputs.is_object()) throw unreadable("not a JSON object");
  json new_inputs = json::parse(fingerprint);
  warn_if_other_processor(old_inputs, new_inputs, run);
  const std::string key = first_difference(old_inputs, new_inputs);
  if (!key.empty())
    throw InputError(SourceLocation{run.string()},
                     fmt::format("the checkpoint was written for other inputs: '{}' differs from the config's; "
                                 "resume with the config it was written for, or delete {} to start over",
                                 key, directory_.string()));
  for (const fs::path& file : files) {
    FrequencyRecord r = frequency_record_from_json(text::read_file(file, "checkpoint record"), file.string());
    const auto at = std::make_pair(r.frequency.green, r.frequency.omega);
    records_.emplace(at, std::move(r));
  }
  started_ = true;
  spdlog::info("resuming from {}: {} finished frequencies read", directory_.string(), records_.size());
}

const FrequencyRecord* Checkpoint::find(const std::string& green, double omega, bool need_pressures) const {
  const auto it = records_.find({green, omega});
  if (it == records_.end() || (need_pressures && !it->second.pressures && std::isfinite(omega) && omega > 0))
    return nullptr;
  return &it->second;
}

std::optional<FrequencyRecord> Checkpoint::take(const std::string& green, double omega) {
  auto node = records_.extract({green, omega});
  if (node.empty()) return std::nullopt;
  return std::move(node.mapped());
}

void Checkpoint::save(const FrequencyRecord& record) {
  const fs::path dir = directory_ / record.frequency.green;
  const fs::path file = dir / checkpoint_file_name(record.frequency.omega);
  try {
    const auto start = std::chrono::steady_clock::now();
    const std::string content = to_json(record);
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!started_) {  // at the first finished frequency: a run that fails before leaves no checkpoint
      fs::create_directories(directory_);
      write_atomically(directory_ / "run.json", json::parse(fingerprint_).dump(1) + "\n");
      started_ = true;
    }
    fs::create_directories(dir);
    write_atomically(file, content);
    spdlog::debug("checkpoint: {} ({:.0f} kB) in {:.3f} s", file.string(), content.size() / 1e3,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  } catch (const std::exception& e) {
    // The run goes on (its results are in memory): only an interruption
    // would lose this frequency.
    spdlog::warn("{}: cannot write the checkpoint ({}); an interrupted run would solve this frequency again",
                 file.string(), e.what());
  }
}

void Checkpoint::remove() {
  std::error_code ec;
  fs::remove_all(directory_, ec);
  if (ec) spdlog::warn("{}: cannot delete the checkpoint of the finished run ({})", directory_.string(), ec.message());
}

}  // namespace hydra
