// YAML run configuration: parsing and validation. Every error names the file,
// line and column of the offending node and says what is expected.
#include "config/config.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>
#include <Eigen/Eigenvalues>

#include "config/defaults.hpp"
#include "config/schema.hpp"
#include "hydra/io/text.hpp"
#include "hydra/util/suggest.hpp"
#include "plugin/registry.hpp"

namespace fs = std::filesystem;

namespace hydra {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A YAML node with its file and dotted key path, for error messages.
// Values set on the command line (`--set KEY=VALUE`) by key path: errors in
// them name the option, not a line of the file.
using Overrides = std::vector<std::pair<std::string, std::string>>;  // key path, option text

class Node {
 public:
  Node(YAML::Node node, std::shared_ptr<const std::string> file, std::string path,
       std::shared_ptr<const Overrides> overrides = nullptr)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), overrides_(std::move(overrides)) {}

  const YAML::Node& yaml() const { return node_; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return *file_; }

  // The `--set` option that gave the value at `path`, if one did.
  std::optional<SourceLocation> override_location(const std::string& path) const {
    if (overrides_)
      for (const auto& [key, option] : *overrides_)
        if (path == key || path.starts_with(key + ".") || path.starts_with(key + "["))
          return SourceLocation{*file_ + ": --set " + option};
    return std::nullopt;
  }

  SourceLocation where() const {
    if (auto o = override_location(path_)) return *o;
    const YAML::Mark m = node_.Mark();
    if (m.is_null() && overrides_)  // a mapping created to hold an overridden key
      for (const auto& [key, option] : *overrides_)
        if (key.starts_with(path_ + ".")) return SourceLocation{*file_ + ": --set " + option};
    if (m.is_null()) return SourceLocation{*file_};
    return SourceLocation{*file_, m.line + 1, m.column + 1};
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(where(), (path_.empty() ? "" : path_ + ": ") + message);
  }

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }

  void expect_map() const {
    if (!is_map()) fail("expected a mapping ({key: value, ...})");
  }

  // Rejects keys not in `allowed`, suggesting the nearest one.
  void allow_keys(const std::vector<std::string>& allowed) const {
    expect_map();
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      // A key that is a list, a mapping or nothing (`{[a]: 1}`, `{&x : 1}`)
      // names no setting; as<std::string>() would throw yaml-cpp's
      // BadConversion instead of saying where (found by tests/fuzz).
      if (!it->first.IsScalar())
        Node(it->first, file_, path_, overrides_).fail("a key must be a name, not a list, a mapping or empty");
      const std::string key = it->first.as<std::string>();
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      Node k(it->first, file_, path_, overrides_);
      if (auto o = override_location(path_.empty() ? key : path_ + "." + key))
        throw InputError(
            *o, (path_.empty() ? "" : path_ + ": ") + "unknown key '" + key + "'" + suggestion_suffix(key, allowed));
      k.fail("unknown key '" + key + "'" + suggestion_suffix(key, allowed));
    }
  }

  std::optional<Node> get(const std::string& key) const {
    expect_map();
    YAML::Node child = node_[key];
    if (!child.IsDefined() || child.IsNull()) return std::nullopt;
    return Node(child, file_, path_.empty() ? key : path_ + "." + key, overrides_);
  }

  Node require(const std::string& key) const {
    auto n = get(key);
    if (!n) fail("missing required key '" + key + "'");
    return *n;
  }

  Node at(std::size_t i) const { return Node(node_[i], file_, fmt::format("{}[{}]", path_, i), overrides_); }
  std::size_t size() const { return node_.size(); }

  std::string scalar() const {
    if (!is_scalar()) fail("expected a single value, not a list or mapping");
    return node_.Scalar();
  }

  double real(double min = -kInf, double max = kInf) const {
    const std::string s = scalar();
    double v = 0.0;
    try {
      std::size_t used = 0;
      v = std::stod(s, &used);
      if (used != s.size()) throw std::invalid_argument(s);
    } catch (const std::exception&) {
      fail("'" + s + "' is not a number");
    }
    if (!std::isfinite(v)) fail("'" + s + "' is not a finite number");
    check_range(v, min, max);
    return v;
  }

  long long integer(double min = -kInf, double max = kInf) const {
    const std::string s = scalar();
    long long v = 0;
    try {
      std::size_t used = 0;
      v = std::stoll(s, &used);
      if (used != s.size()) throw std::invalid_argument(s);
    } catch (const std::exception&) {
      fail("'" + s + "' is not an integer");
    }
    check_range(static_cast<double>(v), min, max);
    return v;
  }

  bool boolean() const {
    const std::string s = scalar();
    if (s == "true" || s == "True" || s == "yes") return true;
    if (s == "false" || s == "False" || s == "no") return false;
    fail("'" + s + "' is not a boolean (true or false)");
  }

  std::vector<double> reals(std::size_t count = 0, double min = -kInf, double max = kInf) const {
    if (!is_sequence()) fail("expected a list of numbers [a, b, ...]");
    if (count && size() != count) fail(fmt::format("expected {} numbers, found {}", count, size()));
    std::vector<double> v;
    for (std::size_t i = 0; i < size(); ++i) v.push_back(at(i).real(min, max));
    return v;
  }

  Vec3 vec3() const {
    const auto v = reals(3);
    return Vec3(v[0], v[1], v[2]);
  }

  template <int N>
  Eigen::Matrix<double, N, N> matrix() const {
    if (!is_sequence() || size() != N) fail(fmt::format("expected a {0}x{0} matrix: {0} rows of {0} numbers", N));
    Eigen::Matrix<double, N, N> m;
    for (int i = 0; i < N; ++i) {
      const auto row = at(i).reals(N);
      for (int j = 0; j < N; ++j) m(i, j) = row[j];
    }
    return m;
  }

  void check_range(double v, double min, double max) const {
    if (v < min || v > max) {
      // A minimum of the smallest positive double stands for "> 0".
      const bool positive = min == std::numeric_limits<double>::min();
      std::string range = positive && std::isfinite(max)             ? fmt::format("in (0, {}]", max)
                          : positive                                 ? std::string("> 0")
                          : std::isfinite(min) && std::isfinite(max) ? fmt::format("in [{}, {}]", min, max)
                          : std::isfinite(min)                       ? fmt::format(">= {}", min)
                                                                     : fmt::format("<= {}", max);
      fail(fmt::format("{} is out of range: expected a value {}", v, range));
    }
  }

 private:
  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
  std::shared_ptr<const Overrides> overrides_;
};

// Smallest positive value accepted where a physical quantity must be > 0.
constexpr double kTiny = std::numeric_limits<double>::min();

// ---- core keys, by their schema (schema.hpp) ----------------------------------

// A key's bounds as Node checks them. An exclusive minimum of 0 is Node's
// "> 0" (kTiny), whose message reads "in (0, 100000]" or "> 0" as before.
double lower(const ParamSpec& p) {
  if (!p.min) return -kInf;
  if (!p.min_exclusive) return *p.min;
  return *p.min == 0.0 ? kTiny : std::nextafter(*p.min, kInf);
}

double upper(const ParamSpec& p) { return p.max.value_or(kInf); }

double real_key(const Node& n, const KeySpec& k) { return n.real(lower(k.param), upper(k.param)); }

long long integer_key(const Node& n, const KeySpec& k) { return n.integer(lower(k.param), upper(k.param)); }

std::vector<double> reals_key(const Node& n, const KeySpec& k, std::size_t count) {
  return n.reals(count, lower(k.param), upper(k.param));
}

double default_real(const KeySpec& k) { return std::get<double>(*k.param.default_value); }

// Refuses the keys of `n` that `s` does not declare, suggesting the nearest.
void allow_section_keys(const Node& n, const SectionSpec& s) { n.allow_keys(key_names(s)); }

// ---- plugin parameters ------------------------------------------------------

// An exclusive lower bound (a length > 0) on a value already within [min, max].
void check_exclusive_min(const Node& n, const ParamSpec& spec, double v) {
  if (spec.min_exclusive && spec.min && v <= *spec.min)
    n.fail(fmt::format("{} is out of range: expected a value > {}", v, *spec.min));
}

ParamValue param_value(const Node& n, const ParamSpec& spec) {
  // An exclusive minimum is checked by check_exclusive_min, whose message says "> min".
  const double lo = spec.min_exclusive ? -kInf : spec.min.value_or(-kInf), hi = spec.max.value_or(kInf);
  switch (spec.type) {
    case ParamType::real: {
      const double v = n.real(lo, hi);
      check_exclusive_min(n, spec, v);
      return v;
    }
    case ParamType::integer: {
      const long long v = n.integer(lo, hi);
      check_exclusive_min(n, spec, static_cast<double>(v));
      return v;
    }
    case ParamType::boolean:
      return n.boolean();
    case ParamType::real_list: {
      auto v = n.reals(0, lo, hi);
      for (std::size_t i = 0; i < v.size(); ++i) check_exclusive_min(n.at(i), spec, v[i]);
      return v;
    }
    case ParamType::string: {
      std::string s = n.scalar();
      if (!spec.choices.empty() && std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end())
        n.fail("'" + s + "' is not allowed" + suggestion_suffix(s, spec.choices));
      return s;
    }
  }
  n.fail("internal: unknown parameter type");
}

// Validates the keys of `n` other than `reserved` against `specs`.
ParamSet validate_params(const Node& n, const std::vector<ParamSpec>& specs, const std::vector<std::string>& reserved,
                         const std::string& owner) {
  std::vector<std::string> allowed = reserved;
  for (const auto& s : specs) allowed.push_back(s.name);
  n.allow_keys(allowed);
  ParamSet params = ParamSet::defaults(specs);
  for (const auto& spec : specs) {
    if (auto v = n.get(spec.name))
      params.set(spec.name, param_value(*v, spec));
    else if (!spec.default_value)
      n.fail("missing required parameter '" + spec.name + "' of " + owner + " (`hydra describe` documents it)");
  }
  return params;
}

PluginChoice plugin_choice(const Node& n, PluginKind kind, const PluginRegistry& registry) {
  PluginChoice c;
  c.where = n.where();
  std::optional<Node> params_node;
  if (n.is_scalar()) {
    c.plugin = n.scalar();
  } else if (n.is_map()) {
    c.plugin = n.require("plugin").scalar();
    params_node = n;
  } else {
    n.fail("expected a plugin name or {plugin: NAME, parameters...}");
  }
  const LoadedPlugin* p = nullptr;
  try {
    p = &registry.get(c.plugin, kind);
  } catch (const InputError& e) {
    (params_node ? params_node->require("plugin") : n).fail(e.what());
  }
  if (params_node) {
    c.params = validate_params(*params_node, p->descriptor.params, {"plugin"}, "plugin '" + c.plugin + "'");
    return c;
  }
  c.params = ParamSet::defaults(p->descriptor.params);
  for (const auto& spec : p->descriptor.params)
    if (!spec.default_value)
      n.fail("missing required parameter '" + spec.name + "' of plugin '" + c.plugin + "': write {plugin: " + c.plugin +
             ", " + spec.name + ": ...} (`hydra describe` documents it)");
  return c;
}

std::vector<PluginChoice> plugin_choices(const Node& n, PluginKind kind, const PluginRegistry& registry) {
  std::vector<PluginChoice> out;
  if (n.is_sequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) out.push_back(plugin_choice(n.at(i), kind, registry));
  } else {
    out.push_back(plugin_choice(n, kind, registry));
  }
  std::set<std::string> seen;
  for (const auto& c : out)
    if (!seen.insert(c.plugin).second) throw InputError(c.where, "plugin '" + c.plugin + "' is listed twice");
  return out;
}

// ---- sections -----------------------------------------------------------------

Environment environment(const std::optional<Node>& n) {
  const SectionSpec& s = section("environment");
  Environment env;
  env.rho = default_real(key(s, "rho"));
  env.g = default_real(key(s, "g"));
  if (!n) return env;
  allow_section_keys(*n, s);
  if (auto v = n->get("rho")) env.rho = real_key(*v, key(s, "rho"));
  if (auto v = n->get("g")) env.g = real_key(*v, key(s, "g"));
  if (auto v = n->get("depth")) {
    const std::string text = v->scalar();
    env.depth = (text == "infinite" || text == "inf") ? kInf : real_key(*v, key(s, "depth"));
  }
  return env;
}

// `x`, `y` or `z` as 0, 1, 2.
int axis_of(const Node& n, const char* what) {
  const std::string s = n.scalar();
  if (s == "x" || s == "y" || s == "z") return s[0] - 'x';
  n.fail("'" + s + "' is not " + what + ": x, y or z");
}

// One step of `transform`: a mapping of one key, rotate, translate, mirror or scale.
MeshTransform mesh_transform(const Node& n) {
  const SectionSpec& s = section("bodies.mesh.transform");
  if (!n.is_map() || n.size() != 1)
    n.fail(
        "expected one step: {rotate: {axis: x|y|z, degrees: D}}, {translate: [dx, dy, dz]}, {mirror: x|y|z} or "
        "{scale: S}");
  allow_section_keys(n, s);
  MeshTransform t;
  t.where = n.where();
  if (auto r = n.get("rotate")) {
    const SectionSpec& rs = section("bodies.mesh.transform.rotate");
    if (!r->is_map()) r->fail("expected {axis: x|y|z, degrees: D}");
    allow_section_keys(*r, rs);
    t.kind = MeshTransform::Kind::rotate;
    t.axis = axis_of(r->require("axis"), "an axis");
    t.degrees = real_key(r->require("degrees"), key(rs, "degrees"));
  } else if (auto d = n.get("translate")) {
    t.kind = MeshTransform::Kind::translate;
    t.offset = d->vec3();
  } else if (auto m = n.get("mirror")) {
    t.kind = MeshTransform::Kind::mirror;
    t.axis = axis_of(*m, "a plane's axis (the plane x = 0, y = 0 or z = 0)");
  } else if (auto f = n.get("scale")) {
    t.kind = MeshTransform::Kind::scale;
    t.factor = real_key(*f, key(s, "scale"));
  } else {
    n.fail("the step has no value");
  }
  return t;
}

// `remesh: {tool: NAME, PARAM: VALUE, ...}`: the remesher plugin of the tool
// and its parameters, validated against its description.
RemeshRequest remesh_request(const Node& r, const PluginRegistry& registry) {
  if (!r.is_map()) r.fail("expected {tool: NAME, PARAM: VALUE, ...} (`hydra plugins` lists the remeshers)");
  RemeshRequest request;
  request.where = r.where();
  const Node tool = r.require("tool");
  request.tool = tool.scalar();
  const LoadedPlugin* p = nullptr;
  try {
    p = &registry.remesher(request.tool);
  } catch (const InputError& e) {
    tool.fail(e.what());
  }
  request.params = validate_params(r, p->descriptor.params, {"tool"}, "remesher '" + request.tool + "'");
  return request;
}

// transform, draft, repair, remesh (schema: bodies.mesh), in MeshChoice::shaping.
void mesh_shaping(const Node& n, MeshChoice& m, const PluginRegistry& registry) {
  const SectionSpec& s = section("bodies.mesh");
  MeshShaping& shaping = m.shaping;
  shaping.check_orientation = !m.file.empty();
  if (auto t = n.get("transform")) {
    if (!t->is_sequence())
      t->fail("expected a list of steps [{rotate: {axis: x, degrees: 180}}, {translate: [0, 0, -1]}]");
    for (std::size_t i = 0; i < t->size(); ++i) shaping.transforms.push_back(mesh_transform(t->at(i)));
  }
  if (auto d = n.get("draft")) shaping.draft = real_key(*d, key(s, "draft")), shaping.draft_where = d->where();
  if (auto r = n.get("repair")) {
    shaping.repair = r->boolean();
    shaping.repair_where = r->where();
  }
  if (auto r = n.get("remesh")) shaping.remesh = remesh_request(*r, registry);
}

MeshChoice mesh_choice(const Node& n, const fs::path& base, const PluginRegistry& registry, bool shaped = true) {
  MeshChoice m;
  m.where = n.where();
  n.expect_map();
  const bool has_file = n.get("file").has_value(), has_generator = n.get("generator").has_value();
  if (has_file == has_generator) n.fail("give exactly one of 'file' (a mesh file) or 'generator' (a mesh generator)");
  const std::vector<std::string> shaping_keys =
      shaped ? std::vector<std::string>{"transform", "draft", "repair", "remesh"} : std::vector<std::string>{};
  if (has_file) {
    std::vector<std::string> allowed{"file", "format"};
    allowed.insert(allowed.end(), shaping_keys.begin(), shaping_keys.end());
    n.allow_keys(allowed);
    const Node file = n.require("file");
    m.file = fs::absolute(base / file.scalar()).lexically_normal();
    if (!fs::is_regular_file(m.file))
      file.fail("mesh file '" + m.file.string() + "' does not exist (paths are relative to the config file)");
    try {
      if (auto f = n.get("format")) {
        m.format = f->scalar();
        m.plugin = registry.mesh_format(m.format).descriptor.name;
      } else {
        std::string ext = m.file.extension().string();  // ".STL" as ".stl": CAD tools write either
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
        const auto& p = registry.mesh_format_for_extension(ext);
        m.plugin = p.descriptor.name;
        m.format = std::get<MeshReaderSpec>(p.descriptor.spec).format;
      }
    } catch (const InputError& e) {
      (n.get("format") ? *n.get("format") : file).fail(e.what());
    }
    if (shaped) mesh_shaping(n, m, registry);
    return m;
  }
  const Node g = n.require("generator");
  m.generator = g.scalar();
  const LoadedPlugin* p = nullptr;
  try {
    p = &registry.generator(m.generator);
  } catch (const InputError& e) {
    g.fail(e.what());
  }
  m.plugin = p->descriptor.name;
  std::vector<std::string> reserved{"generator"};
  reserved.insert(reserved.end(), shaping_keys.begin(), shaping_keys.end());
  m.generator_params = validate_params(n, std::get<GeneratorSpec>(p->descriptor.spec).params, reserved,
                                       "generator '" + m.generator + "'");
  if (shaped) mesh_shaping(n, m, registry);
  return m;
}

MassProperties mass_properties(const Node& n) {
  const SectionSpec& s = section("bodies.mass");
  allow_section_keys(n, s);
  MassProperties mp;
  mp.mass = real_key(n.require("mass"), key(s, "mass"));
  mp.cog = n.require("cog").vec3();
  const auto radii = n.get("radii_of_gyration");
  const auto inertia = n.get("inertia");
  if (radii && inertia) inertia->fail("give either 'radii_of_gyration' or 'inertia', not both");
  if (radii) {
    const auto k = reals_key(*radii, key(s, "radii_of_gyration"), 3);
    mp.inertia = mp.mass * Vec3(k[0] * k[0], k[1] * k[1], k[2] * k[2]).asDiagonal();
  } else if (inertia) {
    mp.inertia = inertia->matrix<3>();
    if (!mp.inertia.isApprox(mp.inertia.transpose(), 1e-12)) inertia->fail("the inertia matrix must be symmetric");
    const double smallest = mp.inertia.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff();
    if (smallest < 0.0)
      inertia->fail(
          fmt::format("the inertia matrix must be positive semi-definite, its smallest principal moment "
                      "is {:.6g} kg m^2; give the inertia about the CoG (kg m^2, I_xx, I_yy, I_zz > 0 "
                      "on the diagonal) or 'radii_of_gyration'",
                      smallest));
  } else {
    n.fail("missing 'radii_of_gyration' [kxx, kyy, kzz] or 'inertia' [[...],[...],[...]] (about the CoG)");
  }
  return mp;
}

// `symmetry: [x, y]` (planes x = 0, y = 0; [] for none) or {x_plane: bool, y_plane: bool}.
Symmetry symmetry_planes(const Node& n) {
  Symmetry s;
  if (n.is_map()) {
    allow_section_keys(n, section("bodies.symmetry"));
    if (auto x = n.get("x_plane")) s.x_plane = x->boolean();
    if (auto y = n.get("y_plane")) s.y_plane = y->boolean();
    return s;
  }
  if (!n.is_sequence()) n.fail("expected a list of symmetry planes [x, y] or {x_plane: true, y_plane: true}");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string plane = n.at(i).scalar();
    if (plane != "x" && plane != "y")
      n.at(i).fail("'" + plane + "' is not a symmetry plane: x (the plane x = 0) or y (y = 0)");
    bool& flag = plane == "x" ? s.x_plane : s.y_plane;
    if (flag) n.at(i).fail("plane '" + plane + "' is listed twice");
    flag = true;
  }
  return s;
}

// `lid: true | false` or `lid: {file: ..., format: ...}` (a lid mesh is read, not generated).
void lid_choice(const Node& n, const fs::path& base, const PluginRegistry& registry, BodyConfig& b) {
  b.lid_where = n.where();
  if (n.is_map()) {
    if (n.get("generator"))
      n.fail("a lid mesh is read from a file: lid: {file: ..., format: ...}; lid: true for the automatic one");
    b.lid = true;
    b.lid_mesh = mesh_choice(n, base, registry, false);
    return;
  }
  const std::string s = n.is_scalar() ? n.scalar() : "";
  if (s == "true" || s == "True" || s == "yes")
    b.lid = true;
  else if (s == "false" || s == "False" || s == "no")
    b.lid = false;
  else
    n.fail("expected lid: true (automatic, from the waterline), false, or {file: ..., format: ...}");
}

BodyConfig body(const Node& n, std::size_t index, const fs::path& base, const PluginRegistry& registry) {
  allow_section_keys(n, section("bodies"));
  BodyConfig b;
  b.where = n.where();
  b.name = n.get("name") ? n.get("name")->scalar() : fmt::format("body{}", index + 1);
  b.mesh = mesh_choice(n.require("mesh"), base, registry);
  if (auto f = n.get("fixed")) b.fixed = f->boolean();
  if (auto m = n.get("mass")) b.mass = mass_properties(*m);
  if (!b.mass && !b.fixed)
    n.fail("body '" + b.name + "' needs 'mass' ({mass, cog, radii_of_gyration}) unless it is 'fixed: true'");
  if (auto r = n.get("reference_point")) b.reference_point = r->vec3();
  if (auto k = n.get("external_stiffness")) b.external_stiffness = k->matrix<6>();
  if (auto c = n.get("external_damping")) b.external_damping = c->matrix<6>();
  b.symmetry_where = b.where;
  if (auto s = n.get("symmetry")) b.symmetry = symmetry_planes(*s), b.symmetry_where = s->where();
  if (auto l = n.get("lid")) lid_choice(*l, base, registry, b);
  return b;
}

// A frequency list entry: a number in the range of `k` (omega or period) or 'infinite'.
double frequency_value(const Node& n, const KeySpec& k) {
  const std::string s = n.scalar();
  if (s == "infinite" || s == "inf") return kInf;
  return real_key(n, k);
}

// {from, to, count}: `count` values evenly spaced from `from` to `to`, both
// included (WAMIT's NPER < 0 / NBETA < 0 give first value and step instead).
// `s` declares the range's keys and bounds (frequencies.range, headings).
std::vector<double> range_values(const Node& n, const SectionSpec& s) {
  allow_section_keys(n, s);
  const double from = real_key(n.require("from"), key(s, "from"));
  const double to = real_key(n.require("to"), key(s, "to"));
  const long long count = integer_key(n.require("count"), key(s, "count"));
  if (to < from) n.require("to").fail(fmt::format("'to' ({}) is smaller than 'from' ({})", to, from));
  if (count == 1 && to != from) n.require("count").fail("a range from != to needs count >= 2");
  std::vector<double> v;
  for (long long i = 0; i < count; ++i) v.push_back(count == 1 ? from : from + (to - from) * i / (count - 1));
  return v;
}

std::vector<double> frequency_values(const Node& n, const KeySpec& k) {
  std::vector<double> v;
  if (n.is_sequence()) {
    // An empty list would run hydrostatics only without a word: absent
    // 'frequencies' says that, an empty list is a mistake.
    if (n.size() == 0)
      n.fail("the list is empty; give at least one frequency, or leave out 'frequencies' for hydrostatics only");
    for (std::size_t i = 0; i < n.size(); ++i) v.push_back(frequency_value(n.at(i), k));
    return v;
  }
  if (!n.is_map()) n.fail("expected a list [a, b, ...] or a range {from, to, count}");
  return range_values(n, section("frequencies.range"));
}

// A frequency listed twice would be solved twice and written twice, and a
// resumed run could not tell its records apart. (A range's values differ.)
void require_distinct(const Node& list, const std::vector<double>& omegas) {
  if (!list.is_sequence()) return;
  for (std::size_t i = 1; i < omegas.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (omegas[i] == omegas[j])
        list.at(i).fail(
            fmt::format("{} is the frequency of entry [{}] too; list each frequency once", list.at(i).scalar(), j));
}

std::vector<double> frequencies(const Node& n) {
  const SectionSpec& s = section("frequencies");
  allow_section_keys(n, s);
  const auto omega = n.get("omega"), period = n.get("period");
  if (omega.has_value() == period.has_value()) n.fail("give exactly one of 'omega' (rad/s) or 'period' (s)");
  std::vector<double> w;
  if (omega) {
    w = frequency_values(*omega, key(s, "omega"));
  } else {
    // WAMIT's convention: period 0 is infinite frequency, infinite period zero frequency.
    for (double T : frequency_values(*period, key(s, "period")))
      w.push_back(T == 0.0 ? kInf : T == kInf ? 0.0 : 2.0 * std::numbers::pi / T);
  }
  require_distinct(omega ? *omega : *period, w);
  return w;
}

// An empty list would solve no diffraction problem without a word (no
// excitation, no RAOs, no drift); a heading listed twice would be written
// twice under one key. Both are mistakes.
std::vector<double> headings(const Node& n) {
  if (n.is_scalar()) return {n.real()};
  if (n.is_map()) return range_values(n, section("headings"));
  if (n.is_sequence() && n.size() == 0)
    n.fail("the list is empty; give at least one heading [deg], or leave out 'headings' for [0]");
  const std::vector<double> v = n.reals();
  for (std::size_t i = 1; i < v.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (v[i] == v[j])
        n.at(i).fail(fmt::format("{} deg is the heading of entry [{}] too; list each heading once", v[i], j));
  return v;
}

// `outputs`; `root` names the place of a default format's refusal when the
// config has no `outputs`.
OutputConfig outputs(const std::optional<Node>& n, const Node& root, const std::string& name,
                     const PluginRegistry& registry) {
  OutputConfig o;
  o.directory = fs::path("out") / name;
  o.formats = run_defaults().formats;  // defaults.yaml
  if (n) {
    const SectionSpec& s = section("outputs");
    allow_section_keys(*n, s);
    if (auto k = n->get("kochin_directions"))
      o.kochin_directions = static_cast<int>(integer_key(*k, key(s, "kochin_directions")));
    if (auto d = n->get("directory")) o.directory = d->scalar();
  }
  if (auto f = n ? n->get("formats") : std::nullopt) {
    o.formats.clear();
    std::vector<Node> items;
    if (f->is_sequence())
      for (std::size_t i = 0; i < f->size(); ++i) items.push_back(f->at(i));
    else
      items.push_back(*f);
    for (const Node& item : items) {
      // `{plugin: NAME, ...}`: the I/O plugin NAME with parameters; it writes
      // the result format of its own name, or its only one.
      if (item.is_map()) {
        const Node name = item.require("plugin");
        const auto writers = registry.entries(name.scalar(), PluginRole::result_writer);
        if (writers.empty()) {
          try {
            registry.result_format(name.scalar());
          } catch (const InputError& e) {
            name.fail(e.what());
          }
          name.fail("'" + name.scalar() + "' is an output format, not an I/O plugin's name: write it alone");
        }
        const auto own = std::find_if(writers.begin(), writers.end(), [&](const LoadedPlugin* w) {
          return entry_name(w->descriptor) == name.scalar();
        });
        if (own == writers.end() && writers.size() != 1) {
          std::vector<std::string> formats;
          for (const LoadedPlugin* w : writers) formats.push_back(entry_name(w->descriptor));
          name.fail(fmt::format("plugin '{}' writes several formats ({}): list them by name", name.scalar(),
                                fmt::join(formats, ", ")));
        }
        const LoadedPlugin& p = own != writers.end() ? **own : *writers.front();
        o.formats.push_back(entry_name(p.descriptor));
        o.format_where.push_back(item.where());
        o.format_params.push_back(
            validate_params(item, p.descriptor.params, {"plugin"}, "output plugin '" + p.descriptor.name + "'"));
        continue;
      }
      const std::string format = item.scalar();
      try {
        const LoadedPlugin& p = registry.result_format(format);
        o.format_params.push_back(ParamSet::defaults(p.descriptor.params));
      } catch (const InputError& e) {
        item.fail(e.what());
      }
      o.formats.push_back(format);
      o.format_where.push_back(item.where());
    }
  } else {
    // A default format is refused like a listed one, by `hydra check` too
    // (`hydra run` alone refused it, without a place): at `outputs`, or the file.
    for (const auto& format : o.formats) {
      try {
        o.format_params.push_back(ParamSet::defaults(registry.result_format(format).descriptor.params));
        o.format_where.push_back(n ? n->where() : SourceLocation{root.file()});
      } catch (const InputError&) {
        const std::string why = fmt::format(
            "no I/O plugin provides the default output format '{}' ({}; `hydra "
            "plugins` lists those found); install its plugin, or list the formats to "
            "write in outputs.formats",
            format, run_defaults().formats_where.str());
        if (n) n->fail(why);
        throw InputError(SourceLocation{root.file()}, "outputs: " + why);
      }
    }
  }
  return o;
}

// `solver: {method: automatic | lu | mixed | gmres, tolerance: 1e-10, max_iterations: N}`
// (linear_solve.hpp). The tolerance is a relative residual: below 1e-14 it is
// under double round-off in the residual itself, above 1e-3 the results
// would be no better than a coarse mesh's.
LinearSolveOptions linear_solver(const std::optional<Node>& n) {
  const SectionSpec& s = section("solver");
  LinearSolveOptions o;
  o.tolerance = default_real(key(s, "tolerance"));
  if (!n) return o;
  if (!n->is_map()) n->fail("expected a mapping {method: automatic | lu | mixed | gmres, tolerance: 1e-10}");
  allow_section_keys(*n, s);
  if (auto m = n->get("method")) {
    const std::string s = m->scalar();
    if (!parse_linear_method(s, o.method))
      m->fail("'" + s + "' is not a linear solver (automatic, lu, mixed or gmres)" +
              suggestion_suffix(s, linear_method_names()));
  }
  if (auto t = n->get("tolerance")) o.tolerance = real_key(*t, key(s, "tolerance"));
  if (auto k = n->get("max_iterations")) o.max_iterations = static_cast<int>(integer_key(*k, key(s, "max_iterations")));
  return o;
}

// `parallel: {threads: automatic | N, frequencies: automatic | true | false}`.
ParallelConfig parallel(const std::optional<Node>& n) {
  const SectionSpec& spec = section("parallel");
  ParallelConfig p;
  if (!n) return p;
  allow_section_keys(*n, spec);
  if (auto t = n->get("threads")) {
    const std::string s = t->scalar();
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) {
      if (s != "automatic") t->fail("'" + s + "' is not a number of threads: expected automatic or an integer >= 1");
    } else {
      p.threads = static_cast<int>(integer_key(*t, key(spec, "threads")));
    }
  }
  if (auto f = n->get("frequencies")) {
    const std::string s = f->scalar();
    if (s == "true" || s == "True" || s == "yes")
      p.frequencies = ConcurrentFrequencies::yes;
    else if (s == "false" || s == "False" || s == "no")
      p.frequencies = ConcurrentFrequencies::no;
    else if (s != "automatic")
      f->fail("'" + s +
              "' is not allowed: expected automatic (by problem size and memory), true (several "
              "frequencies at once, one thread each) or false (one at a time on all threads)");
  }
  return p;
}

// `text`: the file's text, parsed (and kept: RunConfig::text).
YAML::Node parse_yaml(const fs::path& file, const std::string& text) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(SourceLocation{file.string(), e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
  }
}

// Sets `KEY=VALUE` (KEY a dotted path, a list index as a number:
// bodies.0.lid) in the parsed file; VALUE is YAML ("[1, 2]", "{a: 1}", "true").
// Returns the key path as error messages spell it ("bodies[0].lid").
std::string apply_override(YAML::Node& root, const fs::path& file, const std::string& option) {
  const auto fail = [&](const std::string& what) -> void {
    throw InputError(SourceLocation{file.string() + ": --set " + option}, what);
  };
  const std::size_t eq = option.find('=');
  if (eq == std::string::npos || eq == 0) fail("expected KEY=VALUE, e.g. --set frequencies.omega=[0.5, 1.0]");
  YAML::Node value;
  try {
    value = YAML::Load(option.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    fail("YAML syntax error in the value: " + e.msg);
  }
  std::vector<std::string> keys;
  std::stringstream path(option.substr(0, eq));
  for (std::string key; std::getline(path, key, '.');) {
    if (key.empty()) fail("empty key in '" + option.substr(0, eq) + "'");
    keys.push_back(key);
  }
  std::string spelled;
  // yaml-cpp nodes are handles: assigning to `node` would rebind, not descend.
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i < keys.size(); ++i) {
    YAML::Node parent = chain.back();
    const bool index = !keys[i].empty() && std::all_of(keys[i].begin(), keys[i].end(), ::isdigit);
    if (index && !parent.IsSequence()) fail("'" + spelled + "' is not a list, it has no element " + keys[i]);
    if (index && std::stoul(keys[i]) >= parent.size())
      fail(fmt::format("'{}' has {} elements, no element {}", spelled, parent.size(), keys[i]));
    if (!index && parent.IsDefined() && !parent.IsNull() && !parent.IsMap())
      fail("'" + spelled + "' is not a mapping, it has no key '" + keys[i] + "'");
    spelled += index ? "[" + keys[i] + "]" : (spelled.empty() ? "" : ".") + keys[i];
    if (i + 1 == keys.size()) {
      if (index)
        parent[std::stoul(keys[i])] = value;
      else
        parent[keys[i]] = value;
    } else {
      chain.push_back(index ? parent[std::stoul(keys[i])] : parent[keys[i]]);
    }
  }
  return spelled;
}

}  // namespace

RemeshRequest remesh_option(const std::string& text, const PluginRegistry& registry) {
  const std::string where = "--remesh '" + text + "'";
  const Node root(parse_yaml(where, text), std::make_shared<std::string>(where), "", std::make_shared<Overrides>());
  return remesh_request(root, registry);
}

RunConfig load_config(const fs::path& file, PluginRegistry& registry, const std::vector<std::string>& overrides) {
  RunConfig c;
  c.file = fs::absolute(file);
  const fs::path base = c.file.parent_path();
  if (!fs::is_regular_file(file)) throw InputError(SourceLocation{file.string()}, "config file not found");
  c.text = text::read_file(file, "config");
  YAML::Node yaml = parse_yaml(file, c.text);
  auto set = std::make_shared<Overrides>();
  for (const auto& option : overrides) set->emplace_back(apply_override(yaml, file, option), option);
  const Node root(yaml, std::make_shared<std::string>(file.string()), "", set);
  if (!root.is_map()) root.fail("the config must be a mapping of keys (name, environment, bodies, ...)");
  allow_section_keys(root, section("config"));

  // Plugins first: the rest is validated against their descriptors.
  if (auto p = root.get("plugins")) {
    allow_section_keys(*p, section("plugins"));
    if (auto paths = p->get("paths")) {
      if (!paths->is_sequence()) paths->fail("expected a list of directories");
      for (std::size_t i = 0; i < paths->size(); ++i)
        c.plugin_paths.push_back(fs::absolute(base / paths->at(i).scalar()).lexically_normal());
    }
  }
  for (const auto& p : c.plugin_paths) registry.add_search_path(p);
  registry.load_all();

  c.name = root.get("name") ? root.get("name")->scalar() : c.file.stem().string();
  c.environment = environment(root.get("environment"));
  const Node bodies = root.require("bodies");
  if (!bodies.is_sequence() || bodies.size() == 0) bodies.fail("expected a list of one or more bodies");
  std::set<std::string> names;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    c.bodies.push_back(body(bodies.at(i), i, base, registry));
    if (!names.insert(c.bodies.back().name).second)
      bodies.at(i).fail("two bodies are named '" + c.bodies.back().name + "'; body names must be unique");
  }
  if (auto f = root.get("frequencies")) c.omegas = frequencies(*f);
  c.headings_deg = root.get("headings") ? headings(*root.get("headings")) : std::vector<double>{0.0};
  if (auto g = root.get("green")) c.greens = plugin_choices(*g, PluginKind::green, registry);
  if (!c.omegas.empty() && c.greens.empty()) {
    // Without 'green', the Green function that suits the depth (defaults.yaml).
    const RunDefaults& defaults = run_defaults();
    const std::string name = c.environment.deep() ? defaults.infinite_depth_green : defaults.finite_depth_green;
    const Node where = root.require("frequencies");
    try {
      c.greens.push_back(PluginChoice{name, ParamSet::defaults(registry.get(name, PluginKind::green).descriptor.params),
                                      where.where()});
    } catch (const InputError& e) {
      where.fail(fmt::format("no 'green' given, and the default ({}): {}", defaults.green_where.str(), e.what()));
    }
  }
  if (auto d = root.get("drift"); d && !(d->is_sequence() && d->size() == 0))
    c.drifts = plugin_choices(*d, PluginKind::drift, registry);
  c.outputs = outputs(root.get("outputs"), root, c.name, registry);
  c.linear_solver = linear_solver(root.get("solver"));
  c.parallel = parallel(root.get("parallel"));
  return c;
}

}  // namespace hydra
