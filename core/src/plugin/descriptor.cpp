#include "hydra/plugin/descriptor.hpp"

#include <fmt/format.h>

namespace hydra {

const char* to_string(PluginKind kind) {
  switch (kind) {
    case PluginKind::green:
      return "green";
    case PluginKind::drift:
      return "drift";
    case PluginKind::io:
      return "io";
  }
  return "?";
}

const char* to_string(PluginRole role) {
  switch (role) {
    case PluginRole::green_function:
      return "green function";
    case PluginRole::drift_method:
      return "drift method";
    case PluginRole::mesh_reader:
      return "mesh reader";
    case PluginRole::mesh_writer:
      return "mesh writer";
    case PluginRole::mesh_generator:
      return "mesh generator";
    case PluginRole::result_writer:
      return "result writer";
    case PluginRole::result_reader:
      return "result reader";
    case PluginRole::mesh_remesher:
      return "mesh remesher";
  }
  return "?";
}

const char* to_string(ParamType type) {
  switch (type) {
    case ParamType::real:
      return "real";
    case ParamType::integer:
      return "integer";
    case ParamType::boolean:
      return "boolean";
    case ParamType::string:
      return "string";
    case ParamType::real_list:
      return "list of reals";
  }
  return "?";
}

namespace {
struct Render {
  std::string operator()(bool b) const { return b ? "true" : "false"; }
  std::string operator()(long long i) const { return std::to_string(i); }
  std::string operator()(double d) const { return fmt::format("{}", d); }
  std::string operator()(const std::string& s) const { return "'" + s + "'"; }
  std::string operator()(const std::vector<double>& v) const { return fmt::format("[{}]", fmt::join(v, ", ")); }
};
}  // namespace

std::string to_string(const ParamValue& value) { return std::visit(Render{}, value); }

namespace {
struct EntryName {
  const PluginDescriptor& d;
  const std::string& operator()(const GreenFunctionSpec&) const { return d.name; }
  const std::string& operator()(const DriftMethodSpec&) const { return d.name; }
  const std::string& operator()(const GeneratorSpec& s) const { return s.name; }
  const std::string& operator()(const RemesherSpec& s) const { return s.tool; }
  template <class FormatSpec>
  const std::string& operator()(const FormatSpec& s) const {
    return s.format;
  }
};
}  // namespace

const std::string& entry_name(const PluginDescriptor& descriptor) {
  return std::visit(EntryName{descriptor}, descriptor.spec);
}

const ParamSpec* find_param(const std::vector<ParamSpec>& specs, const std::string& name) {
  for (const auto& s : specs)
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace hydra
