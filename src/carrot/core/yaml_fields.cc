#include "carrot/core/yaml_fields.h"

#include <algorithm>
#include <cmath>

namespace carrot::yaml {

void Fail(const std::string& entry, const std::string& problem) { throw FieldError{entry, problem}; }

std::string Join(const std::string& parent, const std::string& child) {
  return parent.empty() ? child : parent + "." + child;
}

void RefuseUnknownKeys(const YAML::Node& node, const std::string& entry, const std::set<std::string>& allowed) {
  std::set<std::string> seen;
  for (const auto& item : node) {
    const std::string key = item.first.as<std::string>();
    if (!seen.insert(key).second) Fail(Join(entry, key), "given twice");
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      Fail(Join(entry, key), "unknown field (expected one of: " + list + ")");
    }
  }
}

YAML::Node Require(const YAML::Node& node, const std::string& key, const std::string& entry) {
  const YAML::Node child = node[key];
  if (!child) Fail(Join(entry, key), "missing field");
  return child;
}

double Number(const YAML::Node& node, const std::string& entry) {
  if (!node.IsScalar()) Fail(entry, "expected a number");
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    Fail(entry, "expected a number, got '" + node.Scalar() + "'");
  }
  if (!std::isfinite(value)) Fail(entry, "non-finite number");
  return value;
}

std::string Text(const YAML::Node& node, const std::string& entry) {
  if (!node.IsScalar()) Fail(entry, "expected a text");
  const std::string& text = node.Scalar();
  if (std::any_of(text.begin(), text.end(), [](unsigned char c) { return c < 0x20 || c == 0x7f; }))
    Fail(entry, "control character in the text");
  return text;
}

std::string Quoted(const std::string& text) {
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

}  // namespace carrot::yaml
