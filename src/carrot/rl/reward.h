#pragma once
// The reward of the navigation MDP (SPEC 8, paper eq. reward):
//   r = w . [r_g, r_theta, r_a, r_v, r_o] + R_F,  w = [0.2, 0.1, 0.25, 0.2, 0.25],
// every sub-reward normalised to [0, 1]. The paper leaves the normalisations open; ours are
// written next to each function and in docs/reward.md.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "carrot/core/angles.h"
#include "carrot/core/outcome.h"
#include "carrot/world/geometry.h"

namespace carrot {

// The named reward variants (docs/reward.md, `--reward`). Both keep every formula of SPEC 8.
//   kNormalised (default, "normalised"): our normalisations bring each term into [0, 1].
//   kPaperLiteral ("paper-literal"): each term exactly as the paper writes it, normalising only
//     what the formula cannot do without (h, and the actions by their bounds):
//     r_g = b_g + a_g dd_g unclipped; r_p = d_c/3 - |phi_c|/(pi/4) in [-1, 1];
//     r_s = 1 - ||a[t] - a[t-1]||_2 on (d_c/3, phi_c/(pi/4)); r_o = h[t] + (zeta - 1) h[t-1] unclipped.
//   kNearBarrier ("near-barrier", ours, an experiment): normalised, except that h is normalised
//     over near_barrier_scale (0.5 m) instead of barrier_scale (2 m), so a clearance beyond
//     r_robot + 0.5 m earns all of r_o and a wider berth earns nothing more.
enum class RewardVariant { kNormalised, kPaperLiteral, kNearBarrier };

const char* RewardVariantName(RewardVariant variant);
std::optional<RewardVariant> ParseRewardVariant(const std::string& name);
std::vector<std::string> RewardVariantNames();
// "normalised, paper-literal, near-barrier": the names for an error message.
std::string RewardVariantList();

struct RewardParams {
  RewardVariant variant = RewardVariant::kNormalised;
  double weight_goal = 0.2;        // w_g
  double weight_heading = 0.1;     // w_theta
  double weight_action = 0.25;     // w_a
  double weight_velocity = 0.2;    // w_v
  double weight_obstacle = 0.25;   // w_o
  double goal_gain = 2.33;         // a_g, per m of progress
  double goal_base = 0.3;          // b_g
  double heading_gain = 1.39;      // a_theta
  double heading_window = kPi / 6; // r_theta = 0 beyond |dtheta_g| > pi/6
  double action_mix = 0.5;         // q_a
  double max_subgoal_distance = 3.0;      // d_c range [0, 3] m
  double max_subgoal_direction = kPi / 4; // phi_c range [-pi/4, pi/4] rad
  double velocity_mix = 0.7;       // q_v
  double velocity_slope = 15.0;    // a_v, s/m
  double velocity_midpoint = 0.5;  // b_v, m/s
  double lateral_limit = 0.4;      // |v_y| <= 0.4 m/s earns the lateral part
  double barrier_zeta = 0.4;       // zeta of the barrier reward
  double barrier_scale = 2.0;      // h is normalised by this distance and clipped to [0, 1], m (ours)
  double near_barrier_scale = 0.5; // ... by this one in the near-barrier variant, m (ours)
  double robot_radius = 0.25;      // h measures clearance beyond r_robot, m
  double goal_reward_scale = 60.0; // R_F(goal) = 60 exp(-0.4 N_step / T_max) + 40
  double goal_reward_decay = 0.4;
  double goal_reward_base = 40.0;
  double failure_penalty = -80.0;  // collision or fall
  double timeout_penalty = -70.0;
  int max_steps = 150;             // T_max, steps
};

// A subgoal action in the robot's polar frame (SPEC 8).
struct SubgoalAction {
  double distance = 0.0;   // d_c, m
  double direction = 0.0;  // phi_c, rad
};

// Maps an action to [-1, 1]^2: d_n = 2 d_c / 3 - 1, phi_n = phi_c / (pi / 4).
Eigen::Vector2d NormaliseAction(const SubgoalAction& action, const RewardParams& params);

// r_g = b_g + a_g dd_g when dd_g = d_prev - d >= 0, else 0; clipped to 1 (reached at dd_g = 0.3 m)
// unless the variant is paper-literal.
double GoalProximityReward(double previous_goal_distance, double goal_distance, const RewardParams& params);

// r_theta = 1 - a_theta |dtheta_g|^3 when |dtheta_g| <= pi/6, else 0 (range [0.80, 1] inside the window).
double HeadingReward(double heading_error, const RewardParams& params);

// r_a = q_a r_p + (1 - q_a) r_s with
//   r_p = (||d_c||_d - ||phi_c||_phi + 1) / 2, ||d_c||_d = d_c / 3, ||phi_c||_phi = |phi_c| / (pi/4)
//   (the paper's difference mapped from [-1, 1] to [0, 1]);
//   r_s = 1 - mean(|a_n[t] - a_n[t-1]|) / 2 over the two normalised components.
// Paper-literal: r_p = ||d_c||_d - ||phi_c||_phi, r_s = 1 - ||(dd_c / 3, dphi_c / (pi/4))||_2.
double ActionReward(const SubgoalAction& action, const SubgoalAction& previous_action, const RewardParams& params);

// r_v = q_v / (1 + exp(-a_v (v_x - b_v))) + (1 - q_v) [|v_y| <= 0.4], robot-frame velocities.
double VelocityReward(double forward_velocity, double lateral_velocity, const RewardParams& params);

// The distance h is normalised by: near_barrier_scale in the near-barrier variant, else barrier_scale.
double BarrierScale(const RewardParams& params);

// Normalised half-plane distance h in [0, 1]: (eta . (p - c_o) - r_robot) / BarrierScale, clipped.
double NormalisedBarrier(const Eigen::Vector2d& normal, const Eigen::Vector2d& boundary_point,
                         const Eigen::Vector2d& position, const RewardParams& params);

// r_o = clip((h[t] + (zeta - 1) h[t-1]) / zeta, 0, 1): 1 while the normalised clearance holds or
// grows, falling to 0 when the robot closes in on the obstacle at rate zeta or faster.
// Paper-literal: h[t] + (zeta - 1) h[t-1] as it is (holding a distance earns zeta h).
double ObstacleReward(double barrier_now, double barrier_previous, const RewardParams& params);

// R_F for an outcome reached after `steps` steps (0 while running).
double TerminalReward(Outcome outcome, int steps, const RewardParams& params);

struct RewardTerms {
  double goal = 0.0;
  double heading = 0.0;
  double action = 0.0;
  double velocity = 0.0;
  double obstacle = 0.0;
  double terminal = 0.0;
  double total = 0.0;
};

// The terms by the names the trajectory and run files and the viewer use: first the five
// shaping terms (r_g, r_theta, r_a, r_v, r_o), then R_F and the total.
struct RewardTermField {
  const char* name;
  double RewardTerms::*value;
};
inline constexpr int kShapingTerms = 5;
inline constexpr std::array<RewardTermField, 7> kRewardTermFields = {{{"goal", &RewardTerms::goal},
                                                                      {"heading", &RewardTerms::heading},
                                                                      {"action", &RewardTerms::action},
                                                                      {"velocity", &RewardTerms::velocity},
                                                                      {"obstacle", &RewardTerms::obstacle},
                                                                      {"terminal", &RewardTerms::terminal},
                                                                      {"total", &RewardTerms::total}}};

// sum += terms, term by term (total included).
void AddTerms(const RewardTerms& terms, RewardTerms* sum);

// Everything the per-step reward needs, measured at the starts of steps t-1 and t.
struct RewardInput {
  Eigen::Vector2d previous_position = Eigen::Vector2d::Zero();
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // world frame at step t
  double heading = 0.0;                                // at step t
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  SubgoalAction action;           // a[t-1], the action that produced this transition
  SubgoalAction previous_action;  // a[t-2] (equal to `action` on the first step)
  Outcome outcome = Outcome::kRunning;
  int steps = 0;                  // steps taken so far
};

// Full reward; the half-plane is taken at the obstacle (hull) closest to the previous position.
RewardTerms ComputeReward(const RewardInput& input, const std::vector<Obstacle>& obstacles,
                          const RewardParams& params);

}  // namespace carrot
