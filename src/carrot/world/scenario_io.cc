#include "carrot/world/scenario_io.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "carrot/core/atomic_file.h"
#include "carrot/core/yaml_fields.h"
#include "carrot/world/generator.h"

namespace carrot {
namespace {

using yaml::Fail;
using yaml::Join;
using yaml::Number;
using yaml::RefuseUnknownKeys;
using yaml::Require;

Eigen::Vector2d Pair(const YAML::Node& node, const std::string& entry) {
  if (!node.IsSequence()) Fail(entry, "expected a list [x, y]");
  if (node.size() != 2) Fail(entry, "wrong arity: expected 2 numbers, got " + std::to_string(node.size()));
  return {Number(node[0], entry + "[0]"), Number(node[1], entry + "[1]")};
}

// {x: .., y: ..} or [x, y].
Eigen::Vector2d Point(const YAML::Node& node, const std::string& entry, bool allow_heading) {
  if (node.IsSequence()) return Pair(node, entry);
  if (!node.IsMap()) Fail(entry, "expected {x: .., y: ..}");
  if (allow_heading) {
    RefuseUnknownKeys(node, entry, {"x", "y", "heading"});
  } else {
    RefuseUnknownKeys(node, entry, {"x", "y"});
  }
  return {Number(Require(node, "x", entry), Join(entry, "x")), Number(Require(node, "y", entry), Join(entry, "y"))};
}

Obstacle ParseObstacle(const YAML::Node& node, const std::string& entry) {
  if (!node.IsMap()) Fail(entry, "expected a map with a 'type' field");
  const YAML::Node type_node = Require(node, "type", entry);
  const std::string type = type_node.IsScalar() ? type_node.Scalar() : "";
  StatusOr<Obstacle> obstacle = Status::Error("unset");
  if (type == "circle") {
    RefuseUnknownKeys(node, entry, {"type", "center", "radius"});
    Circle circle;
    circle.center = Pair(Require(node, "center", entry), Join(entry, "center"));
    circle.radius = Number(Require(node, "radius", entry), Join(entry, "radius"));
    obstacle = Obstacle::MakeCircle(circle);
  } else if (type == "ellipse") {
    RefuseUnknownKeys(node, entry, {"type", "center", "radii", "angle"});
    Ellipse ellipse;
    ellipse.center = Pair(Require(node, "center", entry), Join(entry, "center"));
    ellipse.radii = Pair(Require(node, "radii", entry), Join(entry, "radii"));
    ellipse.angle = node["angle"] ? Number(node["angle"], Join(entry, "angle")) : 0.0;
    obstacle = Obstacle::MakeEllipse(ellipse);
  } else if (type == "polygon") {
    RefuseUnknownKeys(node, entry, {"type", "vertices"});
    const YAML::Node vertices = Require(node, "vertices", entry);
    if (!vertices.IsSequence()) Fail(Join(entry, "vertices"), "expected a list of [x, y] pairs");
    Polygon polygon;
    for (size_t i = 0; i < vertices.size(); ++i)
      polygon.vertices.push_back(Pair(vertices[i], Join(entry, "vertices") + "[" + std::to_string(i) + "]"));
    obstacle = Obstacle::MakePolygon(polygon);
  } else {
    Fail(Join(entry, "type"), "unknown type '" + type + "' (expected circle, ellipse or polygon)");
  }
  if (!obstacle.ok()) Fail(entry, obstacle.status().message());
  return obstacle.value();
}

// A scenario's name names its files (WriteSuite's <name>.yaml, the run's trajectories).
std::string Name(const YAML::Node& node, const std::string& entry) {
  const std::string name = yaml::Text(node, entry);
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos)
    Fail(entry, "must be usable as a file name (not empty, no '/')");
  return name;
}

Scenario ParseOne(const YAML::Node& node, const std::string& entry, const std::string& default_name) {
  if (!node.IsMap()) Fail(entry.empty() ? "document" : entry, "expected a scenario map (name, start, goal, obstacles)");
  RefuseUnknownKeys(node, entry, {"name", "start", "goal", "obstacles"});
  Scenario scenario;
  scenario.name = node["name"] ? Name(node["name"], Join(entry, "name")) : default_name;
  const YAML::Node start = Require(node, "start", entry);
  scenario.start = Point(start, Join(entry, "start"), /*allow_heading=*/true);
  if (start.IsMap() && start["heading"])
    scenario.start_heading = Number(start["heading"], Join(entry, "start.heading"));
  scenario.goal = Point(Require(node, "goal", entry), Join(entry, "goal"), /*allow_heading=*/false);
  if (const YAML::Node obstacles = node["obstacles"]) {
    if (!obstacles.IsSequence() && !obstacles.IsNull()) Fail(Join(entry, "obstacles"), "expected a list");
    for (size_t i = 0; i < obstacles.size(); ++i)
      scenario.obstacles.push_back(ParseObstacle(obstacles[i], Join(entry, "obstacles") + "[" + std::to_string(i) + "]"));
  }
  const Status valid = ValidateScenario(scenario);
  if (!valid.ok()) Fail(entry.empty() ? "scenario" : entry, valid.message());
  return scenario;
}

// Shortest text that reads back as the same double.
std::string Num(double value) {
  char buffer[32];
  auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  (void)error;
  std::string text(buffer, end);
  if (text.find_first_of(".e") == std::string::npos && text.find("inf") == std::string::npos) text += ".0";
  return text;
}

// A YAML scalar for a name: plain when safe, else double-quoted with escapes.
std::string NameText(const std::string& name) {
  const bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '-' || c == '_' || c == '.';
  }) && !std::isdigit(static_cast<unsigned char>(name.front())) && name.front() != '-' && name.front() != '.';
  return plain ? name : yaml::Quoted(name);
}

std::string PairText(const Eigen::Vector2d& v) { return "[" + Num(v.x()) + ", " + Num(v.y()) + "]"; }

}  // namespace

StatusOr<std::vector<Scenario>> ParseScenarios(const std::string& yaml_text, const std::string& source) {
  const std::string stem = std::filesystem::path(source).stem().string();
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& error) {
    return Status::Error(source + ": invalid YAML: " + error.msg + " (line " + std::to_string(error.mark.line + 1) + ")");
  }
  std::vector<Scenario> scenarios;
  try {
    if (root.IsSequence()) {
      for (size_t i = 0; i < root.size(); ++i)
        scenarios.push_back(ParseOne(root[i], "[" + std::to_string(i) + "]", stem + "-" + std::to_string(i)));
    } else {
      scenarios.push_back(ParseOne(root, "", stem));
    }
  } catch (const yaml::FieldError& error) {
    return Status::Error(source + ": " + error.entry + ": " + error.problem);
  } catch (const YAML::Exception& error) {
    return Status::Error(source + ": malformed entry: " + error.msg);
  }
  if (scenarios.empty()) return Status::Error(source + ": no scenario in file");
  return scenarios;
}

StatusOr<std::vector<Scenario>> LoadScenarioFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return Status::Error(path.string() + ": cannot open scenario file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseScenarios(text.str(), path.string());
}

StatusOr<std::vector<Scenario>> LoadSuite(const std::string& name_or_path) {
  if (const auto embedded = EmbeddedSuite(name_or_path)) return *embedded;
  if (const size_t plus = name_or_path.find('+'); plus != std::string::npos && !std::filesystem::exists(name_or_path)) {
    auto first = LoadSuite(name_or_path.substr(0, plus));
    if (!first.ok()) return first.status();
    auto rest = LoadSuite(name_or_path.substr(plus + 1));
    if (!rest.ok()) return rest.status();
    std::vector<Scenario> all = std::move(first).value();
    for (auto& scenario : rest.value()) all.push_back(std::move(scenario));
    return all;
  }
  const std::filesystem::path path(name_or_path);
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    std::vector<std::filesystem::path> files;
    for (const auto& item : std::filesystem::directory_iterator(path)) {
      const std::string ext = item.path().extension().string();
      if (item.is_regular_file() && (ext == ".yaml" || ext == ".yml")) files.push_back(item.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) return Status::Error(path.string() + ": folder holds no .yaml scenario file");
    std::vector<Scenario> all;
    for (const auto& file : files) {
      auto loaded = LoadScenarioFile(file);
      if (!loaded.ok()) return loaded.status();
      for (auto& scenario : loaded.value()) all.push_back(std::move(scenario));
    }
    return all;
  }
  if (std::filesystem::exists(path, error)) return LoadScenarioFile(path);
  return Status::Error(name_or_path + ": no such suite (use " + NamedSuiteList() + ", a scenario file or a folder, or several joined by '+')");
}

std::string ScenarioToYaml(const Scenario& scenario) {
  std::string out = "name: " + NameText(scenario.name) + "\n";
  out += "start: {x: " + Num(scenario.start.x()) + ", y: " + Num(scenario.start.y());
  if (scenario.start_heading) out += ", heading: " + Num(*scenario.start_heading);
  out += "}\n";
  out += "goal: {x: " + Num(scenario.goal.x()) + ", y: " + Num(scenario.goal.y()) + "}\n";
  if (scenario.obstacles.empty()) return out + "obstacles: []\n";
  out += "obstacles:\n";
  for (const auto& obstacle : scenario.obstacles) {
    switch (obstacle.type()) {
      case ShapeType::kCircle:
        out += "  - {type: circle, center: " + PairText(obstacle.circle().center) +
               ", radius: " + Num(obstacle.circle().radius) + "}\n";
        break;
      case ShapeType::kEllipse:
        out += "  - {type: ellipse, center: " + PairText(obstacle.ellipse().center) +
               ", radii: " + PairText(obstacle.ellipse().radii) + ", angle: " + Num(obstacle.ellipse().angle) + "}\n";
        break;
      case ShapeType::kPolygon: {
        out += "  - {type: polygon, vertices: [";
        const auto& vertices = obstacle.polygon().vertices;
        for (size_t i = 0; i < vertices.size(); ++i) out += (i ? ", " : "") + PairText(vertices[i]);
        out += "]}\n";
        break;
      }
    }
  }
  return out;
}

Status WriteSuite(const std::vector<Scenario>& scenarios, const std::filesystem::path& folder) {
  for (const auto& scenario : scenarios) {
    const Status written = WriteFileAtomically(folder / (scenario.name + ".yaml"), ScenarioToYaml(scenario));
    if (!written.ok()) return written;
  }
  return Status::Ok();
}

}  // namespace carrot
