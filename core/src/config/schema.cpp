#include "config/schema.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "hydra/error.hpp"

namespace hydra {

namespace {

// Builds a KeySpec by named steps, so that each declaration below reads as
// its documentation does (and no aggregate leaves a member to position).
class Key {
 public:
  Key(std::string name, ParamType type, std::string doc) {
    k_.param.name = std::move(name);
    k_.param.type = type;
    k_.param.doc = std::move(doc);
  }
  Key& unit(std::string u) { return k_.param.unit = std::move(u), *this; }
  Key& value(ParamValue v) { return k_.param.default_value = std::move(v), *this; }
  Key& fallback(std::string text) { return k_.default_text = std::move(text), *this; }
  Key& min(double v) { return k_.param.min = v, *this; }
  Key& max(double v) { return k_.param.max = v, *this; }
  Key& above(double v) { return k_.param.min = v, k_.param.min_exclusive = true, *this; }  // > v
  Key& choices(std::vector<std::string> c) { return k_.param.choices = std::move(c), *this; }
  Key& forms(std::string f) { return k_.forms = std::move(f), *this; }
  Key& required() { return k_.required = true, *this; }
  operator KeySpec() const { return k_; }  // NOLINT(google-explicit-constructor): the declarations' last step

 private:
  KeySpec k_;
};

constexpr ParamType kReal = ParamType::real, kInteger = ParamType::integer, kBoolean = ParamType::boolean,
                    kString = ParamType::string, kList = ParamType::real_list;

SectionSpec top_level() {
  return {"config",
          "",
          "the top level of a run configuration",
          {Key("name", kString, "name of the run, used in the default output directory").fallback("the file's stem"),
           Key("environment", kString, "water and gravity (`hydra describe environment`)")
               .forms("mapping")
               .fallback("each key's default"),
           Key("bodies", kString, "one entry per body; all bodies interact in one solve (`hydra describe bodies`)")
               .forms("list of mappings")
               .required(),
           Key("frequencies", kString, "`omega` or `period`; absent: hydrostatics only (an empty list is an error)")
               .forms("mapping")
               .fallback("absent"),
           Key("headings", kReal,
               "wave headings, WAMIT convention (docs/conventions.md); a list is not empty and names each "
               "heading once")
               .unit("deg")
               .forms("number, list or `{from, to, count}`")
               .value(std::vector<double>{0.0}),
           Key("green", kString, "Green-function plugin(s); a list runs each and compares them")
               .forms("plugin or list")
               .fallback("by depth (defaults.yaml: `deep_water`, `finite_depth`)"),
           Key("drift", kString,
               "mean drift methods (`near_field`, `far_field`, `middle_field`), compared in "
               "`drift_comparison.csv`; empty or absent: no drift")
               .forms("plugin or list")
               .fallback("none"),
           Key("outputs", kString, "where and in which formats results are written")
               .forms("mapping")
               .fallback("`out/<name>`, defaults.yaml's formats"),
           Key("plugins", kString, "`paths: [DIR, ...]`, extra plugin directories").forms("mapping").fallback("none"),
           Key("solver", kString, "how the boundary-integral systems are solved")
               .forms("mapping")
               .fallback("`{method: automatic, tolerance: 1e-10}`"),
           Key("parallel", kString, "threads, and whether several frequencies are solved at once")
               .forms("mapping")
               .fallback("`{threads: automatic, frequencies: automatic}`")}};
}

SectionSpec environment() {
  return {"environment",
          "environment",
          "water and gravity",
          {Key("rho", kReal, "water density").unit("kg/m^3").value(1000.0).above(0).max(1e5),
           Key("g", kReal, "gravitational acceleration").unit("m/s^2").value(9.81).above(0).max(1e3),
           Key("depth", kReal, "water depth; `infinite` (or `inf`): deep water")
               .unit("m")
               .forms("real or `infinite`")
               .fallback("`infinite`")
               .above(0)}};
}

SectionSpec bodies() {
  return {"bodies",
          "bodies[i]",
          "one body: its mesh, mass and what is added to its equations",
          {Key("name", kString, "the body's name, unique").fallback("`body1`, `body2`, ..."),
           Key("mesh", kString, "the hull (`hydra describe bodies.mesh`)")
               .forms("`{file: PATH, format: NAME}` or `{generator: NAME, PARAM: VALUE, ...}`")
               .required(),
           Key("mass", kString, "mass properties about the CoG in body axes (`hydra describe bodies.mass`)")
               .forms("mapping")
               .fallback("required unless `fixed`"),
           Key("fixed", kBoolean, "the body does not move (diffraction only; RAOs are zero)").value(false),
           Key("reference_point", kList, "point that moments and rotations refer to")
               .unit("m")
               .forms("[x, y, z]")
               .fallback("the CoG"),
           Key("external_stiffness", kList, "added to the restoring matrix (SI, about the reference point)")
               .forms("6x6 matrix")
               .fallback("zeros"),
           Key("external_damping", kList, "added to the radiation damping (SI)").forms("6x6 matrix").fallback("zeros"),
           Key("symmetry", kString, "vertical symmetry planes of the full mesh: x the plane x = 0, y the plane y = 0")
               .forms("`[x, y]` or `{x_plane: BOOL, y_plane: BOOL}`")
               .fallback("none (a half mesh's file planes)"),
           Key("lid", kBoolean,
               "interior free-surface lid for irregular-frequency removal: `true` builds it from "
               "the waterline, a mapping reads it")
               .forms("boolean or `{file: PATH, format: NAME}`")
               .value(false)}};
}

SectionSpec mesh() {
  return {
      "bodies.mesh",
      "bodies[i].mesh",
      "exactly one of `file` or `generator`",
      {Key("file", kString, "mesh file, relative to the config file"),
       Key("format", kString, "mesh format (`hydra plugins`); with `file` only").fallback("by the file's extension"),
       Key("generator", kString, "mesh generator, given its parameters beside it (`hydra describe primitives`)"),
       Key("repair", kBoolean,
           "mend what CAD exports break (slivers, double walls, fins, orientation, small holes) before the transforms, "
           "and report it")
           .value(false),
       Key("transform", kString,
           "steps applied in order after reading, about the origin (`hydra describe bodies.mesh.transform`)")
           .forms("list of `{rotate: {axis, degrees}}`, `{translate: [dx, dy, dz]}`, `{mirror: x|y|z}`, `{scale: S}`")
           .fallback("none"),
       Key("draft", kReal, "after the transforms, the mesh is moved in z to put its lowest point at z = -draft")
           .unit("m")
           .above(0)
           .fallback("none (as placed)"),
       Key("remesh", kString,
           "remesh the clipped hull (its half y >= 0 with `symmetry: [y]`) with a remesher plugin and its parameters "
           "(docs/meshing.md)")
           .forms("`{tool: NAME, PARAM: VALUE, ...}`")
           .fallback("none")}};
}

SectionSpec mesh_transform() {
  return {"bodies.mesh.transform",
          "bodies[i].mesh.transform[j]",
          "one step of `transform`, a mapping of one of these keys",
          {Key("rotate", kString,
               "right-handed rotation about an axis through the origin "
               "(`hydra describe bodies.mesh.transform.rotate`)")
               .forms("`{axis: x|y|z, degrees: D}`"),
           Key("translate", kList, "shift of every vertex").unit("m").forms("[dx, dy, dz]"),
           Key("mirror", kString,
               "reflection in the plane x = 0, y = 0 or z = 0; every panel's vertex order is reversed so "
               "that the normals still point out of the body")
               .choices({"x", "y", "z"}),
           Key("scale", kReal, "every coordinate multiplied by S (a CAD file in mm: 0.001)").above(0)}};
}

SectionSpec mesh_rotation() {
  return {"bodies.mesh.transform.rotate",
          "bodies[i].mesh.transform[j].rotate",
          "a rotation about an axis through the origin, right-handed",
          {Key("axis", kString, "the axis").choices({"x", "y", "z"}).required(),
           Key("degrees", kReal, "the angle, right-handed: anticlockwise seen from the positive end of the axis")
               .unit("deg")
               .required()}};
}

SectionSpec mass() {
  return {"bodies.mass",
          "bodies[i].mass",
          "mass properties, about the CoG in body axes",
          {Key("mass", kReal, "the body's mass").unit("kg").above(0).required(),
           Key("cog", kList, "centre of gravity").unit("m").forms("[x, y, z]").required(),
           Key("radii_of_gyration", kList, "radii of gyration about the CoG; or `inertia`, not both")
               .unit("m")
               .forms("[kxx, kyy, kzz]")
               .min(0),
           Key("inertia", kList,
               "inertia matrix about the CoG, symmetric positive semi-definite; or "
               "`radii_of_gyration`")
               .unit("kg m^2")
               .forms("3x3 matrix")}};
}

SectionSpec symmetry() {
  return {"bodies.symmetry",
          "bodies[i].symmetry",
          "the mapping form of `symmetry` (or a list `[x, y]`)",
          {Key("x_plane", kBoolean, "the mesh is symmetric about the plane x = 0").value(false),
           Key("y_plane", kBoolean, "the mesh is symmetric about the plane y = 0").value(false)}};
}

SectionSpec frequencies() {
  return {"frequencies",
          "frequencies",
          "exactly one of `omega` or `period`",
          {Key("omega", kReal, "wave frequencies; `0` and `infinite` are the limiting frequencies")
               .unit("rad/s")
               .forms("list or `{from, to, count}` (`hydra describe frequencies.range`)")
               .min(0),
           Key("period", kReal, "wave periods; `0` means infinite frequency and `infinite` zero frequency (WAMIT)")
               .unit("s")
               .forms("list or `{from, to, count}`")
               .min(0)}};
}

// {from, to, count}: `count` values evenly spaced, both ends included.
SectionSpec range(std::string name, std::string location, std::string summary, const std::string& unit,
                  std::optional<double> min) {
  Key from("from", kReal, "first value"), to("to", kReal, "last value, >= from");
  from.unit(unit).required();
  to.unit(unit).required();
  if (min) from.min(*min), to.min(*min);
  return {std::move(name),
          std::move(location),
          std::move(summary),
          {from, to, Key("count", kInteger, "number of values; 1 only when from = to").min(1).max(100000).required()}};
}

SectionSpec linear_solver() {
  return {"solver",
          "solver",
          "how the boundary-integral systems are solved",
          {Key("method", kString,
               "`lu`: dense complex LU; `mixed`: LU in single precision refined in double; "
               "`gmres`: restarted GMRES, block-Jacobi preconditioner; `automatic`: the fastest "
               "for each system's size")
               .value(std::string("automatic"))
               .choices({"automatic", "lu", "mixed", "gmres"}),
           Key("tolerance", kReal, "relative residual every right-hand side must reach (`mixed`, `gmres`)")
               .value(1e-10)
               .min(1e-14)
               .max(1e-3),
           Key("max_iterations", kInteger, "refinement steps or iterations before the system is solved by the LU")
               .fallback("10 (`mixed`), 300 (`gmres`)")
               .min(1)
               .max(100000)}};
}

SectionSpec parallel() {
  return {"parallel",
          "parallel",
          "how a frequency sweep uses the threads",
          {Key("threads", kInteger,
               "threads of the run (assembly, LU, drift); `automatic`: `OMP_NUM_THREADS` when "
               "set, else the cores the process may run on")
               .forms("`automatic` or an integer")
               .fallback("`automatic`")
               .min(1)
               .max(4096),
           Key("frequencies", kString,
               "`false`: one frequency at a time on all threads; `true`: up to `threads` at "
               "once, one thread each; `automatic`: by problem size and memory")
               .value(std::string("automatic"))
               .choices({"automatic", "true", "false"})}};
}

SectionSpec outputs() {
  return {"outputs",
          "outputs",
          "where and in which formats results are written",
          {Key("directory", kString, "output directory, relative to the working directory; created if missing")
               .fallback("`out/<name>`"),
           Key("formats", kString,
               "result writers (`hydra plugins`); `{plugin: NAME, PARAM: VALUE, ...}` gives one "
               "its parameters")
               .forms("format, `{plugin: NAME, ...}` or a list of them")
               .fallback("defaults.yaml's (`[csv, json]`)"),
           Key("kochin_directions", kInteger, "> 0: also write `kochin.csv` at this many equally spaced directions")
               .value(0LL)
               .min(0)
               .max(100000)}};
}

SectionSpec plugins() {
  return {"plugins",
          "plugins",
          "where else plugins are found",
          {Key("paths", kString,
               "extra plugin directories, relative to the config file, searched after "
               "HYDRA_PLUGIN_PATH")
               .forms("list of directories")
               .fallback("none")}};
}

std::vector<SectionSpec> all_sections() {
  return {top_level(),
          environment(),
          bodies(),
          mesh(),
          mesh_transform(),
          mesh_rotation(),
          mass(),
          symmetry(),
          frequencies(),
          range("frequencies.range", "frequencies.omega | frequencies.period", "a range of frequencies or periods", "",
                0.0),
          range("headings", "headings", "a range of headings (or one number, or a list)", "deg", std::nullopt),
          linear_solver(),
          parallel(),
          outputs(),
          plugins()};
}

}  // namespace

const std::vector<SectionSpec>& config_sections() {
  static const std::vector<SectionSpec> sections = all_sections();
  return sections;
}

const SectionSpec* find_section(const std::string& name) {
  const std::string wanted = name == "top" ? "config" : name;
  for (const auto& s : config_sections())
    if (s.name == wanted) return &s;
  return nullptr;
}

const SectionSpec& section(const std::string& name) {
  if (const SectionSpec* s = find_section(name)) return *s;
  throw Error("internal: no config section '" + name + "'");
}

const KeySpec& key(const SectionSpec& s, const std::string& name) {
  for (const auto& k : s.keys)
    if (k.param.name == name) return k;
  throw Error("internal: no key '" + name + "' in config section '" + s.name + "'");
}

std::vector<std::string> key_names(const SectionSpec& s) {
  std::vector<std::string> names;
  for (const auto& k : s.keys) names.push_back(k.param.name);
  return names;
}

std::vector<std::string> section_names() {
  std::vector<std::string> names;
  for (const auto& s : config_sections()) names.push_back(s.name);
  return names;
}

std::string key_location(const SectionSpec& s, const KeySpec& k) {
  return s.location.empty() ? k.param.name : s.location + "." + k.param.name;
}

std::string type_text(const KeySpec& k) { return k.forms.empty() ? to_string(k.param.type) : k.forms; }

std::string default_text(const KeySpec& k) {
  if (!k.default_text.empty()) return k.default_text;
  if (k.required) return "required";
  if (!k.param.default_value) return "";
  // Strings as written in YAML, without to_string's quotes.
  if (const auto* s = std::get_if<std::string>(&*k.param.default_value)) return *s;
  return to_string(*k.param.default_value);
}

std::string range_text(const ParamSpec& p) {
  if (!p.choices.empty()) return fmt::format("{}", fmt::join(p.choices, ", "));
  const char open = p.min_exclusive ? '(' : '[';
  if (p.min && p.max) return fmt::format("{}{}, {}]", open, *p.min, *p.max);
  if (p.min) return fmt::format("{} {}", p.min_exclusive ? ">" : ">=", *p.min);
  if (p.max) return fmt::format("<= {}", *p.max);
  return "";
}

KeySpec as_key(const ParamSpec& p) {
  KeySpec k;
  k.param = p;
  k.required = !p.default_value;
  return k;
}

}  // namespace hydra
