#include "carrot/planners/rrt_expert.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>

#include "carrot/core/angles.h"
#include "carrot/world/generator.h"

namespace carrot {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// Uniform samples from the box, with a share drawn at the goal, from a locally seeded RNG so
// that no planner randomness comes from OMPL's process-wide seed.
class SeededSampler final : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, uint32_t seed, const Eigen::Vector2d& goal, double goal_bias)
      : ob::RealVectorStateSampler(space), goal_(goal), goal_bias_(goal_bias) {
    rng_.setLocalSeed(seed);
  }
  void sampleUniform(ob::State* state) override {
    if (goal_bias_ > 0.0 && rng_.uniform01() < goal_bias_) {
      auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
      values[0] = goal_.x();
      values[1] = goal_.y();
      return;
    }
    ob::RealVectorStateSampler::sampleUniform(state);
  }

 private:
  Eigen::Vector2d goal_;
  double goal_bias_;
};

Eigen::Vector2d ToPoint(const ob::State* state) {
  const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  return {values[0], values[1]};
}

}  // namespace

std::vector<std::string> GuideViewNames() { return {"local", "memory", "seen"}; }

std::string GuideViewList() { return "local, memory or seen"; }

bool IsGuideView(const std::string& view) {
  const auto views = GuideViewNames();
  return std::find(views.begin(), views.end(), view) != views.end();
}

RrtParams GuideRrtParams(const SubgoalParams& subgoal, const std::string& view) {
  if (!IsGuideView(view))
    throw std::invalid_argument("a guide's view must be " + GuideViewList() + ", is '" + view + "'");
  RrtParams params;
  params.view = view;
  params.subgoal = subgoal;
  return params;
}

std::vector<std::string> RrtAlgorithmNames() { return {"rrt", "rrtstar", "rrtconnect"}; }
namespace {
// Every view with its name, in the order the help and errors list them.
constexpr std::pair<const char*, RrtView> kViews[] = {
    {"global", RrtView::kGlobal}, {"memory", RrtView::kMemory}, {"local", RrtView::kLocal}, {"seen", RrtView::kSeen}};
}  // namespace

std::vector<std::string> RrtViewNames() {
  std::vector<std::string> names;
  for (const auto& [name, view] : kViews) names.emplace_back(name);
  return names;
}

StatusOr<RrtView> ParseRrtView(const std::string& name) {
  std::string available;
  for (const auto& [known, view] : kViews) {
    if (name == known) return view;
    available += (available.empty() ? "" : ", ") + std::string(known);
  }
  return Status::Error("unknown RRT view '" + name + "' (available: " + available + ")");
}

Status ValidateRrtParams(const RrtParams& params) {
  const auto names = RrtAlgorithmNames();
  if (std::find(names.begin(), names.end(), params.algorithm) == names.end()) {
    return Status::Error("unknown RRT algorithm '" + params.algorithm + "' (available: rrt, rrtstar, rrtconnect)");
  }
  if (auto view = ParseRrtView(params.view); !view.ok()) return view.status();
  if (!(params.range > 0.0) || !(params.resolution > 0.0) || params.iterations < 1 || params.candidates < 1 || !(params.lookahead > 0.0) ||
      !(params.time_limit > 0.0) || params.inflation_margin < 0.0) {
    return Status::Error("RRT parameters must be positive (range, resolution, iterations, candidates, lookahead, time limit)");
  }
  return Status::Ok();
}

PathPlanner::PathPlanner(const RrtParams& params) : params_(params) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // failures are counted and reported by carrot
}

PathPlanner::~PathPlanner() = default;

bool PathPlanner::SegmentClear(const Scenario& scenario, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                               double clearance) const {
  const int samples = std::max(1, static_cast<int>(std::ceil((b - a).norm() / params_.resolution)));
  for (int i = 0; i <= samples; ++i) {
    const Eigen::Vector2d point = a + (b - a) * (static_cast<double>(i) / samples);
    if (scenario.BoundedClearance(point, clearance) <= clearance) return false;
  }
  return true;
}

StatusOr<std::vector<Eigen::Vector2d>> PathPlanner::Plan(const Scenario& scenario, const Eigen::Vector2d& from,
                                                         uint32_t seed, double extra_inflation) {
  // Plan with the full margin; if the start or goal is inside the margin, fall back to r_robot.
  double inflation = params_.robot_radius + params_.inflation_margin + extra_inflation;
  const auto inside = [&](const Eigen::Vector2d& p, double r) { return scenario.BoundedClearance(p, r) <= r; };
  if (inside(from, inflation) || inside(scenario.goal, inflation)) inflation = params_.robot_radius;
  if (inside(from, inflation)) return Status::Error("start is within r_robot of an obstacle");
  if (inside(scenario.goal, inflation)) return Status::Error("goal is within r_robot of an obstacle");

  Eigen::Vector2d low = from.cwiseMin(scenario.goal), high = from.cwiseMax(scenario.goal);
  for (const auto& obstacle : scenario.obstacles) {
    const Eigen::Vector2d r = Eigen::Vector2d::Constant(obstacle.bounding_radius());
    low = low.cwiseMin(obstacle.bounding_center() - r);
    high = high.cwiseMax(obstacle.bounding_center() + r);
  }
  low.array() -= params_.area_margin;
  high.array() += params_.area_margin;

  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  for (int i = 0; i < 2; ++i) {
    bounds.setLow(i, low[i]);
    bounds.setHigh(i, high[i]);
  }
  space->setBounds(bounds);
  const Eigen::Vector2d goal = scenario.goal;
  const double goal_bias = params_.algorithm == "rrtconnect" ? 0.0 : params_.goal_bias;
  space->setStateSamplerAllocator([seed, goal, goal_bias](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(s, seed, goal, goal_bias);
  });

  og::SimpleSetup setup(space);
  setup.setStateValidityChecker([&scenario, inflation](const ob::State* state) {
    return scenario.BoundedClearance(ToPoint(state), inflation) > inflation;
  });
  setup.getSpaceInformation()->setStateValidityCheckingResolution(params_.resolution / space->getMaximumExtent());

  ob::ScopedState<> start(space), target(space);
  start[0] = from.x();
  start[1] = from.y();
  target[0] = goal.x();
  target[1] = goal.y();
  setup.setStartAndGoalStates(start, target, params_.resolution);

  const auto si = setup.getSpaceInformation();
  if (params_.algorithm == "rrt") {
    auto planner = std::make_shared<og::RRT>(si);
    planner->setRange(params_.range);
    planner->setGoalBias(0.0);  // the seeded sampler draws the goal instead
    setup.setPlanner(planner);
  } else if (params_.algorithm == "rrtstar") {
    auto planner = std::make_shared<og::RRTstar>(si);
    planner->setRange(params_.range);
    planner->setGoalBias(0.0);
    setup.setPlanner(planner);
    setup.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  } else if (params_.algorithm == "rrtconnect") {
    auto planner = std::make_shared<og::RRTConnect>(si);
    planner->setRange(params_.range);
    setup.setPlanner(planner);
  } else {
    return Status::Error("unknown RRT algorithm '" + params_.algorithm + "'");
  }

  int calls = 0;
  const int budget = params_.iterations;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(params_.time_limit);
  const ob::PlannerTerminationCondition stop([&calls, budget, deadline] {
    return ++calls > budget || std::chrono::steady_clock::now() > deadline;
  });
  const ob::PlannerStatus status = setup.solve(stop);
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !setup.haveExactSolutionPath()) {
    return Status::Error("no path within " + std::to_string(budget) + " iterations");
  }
  const og::PathGeometric& solution = setup.getSolutionPath();
  std::vector<Eigen::Vector2d> raw;
  raw.reserve(solution.getStateCount() + 1);
  for (std::size_t i = 0; i < solution.getStateCount(); ++i) raw.push_back(ToPoint(solution.getState(i)));
  if ((raw.back() - goal).norm() > 1e-9) raw.push_back(goal);

  // Deterministic shortcutting: from each kept vertex jump to the farthest one in clear sight.
  std::vector<Eigen::Vector2d> path{raw.front()};
  for (std::size_t i = 0; i + 1 < raw.size();) {
    std::size_t next = i + 1;
    for (std::size_t j = raw.size() - 1; j > i + 1; --j) {
      if (SegmentClear(scenario, raw[i], raw[j], inflation)) {
        next = j;
        break;
      }
    }
    path.push_back(raw[next]);
    i = next;
  }
  return path;
}

namespace {
RrtView ViewOrThrow(const std::string& name) {
  auto view = ParseRrtView(name);
  if (!view.ok()) throw std::invalid_argument(view.status().message());
  return *view;
}
}  // namespace

RrtExpertPlanner::RrtExpertPlanner(const RrtParams& params)
    : params_(params), view_(ViewOrThrow(params.view)), planner_(params) {}

void RrtExpertPlanner::Reset(const Scenario& scenario, uint64_t seed) {
  scenario_ = scenario;
  known_ = scenario;
  known_ids_.assign(scenario.obstacles.size(), 0);
  seen_parts_.assign(scenario.obstacles.size(), {});
  if (view_ != RrtView::kGlobal) known_.obstacles.clear();
  seed_ = seed;
  path_.clear();
  arc_.clear();
  history_.clear();
  segment_ = 0;
  progress_ = 0.0;
  attempts_ = 0;
  stats_ = RrtStats{};
}

bool RrtExpertPlanner::Replan(const Eigen::Vector2d& from, double extra_inflation) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Eigen::Vector2d> best;
  double best_length = std::numeric_limits<double>::infinity();
  for (int candidate = 0; candidate < params_.candidates; ++candidate) {
    const uint64_t mixed = MixSeed(seed_, static_cast<uint64_t>(attempts_) * 1024 + static_cast<uint64_t>(candidate));
    auto path = planner_.Plan(known_, from, static_cast<uint32_t>(mixed & 0xffffffffu), extra_inflation);
    if (!path.ok()) continue;
    double length = 0.0;
    for (std::size_t i = 1; i < path->size(); ++i) length += ((*path)[i] - (*path)[i - 1]).norm();
    if (length < best_length) {
      best_length = length;
      best = std::move(path).value();
    }
  }
  ++attempts_;
  stats_.plan_ms_total += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (best.empty()) {
    ++stats_.failures;
    return false;
  }
  if (stats_.plans > 0) ++stats_.replans;
  ++stats_.plans;
  path_ = std::move(best);
  arc_.assign(path_.size(), 0.0);
  for (std::size_t i = 1; i < path_.size(); ++i) arc_[i] = arc_[i - 1] + (path_[i] - path_[i - 1]).norm();
  stats_.path_length = arc_.back();
  segment_ = 0;
  progress_ = 0.0;
  history_.clear();
  return true;
}

namespace {
// The pieces that are valid polygons (slivers are left out).
std::vector<Obstacle> ValidPieces(const std::vector<Polygon>& pieces) {
  std::vector<Obstacle> valid;
  for (const Polygon& piece : pieces) {
    auto obstacle = Obstacle::MakePolygon(piece);
    if (obstacle.ok()) valid.push_back(std::move(obstacle).value());
  }
  return valid;
}
}  // namespace

SeenUpdate UniteSeenParts(const std::vector<Obstacle>& known, const std::vector<Polygon>& cut) {
  std::vector<Polygon> old;
  for (const Obstacle& part : known) old.push_back(part.polygon());
  SeenUpdate update;
  try {
    for (const Polygon& united : UnitePolygons(old, cut)) {
      auto part = Obstacle::MakePolygon(united);
      if (!part.ok()) {
        update.united = false;
        break;
      }
      update.parts.push_back(std::move(part).value());
    }
  } catch (const std::exception&) {
    update.united = false;
  }
  if (update.united) return update;
  update.parts = known;
  update.this_step = ValidPieces(cut);
  return update;
}

bool RrtExpertPlanner::UpdateKnownMap(const WalkerState& walker, const OccupancyGridParams& grid) {
  if (view_ == RrtView::kGlobal) return false;
  bool changed = false;
  std::vector<char> in_window(scenario_.obstacles.size(), 0);
  for (std::size_t i = 0; i < scenario_.obstacles.size(); ++i) {
    // Memory knows a seen obstacle whole for good; seen keeps it too, but a polygon's parts may grow.
    const bool settled = known_ids_[i] && (view_ == RrtView::kMemory || (view_ == RrtView::kSeen &&
                                                                        scenario_.obstacles[i].type() != ShapeType::kPolygon));
    if (settled) continue;
    in_window[i] = ObstacleInMap(scenario_.obstacles[i], walker.com.position, walker.heading, grid) ? 1 : 0;
    if (known_ids_[i] && view_ == RrtView::kSeen) continue;  // seen only grows
    if (in_window[i] != known_ids_[i]) {
      known_ids_[i] = in_window[i];
      changed = true;
    }
  }
  // The window's corners in the world frame, counter-clockwise (the views that cut to it).
  Polygon window;
  if (view_ != RrtView::kMemory) {
    const Eigen::Rotation2Dd to_world(walker.heading);
    for (const Eigen::Vector2d& corner : {Eigen::Vector2d(grid.ahead, grid.side), Eigen::Vector2d(-grid.behind, grid.side),
                                         Eigen::Vector2d(-grid.behind, -grid.side), Eigen::Vector2d(grid.ahead, -grid.side)}) {
      window.vertices.push_back(walker.com.position + to_world * corner);
    }
  }
  // View seen: a polygon in the window may have grown, so the known map is rebuilt. A union that
  // Boost.Geometry refuses (it throws on input it finds self-intersecting) or leaves invalid keeps
  // the old parts, and this step knows the window's cut beside them; the next step tries again.
  bool seen_in_window = false;
  std::vector<std::vector<Obstacle>> unmerged(scenario_.obstacles.size());
  if (view_ == RrtView::kSeen) {
    for (std::size_t i = 0; i < scenario_.obstacles.size(); ++i) {
      const Obstacle& obstacle = scenario_.obstacles[i];
      if (!in_window[i] || obstacle.type() != ShapeType::kPolygon) continue;
      seen_in_window = true;
      SeenUpdate update = UniteSeenParts(seen_parts_[i], IntersectPolygons(obstacle.polygon(), window));
      seen_parts_[i] = std::move(update.parts);
      unmerged[i] = std::move(update.this_step);
    }
  }
  if (changed || seen_in_window || view_ == RrtView::kLocal) {
    // The local view cuts each polygon to the window, and its parts move with the robot, so they
    // are rebuilt every step; the seen view plans on the parts seen so far.
    known_.obstacles.clear();
    for (std::size_t i = 0; i < scenario_.obstacles.size(); ++i) {
      if (!known_ids_[i]) continue;
      const Obstacle& obstacle = scenario_.obstacles[i];
      if (view_ == RrtView::kMemory || obstacle.type() != ShapeType::kPolygon) {
        known_.obstacles.push_back(obstacle);
        continue;
      }
      if (view_ == RrtView::kSeen) {
        known_.obstacles.insert(known_.obstacles.end(), seen_parts_[i].begin(), seen_parts_[i].end());
        known_.obstacles.insert(known_.obstacles.end(), unmerged[i].begin(), unmerged[i].end());
        continue;
      }
      for (Obstacle& piece : ValidPieces(IntersectPolygons(obstacle.polygon(), window)))
        known_.obstacles.push_back(std::move(piece));
    }
  }
  stats_.known_obstacles = static_cast<int>(known_.obstacles.size());
  return changed;
}

bool RrtExpertPlanner::RestOfPathClear(const Eigen::Vector2d& position, double clearance) const {
  Eigen::Vector2d from = position;
  for (std::size_t i = static_cast<std::size_t>(segment_) + 1; i < path_.size(); ++i) {
    if (!planner_.SegmentClear(known_, from, path_[i], clearance)) return false;
    from = path_[i];
  }
  return true;
}

double RrtExpertPlanner::Project(const Eigen::Vector2d& point, double* distance) {
  double best = std::numeric_limits<double>::infinity();
  double best_arc = progress_;
  int best_segment = segment_;
  // Search forward from the current segment (never backward: progress is monotone).
  for (int i = segment_; i + 1 < static_cast<int>(path_.size()); ++i) {
    const Eigen::Vector2d a = path_[i], ab = path_[i + 1] - path_[i];
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((point - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    const double d = (a + t * ab - point).norm();
    if (d < best) {
      best = d;
      best_segment = i;
      best_arc = arc_[i] + t * std::sqrt(length2);
    }
  }
  *distance = best;
  segment_ = best_segment;
  return std::max(progress_, best_arc);
}

Eigen::Vector2d RrtExpertPlanner::PointAt(double arc_length) const {
  if (arc_length >= arc_.back()) return path_.back();
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), arc_length);
  const std::size_t i = std::max<std::size_t>(1, static_cast<std::size_t>(it - arc_.begin())) - 1;
  const double length = arc_[i + 1] - arc_[i];
  const double t = length > 0.0 ? (arc_length - arc_[i]) / length : 0.0;
  return path_[i] + t * (path_[i + 1] - path_[i]);
}

SubgoalCommand RrtExpertPlanner::Plan(const PlannerObservation& observation) {
  const WalkerState& walker = observation.walker;
  const Eigen::Vector2d position = walker.com.position;
  const bool may_replan = attempts_ < params_.max_replans;

  const double extra = observation.extra_clearance;
  // The line of sight to a subgoal, and to the rest of the path, must keep this from obstacles.
  const double clearance = params_.robot_radius + params_.line_of_sight_margin;
  const bool map_changed = UpdateKnownMap(walker, observation.grid);
  const bool parts_move = view_ == RrtView::kLocal || view_ == RrtView::kSeen;
  if (!path_.empty() && (map_changed || (parts_move && !RestOfPathClear(position, clearance)))) {
    // A plan on a map that has changed: plan again on what is known now (keep the old path if
    // that finds none).
    if (Replan(position, extra)) ++stats_.view_replans;
  }
  if (path_.empty() && may_replan) Replan(position, extra);
  if (!path_.empty()) {
    double distance = 0.0;
    progress_ = Project(position, &distance);
    history_.push_back(progress_);
    const int n = static_cast<int>(history_.size());
    const bool strayed = distance > params_.stray_distance;
    const bool stalled = n > params_.stall_steps &&
                         history_[n - 1] - history_[n - 1 - params_.stall_steps] < params_.stall_progress;
    if ((strayed || stalled) && attempts_ < params_.max_replans && Replan(position, extra)) {
      progress_ = Project(position, &distance);
      history_.push_back(progress_);
    }
  }
  if (path_.empty()) {  // no path (yet): head for the goal
    return CommandFromAction(ActionTowards(scenario_.goal, walker, params_.subgoal), walker, params_.subgoal);
  }

  // Look ahead along the path; pull the subgoal back while the straight line to it is blocked.
  double ahead = progress_ + params_.lookahead;
  Eigen::Vector2d subgoal = PointAt(ahead);
  while (ahead > progress_ + params_.resolution && !planner_.SegmentClear(known_, position, subgoal, clearance)) {
    ahead = std::max(progress_ + params_.resolution, ahead - 0.25);
    subgoal = PointAt(ahead);
  }
  return CommandFromAction(ActionTowards(subgoal, walker, params_.subgoal), walker, params_.subgoal);
}

}  // namespace carrot
