#pragma once
// Nonlinear LIP-MPC baseline (SPEC 6, after arXiv 2403.17347): footsteps and turning rates are
// both decision variables, so heading, velocity-frame, reachability and CBF terms are nonlinear.
// Solved with IPOPT (only nmpc.cc sees its headers) with exact first and second derivatives,
// derived by hand in NmpcProblem and checked against finite differences in the tests.
//
// Variables z = [f_0, ..., f_{N-1} (x, y each), omega_0 .. omega_{N-1}, slack]. With x_0 the
// predicted state at the end of the step in progress, p_k and v_k are linear in the footsteps
// and theta_k = theta_0 + T sum_{j<k} omega_j, so every term is a small nonlinear function of a
// few linear maps of z (chain rule with constant Jacobians).
//
// Cost: sum_{k=1..N} q |p_k - goal|^2 + r wrap(theta_k - atan2(goal - p_k))^2 + w slack.
// Rows per step k (heading frame of step k, stance sign s_k as in the LMPC):
//   maneuverability/forward  v_x,min <= u(theta_k) . v_{k+1} + (alpha / pi) |omega_k| <= v_x,max
//   lateral                  v_y,min <= s_k w(theta_k) . v_{k+1} <= v_y,max
//   reachability             |p_k - f_k|^2 <= L_max^2
//   per obstacle (CBF)       h(p_{k+1}) + (gamma - 1) h(p_k) + slack >= 0
// and |omega_k| T <= pi / 16 as variable bounds. |omega| is smoothed as sqrt(omega^2 + eps^2).
// h is the scaled distance to the obstacle inflated by r_robot + margin: exact for circles, an
// ellipse that contains the inflated ellipse for ellipses, and the bounding circle for polygons
// (conservative; ours).
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "carrot/mpc/footstep_controller.h"

namespace carrot {

struct NmpcParams {
  int horizon = 3;                          // N steps (as the LMPC)
  double position_weight = 1.0;             // q (SPEC 6)
  double heading_weight = 50.0;             // r (SPEC 6)
  double forward_velocity_min = 0.4;        // v_x,min, m/s (2403.17347's table, SPEC 6)
  double forward_velocity_max = 0.8;        // v_x,max, m/s
  double lateral_velocity_min = 0.15;       // v_y,min of s_v * lateral velocity, m/s
  double lateral_velocity_max = 0.35;       // v_y,max, m/s
  double reach = 0.3;                       // L_max, m
  double max_turn_per_step = 0.19634954084936207;  // pi / 16 rad per step
  double maneuver_alpha = 3.6;              // alpha
  double abs_smoothing = 1e-3;              // eps of the smooth |omega|, rad/s (ours)
  double cbf_gamma = 0.3;                   // gamma of the discrete CBF
  double robot_radius = 0.25;               // r_robot, m (as the LMPC)
  double cbf_margin = 0.05;                 // extra clearance for the sway between step ends, m (as the LMPC)
  // Obstacles closer than this get CBF rows, m. Default: all of them (far rows stay inactive), so
  // the problem keeps one structure per episode and IPOPT can warm-start its multipliers.
  double obstacle_range = 1e9;
  double slack_penalty = 1000.0;            // exact penalty on the obstacle slack (per m), as the LMPC
  double slack_regularisation = 1e-6;
  double heading_fade_distance = 1.0;       // r fades as (d / this)^2 within this distance of the goal, m (ours)
  double feasibility_tolerance = 1e-5;      // accepted violation of the hard rows
  double slack_tolerance = 1e-5;            // slack above this reports kObstacleRelaxed, m
  double tolerance = 1e-6;                  // IPOPT tol
  int max_iterations = 100;                 // IPOPT iteration budget per solve
  bool warm_start_multipliers = true;       // reuse the previous solve's multipliers (same structure)
  double warm_mu_init = 1e-4;               // barrier parameter of a warm-started solve (ours)
};

// An obstacle as the CBF sees it: an ellipse already inflated by r_robot + margin.
struct InflatedEllipse {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Matrix2d scale = Eigen::Matrix2d::Identity();  // M = D^-1 R^T: q = M (p - center)
  double metric = 1.0;                                  // min semi-axis: h = metric (|q| - 1)
  double Value(const Eigen::Vector2d& p) const;
};
InflatedEllipse InflateObstacle(const Obstacle& obstacle, double inflation);

// One solve's nonlinear program with exact derivatives (dense; n = 3N + 1 is tiny).
class NmpcProblem {
 public:
  NmpcProblem(const NmpcParams& params, const LipModel& lip);

  // Sets x_0, theta_0, the goal and the obstacles in range for this input.
  void Build(const FootstepInput& input);

  int variables() const { return 3 * params_.horizon + 1; }
  int rows() const { return 3 * params_.horizon + static_cast<int>(obstacles_.size()) * params_.horizon; }
  int hard_rows() const { return 3 * params_.horizon; }
  int obstacles() const { return static_cast<int>(obstacles_.size()); }
  int slack_index() const { return 3 * params_.horizon; }
  int turn_index(int k) const { return 2 * params_.horizon + k; }

  double Objective(const Eigen::VectorXd& z) const;
  Eigen::VectorXd Gradient(const Eigen::VectorXd& z) const;
  Eigen::VectorXd Constraints(const Eigen::VectorXd& z) const;
  Eigen::MatrixXd Jacobian(const Eigen::VectorXd& z) const;  // rows() x variables()
  // sigma * Hessian of the cost + sum_i lambda_i * Hessian of row i (full symmetric matrix).
  Eigen::MatrixXd LagrangianHessian(const Eigen::VectorXd& z, double sigma, const Eigen::VectorXd& lambda) const;

  const Eigen::VectorXd& row_lower() const { return row_lower_; }
  const Eigen::VectorXd& row_upper() const { return row_upper_; }
  const Eigen::VectorXd& variable_lower() const { return variable_lower_; }
  const Eigen::VectorXd& variable_upper() const { return variable_upper_; }
  // Largest violation of the hard rows and the variable bounds at z.
  double HardViolation(const Eigen::VectorXd& z) const;
  // The same over every row (obstacle rows too, with z's slack) and the variable bounds.
  double RowViolation(const Eigen::VectorXd& z) const;

  const ComState& x0() const { return x0_; }
  double heading0() const { return heading0_; }
  Eigen::Vector2d Position(const Eigen::VectorXd& z, int k) const;  // p_k
  Eigen::Vector2d Velocity(const Eigen::VectorXd& z, int k) const;  // v_k
  double Heading(const Eigen::VectorXd& z, int k) const;            // theta_k
  double StanceSign(int k) const;                                   // s_k of step k

 private:
  struct Term;  // value, gradient and Hessian of one row or cost term over z
  Term CostTerm(const Eigen::VectorXd& z, int k) const;
  Term RowTerm(const Eigen::VectorXd& z, int row) const;
  // Largest violation of rows 0 .. row_end - 1 and of the variable bounds at z.
  double ViolationOfRows(const Eigen::VectorXd& z, int row_end) const;

  NmpcParams params_;
  const LipModel& lip_;
  // p_k = free_position_[k] + sum_j position_gain_[k][j] f_j (same gain on both axes); v_k alike.
  std::vector<std::vector<double>> position_gain_, velocity_gain_;
  std::vector<Eigen::Vector2d> free_position_, free_velocity_;
  std::vector<Eigen::Matrix2d> power_;  // one LIP step per axis, raised to k: free response of x_0
  ComState x0_;
  double heading0_ = 0.0;
  double first_stance_sign_ = 1.0;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  double heading_weight_ = 0.0;  // r after the fade near the goal
  std::vector<InflatedEllipse> obstacles_;
  Eigen::VectorXd row_lower_, row_upper_, variable_lower_, variable_upper_;
};

class Nmpc final : public FootstepController {
 public:
  explicit Nmpc(const NmpcParams& params = {}, const LipParams& lip = {});
  ~Nmpc() override;

  std::string name() const override { return "nmpc"; }
  void Reset() override;
  int horizon() const override { return params_.horizon; }
  const FootstepPlan& Solve(const FootstepInput& input) override;
  const NmpcParams& params() const { return params_; }
  const NmpcProblem& problem() const { return problem_; }
  const Eigen::VectorXd& solution() const { return solution_; }

 private:
  // A start that satisfies the velocity rows where the LIP allows it (footsteps from the step map).
  void Rollout(int keep, Eigen::VectorXd* z) const;

  struct Solver;  // IPOPT application, created once
  NmpcParams params_;
  LipModel lip_;
  NmpcProblem problem_;
  std::unique_ptr<Solver> solver_;
  Eigen::VectorXd solution_;
  bool has_solution_ = false;
  Stance last_stance_ = Stance::kLeft;
  FootstepPlan plan_;
};

}  // namespace carrot
