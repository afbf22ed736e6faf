#include "carrot/body/mujoco_walker.h"

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>

#include "carrot/body/biped_model.h"
#include "carrot/body/body_poses.h"
#include "carrot/body/offscreen.h"
#include "carrot/core/angles.h"
#include "carrot/world/generator.h"

namespace carrot {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// 3 x nv, MuJoCo's layout; the fixed row count keeps products such as J qdot on the stack.
using Jacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;

constexpr int kBaseDofs = 6;  // the free joint of the torso

// A blend u in [0, 1] -> value and derivatives with respect to u.
struct Blend {
  double value, first, second;
};
// 10u^3 - 15u^4 + 6u^5: from 0 to 1 with zero velocity and acceleration at both ends.
Blend Quintic(double u) {
  return {u * u * u * (10.0 - 15.0 * u + 6.0 * u * u), 30.0 * u * u * (1.0 - u) * (1.0 - u),
          60.0 * u * (1.0 - u) * (1.0 - 2.0 * u)};
}
// 64 u^3 (1-u)^3: 0 at both ends with zero velocity, 1 at u = 1/2.
Blend Bump(double u) {
  const double w = 1.0 - u;
  return {64.0 * u * u * u * w * w * w, 192.0 * u * u * w * w * (1.0 - 2.0 * u),
          384.0 * u * w * ((1.0 - 2.0 * u) * (1.0 - 2.0 * u) - u * w)};
}

Eigen::Matrix3d YawRotation(double yaw) { return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

// Rotation error that takes `actual` to `desired`, as a world-frame rotation vector.
Eigen::Vector3d RotationError(const Eigen::Matrix3d& desired, const Eigen::Matrix3d& actual) {
  const Eigen::AngleAxisd error(desired * actual.transpose());
  return error.angle() * error.axis();
}

std::mutex& LoadMutex() {  // MuJoCo's XML compiler keeps global state
  static std::mutex mutex;
  return mutex;
}

}  // namespace

struct MujocoWalker::Impl {
  MujocoWalkerParams params;
  mjModel* model = nullptr;  // what is simulated
  mjData* data = nullptr;
  // Model mismatch (torso_mass_scale, floor_friction): the controller's model, the one loaded,
  // whose state follows the simulated joints. Null without a mismatch: the controller uses model.
  mjModel* nominal = nullptr;
  mjData* nominal_data = nullptr;
  std::string source;  // the model file, for messages
  int nv = 0;
  int torso = -1;
  std::array<int, 2> foot_site{-1, -1};   // index 0 left, 1 right
  std::array<int, 2> sole_geom{-1, -1};
  int floor_geom = -1;
  std::vector<int> actuator_dof;  // dof driven by each actuator
  std::vector<int> actuator_qpos;
  std::vector<std::string> actuator_names;
  double mass = 0.0;            // the controller's (the loaded model's) total mass, kg
  double simulated_mass = 0.0;  // the simulated body's
  double beta = 0.0;

  // Workspace (no allocation in the 1 kHz loop).
  RowMatrix mass_matrix;
  Jacobian jac_com, jac_torso_lin, jac_torso_rot;
  std::array<Jacobian, 2> jac_foot_lin, jac_foot_rot;
  Eigen::VectorXd qvel, bias;
  struct Workspace {
    Eigen::MatrixXd kkt;
    Eigen::VectorXd rhs, solution;
    Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  };
  std::array<Workspace, 2> workspace;  // one and two feet in contact
  Eigen::VectorXd torque;

  // Gait.
  WalkerState state;
  Stance stance = Stance::kLeft;
  bool standing = false;
  bool swing_landed = false;
  Eigen::Vector3d swing_start = Eigen::Vector3d::Zero();
  double swing_start_yaw = 0.0;
  Eigen::Vector2d swing_target = Eigen::Vector2d::Zero();
  double heading_reference = 0.0;      // torso yaw reference, integrates the turning rate
  double step_start_heading = 0.0;
  Eigen::Vector2d balance_start = Eigen::Vector2d::Zero();  // standing: the CoM moves from here
  Eigen::Vector2d balance_point = Eigen::Vector2d::Zero();  // to here
  double balance_duration = 0.0, balance_time = 0.0;
  bool fallen = false;
  double time_in_step = 0.0;

  // Pushes.
  DeterministicRng rng{0};
  double push_start = -1.0;
  Eigen::Vector3d push_force = Eigen::Vector3d::Zero();
  int pushes = 0;

  // Records.
  bool recording = false;
  JointTrace joints;
  double next_record = 0.0;
  std::vector<Landing> landings;
  long physics_steps = 0;
  double physics_wall_s = 0.0;
  std::unique_ptr<OffscreenRenderer> renderer;
  std::unique_ptr<OffscreenRenderer> snapshot;  // RenderFrame's, in memory
  double frame_period = 0.0;
  double next_frame = 0.0;

  ~Impl() {
    renderer.reset();
    if (data != nullptr) mj_deleteData(data);
    if (model != nullptr) mj_deleteModel(model);
    if (nominal_data != nullptr) mj_deleteData(nominal_data);
    if (nominal != nullptr) mj_deleteModel(nominal);
  }

  static int Side(Stance s) { return s == Stance::kLeft ? 0 : 1; }
  int stance_side() const { return Side(stance); }
  int swing_side() const { return 1 - Side(stance); }

  Eigen::Vector3d SitePosition(int side) const { return Eigen::Map<const Eigen::Vector3d>(data->site_xpos + 3 * foot_site[side]); }
  Eigen::Matrix3d SiteRotation(int side) const {
    return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data->site_xmat + 9 * foot_site[side]);
  }
  Eigen::Matrix3d TorsoRotation() const {
    return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data->xmat + 9 * torso);
  }
  // What the controller computes with: the loaded model and its state (the simulated ones unless mismatched).
  mjModel* control_model() const { return nominal != nullptr ? nominal : model; }
  mjData* control_data() const { return nominal_data != nullptr ? nominal_data : data; }
  // Carries the simulated joint state into the controller's model and computes its positions
  // (and with `velocities`, its velocity-dependent terms). Nothing to do without a mismatch.
  void SyncControlModel(bool velocities) {
    if (nominal == nullptr) return;
    for (int i = 0; i < model->nq; ++i) nominal_data->qpos[i] = data->qpos[i];
    for (int i = 0; i < nv; ++i) nominal_data->qvel[i] = data->qvel[i];
    nominal_data->time = data->time;
    if (velocities) {
      mj_fwdPosition(nominal, nominal_data);
      mj_fwdVelocity(nominal, nominal_data);
    } else {
      mj_kinematics(nominal, nominal_data);
      mj_comPos(nominal, nominal_data);
    }
  }
  // The CoM as the controller estimates it (from its model and the measured joints).
  Eigen::Vector3d Com() const { return Eigen::Map<const Eigen::Vector3d>(control_data()->subtree_com + 3 * torso); }
  static double Yaw(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

  Status Load() {
    char error[1000] = "";
    {
      std::lock_guard<std::mutex> lock(LoadMutex());
      if (params.model_path.empty()) {
        source = "embedded model biped.xml";
        auto vfs = std::make_unique<mjVFS>();
        mj_defaultVFS(vfs.get());
        const size_t size = std::strlen(kBipedModelXml);
        if (mj_makeEmptyFileVFS(vfs.get(), "biped.xml", static_cast<int>(size)) != 0) {
          return Status::Error(source + ": cannot make MuJoCo's virtual file");
        }
        std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "biped.xml")], kBipedModelXml, size);
        model = mj_loadXML("biped.xml", vfs.get(), error, sizeof(error));
        mj_deleteVFS(vfs.get());
      } else {
        source = params.model_path;
        model = mj_loadXML(params.model_path.c_str(), nullptr, error, sizeof(error));
      }
    }
    if (model == nullptr) return Status::Error(source + ": " + error);
    data = mj_makeData(model);
    nv = model->nv;
    torso = mj_name2id(model, mjOBJ_BODY, "torso");
    const char* sites[2] = {"left_foot_site", "right_foot_site"};
    const char* soles[2] = {"left_sole", "right_sole"};
    for (int side = 0; side < 2; ++side) {
      foot_site[side] = mj_name2id(model, mjOBJ_SITE, sites[side]);
      sole_geom[side] = mj_name2id(model, mjOBJ_GEOM, soles[side]);
    }
    floor_geom = mj_name2id(model, mjOBJ_GEOM, "floor");
    if (torso < 0 || foot_site[0] < 0 || foot_site[1] < 0 || sole_geom[0] < 0 || sole_geom[1] < 0 || floor_geom < 0) {
      return Status::Error(source +
                           ": the model needs a body 'torso' with a free joint, sites 'left_foot_site' and "
                           "'right_foot_site', geoms 'left_sole', 'right_sole' and 'floor'");
    }
    if (model->body_jntnum[torso] < 1 || model->jnt_type[model->body_jntadr[torso]] != mjJNT_FREE) {
      return Status::Error(source + ": body 'torso' must have a free joint");
    }
    if (model->nu != nv - kBaseDofs) {
      return Status::Error(source + ": every joint below the torso needs one motor (" + std::to_string(model->nu) +
                           " motors for " + std::to_string(nv - kBaseDofs) + " joints)");
    }
    for (int i = 0; i < model->nu; ++i) {
      const int joint = model->actuator_trnid[2 * i];
      actuator_dof.push_back(model->jnt_dofadr[joint]);
      actuator_qpos.push_back(model->jnt_qposadr[joint]);
      actuator_names.push_back(mj_id2name(model, mjOBJ_ACTUATOR, i));
    }
    mass = mj_getTotalmass(model);
    if (params.torso_mass_scale != 1.0 || params.floor_friction > 0.0) {
      nominal = mj_copyModel(nullptr, model);
      nominal_data = mj_makeData(nominal);
      model->body_mass[torso] *= params.torso_mass_scale;
      for (int i = 0; i < 3; ++i) model->body_inertia[3 * torso + i] *= params.torso_mass_scale;
      if (params.floor_friction > 0.0) {
        // MuJoCo takes the larger of two geoms' frictions: set the floor's and both soles'.
        for (int geom : {floor_geom, sole_geom[0], sole_geom[1]}) model->geom_friction[3 * geom] = params.floor_friction;
      }
      // Derived quantities (body_subtreemass) follow the new masses.
      mj_setConst(model, data);
    }
    simulated_mass = mj_getTotalmass(model);
    beta = std::sqrt(params.lip.gravity / params.lip.com_height);

    mass_matrix.resize(nv, nv);
    jac_com.resize(3, nv);
    jac_torso_lin.resize(3, nv);
    jac_torso_rot.resize(3, nv);
    for (int side = 0; side < 2; ++side) {
      jac_foot_lin[side].resize(3, nv);
      jac_foot_rot[side].resize(3, nv);
    }
    qvel.resize(nv);
    bias.resize(nv);
    torque.resize(nv);
    for (int contacts = 1; contacts <= 2; ++contacts) {
      const int n = nv + 6 * contacts, m = kBaseDofs + 6 * contacts;
      workspace[contacts - 1].kkt.resize(n + m, n + m);
      workspace[contacts - 1].rhs.resize(n + m);
      workspace[contacts - 1].solution.resize(n + m);
      workspace[contacts - 1].lu = Eigen::PartialPivLU<Eigen::MatrixXd>(n + m);
    }
    joints.names = actuator_names;
    DescribeBodies(model, &joints);
    return Status::Ok();
  }

  // A pose with both knees bent by `knee` (hip and ankle pitch at -knee / 2 keep the feet flat and
  // under the hips), soles on the ground, facing `heading`. Returns the CoM height.
  double BentPose(double knee, double heading) {
    mj_resetData(model, data);
    for (int i = 0; i < model->nu; ++i) {
      const std::string& name = actuator_names[i];
      double angle = 0.0;
      if (name.find("hip_pitch") != std::string::npos) angle = -0.5 * knee;
      if (name.find("knee") != std::string::npos) angle = knee;
      if (name.find("ankle_pitch") != std::string::npos) angle = -0.5 * knee;
      data->qpos[actuator_qpos[i]] = angle;
    }
    const Eigen::Quaterniond q(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()));
    data->qpos[3] = q.w();
    data->qpos[4] = q.x();
    data->qpos[5] = q.y();
    data->qpos[6] = q.z();
    mj_kinematics(model, data);
    data->qpos[2] -= std::min(SitePosition(0).z(), SitePosition(1).z());  // soles on the ground
    mj_kinematics(model, data);
    mj_comPos(model, data);
    SyncControlModel(false);
    return Com().z();
  }

  // The standing pose of a reset: knees bent until the CoM is `height` above the soles, CoM
  // above `position` (or, with `left_foot_at`, the left sole there). Returns the knee angle.
  double SetStandingPose(const Eigen::Vector2d& position, double heading, double height, bool left_foot_at = false) {
    double low = 0.0, high = 2.0;  // the CoM drops as the knees bend
    for (int i = 0; i < 50; ++i) {
      const double mid = 0.5 * (low + high);
      (BentPose(mid, heading) > height ? low : high) = mid;
    }
    const double knee = 0.5 * (low + high);
    BentPose(knee, heading);
    const Eigen::Vector2d anchor = left_foot_at ? Eigen::Vector2d(SitePosition(0).head<2>()) : Eigen::Vector2d(Com().head<2>());
    data->qpos[0] += position.x() - anchor.x();
    data->qpos[1] += position.y() - anchor.y();
    mj_forward(model, data);
    SyncControlModel(true);
    return knee;
  }

  void Reset(const WalkerState& initial, uint64_t seed) {
    // The LIP walker starts at rest above its stance foot: stand with the left sole at the start
    // and shift the CoM toward it in double support (not counted as episode time).
    SetStandingPose(initial.com.position, initial.heading, params.lip.com_height, /*left_foot_at=*/true);
    rng = DeterministicRng(seed);
    fallen = false;
    heading_reference = initial.heading;
    landings.clear();
    joints.samples.clear();
    next_record = 0.0;
    physics_steps = 0;
    physics_wall_s = 0.0;
    push_start = -1.0;
    pushes = 0;
    std::fill(data->xfrc_applied, data->xfrc_applied + 6 * model->nbody, 0.0);
    Stand(params.settle_time, /*count_time=*/false, /*over_left_foot=*/true);
    data->time = 0.0;
    physics_steps = 0;
    // Walking starts on the left foot: the first planned footstep is the right one (as in the LIP walker).
    stance = Stance::kLeft;
    standing = false;
    BeginStep(0.0);
    state = WalkerState{};
    state.stance = stance;
    state.heading = heading_reference;
    MeasureState();
    next_frame = 0.0;
  }

  void BeginStep(double turn_rate) {
    swing_landed = false;
    time_in_step = 0.0;
    swing_start = SitePosition(swing_side());
    swing_start_yaw = Yaw(SiteRotation(swing_side()));
    swing_target = swing_start.head<2>();  // until the first plan of the step arrives
    step_start_heading = heading_reference;
    state.turn_rate = turn_rate;
    SchedulePush();
  }

  void SchedulePush() {
    push_start = -1.0;
    const auto& d = params.disturbances;
    if (d.push_probability <= 0.0 || d.push_magnitude <= 0.0) return;
    if (rng.Uniform(0.0, 1.0) >= d.push_probability) return;
    push_start = rng.Uniform(0.0, std::max(0.0, params.lip.step_duration - params.push_duration));
    const double angle = rng.Uniform(-kPi, kPi);
    const double force = simulated_mass * d.push_magnitude / params.push_duration;  // impulse = m dv
    push_force = Eigen::Vector3d(force * std::cos(angle), force * std::sin(angle), 0.0);
    ++pushes;
  }

  void MeasureState() {
    mjData* measured = control_data();
    if (nominal != nullptr) {
      for (int i = 0; i < nv; ++i) measured->qvel[i] = data->qvel[i];
    }
    mj_subtreeVel(control_model(), measured);
    const Eigen::Vector3d com = Com();
    state.com.position = com.head<2>();
    state.com.velocity = Eigen::Vector2d(measured->subtree_linvel[3 * torso], measured->subtree_linvel[3 * torso + 1]);
    state.heading = WrapAngle(Yaw(TorsoRotation()));
    state.stance = stance;
    state.stance_foot = SitePosition(stance_side()).head<2>();
    state.time_in_step = time_in_step;
    state.time = data->time;
  }

  bool InContact(int side) const {
    for (int i = 0; i < data->ncon; ++i) {
      const mjContact& c = data->contact[i];
      if ((c.geom1 == sole_geom[side] && c.geom2 == floor_geom) || (c.geom2 == sole_geom[side] && c.geom1 == floor_geom)) {
        return true;
      }
    }
    return false;
  }

  double Tilt() const { return std::acos(std::clamp(TorsoRotation()(2, 2), -1.0, 1.0)); }

  // The swing foot's yaw at touchdown: the heading at the end of the step in progress.
  double LandingYaw() const { return step_start_heading + params.lip.step_duration * state.turn_rate; }

  // One control period: task references, the least-squares solve, torques, integration.
  void ControlStep(bool count_time) {
    mj_step1(model, data);
    const double dt = model->opt.timestep;
    const double step_time = params.lip.step_duration;

    // Push disturbance on the torso.
    if (!standing && push_start >= 0.0 && time_in_step >= push_start && time_in_step < push_start + params.push_duration) {
      for (int i = 0; i < 3; ++i) data->xfrc_applied[6 * torso + i] = push_force[i];
    } else {
      for (int i = 0; i < 3; ++i) data->xfrc_applied[6 * torso + i] = 0.0;
    }

    // Touchdown by contact late in the swing: the foot then holds where it landed.
    const double phase = std::clamp(time_in_step / step_time, 0.0, 1.0);
    if (!standing && !swing_landed && phase >= params.touchdown_phase && InContact(swing_side()) &&
        (phase >= params.late_touchdown_phase ||
         (SitePosition(swing_side()).head<2>() - swing_target).norm() <= params.touchdown_distance)) {
      swing_landed = true;
    }

    SyncControlModel(true);
    const mjModel* cm = control_model();
    mjData* cd = control_data();
    mj_fullM(cm, mass_matrix.data(), cd->qM);
    mj_jacSubtreeCom(cm, cd, jac_com.data(), torso);
    mj_jacBody(cm, cd, jac_torso_lin.data(), jac_torso_rot.data(), torso);
    for (int side = 0; side < 2; ++side) {
      mj_jacSite(cm, cd, jac_foot_lin[side].data(), jac_foot_rot[side].data(), foot_site[side]);
    }
    for (int i = 0; i < nv; ++i) {
      qvel[i] = data->qvel[i];
      bias[i] = cd->qfrc_bias[i] - cd->qfrc_passive[i];
    }

    // Feet held on the ground.
    std::array<int, 2> contact_sides{};
    int contacts = 0;
    if (standing) {
      contact_sides = {0, 1};
      contacts = 2;
    } else {
      contact_sides[contacts++] = stance_side();
      if (swing_landed) contact_sides[contacts++] = swing_side();
    }
    const bool swinging = !standing && !swing_landed;

    // CoM: LIP about the stance sole (ZMP at its centre) while walking; held above the feet standing.
    const Eigen::Vector3d com = Com();
    const Eigen::Vector3d com_velocity = jac_com * qvel;
    Eigen::Vector3d com_acceleration;
    if (standing) {  // a quintic shift from balance_start to balance_point over balance_duration
      const double u = balance_duration > 0.0 ? std::clamp(balance_time / balance_duration, 0.0, 1.0) : 1.0;
      const Blend blend = Quintic(u);
      const Eigen::Vector2d shift = balance_point - balance_start;
      const double rate = balance_duration > 0.0 ? 1.0 / balance_duration : 0.0;
      const Eigen::Vector2d reference = balance_start + shift * blend.value;
      const Eigen::Vector2d velocity = shift * blend.first * rate;
      com_acceleration.head<2>() = shift * blend.second * rate * rate +
                                   params.balance_kp * (reference - com.head<2>()) +
                                   params.balance_kd * (velocity - com_velocity.head<2>());
      balance_time += dt;
    } else {
      com_acceleration.head<2>() = beta * beta * (com.head<2>() - SitePosition(stance_side()).head<2>());
    }
    com_acceleration.z() =
        params.com_height_kp * (params.lip.com_height - com.z()) - params.com_height_kd * com_velocity.z();

    // Torso upright, turning at the commanded rate.
    const double turn_rate = standing ? 0.0 : state.turn_rate;
    const Eigen::Vector3d torso_omega = jac_torso_rot * qvel;
    const Eigen::Vector3d torso_acceleration =
        params.torso_kp * RotationError(YawRotation(heading_reference), TorsoRotation()) +
        params.torso_kd * (Eigen::Vector3d(0, 0, turn_rate) - torso_omega);

    // Swing foot: quintic blend to the planned footstep with a height bump, landing by contact.
    Eigen::Matrix<double, 6, 1> swing_acceleration = Eigen::Matrix<double, 6, 1>::Zero();
    if (swinging) {
      const int side = swing_side();
      const Blend blend = Quintic(phase), bump = Bump(phase);
      const double rate = 1.0 / step_time, rate2 = rate * rate;
      const Eigen::Vector3d target(swing_target.x(), swing_target.y(), -params.landing_depth);
      const Eigen::Vector3d delta = target - swing_start;
      const Eigen::Vector3d up(0, 0, params.swing_height);
      const Eigen::Vector3d p_ref = swing_start + delta * blend.value + up * bump.value;
      const Eigen::Vector3d v_ref = (delta * blend.first + up * bump.first) * rate;
      const Eigen::Vector3d a_ref = (delta * blend.second + up * bump.second) * rate2;
      const Eigen::Vector3d p = SitePosition(side);
      const Eigen::Vector3d v = jac_foot_lin[side] * qvel;
      swing_acceleration.head<3>() = a_ref + params.swing_kp * (p_ref - p) + params.swing_kd * (v_ref - v);
      // Yaw: from lift-off to the heading at the end of the step.
      const double yaw_delta = WrapAngle(LandingYaw() - swing_start_yaw);
      const double yaw_ref = swing_start_yaw + yaw_delta * blend.value;
      const Eigen::Vector3d omega_ref(0, 0, yaw_delta * blend.first * rate);
      const Eigen::Vector3d alpha_ref(0, 0, yaw_delta * blend.second * rate2);
      const Eigen::Vector3d omega = jac_foot_rot[side] * qvel;
      swing_acceleration.tail<3>() = alpha_ref + params.swing_kp * RotationError(YawRotation(yaw_ref), SiteRotation(side)) +
                                     params.swing_kd * (omega_ref - omega);
    }

    // Equality-constrained least squares over z = [qdd; wrenches]:
    //   min sum_tasks w |J qdd - a|^2 + regularisation
    //   s.t. floating-base rows of M qdd + h = J_c^T f, and J_c qdd = -k J_c qd.
    Workspace& w = workspace[contacts - 1];
    const int n = nv + 6 * contacts, m = kBaseDofs + 6 * contacts;
    auto& kkt = w.kkt;
    kkt.setZero();
    w.rhs.setZero();
    auto hessian = kkt.topLeftCorner(n, n);
    auto gradient = w.rhs.head(n);
    auto add_task = [&](const auto& jac, const auto& target, double weight) {
      hessian.topLeftCorner(nv, nv).noalias() += weight * jac.transpose() * jac;
      gradient.head(nv).noalias() += weight * jac.transpose() * target;
    };
    add_task(jac_com, com_acceleration, params.com_weight);
    add_task(jac_torso_rot, torso_acceleration, params.torso_weight);
    if (swinging) {
      add_task(jac_foot_lin[swing_side()], swing_acceleration.head<3>(), params.swing_weight);
      add_task(jac_foot_rot[swing_side()], swing_acceleration.tail<3>(), params.swing_weight);
    }
    hessian.diagonal().head(nv).array() += params.acceleration_weight;
    // Wrenches: moments toward zero (CoP at the sole's centre); in double support each foot's force
    // toward its share of the weight by where the CoM lies between the soles, so that the
    // least-squares split never asks an unloaded foot to pull.
    for (int c = 0; c < contacts; ++c) {
      double share = 1.0;
      if (standing) {
        const Eigen::Vector2d a = SitePosition(contact_sides[c]).head<2>();
        const Eigen::Vector2d b = SitePosition(contact_sides[1 - c]).head<2>();
        const Eigen::Vector2d ab = b - a;
        share = 1.0 - std::clamp((com.head<2>() - a).dot(ab) / std::max(ab.squaredNorm(), 1e-9), 0.0, 1.0);
      } else if (contacts == 2) {
        share = contact_sides[c] == stance_side() ? 1.0 : 0.0;  // the LIP's ZMP stays on the stance sole until T
      }
      const double load_weight = contacts == 2 ? params.load_weight : params.force_weight;
      // Forces, the tilting moments (CoP) and the yaw moment (friction).
      for (int i = 0; i < 6; ++i) {
        hessian(nv + 6 * c + i, nv + 6 * c + i) += i < 3 ? load_weight : (i < 5 ? params.moment_weight : params.yaw_moment_weight);
      }
      gradient(nv + 6 * c + 2) += load_weight * share * mass * params.lip.gravity;
    }
    auto constraints = kkt.bottomLeftCorner(m, n);
    auto constraint_rhs = w.rhs.tail(m);
    constraints.topLeftCorner(kBaseDofs, nv) = mass_matrix.topRows(kBaseDofs);
    constraint_rhs.head(kBaseDofs) = -bias.head(kBaseDofs);
    for (int c = 0; c < contacts; ++c) {
      const int side = contact_sides[c];
      // A wrench [force; moment] at the sole site enters the dynamics as J_lin^T force + J_rot^T moment.
      constraints.block(0, nv + 6 * c, kBaseDofs, 3) = -jac_foot_lin[side].leftCols(kBaseDofs).transpose();
      constraints.block(0, nv + 6 * c + 3, kBaseDofs, 3) = -jac_foot_rot[side].leftCols(kBaseDofs).transpose();
      constraints.block(kBaseDofs + 6 * c, 0, 3, nv) = jac_foot_lin[side];
      constraints.block(kBaseDofs + 6 * c + 3, 0, 3, nv) = jac_foot_rot[side];
      constraint_rhs.segment(kBaseDofs + 6 * c, 3) = -params.contact_kd * (jac_foot_lin[side] * qvel);
      constraint_rhs.segment(kBaseDofs + 6 * c + 3, 3) = -params.contact_kd * (jac_foot_rot[side] * qvel);
    }
    kkt.topRightCorner(n, m) = constraints.transpose();
    w.lu.compute(kkt);
    w.solution = w.lu.solve(w.rhs);

    // Joint torques from the actuated rows: tau = M qdd + h - J_c^T f.
    torque.noalias() = mass_matrix * w.solution.head(nv);
    torque += bias;
    for (int c = 0; c < contacts; ++c) {
      const int side = contact_sides[c];
      torque.noalias() -= jac_foot_lin[side].transpose() * w.solution.segment(nv + 6 * c, 3);
      torque.noalias() -= jac_foot_rot[side].transpose() * w.solution.segment(nv + 6 * c + 3, 3);
    }
    for (int i = 0; i < model->nu; ++i) data->ctrl[i] = torque[actuator_dof[i]];

    mj_step2(model, data);
    ++physics_steps;
    if (count_time) {
      time_in_step += dt;
      if (!standing) heading_reference = WrapAngle(heading_reference + dt * turn_rate);
    }
    bool finite = true;
    for (int i = 0; i < nv && finite; ++i) finite = std::isfinite(data->qacc[i]) && std::isfinite(data->qvel[i]);
    if (!finite || data->xpos[3 * torso + 2] < params.fall_height || Tilt() > params.fall_tilt) fallen = true;
  }

  void Stand(double seconds, bool count_time, bool over_left_foot = false) {
    standing = true;
    mj_forward(model, data);
    SyncControlModel(true);
    balance_start = Com().head<2>();
    const Eigen::Vector2d middle = 0.5 * (SitePosition(0).head<2>() + SitePosition(1).head<2>());
    // Right above the left sole the right foot would have to pull: stop short of it.
    balance_point = over_left_foot ? Eigen::Vector2d(middle + params.start_shift * (SitePosition(0).head<2>() - middle))
                                   : middle;
    balance_duration = 2.0 / 3.0 * seconds;  // then hold
    balance_time = 0.0;
    const int steps = static_cast<int>(std::lround(seconds / model->opt.timestep));
    for (int i = 0; i < steps && !fallen; ++i) ControlStep(count_time);
    standing = false;
  }

  void Record() {
    while (recording && data->time >= next_record - 1e-9) {
      JointSample sample;
      sample.time = data->time;
      for (int i = 0; i < model->nu; ++i) {
        sample.positions.push_back(data->qpos[actuator_qpos[i]]);
        sample.torques.push_back(data->actuator_force[i]);
      }
      AppendBodyPoses(model, data, &sample.body_poses);
      joints.samples.push_back(std::move(sample));
      next_record += params.record_period;
    }
    if (renderer && data->time >= next_frame - 1e-9) {
      std::vector<SceneMarker> footstep;
      if (!standing && !swing_landed) {  // the planned footstep, drawn as the swing foot's sole
        const mjtNum* sole_size = model->geom_size + 3 * sole_geom[swing_side()];
        SceneMarker sole;
        sole.position = {swing_target.x(), swing_target.y(), 0.002};
        sole.size = {sole_size[0], sole_size[1], 0.002};
        sole.yaw = LandingYaw();
        sole.rgba = {1.0f, 0.55f, 0.1f, 0.9f};
        footstep.push_back(sole);
      }
      renderer->Capture(model, data, torso, footstep);
      next_frame += frame_period;
    }
  }

  void Advance(double dt) {
    const auto start = std::chrono::steady_clock::now();
    const int steps = static_cast<int>(std::lround(dt / model->opt.timestep));
    for (int i = 0; i < steps && !fallen; ++i) {
      ControlStep(true);
      Record();
    }
    physics_wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (fallen) time_in_step = std::min(time_in_step, params.lip.step_duration);
    MeasureState();
  }

  bool Touchdown(double turn_rate) {
    if (fallen) return false;
    const int side = swing_side();
    landings.push_back({state.steps, swing_target, SitePosition(side).head<2>(), data->time});
    stance = Opposite(stance);
    BeginStep(turn_rate);
    ++state.steps;
    MeasureState();
    return true;
  }
};

MujocoWalker::MujocoWalker(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MujocoWalker::~MujocoWalker() = default;

StatusOr<std::unique_ptr<MujocoWalker>> MujocoWalker::Create(const MujocoWalkerParams& params) {
  auto impl = std::make_unique<Impl>();
  impl->params = params;
  if (Status loaded = impl->Load(); !loaded.ok()) return loaded;
  std::unique_ptr<MujocoWalker> walker(new MujocoWalker(std::move(impl)));
  walker->Reset(RestingState(Eigen::Vector2d::Zero(), 0.0), 0);
  return walker;
}

void MujocoWalker::Reset(const WalkerState& initial, uint64_t seed) { impl_->Reset(initial, seed); }
const WalkerState& MujocoWalker::state() const { return impl_->state; }
void MujocoWalker::Advance(double dt) { impl_->Advance(dt); }
bool MujocoWalker::Touchdown(const Eigen::Vector2d& /*foot*/, double turn_rate) { return impl_->Touchdown(turn_rate); }
void MujocoWalker::Plan(const Eigen::Vector2d& footstep, double /*next_turn_rate*/) { impl_->swing_target = footstep; }
void MujocoWalker::set_recording(bool on) { impl_->recording = on; }
const JointTrace* MujocoWalker::joint_trace() const { return &impl_->joints; }
void MujocoWalker::Stand(double seconds) {
  impl_->Stand(seconds, true);
  impl_->MeasureState();
}
bool MujocoWalker::fallen() const { return impl_->fallen; }
const std::vector<Landing>& MujocoWalker::landings() const { return impl_->landings; }
const MujocoWalkerParams& MujocoWalker::params() const { return impl_->params; }
double MujocoWalker::torso_tilt() const { return impl_->Tilt(); }
double MujocoWalker::torso_height() const { return impl_->data->xpos[3 * impl_->torso + 2]; }
int MujocoWalker::pushes() const { return impl_->pushes; }
long MujocoWalker::physics_steps() const { return impl_->physics_steps; }
double MujocoWalker::physics_wall_s() const { return impl_->physics_wall_s; }

BodyFacts MujocoWalker::facts() const {
  BodyFacts facts;
  mjModel* model = impl_->control_model();
  facts.total_mass = impl_->mass;
  facts.simulated_total_mass = impl_->simulated_mass;
  facts.joints = model->nu;
  for (int b = 1; b < model->nbody; ++b) {
    facts.body_names.push_back(mj_id2name(model, mjOBJ_BODY, b));
    facts.body_masses.push_back(model->body_mass[b]);
  }
  // The poses are measured on scratch data, leaving the walker's own state alone.
  Impl scratch;
  scratch.params = impl_->params;
  scratch.model = model;
  scratch.data = mj_makeData(model);
  scratch.torso = impl_->torso;
  scratch.foot_site = impl_->foot_site;
  scratch.actuator_qpos = impl_->actuator_qpos;
  scratch.actuator_names = impl_->actuator_names;
  facts.straight_com_height = scratch.BentPose(0.0, 0.0);
  facts.straight_torso_height = scratch.data->xpos[3 * impl_->torso + 2];
  facts.standing_knee = scratch.SetStandingPose(Eigen::Vector2d::Zero(), 0.0, impl_->params.lip.com_height);
  facts.standing_com_height = scratch.Com().z();
  facts.standing_torso_height = scratch.data->xpos[3 * impl_->torso + 2];
  scratch.model = nullptr;  // owned by the walker
  return facts;
}

Status MujocoWalker::RecordFrames(const std::string& folder, double period, int width, int height) {
  auto renderer = OffscreenRenderer::Create(impl_->model, folder, width, height);
  if (!renderer.ok()) return renderer.status();
  impl_->renderer = std::move(renderer).value();
  impl_->frame_period = period;
  impl_->next_frame = impl_->data->time;
  return Status::Ok();
}

namespace {

// The scenario as decorations: obstacles as 1 m high solids, the goal as a green disc.
std::vector<SceneMarker> ScenarioMarkers(const std::vector<Obstacle>& obstacles, const Eigen::Vector2d& goal,
                                         double goal_radius) {
  constexpr double kHeight = 1.0;  // m, drawn height of an obstacle
  const std::array<float, 4> colour = {0.75f, 0.35f, 0.25f, 0.85f};
  std::vector<SceneMarker> markers;
  SceneMarker disc;
  disc.type = mjGEOM_CYLINDER;
  disc.position = {goal.x(), goal.y(), 0.002};
  disc.size = {goal_radius, goal_radius, 0.002};
  disc.rgba = {0.2f, 0.8f, 0.3f, 0.8f};
  markers.push_back(disc);
  for (const Obstacle& obstacle : obstacles) {
    SceneMarker marker;
    marker.rgba = colour;
    switch (obstacle.type()) {
      case ShapeType::kCircle: {
        const Circle& c = obstacle.circle();
        marker.type = mjGEOM_CYLINDER;
        marker.position = {c.center.x(), c.center.y(), kHeight / 2};
        marker.size = {c.radius, c.radius, kHeight / 2};
        markers.push_back(marker);
        break;
      }
      case ShapeType::kEllipse: {
        const Ellipse& e = obstacle.ellipse();
        marker.type = mjGEOM_ELLIPSOID;
        marker.position = {e.center.x(), e.center.y(), kHeight / 2};
        marker.size = {e.radii.x(), e.radii.y(), kHeight / 2};
        marker.yaw = e.angle;
        markers.push_back(marker);
        break;
      }
      case ShapeType::kPolygon: {  // one thin wall per edge
        const auto& v = obstacle.polygon().vertices;
        for (size_t i = 0; i < v.size(); ++i) {
          const Eigen::Vector2d a = v[i], b = v[(i + 1) % v.size()];
          const Eigen::Vector2d mid = 0.5 * (a + b), edge = b - a;
          marker.type = mjGEOM_BOX;
          marker.position = {mid.x(), mid.y(), kHeight / 2};
          marker.size = {0.5 * edge.norm(), 0.03, kHeight / 2};
          marker.yaw = std::atan2(edge.y(), edge.x());
          markers.push_back(marker);
        }
        break;
      }
    }
  }
  return markers;
}

}  // namespace

void MujocoWalker::ShowInFrames(const std::vector<Obstacle>& obstacles, const Eigen::Vector2d& goal, double goal_radius) {
  if (impl_->renderer) impl_->renderer->set_markers(ScenarioMarkers(obstacles, goal, goal_radius));
}

StatusOr<MujocoWalker::Frame> MujocoWalker::RenderFrame(const std::vector<Obstacle>& obstacles, const Eigen::Vector2d& goal,
                                                        double goal_radius, int width, int height) {
  auto& snapshot = impl_->snapshot;
  if (!snapshot || snapshot->width() != std::min(width, impl_->model->vis.global.offwidth) ||
      snapshot->height() != std::min(height, impl_->model->vis.global.offheight)) {
    auto made = OffscreenRenderer::Create(impl_->model, "", width, height);
    if (!made.ok()) return made.status();
    snapshot = std::move(made).value();
  }
  snapshot->set_markers(ScenarioMarkers(obstacles, goal, goal_radius));
  const Status captured = snapshot->Capture(impl_->model, impl_->data, impl_->torso);
  if (!captured.ok()) return captured;
  return Frame{snapshot->width(), snapshot->height(), snapshot->last_frame()};
}

int MujocoWalker::frames_written() const { return impl_->renderer ? impl_->renderer->frames() : 0; }

}  // namespace carrot
