#include "envs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

#include "carrot/body/mujoco_walker.h"
#include "carrot/planners/rrt_expert.h"
#include "carrot/world/scenario_io.h"

namespace carrot::python {

namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

void CopyObservation(const Observation& observation, uint8_t* grid, double* scalars) {
  std::memcpy(grid, observation.grid.cells().data(), OccupancyGrid::kSize);
  std::copy(observation.scalars.begin(), observation.scalars.end(), scalars);
}

py::dict Terms(const RewardTerms& terms) {
  py::dict d;
  for (int i = 0; i <= kShapingTerms; ++i) d[kRewardTermFields[i].name] = terms.*kRewardTermFields[i].value;  // not the total
  return d;
}

// The info of one step: its reward terms, outcome, clearance and the LMPC solves it made.
py::dict StepInfo(const NavigationEnv& env, const StepResult& step, const EpisodeResult& before) {
  const EpisodeResult& now = env.result();
  py::dict info;
  info["scenario"] = now.scenario;
  info["step"] = now.steps;
  info["outcome"] = OutcomeName(step.outcome);
  info["reward_terms"] = Terms(step.reward);
  info["clearance"] = step.clearance;
  info["footstep"] = py::make_tuple(step.footstep.x(), step.footstep.y());
  py::dict mpc;
  mpc["solves"] = now.solves - before.solves;
  mpc["relaxed"] = now.solves_relaxed - before.solves_relaxed;
  mpc["infeasible"] = now.solves_infeasible - before.solves_infeasible;
  mpc["failed"] = now.solves_failed - before.solves_failed;
  mpc["not_converged"] = now.solves_not_converged - before.solves_not_converged;
  info["mpc"] = mpc;
  if (step.terminated || step.truncated) {
    py::dict episode;
    episode["reward"] = now.reward;
    episode["steps"] = now.steps;
    episode["time_s"] = now.time_s;
    episode["outcome"] = OutcomeName(now.outcome);
    episode["min_clearance"] = now.min_clearance;
    info["episode"] = episode;
  }
  return info;
}

const double* ActionRows(const py::array_t<double, py::array::c_style | py::array::forcecast>& actions, int rows,
                         const char* what) {
  if (actions.ndim() < 1 || actions.shape(actions.ndim() - 1) != 2 || actions.size() != 2L * rows)
    throw py::value_error(std::string(what) + ": expected " + std::to_string(rows) + " actions (d_c, phi_c), got shape " +
                          py::str(py::cast(std::vector<py::ssize_t>(actions.shape(), actions.shape() + actions.ndim())))
                              .cast<std::string>());
  return actions.data();
}

}  // namespace

void Raise(const Status& status) { throw py::value_error(status.message()); }

std::vector<Scenario> ScenariosFrom(const py::object& source) {
  std::vector<Scenario> scenarios;
  auto add = [&](const StatusOr<std::vector<Scenario>>& loaded) {
    if (!loaded.ok()) Raise(loaded.status());
    scenarios.insert(scenarios.end(), loaded.value().begin(), loaded.value().end());
  };
  if (py::isinstance<py::str>(source)) {
    add(LoadSuite(source.cast<std::string>()));
  } else {
    // A list of YAML texts (the Python side turns scenario dicts into YAML first).
    int index = 0;
    for (const auto& item : source) {
      add(ParseScenarios(item.cast<std::string>(), "scenarios[" + std::to_string(index) + "]"));
      ++index;
    }
  }
  if (scenarios.empty()) throw py::value_error("no scenarios given");
  return scenarios;
}

EnvParts MakeEnvParts(const EnvConfig& config) {
  auto controller = MakeController("policy", config.stack);
  if (!controller.ok()) Raise(controller.status());
  auto walker = MakeWalker(config.walker, config.stack);
  if (!walker.ok()) Raise(walker.status());
  return {std::move(controller.value()), std::move(walker.value())};
}

void AttachGuide(const EnvConfig& config, NavigationEnv& env) {
  if (config.guide_view.empty()) return;
  env.SetGuide(std::make_unique<RrtExpertPlanner>(GuideRrtParams(env.subgoal_params(), config.guide_view)),
               config.guide_correction);
}

py::dict ObservationDict(const Observation& observation) {
  py::array_t<uint8_t> grid({OccupancyGrid::kCells, OccupancyGrid::kCells});
  py::array_t<double> scalars(kScalarCount);
  CopyObservation(observation, grid.mutable_data(), scalars.mutable_data());
  py::dict d;
  d["grid"] = grid;
  d["scalars"] = scalars;
  return d;
}

Observation ObservationFrom(const py::dict& observation) {
  if (!observation.contains("grid") || !observation.contains("scalars"))
    throw py::value_error("observation: expected a dict with 'grid' and 'scalars'");
  auto grid = py::array_t<uint8_t, py::array::c_style | py::array::forcecast>::ensure(observation["grid"]);
  auto scalars = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(observation["scalars"]);
  if (!grid || grid.size() != OccupancyGrid::kSize)
    throw py::value_error("observation['grid']: expected 64 x 64 cells");
  if (!scalars || scalars.size() != kScalarCount)
    throw py::value_error("observation['scalars']: expected " + std::to_string(kScalarCount) + " values");
  Observation out;
  std::memcpy(&out.grid.at(0, 0), grid.data(), OccupancyGrid::kSize);
  std::copy(scalars.data(), scalars.data() + kScalarCount, out.scalars.begin());
  return out;
}

// ---------------------------------------------------------------------------------------------

Env::Env(EnvConfig config, uint64_t seed) : config_(std::move(config)), parts_(MakeEnvParts(config_)), rng_(seed) {
  env_ = std::make_unique<NavigationEnv>(*parts_.controller, *parts_.walker, config_.episode, config_.reward,
                                         OccupancyGridParams{}, SubgoalParamsFor(config_.stack));
  AttachGuide(config_, *env_);
}

int Env::ScenarioIndex(const py::object& scenario) {
  const int count = static_cast<int>(config_.scenarios.size());
  if (scenario.is_none()) return rng_.UniformInt(0, count - 1);
  if (py::isinstance<py::str>(scenario)) {
    const auto name = scenario.cast<std::string>();
    for (int i = 0; i < count; ++i)
      if (config_.scenarios[i].name == name) return i;
    throw py::value_error("reset: no scenario named '" + name + "'");
  }
  const int index = scenario.cast<int>();
  if (index < 0 || index >= count)
    throw py::value_error("reset: scenario index " + std::to_string(index) + " outside [0, " + std::to_string(count) + ")");
  return index;
}

void Env::StartEpisode(int scenario_index) {
  episode_seed_ = rng_.NextU64();
  ++episode_;
  py::gil_scoped_release release;
  env_->Reset(config_.scenarios[scenario_index], episode_seed_);
  before_step_ = env_->result();
  walked_.assign(1, env_->walker_state().com.position);
}

py::tuple Env::Reset(std::optional<uint64_t> seed, const py::object& scenario) {
  if (seed) rng_ = DeterministicRng(*seed);
  const int index = ScenarioIndex(scenario);
  StartEpisode(index);
  py::dict info;
  info["scenario"] = config_.scenarios[index].name;
  info["scenario_index"] = index;
  info["episode_seed"] = episode_seed_;
  return py::make_tuple(ObservationDict(env_->observation()), info);
}

py::tuple Env::Step(const py::object& action) {
  if (!started()) throw py::value_error("step: call reset() first");
  if (env_->done()) throw py::value_error("step: the episode has ended; call reset()");
  before_step_ = env_->result();
  const StepResult* step = nullptr;
  if (py::isinstance<SubgoalCommand>(action)) {
    const SubgoalCommand command = action.cast<SubgoalCommand>();
    py::gil_scoped_release release;
    step = &env_->Step(command);
  } else {
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(action);
    if (!a) throw py::value_error("step: expected an action (d_c, phi_c) or a carrot.Command");
    const double* d = ActionRows(a, 1, "step");
    const SubgoalAction subgoal{d[0], d[1]};
    py::gil_scoped_release release;
    step = &env_->Step(subgoal);
  }
  walked_.push_back(env_->walker_state().com.position);
  return py::make_tuple(ObservationDict(env_->observation()), step->reward.total, step->terminated, step->truncated,
                        StepInfo(*env_, *step, before_step_));
}

double Env::StepLoop(const py::array_t<double, py::array::c_style | py::array::forcecast>& actions) {
  if (!started()) throw py::value_error("step_loop: call reset() first");
  const int rows = actions.ndim() == 2 ? static_cast<int>(actions.shape(0)) : 0;
  const double* d = ActionRows(actions, rows, "step_loop");
  const auto start = std::chrono::steady_clock::now();
  for (int t = 0; t < rows; ++t) {
    if (env_->done()) StartEpisode(ScenarioIndex(py::none()));
    py::gil_scoped_release release;
    env_->Step(SubgoalAction{d[2 * t], d[2 * t + 1]});
  }
  return Seconds(start);
}

py::array_t<uint8_t> Env::Render(const std::string& view, int pixels_per_metre, int width, int height) {
  if (!started()) throw py::value_error("render: call reset() first");
  auto* body = dynamic_cast<MujocoWalker*>(parts_.walker.get());
  const std::string chosen = !view.empty() ? view : body ? "frame" : "map";
  if (chosen == "map") return RenderMap(pixels_per_metre);
  if (chosen != "frame") throw py::value_error("render: view must be 'map' or 'frame', not '" + view + "'");
  if (!body) throw py::value_error("render: view 'frame' needs walker='mujoco'");
  const Scenario& scenario = env_->scenario();
  auto frame = body->RenderFrame(scenario.obstacles, scenario.goal, config_.episode.goal_tolerance, width, height);
  if (!frame.ok()) Raise(frame.status());
  py::array_t<uint8_t> image({frame->height, frame->width, 3});
  std::memcpy(image.mutable_data(), frame->rgb.data(), frame->rgb.size());
  return image;
}

py::array_t<uint8_t> Env::RenderMap(int pixels_per_metre) const {
  const Scenario& scenario = env_->scenario();
  const WalkerState& walker = env_->walker_state();
  // The view: start, goal, obstacle centres, the path and the robot, with 1 m around them.
  Eigen::Vector2d low = scenario.start.cwiseMin(scenario.goal), high = scenario.start.cwiseMax(scenario.goal);
  for (const auto& p : walked_) low = low.cwiseMin(p), high = high.cwiseMax(p);
  for (const auto& o : scenario.obstacles) {
    low = low.cwiseMin(o.bounds().min), high = high.cwiseMax(o.bounds().max);
  }
  low.array() -= 1.0;
  high.array() += 1.0;
  const int ppm = std::clamp(pixels_per_metre, 4, 200);
  const int width = std::min(2048, static_cast<int>(std::ceil((high.x() - low.x()) * ppm)));
  const int height = std::min(2048, static_cast<int>(std::ceil((high.y() - low.y()) * ppm)));
  py::array_t<uint8_t> image({height, width, 3});
  uint8_t* px = image.mutable_data();
  auto world = [&](int row, int col) {
    return Eigen::Vector2d(low.x() + (col + 0.5) / ppm, high.y() - (row + 0.5) / ppm);
  };
  auto paint = [&](int row, int col, uint8_t r, uint8_t g, uint8_t b) {
    if (row < 0 || row >= height || col < 0 || col >= width) return;
    uint8_t* p = px + (static_cast<std::size_t>(row) * width + col) * 3;
    p[0] = r, p[1] = g, p[2] = b;
  };
  auto disc = [&](const Eigen::Vector2d& centre, double radius, uint8_t r, uint8_t g, uint8_t b) {
    const int col0 = static_cast<int>((centre.x() - low.x()) * ppm), row0 = static_cast<int>((high.y() - centre.y()) * ppm);
    const int reach = static_cast<int>(std::ceil(radius * ppm)) + 1;
    for (int row = row0 - reach; row <= row0 + reach; ++row)
      for (int col = col0 - reach; col <= col0 + reach; ++col)
        if ((world(row, col) - centre).norm() <= radius) paint(row, col, r, g, b);
  };
  for (int row = 0; row < height; ++row)
    for (int col = 0; col < width; ++col) {
      const Eigen::Vector2d p = world(row, col);
      const bool grid_line = std::fabs(p.x() - std::round(p.x())) < 0.5 / ppm || std::fabs(p.y() - std::round(p.y())) < 0.5 / ppm;
      if (scenario.Clearance(p) <= 0.0) paint(row, col, 90, 90, 90);
      else if (grid_line) paint(row, col, 232, 232, 232);
      else paint(row, col, 255, 255, 255);
    }
  disc(scenario.goal, config_.episode.goal_tolerance, 40, 170, 60);
  for (std::size_t i = 0; i < walked_.size(); ++i) disc(walked_[i], 0.05, 40, 90, 200);
  disc(walker.com.position, config_.episode.robot_radius, 210, 50, 40);
  for (double s = 0.0; s <= 0.5; s += 0.5 / ppm)
    disc(walker.com.position + s * Eigen::Vector2d(std::cos(walker.heading), std::sin(walker.heading)), 0.02, 20, 20, 20);
  return image;
}

// ---------------------------------------------------------------------------------------------

VectorEnv::VectorEnv(EnvConfig config, int size, uint64_t seed, int threads)
    : config_(std::move(config)),
      batch_(size, [this]() { return MakeEnvParts(config_); }, threads, config_.episode, config_.reward,
             SubgoalParamsFor(config_.stack)),
      rng_(seed) {
  for (int i = 0; i < batch_.size(); ++i) AttachGuide(config_, batch_.env(i));
}

void VectorEnv::StartEpisode(int i) {
  const int index = rng_.UniformInt(0, static_cast<int>(config_.scenarios.size()) - 1);
  batch_.Reset(i, config_.scenarios[index], rng_.NextU64());
}

std::vector<SubgoalAction> VectorEnv::Actions(const double* data) const {
  std::vector<SubgoalAction> actions(size());
  for (int i = 0; i < size(); ++i) actions[i] = {data[2 * i], data[2 * i + 1]};
  return actions;
}

namespace {

struct BatchArrays {
  py::array_t<uint8_t> grid;
  py::array_t<double> scalars;
  explicit BatchArrays(int n)
      : grid({n, OccupancyGrid::kCells, OccupancyGrid::kCells}), scalars({n, static_cast<int>(kScalarCount)}) {}
  void Fill(int i, const Observation& observation) {
    CopyObservation(observation, grid.mutable_data() + static_cast<std::size_t>(i) * OccupancyGrid::kSize,
                    scalars.mutable_data() + static_cast<std::size_t>(i) * kScalarCount);
  }
  py::dict Dict() const {
    py::dict d;
    d["grid"] = grid;
    d["scalars"] = scalars;
    return d;
  }
};

}  // namespace

py::tuple VectorEnv::Reset(std::optional<uint64_t> seed) {
  if (seed) rng_ = DeterministicRng(*seed);
  BatchArrays obs(size());
  py::list names;
  for (int i = 0; i < size(); ++i) {
    StartEpisode(i);
    obs.Fill(i, batch_.env(i).observation());
    names.append(batch_.env(i).scenario().name);
  }
  py::dict info;
  info["scenario"] = names;
  return py::make_tuple(obs.Dict(), info);
}

py::tuple VectorEnv::Step(const py::array_t<double, py::array::c_style | py::array::forcecast>& actions) {
  const int n = size();
  const auto subgoals = Actions(ActionRows(actions, n, "VectorEnv.step"));
  std::vector<EpisodeResult> before(n);
  for (int i = 0; i < n; ++i) before[i] = batch_.env(i).result();
  {
    py::gil_scoped_release release;
    batch_.Step(subgoals);
  }
  BatchArrays obs(n);
  py::array_t<double> rewards(n);
  py::array_t<bool> terminated(n), truncated(n), final_mask(n);
  py::list outcomes, scenarios, final_observation, final_info;
  py::dict terms;  // one array per reward term, keyed as in StepInfo
  for (int i = 0; i < n; ++i) {
    const StepResult& step = batch_.last(i);
    rewards.mutable_at(i) = step.reward.total;
    terminated.mutable_at(i) = step.terminated;
    truncated.mutable_at(i) = step.truncated;
    const py::dict info = StepInfo(batch_.env(i), step, before[i]);
    for (auto item : info["reward_terms"].cast<py::dict>()) {
      if (!terms.contains(item.first)) terms[item.first] = py::array_t<double>(n);
      terms[item.first].cast<py::array_t<double>>().mutable_at(i) = item.second.cast<double>();
    }
    outcomes.append(info["outcome"]);
    scenarios.append(info["scenario"]);
    const bool ended = step.terminated || step.truncated;
    final_mask.mutable_at(i) = ended;
    if (ended) {
      final_observation.append(ObservationDict(batch_.env(i).observation()));
      final_info.append(info);
      StartEpisode(i);
    } else {
      final_observation.append(py::none());
      final_info.append(py::none());
    }
    obs.Fill(i, batch_.env(i).observation());
  }
  py::dict infos;
  infos["reward_terms"] = terms;
  infos["outcome"] = outcomes;
  infos["scenario"] = scenarios;
  infos["final_observation"] = final_observation;
  infos["_final_observation"] = final_mask;
  infos["final_info"] = final_info;
  infos["_final_info"] = final_mask;
  return py::make_tuple(obs.Dict(), rewards, terminated, truncated, infos);
}

double VectorEnv::StepLoop(const py::array_t<double, py::array::c_style | py::array::forcecast>& actions) {
  const int n = size();
  const int rows = actions.ndim() == 3 ? static_cast<int>(actions.shape(0)) : 0;
  const double* d = ActionRows(actions, rows * n, "VectorEnv.step_loop");
  const auto start = std::chrono::steady_clock::now();
  py::gil_scoped_release release;
  for (int t = 0; t < rows; ++t) {
    batch_.Step(Actions(d + static_cast<std::size_t>(t) * n * 2));
    for (int i = 0; i < n; ++i)
      if (batch_.env(i).done()) StartEpisode(i);
  }
  return Seconds(start);
}

}  // namespace carrot::python
