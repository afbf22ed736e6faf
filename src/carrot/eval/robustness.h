#pragma once
// `carrot evaluate --disturbances` (docs/evaluation.md, "Robustness"): every method on one suite
// under each disturbance at several levels, and the table of what happened (robustness.json,
// robustness.md). Running the methods is the CLI's job, as for the main tables.
#include <string>
#include <vector>

#include "carrot/eval/metrics.h"
#include "carrot/sim/navigation_env.h"

namespace carrot {

inline constexpr int kRobustnessFormatVersion = 1;

// One kind of disturbance and the levels the sweep runs it at, the undisturbed one among them.
enum class WalkerKinds { kBoth, kLipOnly, kMujocoOnly };
struct DisturbanceSweep {
  std::string name;         // push, velocity-noise, grid-dropout, ..., torso-mass, friction
  std::string unit;         // of the level
  std::string description;  // one line for the tables
  std::vector<double> levels;  // ascending
  double nominal = 0.0;        // the undisturbed level
  WalkerKinds walkers = WalkerKinds::kBoth;
  bool Has(const std::string& walker) const {
    return walkers == WalkerKinds::kBoth || (walker == "mujoco") == (walkers == WalkerKinds::kMujocoOnly);
  }
};

// The sweep's disturbances and levels (docs/evaluation.md lists them with their reasons).
const std::vector<DisturbanceSweep>& DisturbanceSweeps();
const DisturbanceSweep* FindDisturbance(const std::string& name);

// A level as the sweep writes it in `carrot run` options, run-file names and progress ("%g").
std::string LevelText(double level);

// The `carrot run` options that apply `disturbance` at `level` (empty at its nominal level).
std::vector<std::string> DisturbanceRunArguments(const std::string& disturbance, double level);

// The share of steps pushed, and the heading error that goes with a position error.
inline constexpr double kPushProbability = 0.25;        // per walking step
inline constexpr double kHeadingErrorPerMetre = 0.698;  // rad of heading std per m of position std: 5 cm <-> 2 deg

// Why an episode that collided did: the strongest sign in its LMPC statuses.
enum class CollisionCause {
  kVerified,        // every solve verified optimal without slack: the disturbance acted between solves or on a wrong pose
  kSlack,           // an obstacle constraint used its slack
  kNoVerifiedPlan,  // a solve was infeasible, failed or stopped at its iteration limit, or the walker walked on an old plan or a capture step
};
const char* CollisionCauseName(CollisionCause cause);
CollisionCause CauseOfCollision(const EpisodeResult& episode);

struct RobustnessRow {
  std::string method;
  std::string disturbance;
  double level = 0.0;
  std::string error;  // empty: the run finished
  int episodes = 0;
  double success_rate = 0.0;  // 0..1 over every episode
  int collisions = 0;
  int falls = 0;
  int timeouts = 0;
  int collisions_verified = 0;  // by cause (CauseOfCollision)
  int collisions_slack = 0;
  int collisions_no_plan = 0;
  double mean_steps = 0.0;
};

RobustnessRow SummariseRobustness(const std::string& method, const std::string& disturbance, double level,
                                  const std::vector<EpisodeResult>& episodes);

struct Robustness {
  std::string date;
  std::string machine;
  std::string suite;
  std::string walker = "lip";
  Recovery recovery = EpisodeParams().recovery;  // full-body walkers without a feasible footstep
  double uncertainty_clearance = EpisodeParams().uncertainty_clearance;  // under localisation error
  int trials = 4;
  uint64_t seed = 1;
  std::vector<std::string> methods;
  std::vector<std::string> disturbances;
  std::vector<RobustnessRow> rows;  // the nominal level appears once per disturbance (the same undisturbed run)
};

// The levels around the nominal one at which `method` still solves at least `rate` under
// `disturbance`: from the nominal level outward, up to the last level before the first one below.
struct LevelRange {
  bool held = false;  // false: below `rate` even undisturbed
  double low = 0.0, high = 0.0;
};
LevelRange LevelsAtOrAbove(const Robustness& robustness, const std::string& method, const std::string& disturbance,
                           double rate);

std::string RobustnessJson(const Robustness& robustness);
std::string RobustnessMarkdown(const Robustness& robustness);

}  // namespace carrot
