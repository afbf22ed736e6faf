#pragma once
// The full-body walker's own acceptance runs (issue goals): the LMPC chases a reference point
// that moves at a set speed, straight ahead or on a circle at the maximum turning rate, with
// small random pushes, on several seeds. Reports falls, speed, turning and the real-time factor.
#include <string>
#include <vector>

#include "carrot/body/mujoco_walker.h"
#include "carrot/core/angles.h"
#include "carrot/core/status.h"
#include "carrot/mpc/lmpc.h"
#include "carrot/sim/navigation_env.h"

namespace carrot {

struct GaitCheckParams {
  double speed = 0.5;             // straight walking, m/s
  double turn_speed = 0.2;        // forward speed while turning, m/s (maneuverability allows 0.24 at the maximum rate)
  double turn_rate = 0.156 * kPi;  // the LMPC's |omega| bound (SPEC 5), rad/s
  double duration = 60.0;         // per run, s
  int seeds = 10;
  double push_probability = 0.25;  // per step
  double push_magnitude = 0.1;     // velocity impulse, m/s (about 48 N for 0.1 s on the 48 kg body)
  Recovery recovery = EpisodeParams().recovery;  // without a feasible footstep, as in a navigation episode
};

struct GaitRun {
  std::string mode;               // "straight" or "turn"
  uint64_t seed = 0;
  bool fell = false;               // the body fell (torso height or tilt, docs/mujoco.md)
  int infeasible_touchdowns = 0;   // touchdowns whose last LMPC solve had no footstep (a capture step or the last plan was walked)
  double walked_s = 0.0;          // simulated time before the end or the fall, s
  double distance_m = 0.0;        // CoM path length, m
  double mean_speed = 0.0;        // m/s
  double turned_rad = 0.0;        // accumulated heading change, rad
  int pushes = 0;
  double max_landing_error = 0.0; // largest |actual - planned| footstep, m
  double real_time_factor = 0.0;  // simulated s per wall s of physics and control (one core)
};

// Runs `modes` ("straight", "turn") on seeds 1..params.seeds.
StatusOr<std::vector<GaitRun>> RunGaitCheck(const GaitCheckParams& params, const MujocoWalkerParams& walker,
                                            const LmpcParams& lmpc, const std::vector<std::string>& modes);

}  // namespace carrot
