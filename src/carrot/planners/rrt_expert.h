#pragma once
// The RRT-LMPC expert (SPEC 9): a sampling-based planner (OMPL: RRT, RRT* or RRT-Connect) finds
// a collision-free path on the global map with obstacles inflated by r_robot + inflation_margin +
// the observation's extra_clearance; once per walking step the expert takes the point `lookahead`
// metres further along the path (pulled back while the straight line to it is not clear), and
// commands it as a polar action a = (d_c, phi_c) with d_c <= 3 m and |phi_c| <= pi/4, which the
// LMPC then follows. It replans when the robot strays from the path or stops making progress
// along it.
//
// What the expert knows of the map (`view`, ours, an experiment; SPEC 9's expert plans on the
// global map): `global`, every obstacle of the scenario; `memory`, every obstacle that has
// overlapped the robot's local map (SPEC 3's 6 x 6 m window around the pose it observes) at some
// step of the episode so far, each known whole once any part of it was in the window; `local`,
// what the window shows at this step: polygons cut to the window, circles and ellipses (at most
// 2.2 m across in the embedded suites) whole; `seen`, what the window has shown at some step so
// far: each polygon as the union of its cuts to every window it overlapped (Boost.Geometry),
// circles and ellipses whole, as a robot that maps what it sees would know them. With `memory`,
// `local` and `seen` it replans whenever the set of known obstacles changes, and with `local` and
// `seen` also when the rest of its path comes closer than r_robot + line_of_sight_margin to what
// is known now (those replans are not limited by max_replans); the line-of-sight check of the
// subgoal looks only at known obstacles. The policy sees the same window as a grid, without
// memory; so `local` is about the policy's information, `seen` a robot that maps what it sees,
// `memory` one that maps whole shapes.
//
// Reproducibility: every random number OMPL's planner uses comes from a sampler seeded from
// (episode seed, replan count); the planner is stopped by an iteration budget rather than a
// clock (a wall-time cap only guards against pathological cases), and path shortcutting is
// deterministic. The same seed gives the same episode on every run and thread count.
#include <memory>
#include <string>
#include <vector>

#include "carrot/core/status.h"
#include "carrot/perception/occupancy_grid.h"
#include "carrot/planners/subgoal_planner.h"

namespace carrot {

struct RrtParams {
  std::string algorithm = "rrt";     // rrt | rrtstar | rrtconnect
  double robot_radius = 0.25;        // r_robot, m
  double inflation_margin = 0.15;    // obstacles are inflated by r_robot + this for planning, m
  double range = 1.0;                // longest tree edge, m
  double goal_bias = 0.05;           // share of samples drawn at the goal (RRT, RRT*)
  int iterations = 20000;            // planner iterations per plan (the deterministic budget)
  int candidates = 8;                // independent plans per (re)plan; the shortest path is kept
  double time_limit = 0.5;           // wall-time cap per plan, s (a guard; the budget stops first)
  double resolution = 0.05;          // collision-check spacing along edges, m
  double area_margin = 2.0;          // sampling box = scenario bounds grown by this, m
  double lookahead = 3.0;            // subgoal distance along the path, m (clipped to d_c <= 3 m)
  double line_of_sight_margin = 0.05;  // the line to the subgoal must clear r_robot + this, m
  double stray_distance = 0.8;       // replan when the CoM is farther than this from the path, m
  int stall_steps = 10;              // replan when the path progress grew < stall_progress ...
  double stall_progress = 0.3;       // ... m over this many steps
  int max_replans = 30;              // per episode; past it the expert keeps its last path
  std::string view = "global";       // global | memory | local | seen (above)
  SubgoalParams subgoal;
};

// The guide of a guided (observation version 4) policy: the expert with view `view`, local (the
// default: it knows what the policy's window shows and no more), memory (it also keeps every
// obstacle the window has shown this episode, whole) or seen (it keeps what the window has shown
// of each); never global (docs/mdp.md). The other settings are SPEC 9's. An unknown view throws
// std::invalid_argument.
RrtParams GuideRrtParams(const SubgoalParams& subgoal, const std::string& view = "local");
// The views a guide may have: local, memory and seen.
std::vector<std::string> GuideViewNames();
// Them in words for messages: "local, memory or seen".
std::string GuideViewList();
// True when `view` is one of GuideViewNames().
bool IsGuideView(const std::string& view);

// Names accepted by RrtParams::algorithm and RrtParams::view.
std::vector<std::string> RrtAlgorithmNames();
std::vector<std::string> RrtViewNames();

enum class RrtView { kGlobal, kMemory, kLocal, kSeen };
// RrtParams::view parsed; an error names the views there are.
StatusOr<RrtView> ParseRrtView(const std::string& name);
Status ValidateRrtParams(const RrtParams& params);

// View seen, one polygon: what is known of it after a window cut `cut` from it. `parts` is the
// union of the known parts and the cut, each a valid obstacle. Where Boost.Geometry throws on
// them, or leaves a part that is not a valid polygon, `parts` is the known parts unchanged and
// `this_step` the cut's valid pieces, known for this step only (the next step unites again).
struct SeenUpdate {
  std::vector<Obstacle> parts;
  std::vector<Obstacle> this_step;
  bool united = true;
};
SeenUpdate UniteSeenParts(const std::vector<Obstacle>& known, const std::vector<Polygon>& cut);

struct RrtStats {
  int plans = 0;           // successful plans this episode
  int failures = 0;        // plans that found no exact path within the budget
  int replans = 0;         // plans after the first
  int view_replans = 0;    // plans made because the known obstacles changed (views other than global)
  int known_obstacles = 0;  // obstacles the expert knows at its last step
  double plan_ms_total = 0.0;
  double path_length = 0.0;  // of the current path, m
};

// A planar path planner on the scenario's inflated obstacles (OMPL behind this interface).
class PathPlanner {
 public:
  explicit PathPlanner(const RrtParams& params);
  ~PathPlanner();
  PathPlanner(const PathPlanner&) = delete;
  PathPlanner& operator=(const PathPlanner&) = delete;

  // A shortcut collision-free path from `from` to the scenario's goal, or an error. Obstacles are
  // inflated by r_robot + inflation_margin + extra_inflation.
  StatusOr<std::vector<Eigen::Vector2d>> Plan(const Scenario& scenario, const Eigen::Vector2d& from, uint32_t seed,
                                              double extra_inflation = 0.0);
  // True when the segment keeps at least `clearance` from every obstacle (checked every resolution m).
  bool SegmentClear(const Scenario& scenario, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                    double clearance) const;

 private:
  RrtParams params_;
};

class RrtExpertPlanner final : public SubgoalPlanner {
 public:
  // `params` must pass ValidateRrtParams (an unknown view throws std::invalid_argument).
  explicit RrtExpertPlanner(const RrtParams& params = {});
  std::string name() const override { return "rrt-lmpc"; }
  void Reset(const Scenario& scenario, uint64_t seed) override;
  SubgoalCommand Plan(const PlannerObservation& observation) override;

  const std::vector<Eigen::Vector2d>& path() const { return path_; }
  const RrtStats& stats() const { return stats_; }
  // The obstacles it plans on (all of the scenario's with view global).
  const Scenario& known_map() const { return known_; }

 private:
  bool Replan(const Eigen::Vector2d& from, double extra_inflation);
  // Updates known_ from what the window (extents `grid`) around `walker` shows; true when the
  // set changed.
  bool UpdateKnownMap(const WalkerState& walker, const OccupancyGridParams& grid);
  // True when the path from `position` on keeps `clearance` from every known obstacle.
  bool RestOfPathClear(const Eigen::Vector2d& position, double clearance) const;
  // Arc length of the projection of `point` onto the path, searched forward from the current
  // segment; sets *distance to the distance from the path.
  double Project(const Eigen::Vector2d& point, double* distance);
  Eigen::Vector2d PointAt(double arc_length) const;

  RrtParams params_;
  RrtView view_;
  PathPlanner planner_;
  Scenario scenario_;
  Scenario known_;              // scenario_ with only the obstacles the view knows
  std::vector<char> known_ids_;  // per obstacle of scenario_: known (views other than global)
  std::vector<std::vector<Obstacle>> seen_parts_;  // per obstacle: what the windows showed (view seen)
  uint64_t seed_ = 0;
  std::vector<Eigen::Vector2d> path_;
  std::vector<double> arc_;     // cumulative arc length at each path vertex
  int segment_ = 0;             // current segment index (monotone along the path)
  double progress_ = 0.0;       // arc length reached
  std::vector<double> history_;  // progress at each step since the last plan
  int attempts_ = 0;            // plans tried this episode (seeds the next)
  RrtStats stats_;
};

}  // namespace carrot
