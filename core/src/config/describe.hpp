#pragma once
// `hydra describe NAME|SECTION --format text|markdown|json`: a plugin's
// entries and parameters, or a core config section's keys (schema.hpp), in
// one column set for both. docs/config.md's tables and docs/plugins/*.md are
// this markdown (scripts/docs-tables).

#include <string>
#include <vector>

#include "config/schema.hpp"
#include "plugin/registry.hpp"

namespace hydra {

enum class DescribeFormat { text, markdown, json };

// "text", "markdown", "json".
std::vector<std::string> describe_format_names();
// The format called `name`; InputError suggesting the nearest otherwise.
DescribeFormat describe_format(const std::string& name);

std::string describe_section(const SectionSpec& section, DescribeFormat format);

// A plugin: its library's entries (every one named `entries.front()->descriptor.name`).
std::string describe_plugin(const std::vector<const LoadedPlugin*>& entries, DescribeFormat format);

// NAME a plugin, or a section (schema.hpp; "top" for "config"); InputError
// naming the nearest of both otherwise.
std::string describe(const PluginRegistry& registry, const std::string& name, DescribeFormat format);

}  // namespace hydra
