#include "carrot/sim/trajectory_io.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "carrot/core/atomic_file.h"
#include "carrot/core/base64.h"
#include "carrot/core/version.h"
#include "carrot/world/scenario_io.h"

namespace carrot {
namespace {

nlohmann::json Xy(const Eigen::Vector2d& v) { return nlohmann::json::array({v.x(), v.y()}); }

// Planned footsteps, half-planes and body poses at 0.1 mm (1e-4 of a unit vector or quaternion):
// finer than any viewer draws, and short in JSON.
double Rounded(double value) { return std::round(value * 1e4) / 1e4; }

}  // namespace

std::string EpisodeTraceJson(const EpisodeResult& result, const Scenario& scenario, double path_dt) {
  nlohmann::json json;
  json["format"] = "carrot-trajectory";
  json["format_version"] = kTrajectoryFormatVersion;
  json["carrot_version"] = kVersion;
  json["scenario"] = result.scenario;
  json["scenario_yaml"] = ScenarioToYaml(scenario);
  json["planner"] = result.planner;
  json["trial"] = result.trial;
  json["seed"] = result.seed;
  json["outcome"] = OutcomeName(result.outcome);
  json["steps"] = result.steps;
  json["time_s"] = result.time_s;
  json["reward"] = result.reward;
  json["min_clearance_m"] = result.min_clearance;
  json["goal"] = Xy(scenario.goal);
  json["start"] = Xy(scenario.start);

  auto& path = json["path"];  // dense CoM path
  path["t"] = nlohmann::json::array();
  path["x"] = nlohmann::json::array();
  path["y"] = nlohmann::json::array();
  path["vx"] = nlohmann::json::array();
  path["vy"] = nlohmann::json::array();
  path["heading"] = nlohmann::json::array();
  double next_kept = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < result.trace.path.size(); ++i) {
    const auto& s = result.trace.path[i];
    const bool last = i + 1 == result.trace.path.size();
    if (s.time < next_kept - 1e-9 && !last) continue;
    next_kept = s.time + path_dt;
    path["t"].push_back(s.time);
    path["x"].push_back(s.position.x());
    path["y"].push_back(s.position.y());
    path["vx"].push_back(s.velocity.x());
    path["vy"].push_back(s.velocity.y());
    path["heading"].push_back(s.heading);
  }
  auto& steps = json["steps_detail"];
  steps = nlohmann::json::array();
  for (const auto& s : result.trace.steps) {
    nlohmann::json step;
    step["step"] = s.step;
    step["t"] = s.time;
    step["com"] = Xy(s.walker.com.position);
    step["velocity"] = Xy(s.walker.com.velocity);
    step["heading"] = s.walker.heading;
    step["stance"] = s.walker.stance == Stance::kLeft ? "left" : "right";
    step["stance_foot"] = Xy(s.walker.stance_foot);
    step["target"] = Xy(s.command.target);
    step["action"] = {{"d_c", s.command.action.distance}, {"phi_c", s.command.action.direction}};
    step["footstep"] = Xy(s.footstep);
    step["turn_rate"] = s.turn_rate;
    step["clearance_m"] = s.clearance;
    step["d_o"] = s.nearest_obstacle_distance;
    step["grid"] = EncodeBase64(PackBits(s.grid.cells().data(), s.grid.cells().size()));
    nlohmann::json& reward = step["reward"];
    for (const RewardTermField& field : kRewardTermFields) reward[field.name] = s.reward.*field.value;
    steps.push_back(step);
  }
  auto& solves = json["solves"];
  solves["step"] = nlohmann::json::array();
  solves["t"] = nlohmann::json::array();
  solves["solve_us"] = nlohmann::json::array();
  solves["status"] = nlohmann::json::array();
  solves["obstacles"] = nlohmann::json::array();
  solves["relaxed_obstacles"] = nlohmann::json::array();
  solves["footsteps"] = nlohmann::json::array();
  solves["half_planes"] = nlohmann::json::array();
  for (const auto& s : result.trace.solves) {
    solves["step"].push_back(s.step);
    solves["t"].push_back(s.time);
    solves["solve_us"].push_back(s.solve_us);
    solves["status"].push_back(FootstepStatusName(s.status));
    solves["obstacles"].push_back(s.obstacle_constraints);
    solves["relaxed_obstacles"].push_back(s.relaxed_obstacles);
    nlohmann::json footsteps = nlohmann::json::array();
    for (const auto& f : s.footsteps) footsteps.push_back({Rounded(f.x()), Rounded(f.y())});
    solves["footsteps"].push_back(std::move(footsteps));
    nlohmann::json planes = nlohmann::json::array();
    for (const auto& h : s.half_planes)
      planes.push_back({Rounded(h.point.x()), Rounded(h.point.y()), Rounded(h.normal.x()), Rounded(h.normal.y()),
                        Rounded(h.clearance)});
    solves["half_planes"].push_back(std::move(planes));
  }
  const JointTrace& joints = result.trace.joints;
  if (!joints.samples.empty()) {  // full-body walkers: columns per joint, thinned like the path
    auto& out = json["joints"];
    out["names"] = joints.names;
    out["t"] = nlohmann::json::array();
    out["position_rad"] = nlohmann::json::array();
    out["torque_nm"] = nlohmann::json::array();
    const bool bodies = !joints.bodies.empty();
    if (bodies) {
      out["bodies"] = joints.bodies;
      out["shapes"] = nlohmann::json::array();
      for (const BodyShape& shape : joints.shapes)
        out["shapes"].push_back({{"body", shape.body},
                                 {"type", shape.type},
                                 {"size", shape.size},
                                 {"position", shape.position},
                                 {"quaternion", shape.quaternion},
                                 {"rgba", shape.rgba}});
      out["body_poses"] = nlohmann::json::array();
    }
    double next_joint = -std::numeric_limits<double>::infinity();
    for (const auto& s : joints.samples) {
      if (s.time < next_joint - 1e-9) continue;
      next_joint = s.time + path_dt;
      out["t"].push_back(s.time);
      out["position_rad"].push_back(s.positions);
      out["torque_nm"].push_back(s.torques);
      if (bodies) {
        nlohmann::json poses = nlohmann::json::array();
        for (double v : s.body_poses) poses.push_back(Rounded(v));
        out["body_poses"].push_back(std::move(poses));
      }
    }
  }
  return json.dump();  // compact: evaluations keep hundreds of these
}

Status WriteEpisodeTrace(const EpisodeResult& result, const Scenario& scenario, const std::filesystem::path& folder,
                         double path_dt) {
  const std::string file = result.scenario + "-trial" + std::to_string(result.trial) + ".json";
  return WriteFileAtomically(folder / file, EpisodeTraceJson(result, scenario, path_dt));
}

}  // namespace carrot
