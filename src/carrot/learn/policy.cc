#include "carrot/learn/policy.h"

#include <dlfcn.h>
#include <torch/torch.h>

#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>

#include "carrot/learn/networks.h"
#include "carrot/learn/policy_impl.h"
#include "carrot/learn/replay.h"
#include "carrot/learn/squashed_gaussian.h"
#include "carrot/learn/stored_tensors.h"
#include "carrot/planners/rrt_expert.h"

namespace carrot::learn {

Policy::Policy(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Policy::~Policy() = default;

namespace {

constexpr int kMaxStride = 8;       // the 64-cell grid still leaves one cell after three poolings
constexpr double kMaxLogStd = 20.0;  // |log_std| bound; exp(20) is already no policy's spread
// |weight| bound: trained weights are far below; with it, every layer's output stays finite.
constexpr double kMaxWeight = 1e4;

int IntIn(const nlohmann::json& value, const std::string& key, int low, int high) {
  if (!value.is_number_integer() || value.get<int64_t>() < low || value.get<int64_t>() > high)
    throw std::runtime_error("network '" + key + "' must be an integer in [" + std::to_string(low) + ", " +
                             std::to_string(high) + "]");
  return static_cast<int>(value.get<int64_t>());
}

std::array<int, 3> ThreeIn(const nlohmann::json& json, const std::string& key, int low, int high) {
  const nlohmann::json& value = json.at(key);
  if (!value.is_array() || value.size() != 3) throw std::runtime_error("network '" + key + "' must list 3 integers");
  return {IntIn(value[0], key, low, high), IntIn(value[1], key, low, high), IntIn(value[2], key, low, high)};
}

double LogStd(const nlohmann::json& json, const std::string& key) {
  const nlohmann::json& value = json.at(key);
  if (!value.is_number() || !(std::abs(value.get<double>()) <= kMaxLogStd))
    throw std::runtime_error("network '" + key + "' must be a number in [-20, 20]");
  return value.get<double>();
}

// The file's network description, refusing sizes outside the bounds above and NetworkConfig's.
NetworkConfig NetworkConfigFromJson(const nlohmann::json& json) {
  if (!json.is_object()) throw std::runtime_error("network description is not a JSON object");
  NetworkConfig c;
  c.channels = ThreeIn(json, "channels", 1, NetworkConfig::kMaxChannels);
  c.first_stride = IntIn(json.at("first_stride"), "first_stride", 1, kMaxStride);
  c.encoder_hidden = IntIn(json.at("encoder_hidden"), "encoder_hidden", 1, NetworkConfig::kMaxWidth);
  c.features = IntIn(json.at("features"), "features", 1, NetworkConfig::kMaxWidth);
  c.hidden = ThreeIn(json, "hidden", 1, NetworkConfig::kMaxWidth);
  c.log_std_min = LogStd(json, "log_std_min");
  c.log_std_max = LogStd(json, "log_std_max");
  if (!(c.log_std_min < c.log_std_max)) throw std::runtime_error("network 'log_std_min' must be below 'log_std_max'");
  c.scalar_inputs = json.contains("scalar_inputs") ? IntIn(json["scalar_inputs"], "scalar_inputs", 0, kScalarCount)
                                                   : kScalarCountV1;  // absent: observation version 1
  if (ObservationVersion(c.scalar_inputs) == 0)
    throw std::runtime_error("network 'scalar_inputs' must be 11, 14, 17 or 19 (observation version 1 to 4), is " +
                             std::to_string(c.scalar_inputs));
  if (json.contains("guide_correction")) {  // absent: 1, the whole range
    const nlohmann::json& value = json["guide_correction"];
    if (!value.is_number() || !(value.get<double>() > 0.0 && value.get<double>() <= 1.0))
      throw std::runtime_error("network 'guide_correction' must be a number in (0, 1]");
    c.guide_correction = value.get<double>();
  }
  if (json.contains("guide_view")) {  // absent: local, the only view before there was a choice
    const nlohmann::json& value = json["guide_view"];
    if (!value.is_string() || !IsGuideView(value.get<std::string>()))
      throw std::runtime_error("network 'guide_view' must be " + GuideViewList());
    c.guide_view = value.get<std::string>();
  }
  return c;
}

}  // namespace

StatusOr<std::unique_ptr<Policy>> Policy::Load(const std::filesystem::path& path) {
  const std::string name = path.string();
  if (!std::filesystem::is_regular_file(path)) return Status::Error(name + ": no such policy file");
  auto impl = std::make_unique<Impl>();
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(name);
    c10::IValue format, version, network, metadata;
    if (!archive.try_read("format", format) || !format.isString() || format.toStringRef() != kPolicyFormat) {
      return Status::Error(name + ": not a carrot policy file (no 'format' = '" + std::string(kPolicyFormat) + "')");
    }
    if (!archive.try_read("format_version", version) || !version.isInt() || version.toInt() != kPolicyFormatVersion) {
      return Status::Error(name + ": unsupported policy format version");
    }
    if (!archive.try_read("network", network) || !network.isString()) {
      return Status::Error(name + ": policy file has no network description");
    }
    const NetworkConfig config = NetworkConfigFromJson(nlohmann::json::parse(network.toStringRef()));
    if (archive.try_read("metadata", metadata) && metadata.isString()) impl->metadata = metadata.toStringRef();
    impl->config = config;
    impl->actor = Actor(config);
    // Loading takes each tensor as stored, so the shapes and types the description implies are
    // checked afterwards: a mismatch would only fail at the first Act.
    const TensorShapes shapes = ShapesOf(*impl->actor);
    torch::serialize::InputArchive actor;
    archive.read("actor", actor);
    impl->actor->load(actor);
    impl->actor->eval();
    for (const auto& parameter : impl->actor->named_parameters()) {
      const torch::Tensor& value = parameter.value();
      const std::string field = name + ": policy parameter '" + parameter.key() + "'";
      if (const std::string problem = ShapeOrStorageProblem(value, shapes.at(parameter.key())); !problem.empty())
        return Status::Error(field + " " + problem);
      if (!torch::isfinite(value).all().item<bool>() || value.abs().max().item<float>() > kMaxWeight)
        return Status::Error(field + " holds a non-finite number or one beyond 1e4");
    }
  } catch (const std::exception& e) {
    std::string what = e.what();
    what = what.substr(0, what.find('\n'));
    return Status::Error(name + ": cannot load the policy (" + what + ")");
  }
  return std::unique_ptr<Policy>(new Policy(std::move(impl)));
}

void Policy::Seed(uint64_t seed) { impl_->generator = at::detail::createCPUGenerator(seed); }

const std::string& Policy::metadata() const { return impl_->metadata; }

bool Policy::guided() const { return ObservationVersion(impl_->config.scalar_inputs) == kGuidedObservationVersion; }

double Policy::guide_correction() const { return impl_->config.guide_correction; }

const std::string& Policy::guide_view() const { return impl_->config.guide_view; }

SubgoalAction Policy::Act(const Observation& observation, bool stochastic) {
  c10::InferenceMode inference;
  const torch::Tensor grid = GridTensor(observation.grid);
  const torch::Tensor scalars = ScalarTensor(observation.scalars);
  const GaussianOutput g = impl_->actor->forward(grid, scalars);
  const torch::Tensor a =
      stochastic ? SampleSquashed(g.mean, g.log_std, impl_->generator).action : torch::tanh(g.mean);
  const float* p = a.data_ptr<float>();
  return ActionFromNormalised(p[0], p[1]);
}

PolicyPlanner::PolicyPlanner(std::unique_ptr<Policy> policy, bool stochastic, const SubgoalParams& subgoal)
    : policy_(std::move(policy)), stochastic_(stochastic), subgoal_(subgoal) {
  if (policy_->guided()) guide_ = std::make_unique<RrtExpertPlanner>(GuideRrtParams(subgoal_, policy_->guide_view()));
}

PolicyPlanner::~PolicyPlanner() = default;

void PolicyPlanner::Reset(const Scenario& scenario, uint64_t seed) {
  policy_->Seed(seed);
  if (guide_) guide_->Reset(scenario, seed);
}

SubgoalCommand PolicyPlanner::Plan(const PlannerObservation& observation) {
  FillObservation(*observation.scenario, observation.walker, *observation.local_map, observation.previous_action,
                  observation.progress, observation.step, &observation_);
  if (!guide_) return CommandFromAction(policy_->Act(observation_, stochastic_), observation.walker, subgoal_);
  // As NavigationEnv does for a guided training (SetGuide): the guide plans first, the policy corrects it.
  const SubgoalAction guide = guide_->Plan(observation).action;
  SetGuideScalars(guide, &observation_);
  return CommandFromAction(
      GuidedAction(guide, policy_->Act(observation_, stochastic_), subgoal_, policy_->guide_correction()),
      observation.walker, subgoal_);
}

StatusOr<std::unique_ptr<SubgoalPlanner>> MakePolicyPlanner(const std::string& path, bool stochastic,
                                                            const SubgoalParams& subgoal) {
  auto policy = Policy::Load(path);
  if (!policy.ok()) return policy.status();
  return std::unique_ptr<SubgoalPlanner>(std::make_unique<PolicyPlanner>(std::move(policy).value(), stochastic, subgoal));
}

void SetTorchThreads(int threads) {
  threads = std::max(1, threads);
  torch::set_num_threads(threads);
  // OpenBLAS (Debian's pthread build) keeps its own worker threads, which spin beside LibTorch's
  // and doubled the time of an update on two cores. Its setter is looked up at run time, so
  // carrot does not depend on which BLAS is installed.
  using SetThreads = void (*)(int);
  if (auto* set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(threads);
}

}  // namespace carrot::learn
