#include "carrot/eval/viewer_page.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "carrot/core/base64.h"
#include "carrot/core/data_path.h"
#include "carrot/core/version.h"
#include "carrot/perception/occupancy_grid.h"
#include "carrot/sim/navigation_env.h"
#include "carrot/sim/trajectory_io.h"
#include "carrot/world/scenario_io.h"

namespace carrot {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr int kViewFormatVersion = 1;
constexpr double kNoObstacle = 99.0;  // m: a clearance shown for "no obstacle anywhere"

// Numbers as the viewer needs them: mm, ms, mrad. Rounded values print short and compress well.
double Round(double value, double unit) { return std::round(value / unit) * unit; }
// Distances that were infinite (no obstacle at all) are written as null by the trace's JSON.
double Distance(const Json& value) {
  return value.is_null() ? kNoObstacle : std::min(value.get<double>(), kNoObstacle);
}

Json Column(const Json& rows, const char* key, double unit) {
  Json column = Json::array();
  for (const auto& v : rows.at(key)) column.push_back(Round(v.get<double>(), unit));
  return column;
}

void XyColumns(const Json& steps, const char* key, Json* x, Json* y) {
  for (const auto& s : steps) {
    const auto& p = s.at(key);
    x->push_back(Round(p.at(0).get<double>(), 1e-3));
    y->push_back(Round(p.at(1).get<double>(), 1e-3));
  }
}

Json ObstacleJson(const Obstacle& obstacle) {
  switch (obstacle.type()) {
    case ShapeType::kCircle: {
      const Circle& c = obstacle.circle();
      return {{"type", "circle"}, {"center", {c.center.x(), c.center.y()}}, {"radius", c.radius}};
    }
    case ShapeType::kEllipse: {
      const Ellipse& e = obstacle.ellipse();
      return {{"type", "ellipse"},
              {"center", {e.center.x(), e.center.y()}},
              {"radii", {e.radii.x(), e.radii.y()}},
              {"angle", e.angle}};
    }
    case ShapeType::kPolygon: {
      Json vertices = Json::array();
      for (const auto& v : obstacle.polygon().vertices) vertices.push_back({v.x(), v.y()});
      return {{"type", "polygon"}, {"vertices", vertices}};
    }
  }
  return {};
}

// The viewer's compact copy of one trajectory file (docs/viewer.md lists its fields).
Json EpisodeJson(const Json& trace, const std::string& method) {
  Json episode = {{"method", method},
                  {"planner", trace.at("planner")},
                  {"trial", trace.at("trial")},
                  {"outcome", trace.at("outcome")},
                  {"steps", trace.at("steps")},
                  {"time_s", trace.at("time_s")},
                  {"reward", trace.at("reward")},
                  {"min_clearance_m", Distance(trace.at("min_clearance_m"))},
                  {"format_version", trace.at("format_version")}};
  const Json& path = trace.at("path");
  episode["path"] = {{"t", Column(path, "t", 1e-3)},   {"x", Column(path, "x", 1e-3)},
                     {"y", Column(path, "y", 1e-3)},   {"vx", Column(path, "vx", 1e-3)},
                     {"vy", Column(path, "vy", 1e-3)}, {"heading", Column(path, "heading", 1e-3)}};
  const Json& steps = trace.at("steps_detail");
  Json s = {{"t", Json::array()},         {"heading", Json::array()}, {"right", Json::array()},
            {"d_c", Json::array()},       {"phi_c", Json::array()},   {"turn_rate", Json::array()},
            {"clearance", Json::array()}, {"d_o", Json::array()},     {"grid", Json::array()}};
  for (const char* key : {"com", "stance_foot", "target", "footstep"}) {
    s[std::string(key) + "_x"] = Json::array();
    s[std::string(key) + "_y"] = Json::array();
  }
  for (const RewardTermField& term : kRewardTermFields) s[std::string("r_") + term.name] = Json::array();
  for (const auto& step : steps) {
    s["t"].push_back(Round(step.at("t").get<double>(), 1e-3));
    s["heading"].push_back(Round(step.at("heading").get<double>(), 1e-3));
    s["right"].push_back(step.at("stance").get<std::string>() == "right" ? 1 : 0);
    s["d_c"].push_back(Round(step.at("action").at("d_c").get<double>(), 1e-3));
    s["phi_c"].push_back(Round(step.at("action").at("phi_c").get<double>(), 1e-3));
    s["turn_rate"].push_back(Round(step.at("turn_rate").get<double>(), 1e-3));
    s["clearance"].push_back(Round(Distance(step.at("clearance_m")), 1e-3));
    s["d_o"].push_back(Round(step.at("d_o").get<double>(), 1e-3));
    for (const RewardTermField& term : kRewardTermFields)
      s[std::string("r_") + term.name].push_back(Round(step.at("reward").at(term.name).get<double>(), 1e-4));
    s["grid"].push_back(step.value("grid", ""));  // trajectory format 1 has no grids
  }
  for (const char* key : {"com", "stance_foot", "target", "footstep"})
    XyColumns(steps, key, &s[std::string(key) + "_x"], &s[std::string(key) + "_y"]);
  episode["step"] = std::move(s);

  const Json& solves = trace.at("solves");
  Json v = {{"t", Column(solves, "t", 1e-3)},
            {"step", solves.at("step")},
            {"solve_us", Column(solves, "solve_us", 0.1)},
            {"status", solves.at("status")},
            {"obstacles", solves.at("obstacles")}};
  v["footsteps"] = solves.value("footsteps", Json::array());
  v["half_planes"] = solves.value("half_planes", Json::array());
  episode["solve"] = std::move(v);

  if (trace.contains("joints") && trace["joints"].contains("body_poses")) {
    const Json& joints = trace["joints"];
    Json poses = Json::array();  // flattened, 7 numbers per body per sample
    for (const auto& sample : joints.at("body_poses"))
      for (const auto& value : sample) poses.push_back(value);
    episode["body"] = {{"bodies", joints.at("bodies")},
                       {"shapes", joints.at("shapes")},
                       {"t", Column(joints, "t", 1e-3)},
                       {"poses", std::move(poses)}};
  }
  return episode;
}

std::string Deflate(const std::string& text) {
  uLongf size = compressBound(text.size());
  std::string out(size, '\0');
  compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(text.data()), text.size(),
            Z_BEST_COMPRESSION);
  out.resize(size);
  return out;
}

std::string PackedJson(const Json& json) {
  const std::string deflated = Deflate(json.dump());
  return EncodeBase64(std::vector<uint8_t>(deflated.begin(), deflated.end()));
}

// JSON inside <script>: "</" would end the element, so it is written as "<\/" (same string).
std::string ScriptSafe(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';
  }
  return out;
}

std::string HtmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

struct TraceFile {
  fs::path path;
  std::string method;  // evaluation folders: traces/<method>/<suite>/; otherwise the planner
  std::string suite;
};

std::vector<TraceFile> FindTraceFiles(const fs::path& folder) {
  std::vector<TraceFile> files;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(folder, error); !error && it != fs::recursive_directory_iterator();
       it.increment(error)) {
    if (!it->is_regular_file() || it->path().extension() != ".json") continue;
    const std::string name = it->path().filename().string();
    if (name.find("-trial") == std::string::npos) continue;  // summary.json, results.json, ...
    TraceFile file{it->path(), "", it->path().parent_path().filename().string()};
    const fs::path relative = fs::relative(it->path(), folder, error);
    std::vector<std::string> parts;
    for (const auto& part : relative.parent_path()) parts.push_back(part.string());
    if (parts.size() >= 3 && parts[parts.size() - 3] == "traces") file.method = parts[parts.size() - 2];
    if (parts.empty()) file.suite = folder.filename().string();
    files.push_back(std::move(file));
  }
  std::sort(files.begin(), files.end(), [](const TraceFile& a, const TraceFile& b) { return a.path < b.path; });
  return files;
}

}  // namespace

StatusOr<ViewerBundle> LoadViewerBundle() {
  ViewerBundle bundle;
  for (auto [file, text] :
       {std::pair{"viewer/dist/viewer.js", &bundle.main}, {"viewer/dist/viewer-3d.js", &bundle.body_3d}}) {
    const fs::path path = FindDataPath(file);
    std::ifstream in(path, std::ios::binary);
    if (!in)
      return Status::Error(
          path.string() +
          ": the viewer's script is missing; build it with `bash scripts/build.sh` (needs nodejs and npm)");
    std::stringstream contents;
    contents << in.rdbuf();
    *text = contents.str();
    if (text->find("</script") != std::string::npos)
      return Status::Error(path.string() + ": contains \"</script\" and cannot be inlined");
  }
  return bundle;
}

StatusOr<ViewerPage> BuildViewerPage(const fs::path& folder, const ViewerBundle& bundle,
                                     const ViewerPageOptions& options) {
  if (!fs::is_directory(folder)) return Status::Error(folder.string() + ": not a folder");
  ViewerPage page;
  // scenario key -> scenario entry; episodes are packed one blob each, decoded when shown.
  std::map<std::string, Json> scenarios;
  std::vector<std::string> blobs;  // one <script> element each, read only when shown
  bool body_3d = false;
  for (const TraceFile& file : FindTraceFiles(folder)) {
    if (!options.suite.empty() && file.suite != options.suite) continue;
    std::ifstream in(file.path);
    const Json trace = Json::parse(in, nullptr, /*allow_exceptions=*/false);
    const std::string where = file.path.string();
    if (trace.is_discarded() || !trace.is_object()) {
      page.broken.push_back(where + ": not valid JSON (truncated?)");
      continue;
    }
    if (trace.value("format", "") != "carrot-trajectory") continue;
    const int version = trace.value("format_version", 0);
    if (version < 1 || version > kTrajectoryFormatVersion) {
      page.broken.push_back(where + ": format_version " + std::to_string(version) + " (this carrot reads 1 to " +
                            std::to_string(kTrajectoryFormatVersion) + ")");
      continue;
    }
    try {
      const std::string name = trace.at("scenario").get<std::string>();
      if (!options.scenarios.empty() &&
          std::find(options.scenarios.begin(), options.scenarios.end(), name) == options.scenarios.end())
        continue;
      const std::string key = file.suite + "/" + name;
      if (!scenarios.count(key)) {
        auto parsed = ParseScenarios(trace.at("scenario_yaml").get<std::string>(), where + ": scenario_yaml");
        if (!parsed.ok()) {
          page.broken.push_back(parsed.status().message());
          continue;
        }
        if (parsed->size() != 1) {
          page.broken.push_back(where + ": scenario_yaml: expected one scenario");
          continue;
        }
        const Scenario& scenario = parsed->front();
        Json obstacles = Json::array();
        for (const auto& obstacle : scenario.obstacles) obstacles.push_back(ObstacleJson(obstacle));
        scenarios[key] = {{"key", key},
                          {"suite", file.suite},
                          {"name", name},
                          {"start", {scenario.start.x(), scenario.start.y()}},
                          {"goal", {scenario.goal.x(), scenario.goal.y()}},
                          {"obstacles", obstacles},
                          {"episodes", Json::array()}};
      }
      const std::string method = file.method.empty() ? trace.at("planner").get<std::string>() : file.method;
      Json episode = EpisodeJson(trace, method);
      scenarios[key]["episodes"].push_back({{"method", method},
                                            {"trial", episode["trial"]},
                                            {"outcome", episode["outcome"]},
                                            {"steps", episode["steps"]},
                                            {"time_s", episode["time_s"]},
                                            {"walker", episode.contains("body") ? "mujoco" : "lip"},
                                            {"blob", blobs.size()}});
      body_3d |= episode.contains("body");
      blobs.push_back(PackedJson(episode));
      ++page.episodes;
    } catch (const Json::exception& e) {
      page.broken.push_back(where + ": missing or mistyped field (" + std::string(e.what()) + ")");
    }
  }
  if (scenarios.empty()) {
    std::string why =
        folder.string() + ": no readable trajectory files (run `carrot run --out DIR` or `carrot evaluate`)";
    if (!page.broken.empty()) why += "; " + page.broken.front();
    return Status::Error(why);
  }
  page.scenarios = static_cast<int>(scenarios.size());

  const EpisodeParams episode_defaults;
  const OccupancyGridParams grid;
  Json index = {{"format", "carrot-view"},
                {"format_version", kViewFormatVersion},
                {"carrot_version", kVersion},
                {"title", options.title.empty() ? folder.filename().string() : options.title},
                {"goal_tolerance", episode_defaults.goal_tolerance},
                {"robot_radius", episode_defaults.robot_radius},
                {"grid",
                 {{"cells", OccupancyGrid::kCells},
                  {"cell_m", GridCellSize(grid)},
                  {"ahead", grid.ahead},
                  {"behind", grid.behind},
                  {"side", grid.side}}},
                {"broken", page.broken},
                {"scenarios", Json::array()}};
  for (auto& [key, scenario] : scenarios) index["scenarios"].push_back(std::move(scenario));

  const std::string title = HtmlEscape("carrot view: " + index["title"].get<std::string>());
  std::string& html = page.html;
  html = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + title +
         "</title><meta name=\"viewport\" content=\"width=device-width\"></head><body>\n"
         "<noscript>This page needs JavaScript.</noscript>\n"
         "<div id=\"carrot-viewer\"><p id=\"loading\">Loading " +
         title +
         "...</p></div>\n"
         "<script type=\"application/json\" id=\"carrot-index\">" +
         ScriptSafe(index.dump()) + "</script>\n";
  for (size_t i = 0; i < blobs.size(); ++i)
    html += "<script type=\"application/octet-stream\" id=\"carrot-episode-" + std::to_string(i) + "\">" + blobs[i] +
            "</script>\n";
  html += (body_3d ? "<script>\n" + bundle.body_3d + "\n</script>\n" : std::string()) + "<script>\n" + bundle.main +
          "\n</script>\n</body></html>\n";
  return page;
}

}  // namespace carrot
