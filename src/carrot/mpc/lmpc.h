#pragma once
// Linear LIP-MPC (SPEC 5): with the turning rates fixed beforehand, every constraint is linear in
// the N future footsteps and the problem is a QP in the 2N footstep coordinates and the slacks of
// the obstacle constraints (an exact L1 penalty each). Its answer has one slack per obstacle in
// range, so that relaxing one obstacle never loosens another's CBF (see Solve in the .cc).
#include <memory>

#include "carrot/mpc/footstep_controller.h"
#include "carrot/mpc/qp_problem.h"
#include "carrot/mpc/qp_solvers.h"

namespace carrot {

struct LmpcParams {
  int horizon = 3;                     // N steps (SPEC 5)
  double forward_velocity_min = -0.1;  // v_x,min at step ends, heading frame, m/s
  double forward_velocity_max = 0.8;   // v_x,max, m/s
  double lateral_velocity_min = 0.1;   // v_y,min of s_v * lateral velocity, m/s
  double lateral_velocity_max = 0.4;   // v_y,max, m/s
  double reach = 0.17320508075688773; // l_max = 0.1 sqrt(3), m, per heading-frame axis
  double maneuver_alpha = 3.6;         // alpha: v_x <= v_x,max - (alpha / pi) |omega|
  double cbf_gamma = 0.3;              // gamma of the linear discrete CBF
  double robot_radius = 0.25;          // r_robot, m (ours)
  double cbf_margin = 0.05;            // extra clearance for the CoM sway between step ends, m (ours)
  double obstacle_range = 4.0;         // obstacles closer than this get a CBF, m
  double slack_penalty = 1000.0;       // exact-penalty weight on each obstacle slack (per m)
  double slack_regularisation = 1e-6;  // keeps each slack's Hessian entry positive
  double feasibility_tolerance = 1e-6; // accepted violation of the hard constraints
  double slack_tolerance = 1e-5;       // slack above this reports kObstacleRelaxed, m
  // Turn-rate governor (ours): a commanded omega_k whose maneuverability bound lies below the
  // slowest forward speed the LIP can reach by then is slowed to the fastest feasible turn.
  bool turn_governor = true;
  double turn_governor_margin = 0.05;  // m/s kept between that speed and the bound
  AlglibQpSettings solver;             // ALGLIB BLEIC, warm-started
  // Try the previous solve's active set first (one KKT solve, returned only when verified
  // optimal); ALGLIB runs whenever the check fails. Off: every solve goes to ALGLIB.
  bool active_set_shortcut = true;
  // Constraint tightening (ours, off by default; docs/evaluation.md, "Robustness"): the walking
  // velocity bounds of the plan are first tightened by this much, m/s, on both sides, so that
  // the state the next step starts from keeps room inside SPEC 5's bounds; when the tightened
  // problem has no solution, the solve is repeated with SPEC 5's bounds. Never looser than SPEC 5.
  double velocity_margin = 0.0;
  // Recover (ours, full-body walkers only): exact-penalty weight on each walking-velocity row's
  // violation, per m/s. Below the obstacle slack's weight, so a capture step never buys speed
  // back with clearance.
  double recovery_velocity_penalty = 100.0;
};

// Where the obstacle rows get their slack: one shared by every obstacle (2N + 1 variables), or
// one per obstacle in range (2N + M).
enum class SlackLayout { kShared, kPerObstacle };

class Lmpc final : public FootstepController {
 public:
  explicit Lmpc(const LmpcParams& params = {}, const LipParams& lip = {});
  ~Lmpc() override;

  std::string name() const override { return "lmpc"; }
  void Reset() override;
  int horizon() const override { return params_.horizon; }
  const FootstepPlan& Solve(const FootstepInput& input) override;
  void LastHalfPlanes(std::vector<CbfHalfPlane>* out) const override;
  // The capture step (FootstepController::Recover): Solve's problem with one slack per obstacle
  // and one more per walking-velocity row (maneuverability included), the leg-reach rows kept
  // hard. It always has an answer (every footstep under its CoM is reachable); `out->max_violation`
  // is the largest walking-velocity violation its footsteps leave, m/s.
  bool Recover(const FootstepInput& input, FootstepPlan* out) override;

  // Builds the QP for `input` without solving it (for tests and the IPOPT reference).
  // `velocity_margin` tightens the walking-velocity rows (LmpcParams::velocity_margin).
  void BuildProblem(const FootstepInput& input, QpProblem* problem, FootstepPlan* plan,
                    double velocity_margin = 0.0, SlackLayout slacks = SlackLayout::kShared) const;
  // Sets z's slacks (after its 2N footstep coordinates; z is resized to `problem`, one this LMPC
  // built in either layout) to the least that the obstacle rows of `problem` need at z's footsteps.
  void FitSlacks(const QpProblem& problem, Eigen::VectorXd* z) const;
  const LmpcParams& params() const { return params_; }
  const LipModel& lip() const { return lip_; }
  // The QP the last Solve answered and its answer z (footsteps, then its slacks): the
  // per-obstacle problem whenever the plan needed slack, else the shared one.
  const QpProblem& last_problem() const;
  const Eigen::VectorXd& last_solution() const;
  SlackLayout last_slack_layout() const { return last_layout_; }

 private:
  // Upper bound of the heading-frame forward velocity at a step end while turning at `turn_rate`.
  double ForwardVelocityLimit(double turn_rate) const;
  // The commanded turning rates, each slowed to what the maneuverability bound allows (see .cc).
  std::array<double, kMaxHorizon> GovernTurnRates(const std::array<double, kMaxHorizon>& commanded, const ComState& x0,
                                                  double heading0) const;
  // One build and solve into plan_ (without its solve time).
  void SolveWithMargin(const FootstepInput& input, double velocity_margin);
  // The per-obstacle re-solve of a plan that needed slack (see .cc); `plan` stays as it was when
  // it finds no answer.
  void SolvePerObstacle(const FootstepInput& input, double velocity_margin, FootstepPlan* plan);
  // Fills footsteps `keep`.. of z from a kinematically consistent rollout (see .cc) and fits
  // the slacks of `problem` to them.
  void RolloutWarmStart(const FootstepInput& input, const FootstepPlan& plan, int keep, const QpProblem& problem,
                        Eigen::VectorXd* z) const;
  // Fills predicted states, slack and hard-constraint violation of a candidate z of `problem`.
  void Evaluate(const QpProblem& problem, const Eigen::VectorXd& z, FootstepPlan* plan) const;
  // Whether `result` answered `problem` at z: solved, or stopped early at a point whose every row
  // holds to the feasibility tolerance.
  bool Answered(const QpResult& result, const QpProblem& problem, const Eigen::VectorXd& z) const;
  // The status of an answer of `problem` that `solver` returned as `result`.
  FootstepStatus Classify(const QpResult& result, const QpProblem& problem, const Eigen::VectorXd& z,
                          const FootstepPlan& plan) const;

  LmpcParams params_;
  LipModel lip_;
  // Step-boundary position/velocity coefficient of footstep j in x_k (same on both axes).
  std::array<std::array<double, kMaxHorizon>, kMaxHorizon + 1> position_gain_{};
  std::array<std::array<double, kMaxHorizon>, kMaxHorizon + 1> velocity_gain_{};
  // Free response of x_0 after k steps: p_k = pp p0 + pv v0 (+ pf f-terms), per axis.
  std::array<Eigen::Matrix2d, kMaxHorizon + 1> free_response_;

  mutable std::vector<BoundaryPoint> in_range_;  // scratch of BuildProblem, reused across calls
  mutable double in_range_clearance_ = 0.0;     // their CBF clearance in the last BuildProblem, m
  std::unique_ptr<QpSolver> solver_;           // the shared-slack problem, warm-started from solve to solve
  std::unique_ptr<QpSolver> relaxed_solver_;   // the per-obstacle problem
  std::unique_ptr<QpSolver> recovery_solver_;  // Recover's problem
  QpProblem problem_, relaxed_problem_, recovery_base_, recovery_problem_;
  Eigen::VectorXd solution_, relaxed_solution_, recovery_solution_;
  Eigen::VectorXd rollout_;  // scratch for the alternative warm start
  SlackLayout last_layout_ = SlackLayout::kShared;
  bool has_solution_ = false;
  Stance last_stance_ = Stance::kLeft;
  FootstepPlan plan_;
};

}  // namespace carrot
