#include "config/describe.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "hydra/error.hpp"
#include "hydra/util/suggest.hpp"

namespace hydra {

namespace {

using nlohmann::ordered_json;

// ---- one key or parameter ---------------------------------------------------------

// The text line `hydra describe` has always printed for a parameter:
// "radius (real, m, default 1, range (0, inf]): doc".
std::string text_line(const KeySpec& k, const std::string& indent) {
  const ParamSpec& p = k.param;
  std::string line = fmt::format("{}{} ({}", indent, p.name, type_text(k));
  if (!p.unit.empty()) line += ", " + p.unit;
  line += !k.default_text.empty() ? ", default " + k.default_text
          : k.required            ? ", required"
          : p.default_value       ? ", default " + to_string(*p.default_value)
                                  : ", optional";
  if (p.min || p.max)
    line += fmt::format(", range {}{}, {}]", p.min_exclusive ? "(" : "[", p.min ? fmt::format("{}", *p.min) : "-inf",
                        p.max ? fmt::format("{}", *p.max) : "inf");
  if (!p.choices.empty()) line += fmt::format(", one of {}", fmt::join(p.choices, "|"));
  return fmt::format("{}): {}\n", line, p.doc);
}

// A table cell: a `|` would end it.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string code_or_blank(const std::string& text) { return text.empty() ? "" : "`" + text + "`"; }

// A default that is a value is code (`1000`); a described one is prose, as written.
std::string default_cell(const KeySpec& k) {
  if (!k.default_text.empty() || k.required || !k.param.default_value) return default_text(k);
  return code_or_blank(default_text(k));
}

const char* const kTableHead = "| key | type | unit | default | range/choices | meaning |\n|---|---|---|---|---|---|\n";

std::string markdown_row(const KeySpec& k) {
  return fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", k.param.name, cell(type_text(k)), cell(k.param.unit),
                     cell(default_cell(k)), cell(range_text(k.param)), cell(k.param.doc));
}

std::string markdown_table(const std::vector<KeySpec>& keys) {
  std::string out = kTableHead;
  for (const auto& k : keys) out += markdown_row(k);
  return out;
}

ordered_json value_json(const ParamValue& v) {
  return std::visit([](const auto& x) { return ordered_json(x); }, v);
}

ordered_json key_json(const KeySpec& k, const std::string& location) {
  const ParamSpec& p = k.param;
  ordered_json j;
  j["name"] = p.name;
  j["location"] = location;
  j["type"] = to_string(p.type);
  j["forms"] = k.forms;
  j["unit"] = p.unit;
  j["required"] = k.required;
  j["default"] = p.default_value && k.default_text.empty() ? value_json(*p.default_value)
                 : k.default_text.empty()                  ? ordered_json(nullptr)
                                                           : ordered_json(k.default_text);
  j["min"] = p.min ? ordered_json(*p.min) : ordered_json(nullptr);
  j["max"] = p.max ? ordered_json(*p.max) : ordered_json(nullptr);
  j["min_exclusive"] = p.min_exclusive;
  j["choices"] = p.choices;
  j["range"] = range_text(p);
  j["doc"] = p.doc;
  return j;
}

std::vector<KeySpec> as_keys(const std::vector<ParamSpec>& params) {
  std::vector<KeySpec> keys;
  for (const auto& p : params) keys.push_back(as_key(p));
  return keys;
}

// ---- one plugin entry ---------------------------------------------------------------

// What a plugin entry is, where the config names it, and its parameters.
struct EntryView {
  std::string role;      // "generator", "result writer", ...
  std::string provides;  // the name it is found by in its role
  std::string location;  // where its parameters are given ("" for none)
  std::string detail;    // extensions, summary, ...
  std::vector<ParamSpec> params;
};

std::string extension_list(const std::vector<std::string>& extensions) {
  return fmt::format("{}", fmt::join(extensions, ", "));
}

EntryView entry_view(const PluginDescriptor& d) {
  EntryView v{to_string(d.role), entry_name(d), "", "", d.params};
  if (const auto* r = std::get_if<MeshReaderSpec>(&d.spec)) {
    v.location = "bodies[i].mesh.format", v.detail = extension_list(r->extensions);
  } else if (const auto* w = std::get_if<MeshWriterSpec>(&d.spec)) {
    v.location = "hydra mesh-convert --out-format", v.detail = extension_list(w->extensions);
  } else if (const auto* g = std::get_if<GeneratorSpec>(&d.spec)) {
    v.role = "generator", v.location = "bodies[i].mesh", v.detail = g->summary, v.params = g->params;
  } else if (const auto* rw = std::get_if<ResultWriterSpec>(&d.spec)) {
    v.location = "outputs.formats";
    if (rw->needs_panel_fields) v.detail = "needs panel fields (the run keeps every panel's pressure per frequency)";
  } else if (const auto* rr = std::get_if<ResultReaderSpec>(&d.spec)) {
    v.location = "hydra compare (defaults.yaml: compare)", v.params = rr->params;
  } else if (const auto* rm = std::get_if<RemesherSpec>(&d.spec)) {
    v.role = "remesher", v.location = "bodies[i].mesh.remesh", v.detail = rm->summary;
  } else {
    v.location = d.kind == PluginKind::green ? "green" : "drift";
  }
  return v;
}

// The text `hydra describe NAME` has always printed for an entry.
std::string entry_text(const PluginDescriptor& d, const EntryView& v) {
  std::string out;
  if (std::holds_alternative<MeshReaderSpec>(d.spec) || std::holds_alternative<MeshWriterSpec>(d.spec))
    return fmt::format("{}: {} ({})\n", v.role, v.provides, v.detail);
  if (std::holds_alternative<GeneratorSpec>(d.spec))
    out = fmt::format("generator:   {}: {}\n", v.provides, v.detail);
  else if (std::holds_alternative<RemesherSpec>(d.spec))
    out = fmt::format("remesher: tool {} (bodies[i].mesh.remesh.tool): {}\n", v.provides, v.detail);
  else if (std::holds_alternative<ResultWriterSpec>(d.spec))
    out = fmt::format("result writer: {} (outputs.formats){}\n", v.provides, v.detail.empty() ? "" : "; " + v.detail);
  else if (std::holds_alternative<ResultReaderSpec>(d.spec))
    out = fmt::format("result reader: {} (hydra compare)\n", v.provides);
  else
    out = fmt::format("{}: {}\n", v.role, v.provides);
  for (const auto& k : as_keys(v.params)) out += text_line(k, "  ");
  return out;
}

std::string entry_markdown(const EntryView& v) {
  std::string out = fmt::format("\n## {} `{}`\n\n", v.role, v.provides);
  if (!v.detail.empty()) out += v.detail + "\n\n";
  if (v.params.empty()) return out + fmt::format("Config: `{}`. No parameters.\n", v.location);
  return out + fmt::format("Parameters, at `{}`:\n\n", v.location) + markdown_table(as_keys(v.params));
}

ordered_json entry_json(const EntryView& v) {
  ordered_json j;
  j["role"] = v.role;
  j["provides"] = v.provides;
  j["location"] = v.location;
  j["detail"] = v.detail;
  j["parameters"] = ordered_json::array();
  for (const auto& k : as_keys(v.params)) j["parameters"].push_back(key_json(k, v.location));
  return j;
}

std::vector<std::string> describable_names(const PluginRegistry& registry) {
  std::vector<std::string> names;
  for (const auto& p : registry.plugins())
    if (std::find(names.begin(), names.end(), p.descriptor.name) == names.end()) names.push_back(p.descriptor.name);
  for (const auto& s : section_names()) names.push_back(s);
  names.push_back("top");
  return names;
}

}  // namespace

std::vector<std::string> describe_format_names() { return {"text", "markdown", "json"}; }

DescribeFormat describe_format(const std::string& name) {
  if (name == "text") return DescribeFormat::text;
  if (name == "markdown") return DescribeFormat::markdown;
  if (name == "json") return DescribeFormat::json;
  throw InputError("--format: unknown format '" + name + "'" + suggestion_suffix(name, describe_format_names()));
}

std::string describe_section(const SectionSpec& s, DescribeFormat format) {
  if (format == DescribeFormat::markdown) return markdown_table(s.keys);
  if (format == DescribeFormat::json) {
    ordered_json j;
    j["section"] = s.name;
    j["location"] = s.location;
    j["summary"] = s.summary;
    j["keys"] = ordered_json::array();
    for (const auto& k : s.keys) j["keys"].push_back(key_json(k, key_location(s, k)));
    return j.dump(2) + "\n";
  }
  std::string out = fmt::format("section:     {}\nlocation:    {}\nsummary:     {}\n", s.name,
                                s.location.empty() ? "(top level)" : s.location, s.summary);
  for (const auto& k : s.keys) out += text_line(k, "  ");
  return out;
}

std::string describe_plugin(const std::vector<const LoadedPlugin*>& entries, DescribeFormat format) {
  const PluginDescriptor& d = entries.front()->descriptor;
  if (format == DescribeFormat::markdown) {
    std::string out =
        fmt::format("# Plugin `{}`\n\n{} plugin, version {}: {}\n", d.name, to_string(d.kind), d.version, d.summary);
    for (const LoadedPlugin* e : entries) out += entry_markdown(entry_view(e->descriptor));
    return out;
  }
  if (format == DescribeFormat::json) {
    ordered_json j;
    j["name"] = d.name;
    j["kind"] = to_string(d.kind);
    j["version"] = d.version;
    j["abi_version"] = d.abi_version;
    j["library"] = entries.front()->library.string();
    j["summary"] = d.summary;
    j["entries"] = ordered_json::array();
    for (const LoadedPlugin* e : entries) j["entries"].push_back(entry_json(entry_view(e->descriptor)));
    return j.dump(2) + "\n";
  }
  std::string out = fmt::format(
      "name:        {}\nkind:        {}\nversion:     {}\nabi:         {}\nlibrary:     {}\nsummary:     {}\n", d.name,
      to_string(d.kind), d.version, d.abi_version, entries.front()->library.string(), d.summary);
  for (const LoadedPlugin* e : entries) out += entry_text(e->descriptor, entry_view(e->descriptor));
  return out;
}

std::string describe(const PluginRegistry& registry, const std::string& name, DescribeFormat format) {
  std::vector<const LoadedPlugin*> entries;
  for (const auto& p : registry.plugins())
    if (p.descriptor.name == name) entries.push_back(&p);
  if (!entries.empty()) return describe_plugin(entries, format);
  if (const SectionSpec* s = find_section(name)) return describe_section(*s, format);
  throw InputError(
      "'" + name + "' is neither a plugin nor a config section" + suggestion_suffix(name, describable_names(registry)) +
      " (`hydra plugins` lists the plugins; sections: " + fmt::format("{}", fmt::join(section_names(), ", ")) + ")");
}

}  // namespace hydra
