// The `carrot._carrot` extension: environments, planners, policies, scenarios and suite runs.
// python/carrot/__init__.py wraps it in the Gymnasium API; docs/python.md documents both.
#include <malloc.h>
#include <pybind11/stl.h>

#include <filesystem>

#include "carrot/core/data_path.h"
#include "carrot/eval/metrics.h"
#include "carrot/eval/run_json.h"
#include "carrot/eval/runner.h"
#include "carrot/learn/policy.h"
#include "carrot/planners/rrt_expert.h"
#include "carrot/world/scenario_io.h"
#include "envs.h"

namespace carrot::python {
namespace {

// Keyword options shared by Env, VectorEnv and run(); unknown keys are an error.
EnvConfig ConfigFrom(const py::object& source, const std::string& walker, const py::dict& options) {
  EnvConfig config;
  config.scenarios = ScenariosFrom(source);
  config.walker = walker;
  for (auto item : options) {
    const auto key = item.first.cast<std::string>();
    const py::handle value = item.second;
    if (key == "max_steps") config.episode.max_steps = value.cast<int>();
    else if (key == "mpc_rate_hz") config.episode.mpc_rate_hz = value.cast<double>();
    else if (key == "goal_tolerance") config.episode.goal_tolerance = value.cast<double>();
    else if (key == "velocity_noise") config.stack.disturbances.velocity_noise = value.cast<double>();
    else if (key == "push_probability") config.stack.disturbances.push_probability = value.cast<double>();
    else if (key == "push_magnitude") config.stack.disturbances.push_magnitude = value.cast<double>();
    else if (key == "reward") {
      const auto name = value.cast<std::string>();
      const auto variant = ParseRewardVariant(name);
      if (!variant) throw py::value_error("reward '" + name + "' is not a variant (" + RewardVariantList() + ")");
      config.reward.variant = *variant;
    } else if (key == "guide_view") {
      if (!value.is_none() && !py::isinstance<py::str>(value)) throw py::type_error("guide_view must be a string or None");
      config.guide_view = value.is_none() ? std::string() : value.cast<std::string>();
      if (!config.guide_view.empty() && !IsGuideView(config.guide_view))
        throw py::value_error("guide_view must be " + GuideViewList() + " (or None), is '" + config.guide_view + "'");
    } else if (key == "guide_correction") {
      if (!py::isinstance<py::float_>(value) && !py::isinstance<py::int_>(value))
        throw py::type_error("guide_correction must be a number");
      config.guide_correction = value.cast<double>();
    } else
      throw py::type_error("unknown option '" + key +
                           "' (known: max_steps, mpc_rate_hz, goal_tolerance, velocity_noise, push_probability, "
                           "push_magnitude, reward, guide_view, guide_correction)");
  }
  if (!(config.guide_correction > 0.0 && config.guide_correction <= 1.0))
    throw py::value_error("guide_correction must be in (0, 1]");
  if (config.guide_view.empty() && config.guide_correction != 1.0)
    throw py::value_error("guide_correction needs guide_view");
  if (config.episode.max_steps < 1) throw py::value_error("max_steps must be at least 1");
  if (config.episode.mpc_rate_hz < 2.5) throw py::value_error("mpc_rate_hz must be at least 2.5");
  return config;
}

// A committed policy's short name (policies/NAME/policy.pt, found from any working directory)
// or a policy file; empty: the committed sac-demo.
std::string PolicyPath(const std::string& name_or_path) {
  if (name_or_path.empty()) return PolicyPath("sac-demo");
  const std::filesystem::path path(name_or_path);
  if (path.has_extension() || path.has_parent_path() || std::filesystem::exists(path)) return name_or_path;
  return FindDataPath(std::filesystem::path("policies") / name_or_path / "policy.pt").string();
}

class PyPolicy {
 public:
  explicit PyPolicy(const std::string& name_or_path) : path_(PolicyPath(name_or_path)) {
    auto loaded = learn::Policy::Load(path_);
    if (!loaded.ok()) Raise(loaded.status());
    policy_ = std::move(loaded.value());
  }
  py::array_t<double> Act(const py::dict& observation, bool deterministic) {
    const Observation obs = ObservationFrom(observation);
    if (policy_->guided() && obs.scalars[kGuideDistance] == 0.0 && obs.scalars[kGuideDirection] == 0.0) {
      // Its action corrects the guide's, which an env without a guide leaves at 0 (docs/python.md).
      Raise(Status::Error(path_ + ": a guided policy acts on observations of an env with its guide; this one carries "
                                  "no guide action: make the env with guide_view='" + policy_->guide_view() +
                                  "', guide_correction=" + std::to_string(policy_->guide_correction())));
    }
    SubgoalAction action;
    {
      py::gil_scoped_release release;
      action = policy_->Act(obs, !deterministic);
    }
    py::array_t<double> out(2);
    out.mutable_at(0) = action.distance;
    out.mutable_at(1) = action.direction;
    return out;
  }
  void Seed(uint64_t seed) { policy_->Seed(seed); }
  bool guided() const { return policy_->guided(); }
  std::string guide_view() const { return policy_->guided() ? policy_->guide_view() : std::string(); }
  double guide_correction() const { return policy_->guide_correction(); }
  const std::string& metadata() const { return policy_->metadata(); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::unique_ptr<learn::Policy> policy_;
};

// A model-based or learned subgoal planner that commands an Env. It restarts with each new
// episode of the env it is asked about.
class PyPlanner {
 public:
  PyPlanner(const std::string& name, const std::string& policy, bool stochastic, const RrtParams& rrt) : name_(name) {
    StackOptions options;
    options.rrt = rrt;
    options.stochastic = stochastic;
    if (name == "policy") options.policy_path = PolicyPath(policy);
    auto made = MakePlanner(name, options);
    if (!made.ok()) Raise(made.status());
    planner_ = std::move(made.value());
  }
  SubgoalCommand Plan(Env& env) {
    if (!env.started()) throw py::value_error("plan: reset the env first");
    py::gil_scoped_release release;
    if (&env != last_env_ || env.episode() != last_episode_) {
      planner_->Reset(env.env().scenario(), env.episode_seed());
      last_env_ = &env;
      last_episode_ = env.episode();
    }
    return planner_->Plan(env.env().planner_observation());
  }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  std::unique_ptr<SubgoalPlanner> planner_;
  const Env* last_env_ = nullptr;
  long long last_episode_ = -1;
};

std::vector<std::string> YamlTexts(const std::vector<Scenario>& scenarios) {
  std::vector<std::string> texts;
  for (const auto& s : scenarios) texts.push_back(ScenarioToYaml(s));
  return texts;
}

std::string Run(const std::string& planner, const py::object& suite, int trials, uint64_t seed, const std::string& walker,
                const std::string& policy, bool stochastic, int threads, const py::dict& options) {
  if (options.contains("guide_view") || options.contains("guide_correction"))
    throw py::value_error("run: guide_view and guide_correction are env options; a guided policy's planner runs its own guide");
  const EnvConfig config = ConfigFrom(suite, walker, options);
  RunRequest request;
  request.planner = planner;
  request.walker = walker;
  request.trials = trials;
  request.seed = seed;
  request.threads = threads;
  StackOptions stack = config.stack;
  stack.stochastic = stochastic;
  if (planner == "policy") stack.policy_path = PolicyPath(policy);
  request.make_stack = MakeStackFactory(stack);
  request.episode = config.episode;
  request.reward = config.reward;
  if (trials < 1) throw py::value_error("trials must be at least 1");
  StatusOr<std::vector<EpisodeResult>> results = Status::Ok();
  {
    py::gil_scoped_release release;
    results = RunSuite(config.scenarios, request);
  }
  if (!results.ok()) Raise(results.status());
  const std::string source = py::isinstance<py::str>(suite) ? suite.cast<std::string>() : "scenarios";
  return RunJson(Summarise(results.value(), planner, source), results.value(), false);
}

}  // namespace
}  // namespace carrot::python

PYBIND11_MODULE(_carrot, m) {
  using namespace carrot;
  using namespace carrot::python;
  // As in the CLI: large LibTorch buffers stay in the heap instead of fresh mmap pages.
  mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);

  m.doc() = "carrot's C++ core (use the `carrot` package, not this module)";
  m.attr("SCALAR_NAMES") = [] {
    std::vector<std::string> names;
    for (const char* n : ScalarNames()) names.emplace_back(n);
    return names;
  }();
  m.attr("GRID_CELLS") = OccupancyGrid::kCells;
  m.attr("MAX_DISTANCE") = SubgoalParams{}.max_distance;
  m.attr("MAX_DIRECTION") = SubgoalParams{}.max_direction;
  m.attr("PLANNERS") = PlannerNames();
  m.attr("WALKERS") = WalkerNames();
  m.attr("STRESS_FAMILIES") = StressFamilies();
  m.attr("WALLS_FAMILIES") = WallsFamilies();

  py::class_<SubgoalCommand>(m, "Command", "A planner's subgoal: MPC target, turning rates and the polar action")
      .def_property_readonly("action", [](const SubgoalCommand& c) { return py::make_tuple(c.action.distance, c.action.direction); })
      .def_property_readonly("target", [](const SubgoalCommand& c) { return py::make_tuple(c.target.x(), c.target.y()); })
      .def_property_readonly("turn_rates", [](const SubgoalCommand& c) { return std::vector<double>(c.turn_rates.begin(), c.turn_rates.end()); });

  py::class_<Env>(m, "Env")
      .def(py::init([](const py::object& source, const std::string& walker, uint64_t seed, const py::dict& options) {
             return std::make_unique<Env>(ConfigFrom(source, walker, options), seed);
           }),
           py::arg("source"), py::arg("walker"), py::arg("seed"), py::arg("options"))
      .def("reset", &Env::Reset, py::arg("seed") = py::none(), py::arg("scenario") = py::none())
      .def("step", &Env::Step, py::arg("action"))
      .def("render", &Env::Render, py::arg("view") = "", py::arg("pixels_per_metre") = 40, py::arg("width") = 640,
           py::arg("height") = 480)
      .def("step_loop", &Env::StepLoop, py::arg("actions"))
      .def_property_readonly("scenario_names", [](const Env& e) {
        std::vector<std::string> names;
        for (const auto& s : e.config().scenarios) names.push_back(s.name);
        return names;
      })
      .def_property_readonly("scenario_yaml", [](const Env& e) { return ScenarioToYaml(e.env().scenario()); })
      .def_property_readonly("walker_state", [](const Env& e) {
        const WalkerState& w = e.env().walker_state();
        py::dict d;
        d["position"] = py::make_tuple(w.com.position.x(), w.com.position.y());
        d["velocity"] = py::make_tuple(w.com.velocity.x(), w.com.velocity.y());
        d["heading"] = w.heading;
        d["turn_rate"] = w.turn_rate;
        d["stance"] = w.stance == Stance::kLeft ? "left" : "right";
        d["time"] = w.time;
        return d;
      })
      .def_property_readonly("episode_result", [](const Env& e) {
        return RunJson(Summarise({e.env().result()}, "python", "env"), {e.env().result()}, false);
      });

  py::class_<VectorEnv>(m, "VectorEnv")
      .def(py::init([](const py::object& source, const std::string& walker, int size, uint64_t seed, int threads,
                       const py::dict& options) {
             if (size < 1) throw py::value_error("VectorEnv: num_envs must be at least 1");
             return std::make_unique<VectorEnv>(ConfigFrom(source, walker, options), size, seed, threads);
           }),
           py::arg("source"), py::arg("walker"), py::arg("size"), py::arg("seed"), py::arg("threads"), py::arg("options"))
      .def_property_readonly("num_envs", &VectorEnv::size)
      .def("reset", &VectorEnv::Reset, py::arg("seed") = py::none())
      .def("step", &VectorEnv::Step, py::arg("actions"))
      .def("step_loop", &VectorEnv::StepLoop, py::arg("actions"));

  py::class_<PyPlanner>(m, "Planner")
      .def(py::init([](const std::string& name, const std::string& policy, bool stochastic) {
             return std::make_unique<PyPlanner>(name, policy, stochastic, RrtParams{});
           }),
           py::arg("name"), py::arg("policy") = "", py::arg("stochastic") = false)
      .def_property_readonly("name", &PyPlanner::name)
      .def("plan", &PyPlanner::Plan, py::arg("env"));

  py::class_<PyPolicy>(m, "Policy")
      .def(py::init<const std::string&>(), py::arg("name_or_path"))
      .def("act", &PyPolicy::Act, py::arg("observation"), py::arg("deterministic") = true)
      .def("seed", &PyPolicy::Seed, py::arg("seed"))
      .def_property_readonly("metadata_json", &PyPolicy::metadata)
      .def_property_readonly("guided", &PyPolicy::guided)
      .def_property_readonly("guide_view", &PyPolicy::guide_view)
      .def_property_readonly("guide_correction", &PyPolicy::guide_correction)
      .def_property_readonly("path", &PyPolicy::path);

  m.def("normalise_scalars", [](const py::array_t<double, py::array::c_style | py::array::forcecast>& scalars) {
    if (scalars.size() % kScalarCount != 0 || scalars.size() == 0)
      throw py::value_error("normalise_scalars: expected (..., " + std::to_string(kScalarCount) + ") values");
    py::array_t<float> out(std::vector<py::ssize_t>(scalars.shape(), scalars.shape() + scalars.ndim()));
    for (py::ssize_t row = 0; row < scalars.size() / kScalarCount; ++row) {
      std::array<double, kScalarCount> raw;
      std::copy(scalars.data() + row * kScalarCount, scalars.data() + (row + 1) * kScalarCount, raw.begin());
      const auto normalised = NormalisedScalars(raw);
      std::copy(normalised.begin(), normalised.end(), out.mutable_data() + row * kScalarCount);
    }
    return out;
  });
  m.def("suite_yaml", [](const py::object& source) { return YamlTexts(ScenariosFrom(source)); }, py::arg("source"));
  m.def("generate_suite_yaml", [](const std::string& kind, uint64_t seed) {
    const auto named = FindNamedSuite(kind);
    if (!named) throw py::value_error("suite kind: " + NamedSuiteList());
    return YamlTexts(GenerateSuite(named->kind, seed));
  }, py::arg("kind"), py::arg("seed"));
  m.def("run_json", &Run, py::arg("planner"), py::arg("suite"), py::arg("trials"), py::arg("seed"), py::arg("walker"),
        py::arg("policy"), py::arg("stochastic"), py::arg("threads"), py::arg("options"));
}
