#include "carrot/mpc/nmpc.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <sys/resource.h>

#include <cstring>
#include <ctime>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>

#include "carrot/core/angles.h"
#include "carrot/mpc/ipopt_dense.h"

// IPOPT 3.11 (Debian's) times every internal task with two getrusage calls and cannot be told
// not to; on virtual machines that syscall is slow, and it was half of each NMPC solve here
// (median 7.3 ms -> 3.4 ms without it). This definition replaces libc's for the whole process:
// it reports a coarse monotonic clock as user time and zero system time, without a syscall.
// Nothing in carrot reads resource usage; IPOPT only prints these times, and our solves are
// bounded by iterations, not CPU time.
extern "C" int getrusage(int, struct rusage* usage) {
  std::memset(usage, 0, sizeof(*usage));
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC_COARSE, &now);
  usage->ru_utime.tv_sec = now.tv_sec;
  usage->ru_utime.tv_usec = now.tv_nsec / 1000;
  return 0;
}

namespace carrot {
namespace {

constexpr double kIpoptInfinity = 2e19;  // IPOPT reads |bound| >= 1e19 as no bound

}  // namespace

// ---- obstacles -----------------------------------------------------------------------------

double InflatedEllipse::Value(const Eigen::Vector2d& p) const { return metric * ((scale * (p - center)).norm() - 1.0); }

InflatedEllipse InflateObstacle(const Obstacle& obstacle, double inflation) {
  InflatedEllipse e;
  Eigen::Vector2d axes = Eigen::Vector2d::Zero();
  double angle = 0.0;
  switch (obstacle.type()) {
    case ShapeType::kCircle:
      e.center = obstacle.circle().center;
      axes.setConstant(obstacle.circle().radius);
      break;
    case ShapeType::kEllipse:
      e.center = obstacle.ellipse().center;
      axes = obstacle.ellipse().radii;
      angle = obstacle.ellipse().angle;
      break;
    case ShapeType::kPolygon:  // the bounding circle: conservative, smooth
      e.center = obstacle.bounding_center();
      axes.setConstant(obstacle.bounding_radius());
      break;
  }
  // The points `inflation` outside an ellipse do not all lie inside the ellipse with both axes
  // grown by `inflation`: grow that one further by the largest scaled norm of those points
  // (closed-form offset points e(t) + inflation * n(t), sampled over a quarter: symmetric).
  Eigen::Vector2d grown = axes.array() + inflation;
  if (axes.x() != axes.y()) {
    double worst = 1.0;
    for (int i = 0; i <= 90; ++i) {
      const double t = i * kPi / 180.0;
      const Eigen::Vector2d point(axes.x() * std::cos(t), axes.y() * std::sin(t));
      const Eigen::Vector2d normal = Eigen::Vector2d(axes.y() * std::cos(t), axes.x() * std::sin(t)).normalized();
      worst = std::max(worst, (point + inflation * normal).cwiseQuotient(grown).norm());
    }
    grown *= worst * (1.0 + 1e-3);  // the samples are 1 degree apart
  }
  const Eigen::Matrix2d rotation = Eigen::Rotation2D<double>(angle).toRotationMatrix();
  e.scale = grown.cwiseInverse().asDiagonal() * rotation.transpose();
  e.metric = grown.minCoeff();
  return e;
}

// ---- the nonlinear program -----------------------------------------------------------------

// A scalar function of z through a local vector y = y0 + J z: value, local gradient and Hessian.
struct NmpcProblem::Term {
  double value = 0.0;
  Eigen::MatrixXd jacobian;  // d x n
  Eigen::VectorXd gradient;  // d
  Eigen::MatrixXd hessian;   // d x d
  Eigen::VectorXd FullGradient() const { return jacobian.transpose() * gradient; }
  Eigen::MatrixXd FullHessian() const { return jacobian.transpose() * hessian * jacobian; }
};

NmpcProblem::NmpcProblem(const NmpcParams& params, const LipModel& lip) : params_(params), lip_(lip) {
  params_.horizon = std::clamp(params_.horizon, 1, kMaxHorizon);
  const int steps = params_.horizon;
  const double c = lip_.cosh_step(), s = lip_.sinh_step(), b = lip_.beta();
  Eigen::Matrix2d step;
  step << c, s / b, b * s, c;
  const Eigen::Vector2d input(1.0 - c, -b * s);
  std::vector<Eigen::Matrix2d> power(steps + 1, Eigen::Matrix2d::Identity());
  for (int k = 1; k <= steps; ++k) power[k] = step * power[k - 1];
  position_gain_.assign(steps + 1, std::vector<double>(steps, 0.0));
  velocity_gain_ = position_gain_;
  for (int k = 1; k <= steps; ++k) {
    for (int j = 0; j < k; ++j) {
      const Eigen::Vector2d gain = power[k - 1 - j] * input;  // effect of f_j on x_k
      position_gain_[k][j] = gain.x();
      velocity_gain_[k][j] = gain.y();
    }
  }
  free_position_.assign(steps + 1, Eigen::Vector2d::Zero());
  free_velocity_ = free_position_;
  power_ = power;
}

void NmpcProblem::Build(const FootstepInput& input) {
  const int steps = params_.horizon;
  const double remaining = std::max(0.0, lip_.step_duration() - input.time_in_step);
  x0_ = lip_.Evolve(input.com, input.stance_foot, remaining);
  heading0_ = input.heading + remaining * input.current_turn_rate;
  first_stance_sign_ = -carrot::StanceSign(input.stance);  // step 0 stands on the foot placed next
  goal_ = input.target;
  for (int k = 0; k <= steps; ++k) {
    for (int axis = 0; axis < 2; ++axis) {
      const Eigen::Vector2d state = power_[k] * Eigen::Vector2d(x0_.position[axis], x0_.velocity[axis]);
      free_position_[k][axis] = state.x();
      free_velocity_[k][axis] = state.y();
    }
  }
  const double distance = (input.com.position - goal_).norm();
  const double fade = std::min(1.0, distance / params_.heading_fade_distance);
  heading_weight_ = params_.heading_weight * fade * fade;

  obstacles_.clear();
  if (input.obstacles) {
    const double inflation = params_.robot_radius + params_.cbf_margin + std::max(0.0, input.extra_clearance);
    for (const auto& obstacle : *input.obstacles) {
      const double gap = (obstacle.bounding_center() - input.com.position).norm() - obstacle.bounding_radius();
      if (gap <= params_.obstacle_range) obstacles_.push_back(InflateObstacle(obstacle, inflation));
    }
  }
  const int n = variables(), m = rows();
  variable_lower_ = Eigen::VectorXd::Constant(n, -kIpoptInfinity);
  variable_upper_ = Eigen::VectorXd::Constant(n, kIpoptInfinity);
  const double turn_limit = params_.max_turn_per_step / lip_.step_duration();
  for (int k = 0; k < steps; ++k) {
    variable_lower_(turn_index(k)) = -turn_limit;
    variable_upper_(turn_index(k)) = turn_limit;
  }
  variable_lower_(slack_index()) = 0.0;
  row_lower_.resize(m);
  row_upper_.resize(m);
  for (int k = 0; k < steps; ++k) {
    row_lower_(3 * k) = params_.forward_velocity_min;
    row_upper_(3 * k) = params_.forward_velocity_max;
    row_lower_(3 * k + 1) = params_.lateral_velocity_min;
    row_upper_(3 * k + 1) = params_.lateral_velocity_max;
    row_lower_(3 * k + 2) = -kIpoptInfinity;
    row_upper_(3 * k + 2) = params_.reach * params_.reach;
  }
  for (int r = hard_rows(); r < m; ++r) {
    row_lower_(r) = 0.0;
    row_upper_(r) = kIpoptInfinity;
  }
}

double NmpcProblem::StanceSign(int k) const { return k % 2 == 0 ? first_stance_sign_ : -first_stance_sign_; }

Eigen::Vector2d NmpcProblem::Position(const Eigen::VectorXd& z, int k) const {
  Eigen::Vector2d p = free_position_[k];
  for (int j = 0; j < k; ++j) p += position_gain_[k][j] * z.segment<2>(2 * j);
  return p;
}

Eigen::Vector2d NmpcProblem::Velocity(const Eigen::VectorXd& z, int k) const {
  Eigen::Vector2d v = free_velocity_[k];
  for (int j = 0; j < k; ++j) v += velocity_gain_[k][j] * z.segment<2>(2 * j);
  return v;
}

double NmpcProblem::Heading(const Eigen::VectorXd& z, int k) const {
  double th = heading0_;
  for (int j = 0; j < k; ++j) th += lip_.step_duration() * z(turn_index(j));
  return th;
}

namespace {

// Rows of the local Jacobians: position / velocity at boundary k, heading k, foot k, omega k.
void AddGainRows(const std::vector<double>& gains, int k, int first_row, Eigen::MatrixXd* jacobian) {
  for (int j = 0; j < k; ++j) {
    (*jacobian)(first_row, 2 * j) = gains[j];
    (*jacobian)(first_row + 1, 2 * j + 1) = gains[j];
  }
}

}  // namespace

NmpcProblem::Term NmpcProblem::CostTerm(const Eigen::VectorXd& z, int k) const {
  // y = (p_k, theta_k): q |p - goal|^2 + r e^2, e = wrap(theta - phi(p)), phi = atan2(goal - p).
  Term t;
  const int n = variables();
  t.jacobian = Eigen::MatrixXd::Zero(3, n);
  AddGainRows(position_gain_[k], k, 0, &t.jacobian);
  for (int j = 0; j < k; ++j) t.jacobian(2, turn_index(j)) = lip_.step_duration();
  const Eigen::Vector2d p = Position(z, k);
  const double theta = Heading(z, k);
  const Eigen::Vector2d d = goal_ - p;
  const double rho = d.squaredNorm();
  const double q = params_.position_weight, r = heading_weight_;
  t.value = q * rho;
  t.gradient = Eigen::VectorXd::Zero(3);
  t.hessian = Eigen::MatrixXd::Zero(3, 3);
  t.gradient.head<2>() = -2.0 * q * d;
  t.hessian.topLeftCorner<2, 2>() = 2.0 * q * Eigen::Matrix2d::Identity();
  if (rho > 1e-8 && r > 0.0) {
    const double e = WrapAngle(theta - std::atan2(d.y(), d.x()));
    const Eigen::Vector2d grad_phi = Eigen::Vector2d(d.y(), -d.x()) / rho;  // d phi / d p
    Eigen::Matrix2d hess_phi;
    hess_phi << 2.0 * d.x() * d.y(), d.y() * d.y() - d.x() * d.x(), d.y() * d.y() - d.x() * d.x(), -2.0 * d.x() * d.y();
    hess_phi /= rho * rho;
    Eigen::Vector3d grad_e(-grad_phi.x(), -grad_phi.y(), 1.0);
    t.value += r * e * e;
    t.gradient += 2.0 * r * e * grad_e;
    t.hessian += 2.0 * r * grad_e * grad_e.transpose();
    t.hessian.topLeftCorner<2, 2>() += -2.0 * r * e * hess_phi;
  }
  return t;
}

NmpcProblem::Term NmpcProblem::RowTerm(const Eigen::VectorXd& z, int row) const {
  Term t;
  const int n = variables();
  const double step = lip_.step_duration();
  if (row < hard_rows()) {
    const int k = row / 3, kind = row % 3;
    const double theta = Heading(z, k);
    const Eigen::Vector2d u(std::cos(theta), std::sin(theta)), w(-std::sin(theta), std::cos(theta));
    if (kind == 0 || kind == 1) {
      // y = (theta_k, v_{k+1}, omega_k)
      t.jacobian = Eigen::MatrixXd::Zero(4, n);
      for (int j = 0; j < k; ++j) t.jacobian(0, turn_index(j)) = step;
      AddGainRows(velocity_gain_[k + 1], k + 1, 1, &t.jacobian);
      t.jacobian(3, turn_index(k)) = 1.0;
      const Eigen::Vector2d v = Velocity(z, k + 1);
      t.gradient = Eigen::VectorXd::Zero(4);
      t.hessian = Eigen::MatrixXd::Zero(4, 4);
      if (kind == 0) {
        // u . v + (alpha / pi) sqrt(omega^2 + eps^2)
        const double omega = z(turn_index(k)), eps = params_.abs_smoothing;
        const double smooth = std::sqrt(omega * omega + eps * eps), a = params_.maneuver_alpha / kPi;
        t.value = u.dot(v) + a * smooth;
        t.gradient << w.dot(v), u.x(), u.y(), a * omega / smooth;
        t.hessian(0, 0) = -u.dot(v);
        t.hessian(0, 1) = t.hessian(1, 0) = w.x();
        t.hessian(0, 2) = t.hessian(2, 0) = w.y();
        t.hessian(3, 3) = a * eps * eps / (smooth * smooth * smooth);
      } else {
        // s w . v
        const double s = StanceSign(k);
        t.value = s * w.dot(v);
        t.gradient << -s * u.dot(v), s * w.x(), s * w.y(), 0.0;
        t.hessian(0, 0) = -s * w.dot(v);
        t.hessian(0, 1) = t.hessian(1, 0) = -s * u.x();
        t.hessian(0, 2) = t.hessian(2, 0) = -s * u.y();
      }
      return t;
    }
    // Reachability: y = (p_k, f_k), |p - f|^2.
    t.jacobian = Eigen::MatrixXd::Zero(4, n);
    AddGainRows(position_gain_[k], k, 0, &t.jacobian);
    t.jacobian(2, 2 * k) = 1.0;
    t.jacobian(3, 2 * k + 1) = 1.0;
    const Eigen::Vector2d delta = Position(z, k) - z.segment<2>(2 * k);
    t.value = delta.squaredNorm();
    t.gradient.resize(4);
    t.gradient << 2.0 * delta, -2.0 * delta;
    t.hessian = Eigen::MatrixXd::Zero(4, 4);
    t.hessian.topLeftCorner<2, 2>() = 2.0 * Eigen::Matrix2d::Identity();
    t.hessian.bottomRightCorner<2, 2>() = 2.0 * Eigen::Matrix2d::Identity();
    t.hessian.topRightCorner<2, 2>() = -2.0 * Eigen::Matrix2d::Identity();
    t.hessian.bottomLeftCorner<2, 2>() = -2.0 * Eigen::Matrix2d::Identity();
    return t;
  }
  // CBF: y = (p_{k+1}, p_k, slack), h(p_{k+1}) + (gamma - 1) h(p_k) + slack.
  const int index = row - hard_rows();
  const int obstacle = index / params_.horizon, k = index % params_.horizon;
  const InflatedEllipse& e = obstacles_[obstacle];
  t.jacobian = Eigen::MatrixXd::Zero(5, n);
  AddGainRows(position_gain_[k + 1], k + 1, 0, &t.jacobian);
  AddGainRows(position_gain_[k], k, 2, &t.jacobian);
  t.jacobian(4, slack_index()) = 1.0;
  t.gradient = Eigen::VectorXd::Zero(5);
  t.hessian = Eigen::MatrixXd::Zero(5, 5);
  t.gradient(4) = 1.0;
  t.value = z(slack_index());
  const double weights[2] = {1.0, params_.cbf_gamma - 1.0};
  for (int part = 0; part < 2; ++part) {
    const Eigen::Vector2d p = Position(z, k + 1 - part);
    const Eigen::Vector2d q = e.scale * (p - e.center);
    const double norm = std::max(q.norm(), 1e-9);
    const Eigen::Vector2d unit = q / norm;
    t.value += weights[part] * e.Value(p);
    t.gradient.segment<2>(2 * part) = weights[part] * e.metric * e.scale.transpose() * unit;
    t.hessian.block<2, 2>(2 * part, 2 * part) = weights[part] * e.metric / norm * e.scale.transpose() *
                                                (Eigen::Matrix2d::Identity() - unit * unit.transpose()) * e.scale;
  }
  return t;
}

double NmpcProblem::Objective(const Eigen::VectorXd& z) const {
  double value = params_.slack_penalty * z(slack_index()) +
                 0.5 * params_.slack_regularisation * z(slack_index()) * z(slack_index());
  for (int k = 1; k <= params_.horizon; ++k) value += CostTerm(z, k).value;
  return value;
}

Eigen::VectorXd NmpcProblem::Gradient(const Eigen::VectorXd& z) const {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(variables());
  g(slack_index()) = params_.slack_penalty + params_.slack_regularisation * z(slack_index());
  for (int k = 1; k <= params_.horizon; ++k) g += CostTerm(z, k).FullGradient();
  return g;
}

Eigen::VectorXd NmpcProblem::Constraints(const Eigen::VectorXd& z) const {
  Eigen::VectorXd c(rows());
  for (int r = 0; r < rows(); ++r) c(r) = RowTerm(z, r).value;
  return c;
}

Eigen::MatrixXd NmpcProblem::Jacobian(const Eigen::VectorXd& z) const {
  Eigen::MatrixXd jacobian(rows(), variables());
  for (int r = 0; r < rows(); ++r) jacobian.row(r) = RowTerm(z, r).FullGradient().transpose();
  return jacobian;
}

Eigen::MatrixXd NmpcProblem::LagrangianHessian(const Eigen::VectorXd& z, double sigma, const Eigen::VectorXd& lambda) const {
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(variables(), variables());
  h(slack_index(), slack_index()) = sigma * params_.slack_regularisation;
  if (sigma != 0.0)
    for (int k = 1; k <= params_.horizon; ++k) h += sigma * CostTerm(z, k).FullHessian();
  for (int r = 0; r < rows(); ++r)
    if (lambda(r) != 0.0) h += lambda(r) * RowTerm(z, r).FullHessian();
  return h;
}

double NmpcProblem::RowViolation(const Eigen::VectorXd& z) const { return ViolationOfRows(z, rows()); }

double NmpcProblem::HardViolation(const Eigen::VectorXd& z) const { return ViolationOfRows(z, hard_rows()); }

double NmpcProblem::ViolationOfRows(const Eigen::VectorXd& z, int row_end) const {
  double violation = 0.0;
  for (int r = 0; r < row_end; ++r) {
    const double value = RowTerm(z, r).value;
    violation = std::max({violation, row_lower_(r) - value, value - row_upper_(r)});
  }
  for (int i = 0; i < variables(); ++i)
    violation = std::max({violation, variable_lower_(i) - z(i), z(i) - variable_upper_(i)});
  return violation;
}

// ---- IPOPT ---------------------------------------------------------------------------------

namespace {

// Primal-dual point of a solve, kept to warm-start the next one.
struct Multipliers {
  Eigen::VectorXd lower, upper, rows;  // z_L, z_U, lambda
  bool valid = false;
};

class NmpcNlp final : public Ipopt::TNLP {
 public:
  NmpcNlp(const NmpcProblem& problem, Eigen::VectorXd* z, Multipliers* multipliers)
      : problem_(problem), z_(z), multipliers_(multipliers) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_hess,
                    IndexStyleEnum& style) override {
    return ipopt_dense::NlpInfo(problem_.variables(), problem_.rows(), n, m, nnz_jac, nnz_hess, style);
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    Eigen::Map<Eigen::VectorXd>(x_l, n) = problem_.variable_lower();
    Eigen::Map<Eigen::VectorXd>(x_u, n) = problem_.variable_upper();
    Eigen::Map<Eigen::VectorXd>(g_l, m) = problem_.row_lower();
    Eigen::Map<Eigen::VectorXd>(g_u, m) = problem_.row_upper();
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_l,
                          Ipopt::Number* z_u, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override {
    if (init_x) Eigen::Map<Eigen::VectorXd>(x, n) = *z_;
    if ((init_z || init_lambda) && (!multipliers_->valid || multipliers_->rows.size() != m)) return false;
    if (init_z) {
      Eigen::Map<Eigen::VectorXd>(z_l, n) = multipliers_->lower;
      Eigen::Map<Eigen::VectorXd>(z_u, n) = multipliers_->upper;
    }
    if (init_lambda) Eigen::Map<Eigen::VectorXd>(lambda, m) = multipliers_->rows;
    return true;
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& value) override {
    value = problem_.Objective(Eigen::Map<const Eigen::VectorXd>(x, n));
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    Eigen::Map<Eigen::VectorXd>(grad, n) = problem_.Gradient(Eigen::Map<const Eigen::VectorXd>(x, n));
    return true;
  }

  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    Eigen::Map<Eigen::VectorXd>(g, m) = problem_.Constraints(Eigen::Map<const Eigen::VectorXd>(x, n));
    return true;
  }

  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Index, Ipopt::Index* rows,
                  Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      ipopt_dense::JacobianStructure(m, n, rows, cols);
    } else {
      ipopt_dense::JacobianValues(problem_.Jacobian(Eigen::Map<const Eigen::VectorXd>(x, n)), values);
    }
    return true;
  }

  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* rows, Ipopt::Index* cols,
              Ipopt::Number* values) override {
    if (values == nullptr) {
      ipopt_dense::HessianStructure(n, rows, cols);
    } else {
      ipopt_dense::HessianValues(problem_.LagrangianHessian(Eigen::Map<const Eigen::VectorXd>(x, n), obj_factor,
                                                            Eigen::Map<const Eigen::VectorXd>(lambda, m)),
                                 1.0, values);
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* z_l,
                         const Ipopt::Number* z_u, Ipopt::Index m, const Ipopt::Number*, const Ipopt::Number* lambda,
                         Ipopt::Number, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    *z_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    multipliers_->lower = Eigen::Map<const Eigen::VectorXd>(z_l, n);
    multipliers_->upper = Eigen::Map<const Eigen::VectorXd>(z_u, n);
    multipliers_->rows = Eigen::Map<const Eigen::VectorXd>(lambda, m);
  }

 private:
  const NmpcProblem& problem_;
  Eigen::VectorXd* z_;
  Multipliers* multipliers_;
};

}  // namespace

struct Nmpc::Solver {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication();
  bool initialised = false;
  Multipliers multipliers;
  bool warm = false;  // the warm-start options are set
};

Nmpc::Nmpc(const NmpcParams& params, const LipParams& lip)
    : params_(params), lip_(lip), problem_(params_, lip_), solver_(std::make_unique<Solver>()) {
  params_.horizon = std::clamp(params_.horizon, 1, kMaxHorizon);
  auto options = solver_->app->Options();
  options->SetIntegerValue("print_level", 0);
  options->SetStringValue("sb", "yes");
  options->SetNumericValue("tol", params_.tolerance);
  options->SetIntegerValue("max_iter", params_.max_iterations);
  options->SetStringValue("mu_strategy", "adaptive");
  options->SetNumericValue("bound_push", 1e-6);  // the warm start is usually good: keep it
  options->SetNumericValue("bound_frac", 1e-6);
  options->SetNumericValue("warm_start_bound_push", 1e-6);
  options->SetNumericValue("warm_start_mult_bound_push", 1e-6);
  solver_->initialised = solver_->app->Initialize() == Ipopt::Solve_Succeeded;
  Reset();
}

Nmpc::~Nmpc() = default;

void Nmpc::Reset() {
  has_solution_ = false;
  if (solver_) solver_->multipliers.valid = false;
  solution_ = Eigen::VectorXd::Zero(problem_.variables());
  plan_ = FootstepPlan();
}

void Nmpc::Rollout(int keep, Eigen::VectorXd* z) const {
  // Footsteps from the LIP step map for a target end-of-step velocity inside the velocity box:
  // v_{k+1} = beta S (p_k - f_k) + C v_k  =>  f_k = p_k + (C v_k - v*) / (beta S), clipped to L_max.
  const double c = lip_.cosh_step(), bs = lip_.beta() * lip_.sinh_step();
  const double forward_target = 0.5 * (params_.forward_velocity_min + params_.forward_velocity_max);
  const double lateral_target = 0.5 * (params_.lateral_velocity_min + params_.lateral_velocity_max);
  ComState state = problem_.x0();
  for (int k = 0; k < params_.horizon; ++k) {
    if (k >= keep) {
      (*z)(problem_.turn_index(k)) = 0.0;
      const double th = problem_.Heading(*z, k);
      const Eigen::Vector2d forward(std::cos(th), std::sin(th)), lateral(-std::sin(th), std::cos(th));
      const Eigen::Vector2d target = forward_target * forward + problem_.StanceSign(k) * lateral_target * lateral;
      Eigen::Vector2d offset = (c * state.velocity - target) / bs;  // f_k - p_k
      if (offset.norm() > 0.95 * params_.reach) offset *= 0.95 * params_.reach / offset.norm();
      z->segment<2>(2 * k) = state.position + offset;
    }
    state = lip_.Evolve(state, z->segment<2>(2 * k), lip_.step_duration());
  }
  // The slack just large enough for the obstacle rows at this point.
  (*z)(problem_.slack_index()) = 0.0;
  const Eigen::VectorXd rows = problem_.Constraints(*z);
  double need = 0.0;
  for (int r = problem_.hard_rows(); r < problem_.rows(); ++r) need = std::max(need, -rows(r));
  (*z)(problem_.slack_index()) = need;
}

// Debian's sequential MUMPS (IPOPT's linear solver) keeps module-level state: two IPOPT solves
// at once in one process corrupt each other. NMPC solves therefore take turns; the solve time
// is measured once the turn has come.
namespace {
std::mutex& MumpsMutex() {
  static std::mutex mutex;
  return mutex;
}
}  // namespace

const FootstepPlan& Nmpc::Solve(const FootstepInput& input) {
  const std::lock_guard<std::mutex> turn(MumpsMutex());
  const auto begin = std::chrono::steady_clock::now();
  const int steps = params_.horizon;
  problem_.Build(input);
  // Warm start: within a step the previous answer; at a new step, shifted by one footstep with
  // a rolled-out last one; without a previous answer, a rollout at zero turning rate.
  if (!has_solution_) {
    Rollout(0, &solution_);
  } else if (input.stance != last_stance_) {
    for (int k = 0; k + 1 < steps; ++k) {
      solution_.segment<2>(2 * k) = solution_.segment<2>(2 * k + 2);
      solution_(problem_.turn_index(k)) = solution_(problem_.turn_index(k + 1));
    }
    Rollout(steps - 1, &solution_);
  }
  last_stance_ = input.stance;
  const Eigen::VectorXd start = solution_;

  FootstepPlan plan;
  plan.horizon = steps;
  plan.obstacle_constraints = problem_.obstacles();
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  if (solver_->initialised) {
    // Warm-start the multipliers when the previous solve succeeded on a problem of this shape.
    Multipliers& multipliers = solver_->multipliers;
    const bool warm = params_.warm_start_multipliers && has_solution_ && multipliers.valid &&
                      multipliers.rows.size() == problem_.rows();
    if (warm != solver_->warm) {
      auto options = solver_->app->Options();
      options->SetStringValue("warm_start_init_point", warm ? "yes" : "no");
      options->SetNumericValue("mu_init", warm ? params_.warm_mu_init : 0.1);
      solver_->warm = warm;
    }
    Ipopt::SmartPtr<Ipopt::TNLP> nlp = new NmpcNlp(problem_, &solution_, &multipliers);
    status = solver_->app->OptimizeTNLP(nlp);
    Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = solver_->app->Statistics();
    if (Ipopt::IsValid(stats)) plan.iterations = stats->IterationCount();
  }
  const bool solved = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  solver_->multipliers.valid = solved;
  plan.max_violation = problem_.HardViolation(solution_);
  if (!solved && problem_.HardViolation(start) < plan.max_violation) {
    solution_ = start;  // keep the better of the start and what IPOPT stopped at
    plan.max_violation = problem_.HardViolation(solution_);
  }
  plan.slack = solution_(problem_.slack_index());
  if (plan.max_violation > params_.feasibility_tolerance) {
    plan.status = status == Ipopt::Infeasible_Problem_Detected || solved ? FootstepStatus::kInfeasible
                                                                        : FootstepStatus::kSolverFailure;
  } else if (plan.slack > params_.slack_tolerance) {
    plan.status = FootstepStatus::kObstacleRelaxed;
    plan.relaxed_obstacles = plan.obstacle_constraints;  // one shared slack: any of them
  } else if (solved) {
    plan.status = FootstepStatus::kOptimal;
  } else {
    // IPOPT stopped before its tests: safe only if every row, obstacle rows included, holds.
    plan.status = problem_.RowViolation(solution_) <= params_.feasibility_tolerance ? FootstepStatus::kNotConverged
                                                                                    : FootstepStatus::kSolverFailure;
  }
  ComState state = problem_.x0();
  plan.predicted[0] = state;
  for (int k = 0; k <= steps; ++k) plan.predicted_heading[k] = problem_.Heading(solution_, k);
  for (int k = 0; k < steps; ++k) {
    plan.footsteps[k] = solution_.segment<2>(2 * k);
    plan.turn_rates[k] = solution_(problem_.turn_index(k));
    state = lip_.Evolve(state, plan.footsteps[k], lip_.step_duration());
    plan.predicted[k + 1] = state;
  }
  has_solution_ = IsUsable(plan.status);
  if (!has_solution_) solution_.setZero();
  plan.solve_time_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - begin).count();
  plan_ = plan;
  return plan_;
}

}  // namespace carrot
