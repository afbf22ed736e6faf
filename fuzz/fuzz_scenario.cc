// Scenario files (world/scenario_io.h): ParseScenarios on arbitrary text. What it accepts must
// pass ValidateScenario, carry a name usable as a file name (WriteSuite writes <name>.yaml),
// and read back unchanged from ScenarioToYaml.
#include <algorithm>
#include <cstdint>
#include <string>

#include "carrot/world/scenario_io.h"
#include "fuzz_input.h"

namespace {

bool UsableFileName(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  return std::none_of(name.begin(), name.end(), [](unsigned char c) { return c == '/' || c < 0x20 || c == 0x7f; });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using carrot::fuzz::Accepted;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto parsed = carrot::ParseScenarios(text, "fuzz.yaml");
  if (!parsed.ok()) {
    if (parsed.status().message().find("fuzz.yaml") == std::string::npos) Accepted("error without the file name");
    return 0;
  }
  for (const carrot::Scenario& scenario : parsed.value()) {
    if (!carrot::ValidateScenario(scenario).ok()) Accepted("scenario failing ValidateScenario");
    if (!UsableFileName(scenario.name)) Accepted("scenario name unusable as a file name");
    const auto again = carrot::ParseScenarios(carrot::ScenarioToYaml(scenario), "again.yaml");
    if (!again.ok()) Accepted("scenario whose written form does not read back: " + again.status().message());
    const carrot::Scenario& back = again.value().front();
    if (again.value().size() != 1 || back.name != scenario.name || back.start != scenario.start ||
        back.goal != scenario.goal || back.start_heading != scenario.start_heading ||
        back.obstacles.size() != scenario.obstacles.size())
      Accepted("scenario that reads back different");
  }
  return 0;
}
