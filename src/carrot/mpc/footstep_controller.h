#pragma once
// The low level (SPEC 5/6): from the instantaneous walking state and a target, choose the next
// footsteps. LMPC is the first implementation; the nonlinear MPC comes later.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "carrot/lip/lip_model.h"
#include "carrot/world/geometry.h"

namespace carrot {

inline constexpr int kMaxHorizon = 6;

// What the controller sees at a re-solve instant.
struct FootstepInput {
  ComState com;                                  // instantaneous CoM state, world frame
  double heading = 0.0;                          // instantaneous heading, rad
  double current_turn_rate = 0.0;                // omega of the step in progress, rad/s
  Stance stance = Stance::kLeft;                 // stance foot of the step in progress
  Eigen::Vector2d stance_foot = Eigen::Vector2d::Zero();
  double time_in_step = 0.0;                     // s since the step began
  Eigen::Vector2d target = Eigen::Vector2d::Zero();  // subgoal c (or the goal), world frame
  std::array<double, kMaxHorizon> turn_rates{};  // omega_k for the next N steps, rad/s
  const std::vector<Obstacle>* obstacles = nullptr;
  // Clearance added to every obstacle's (robot radius + margin), m: what the pose estimate's
  // reported uncertainty asks for when the state above is an estimate (NavigationEnv, docs/evaluation.md).
  double extra_clearance = 0.0;
};

enum class FootstepStatus {
  kOptimal,          // every constraint holds
  kObstacleRelaxed,  // kinematics hold; an obstacle constraint needed its slack (exact penalty)
  kInfeasible,       // no footstep satisfies the kinematic constraints
  kSolverFailure,    // the solver stopped without an answer (numerical trouble)
  // The solver stopped before its convergence test (iteration limit) at a point that satisfies
  // every constraint, obstacles included, to the feasibility tolerance: safe, not proven optimal.
  kNotConverged,
};
const char* FootstepStatusName(FootstepStatus status);
inline bool IsUsable(FootstepStatus status) {
  return status == FootstepStatus::kOptimal || status == FootstepStatus::kObstacleRelaxed ||
         status == FootstepStatus::kNotConverged;
}

struct FootstepPlan {
  FootstepStatus status = FootstepStatus::kSolverFailure;
  int horizon = 0;
  std::array<Eigen::Vector2d, kMaxHorizon> footsteps;       // f_0 .. f_{N-1}; f_0 is executed next
  std::array<double, kMaxHorizon> turn_rates{};             // omega_0 .. omega_{N-1}
  std::array<ComState, kMaxHorizon + 1> predicted;          // CoM at step boundaries x_0 .. x_N
  std::array<double, kMaxHorizon + 1> predicted_heading{};  // theta_0 .. theta_N
  double slack = 0.0;             // largest obstacle-constraint relaxation, m
  // Obstacles whose constraints may be relaxed by more than the slack tolerance (LMPC: those
  // whose own slack needed it; every obstacle in range where only a shared slack was solved).
  int relaxed_obstacles = 0;
  double max_violation = 0.0;     // of the hard constraints, checked after the solve
  int obstacle_constraints = 0;   // obstacles within range this solve
  int iterations = 0;
  double solve_time_us = 0.0;     // wall time of build + solve
};

// The last usable plan, walked on footstep by footstep while the controller finds none: what a
// full-body walker does when a measured state leaves the LMPC's feasible set (its falls are
// physical, so a plan without a feasible re-solve is not one; the LIP walker ends the episode
// there instead, SPEC 7).
class PlanFallback {
 public:
  void Reset() { *this = PlanFallback(); }
  // A usable plan: its first footstep is the next touchdown's.
  void Remember(const FootstepPlan& plan) {
    plan_ = plan;
    next_ = 0;
  }
  // After each touchdown: the following footstep of the plan comes next.
  void Advance() { ++next_; }
  bool available() const { return next_ < plan_.horizon; }
  // Valid while available().
  const Eigen::Vector2d& footstep() const { return plan_.footsteps[next_]; }
  double turn_rate() const { return plan_.turn_rates[next_]; }

 private:
  FootstepPlan plan_;
  int next_ = 0;
};

// One linear CBF row set of the last solve, as a half-plane of the CoM: the controller keeps
// normal . (p - point) >= clearance (up to its slack) at every predicted step boundary.
struct CbfHalfPlane {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();   // closest point of the obstacle's hull, m
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();  // outward unit normal there
  double clearance = 0.0;                              // robot radius + margin (+ extra clearance), m
};

class FootstepController {
 public:
  virtual ~FootstepController() = default;
  virtual std::string name() const = 0;
  virtual void Reset() = 0;
  virtual int horizon() const = 0;
  virtual const FootstepPlan& Solve(const FootstepInput& input) = 0;
  // A capture step for a walker whose falls are physical, when the last Solve found no usable
  // plan (docs/mujoco.md, "Recovery"): footsteps that keep every leg-reach and obstacle row of
  // Solve's problem and bring the walking velocities back toward their bounds by the least
  // violation. Its status is never usable: it is not a plan SPEC 5 admits. Returns false when the
  // controller has no such step (the walker then walks its last usable plan on).
  virtual bool Recover(const FootstepInput& input, FootstepPlan* out) {
    (void)input;
    (void)out;
    return false;
  }
  // The obstacle half-planes of the last Solve, for traces and viewers (none for controllers
  // whose obstacle constraints are not half-planes).
  virtual void LastHalfPlanes(std::vector<CbfHalfPlane>* out) const { out->clear(); }
};

}  // namespace carrot
