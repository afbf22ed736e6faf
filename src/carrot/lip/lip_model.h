#pragma once
// Linear Inverted Pendulum walking model (SPEC 4).
// Per axis, with stance foot f during a step of duration T and beta = sqrt(g / H):
//   p(t) = f + (p0 - f) cosh(beta t) + v0 / beta sinh(beta t)
//   v(t) = (p0 - f) beta sinh(beta t) + v0 cosh(beta t)
// Step to step: x = [p_x, v_x, p_y, v_y, theta], u = [f_x, f_y, omega], x_{k+1} = A_L x_k + B_L u_k.
#include <Eigen/Core>

namespace carrot {

struct LipParams {
  double gravity = 9.81;      // m/s^2
  double com_height = 1.0;    // H, m
  double step_duration = 0.4; // T, s
};

// Stance side: s_v = +1 when the right foot is stance, -1 when the left (SPEC 4; i_l in SPEC 8).
enum class Stance : int { kLeft = -1, kRight = 1 };
inline Stance Opposite(Stance stance) { return stance == Stance::kLeft ? Stance::kRight : Stance::kLeft; }
inline double StanceSign(Stance stance) { return static_cast<double>(static_cast<int>(stance)); }

struct ComState {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // CoM ground projection, world frame, m
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s
};

class LipModel {
 public:
  explicit LipModel(const LipParams& params = {});

  const LipParams& params() const { return params_; }
  double beta() const { return beta_; }
  double step_duration() const { return params_.step_duration; }

  // CoM state after time t in a step on stance foot `foot` (closed form).
  ComState Evolve(const ComState& state, const Eigen::Vector2d& foot, double t) const;
  // Same with precomputed cosh/sinh(beta t), for hot loops.
  ComState EvolveWith(const ComState& state, const Eigen::Vector2d& foot, double cosh_bt, double sinh_bt) const;

  // Step-to-step matrices over one full step (5 x 5 and 5 x 3).
  const Eigen::Matrix<double, 5, 5>& A() const { return a_; }
  const Eigen::Matrix<double, 5, 3>& B() const { return b_; }

  // Per-axis coefficients of one full step: [p; v]' = [[c, s/beta], [beta s, c]] [p; v] + [1 - c; -beta s] f.
  double cosh_step() const { return cosh_step_; }
  double sinh_step() const { return sinh_step_; }

 private:
  LipParams params_;
  double beta_;
  double cosh_step_;
  double sinh_step_;
  Eigen::Matrix<double, 5, 5> a_;
  Eigen::Matrix<double, 5, 3> b_;
};

}  // namespace carrot
