#pragma once
// Reading YAML files field by field, with errors that name the entry (scenario files, walker
// configuration files). The readers throw FieldError; callers turn it into a Status that names
// the file as well.
#include <yaml-cpp/yaml.h>

#include <set>
#include <string>

namespace carrot::yaml {

struct FieldError {
  std::string entry;    // dotted path of the field, e.g. "obstacles[2].radius"
  std::string problem;  // what is wrong with it
};

[[noreturn]] void Fail(const std::string& entry, const std::string& problem);
// "parent.child", or "child" at the top level.
std::string Join(const std::string& parent, const std::string& child);
// Fails on the first key of the map `node` that is not in `allowed` (listing the allowed ones) or
// that is given twice.
void RefuseUnknownKeys(const YAML::Node& node, const std::string& entry, const std::set<std::string>& allowed);
YAML::Node Require(const YAML::Node& node, const std::string& key, const std::string& entry);
// A finite number.
double Number(const YAML::Node& node, const std::string& entry);
// A scalar's text, refusing control characters (line breaks, NUL) that no name or path holds.
std::string Text(const YAML::Node& node, const std::string& entry);

// `text` as a double-quoted YAML scalar that reads back as `text` (quotes and backslashes escaped).
std::string Quoted(const std::string& text);

}  // namespace carrot::yaml
