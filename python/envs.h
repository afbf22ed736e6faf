#pragma once
// The Python-facing environments: one NavigationEnv (Env) and an EnvBatch with autoreset
// (VectorEnv). They speak NumPy and Python dicts; the Gymnasium shape (spaces, reset/step
// tuples) is completed in python/carrot/__init__.py.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "carrot/stack/registry.h"
#include "carrot/sim/env_batch.h"
#include "carrot/world/generator.h"

namespace carrot::python {

namespace py = pybind11;

// What every env of one configuration shares.
struct EnvConfig {
  std::vector<Scenario> scenarios;  // an episode draws one uniformly, unless reset names one
  std::string walker = "lip";       // lip | mujoco
  StackOptions stack;
  EpisodeParams episode;
  RewardParams reward;
  // A guide (observation version 4, docs/mdp.md): local, memory or seen runs one in every env, as a
  // guided training does; empty: none. Actions are then corrections of its action over
  // guide_correction of the half range.
  std::string guide_view;
  double guide_correction = 1.0;
};

// Scenarios from a suite name, a path, or YAML texts (one scenario or a list per text).
std::vector<Scenario> ScenariosFrom(const py::object& source);
// Raises ValueError with carrot's one-line message.
[[noreturn]] void Raise(const Status& status);

// A controller and walker for `config` (the LMPC every planner runs on).
EnvParts MakeEnvParts(const EnvConfig& config);
// Gives `env` the guide `config` asks for (none when guide_view is empty).
void AttachGuide(const EnvConfig& config, NavigationEnv& env);

class Env {
 public:
  Env(EnvConfig config, uint64_t seed);

  // (observation dict, info dict). `seed` restarts the env's stream (scenario draw and episode
  // seeds); `scenario` picks one by index or name instead of drawing.
  py::tuple Reset(std::optional<uint64_t> seed, const py::object& scenario);
  // (observation, reward, terminated, truncated, info) for an action (d_c, phi_c) or a Command.
  py::tuple Step(const py::object& action);
  // An RGB image (H, W, 3) uint8. view "map": top-down, the scenario, the walked path and the
  // robot; "frame": the MuJoCo walker's camera (walker mujoco only); "" picks frame for mujoco.
  py::array_t<uint8_t> Render(const std::string& view, int pixels_per_metre, int width, int height);
  // Steps `actions` (T, 2) without returning to Python, resetting after each episode end.
  // Returns the wall seconds (the baseline of the Python step benchmark).
  double StepLoop(const py::array_t<double, py::array::c_style | py::array::forcecast>& actions);

  NavigationEnv& env() { return *env_; }
  const NavigationEnv& env() const { return *env_; }
  const EnvConfig& config() const { return config_; }
  long long episode() const { return episode_; }
  uint64_t episode_seed() const { return episode_seed_; }
  bool started() const { return episode_ > 0; }

 private:
  void StartEpisode(int scenario_index);
  int ScenarioIndex(const py::object& scenario);
  py::array_t<uint8_t> RenderMap(int pixels_per_metre) const;

  EnvConfig config_;
  EnvParts parts_;
  std::unique_ptr<NavigationEnv> env_;
  DeterministicRng rng_;
  long long episode_ = 0;
  uint64_t episode_seed_ = 0;
  EpisodeResult before_step_;                 // solve counts before the last step (per-step deltas)
  std::vector<Eigen::Vector2d> walked_;       // CoM at each step start (render)
};

class VectorEnv {
 public:
  VectorEnv(EnvConfig config, int size, uint64_t seed, int threads);

  int size() const { return batch_.size(); }
  // (batched observation dict, info dict).
  py::tuple Reset(std::optional<uint64_t> seed);
  // (observations, rewards, terminations, truncations, infos) with same-step autoreset: an env
  // whose episode ended returns the first observation of its next episode; the last one is in
  // infos["final_observation"][i] and its info in infos["final_info"][i].
  py::tuple Step(const py::array_t<double, py::array::c_style | py::array::forcecast>& actions);
  // Steps `actions` (T, size, 2) with the same autoreset without returning to Python; wall seconds.
  double StepLoop(const py::array_t<double, py::array::c_style | py::array::forcecast>& actions);

 private:
  void StartEpisode(int i);
  std::vector<SubgoalAction> Actions(const double* data) const;

  EnvConfig config_;
  EnvBatch batch_;
  DeterministicRng rng_;
};

// Observation as NumPy: {"grid": uint8 (64, 64), "scalars": float64 (19,)}, raw SI values.
py::dict ObservationDict(const Observation& observation);
// The inverse (for Policy.act on observations that came from Python).
Observation ObservationFrom(const py::dict& observation);

}  // namespace carrot::python
