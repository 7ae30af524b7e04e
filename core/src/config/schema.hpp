#pragma once
// The run configuration's core sections as data: each key's type, unit,
// default, range or choices, meaning and place in the YAML. The parsers of
// config.cpp take their allowed keys, ranges, defaults and choices from here,
// `hydra describe SECTION` prints it, and docs/config.md's tables are
// generated from it (scripts/docs-tables): the range documented is the range
// checked. Plugins declare their parameters with the same ParamSpec (SDK);
// what only a core key needs (a value that is not one scalar, a default that
// is not a value) is here, outside the SDK.

#include <string>
#include <vector>

#include "hydra/plugin/descriptor.hpp"

namespace hydra {

struct KeySpec {
  // name, type, unit, default, min/max (min_exclusive: > min), choices, doc.
  // A key with genuinely custom parsing (a mapping, a matrix, a one-of) still
  // has a type here for its scalar parts, and `forms` for the whole value.
  ParamSpec param;
  std::string forms;         // the value's forms when not one plain scalar: "real or `infinite`"
  std::string default_text;  // a default that is no value ("the file's stem"); overrides param.default_value
  bool required = false;
};

struct SectionSpec {
  std::string name;      // `hydra describe NAME`: "environment", "bodies.mass"
  std::string location;  // where its keys are in the YAML: "environment", "bodies[i].mass", "" (top level)
  std::string summary;   // one line
  std::vector<KeySpec> keys;
};

// Every core section, in the order docs/config.md presents them.
const std::vector<SectionSpec>& config_sections();

// The section called `name` ("top" is "config"), nullptr if none.
const SectionSpec* find_section(const std::string& name);
// The section called `name`; a programming error (hydra::Error) if absent.
const SectionSpec& section(const std::string& name);
// The key `name` of `s`; a programming error (hydra::Error) if absent.
const KeySpec& key(const SectionSpec& s, const std::string& name);

std::vector<std::string> key_names(const SectionSpec& s);
std::vector<std::string> section_names();

// The YAML place of a key: "environment.rho", "bodies[i].lid", "name".
std::string key_location(const SectionSpec& s, const KeySpec& k);

// What a describe table shows of a key or parameter.
std::string type_text(const KeySpec& k);
std::string default_text(const KeySpec& k);
std::string range_text(const ParamSpec& p);  // "(0, 100000]", ">= 1", "automatic, lu", "" when unbounded

// A core key as a plugin parameter would be declared (describe renders both alike).
KeySpec as_key(const ParamSpec& p);

}  // namespace hydra
