#pragma once
// Scenario files (SPEC 2): one scenario per YAML file, or a YAML list of scenarios; a suite is a
// folder of such files or the name of an embedded suite ("train", "unseen").
#include <filesystem>
#include <string>
#include <vector>

#include "carrot/world/scenario.h"

namespace carrot {

// Parses YAML text; `source` names the file in error messages.
StatusOr<std::vector<Scenario>> ParseScenarios(const std::string& yaml_text, const std::string& source);
StatusOr<std::vector<Scenario>> LoadScenarioFile(const std::filesystem::path& path);
// A file, a folder (every *.yaml / *.yml, sorted by name) or an embedded suite name, or several
// of these joined by "+" (their scenarios in that order), e.g. "train+walls".
StatusOr<std::vector<Scenario>> LoadSuite(const std::string& name_or_path);

std::string ScenarioToYaml(const Scenario& scenario);
// Writes one file per scenario (<name>.yaml) into `folder`, atomically.
Status WriteSuite(const std::vector<Scenario>& scenarios, const std::filesystem::path& folder);

}  // namespace carrot
