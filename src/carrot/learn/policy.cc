#include "carrot/learn/policy.h"

#include <dlfcn.h>
#include <torch/torch.h>

#include <nlohmann/json.hpp>

#include "carrot/learn/networks.h"
#include "carrot/learn/policy_impl.h"
#include "carrot/learn/replay.h"
#include "carrot/learn/squashed_gaussian.h"

namespace carrot::learn {

Policy::Policy(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Policy::~Policy() = default;

namespace {
NetworkConfig NetworkConfigFromJson(const nlohmann::json& json) {
  NetworkConfig c;
  c.channels = json.at("channels").get<std::array<int, 3>>();
  c.first_stride = json.at("first_stride").get<int>();
  c.encoder_hidden = json.at("encoder_hidden").get<int>();
  c.features = json.at("features").get<int>();
  c.hidden = json.at("hidden").get<std::array<int, 3>>();
  c.log_std_min = json.at("log_std_min").get<double>();
  c.log_std_max = json.at("log_std_max").get<double>();
  c.scalar_inputs = json.value("scalar_inputs", kScalarCountV1);  // absent: observation version 1
  if (c.scalar_inputs != kScalarCountV1 && c.scalar_inputs != kScalarCount)
    throw std::runtime_error("network 'scalar_inputs' must be 11 or 14, is " + std::to_string(c.scalar_inputs));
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
    torch::serialize::InputArchive actor;
    archive.read("actor", actor);
    impl->actor->load(actor);
    impl->actor->eval();
  } catch (const std::exception& e) {
    std::string what = e.what();
    what = what.substr(0, what.find('\n'));
    return Status::Error(name + ": cannot load the policy (" + what + ")");
  }
  return std::unique_ptr<Policy>(new Policy(std::move(impl)));
}

void Policy::Seed(uint64_t seed) { impl_->generator = at::detail::createCPUGenerator(seed); }

const std::string& Policy::metadata() const { return impl_->metadata; }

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
    : policy_(std::move(policy)), stochastic_(stochastic), subgoal_(subgoal) {}

void PolicyPlanner::Reset(const Scenario&, uint64_t seed) { policy_->Seed(seed); }

SubgoalCommand PolicyPlanner::Plan(const PlannerObservation& observation) {
  FillObservation(*observation.scenario, observation.walker, *observation.local_map, observation.previous_action,
                  &observation_);
  return CommandFromAction(policy_->Act(observation_, stochastic_), observation.walker, subgoal_);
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
